"""`tethered-sim robustness`: where each controller stops tracking when the truth departs from its model.

One factor at a time from a nominal truth (the paper's task, case a, on the elastic tether with the default
2 mm Dyneema, slack allowed: sim.on_slack = continue): the tether's axial stiffness, the rotor time constant
(alone: thrust in [0, 40] N, no torque limits, no winch lag) and the wind (W20 of MIL-F-8785C: mean wind W20
along x and the low-altitude Dryden gusts at h = 3 m for that W20, drag on the vehicle; W20 = 0 is still air,
which drags the vehicle moving with the platform), with the observer (as designed) and with state feedback
(the laws' own robustness: the observer's attitude W_R takes the drag in the accelerometer for tension); and,
on the rigid truth (sim.on_slack = stop), a constant accelerometer bias along the body x axis: what an
unmodelled force d = m_R b does to the observer alone (the specific force it cannot explain), the dynamics
untouched.
Each setting runs for our law (as the paper has it, and with case b's integral term), our law with the
extensions beyond the paper (EXTENSION), the hierarchical baseline with high and low gains (controller.kind =
baseline) and the faithful baseline (controller.kind = faithful_baseline), on every factor (the extended law's
and the faithful baseline's steps on the truth models: derivation/step_ext.py build_truths). A setting the
schema refuses would be recorded as not run, with the schema's reason. A run loses tracking when,
after metrics.settle_time, the vehicle's position in the platform frame is more than POSITION_LIMIT from
the desired one or the tension more than TENSION_LIMIT from the desired one, or when it stops; it goes
slack when the tether's tension is zero at some step (or, on the rigid truth, when the run stops because the
link would push). The runs go on the lane-batched kernels; the steps without one (the extensions', the faithful
baseline's) run one by one through the same engine (sim.batch.run_batch).

Output (through OutputDir): robustness.md (the boundaries and every run), robustness.json, one figure per
factor (position and tension errors against the factor, the limits, slack marked).
"""
from __future__ import annotations

import math
import time
from typing import NamedTuple

import numpy as np

from ..config import load_config
from ..errors import ConfigError
from ..results.files import summary_json
from ..results.outdir import OutputDir
from ..sim.log import col
from ..world.wind import mil_f_8785c_low_altitude
from .extension_runs import SWITCHES
from .measures import position_error

__all__ = ["CONTROLLERS", "EXTENSION", "FACTORS", "POSITION_LIMIT", "TENSION_LIMIT", "Setting", "boundaries",
           "boundary_text", "evaluate", "not_run", "report_dir", "run_settings", "settings", "write_report"]

POSITION_LIMIT = 0.05        # m, position error after settling
TENSION_LIMIT = 0.25         # N, tension error after settling
GUST_HEIGHT = 3.0            # m, the height of the Dryden scales (the task circles at 3 m)
NOMINAL = ["truth.tether.kind='elastic'", "sim.on_slack='continue'"]
#: The extensions beyond the paper the scan runs (issue 13; tethered_sim.paper.extension_runs): the switches of the
#: report's case-b target (SWITCHES["b"]: mass estimate with the load cell's tension, Cartesian integral, which
#: needs the integral gains of controller.integral) and of its case-e target (SWITCHES["e"]: the torque observer):
#: the ones aimed at a truth the law does not model (a wrong mass, an unmodelled force or torque). The winch
#: observer as the tension source is not used: it takes the link slack in its own start-up transient, in case a
#: as in case b (README, Extensions). The platform IMU is not used: it targets unknown platform derivatives (c),
#: which no factor here changes.
EXTENSION = ["controller.integral=true"] + SWITCHES["b"] + SWITCHES["e"]
#: (name, label, --set items)
CONTROLLERS = (("ours", "ours (decoupling + observer)", ["controller.kind='decoupling'"]),
               ("ours_integral", "ours + integral term (case b's)", ["controller.kind='decoupling'",
                                                                     "controller.integral=true"]),
               ("ours_ext", "ours + extensions (mass est., load cell, Cartesian integral, torque obs.)",
                ["controller.kind='decoupling'"] + EXTENSION),
               ("baseline_high", "baseline, high gains",
                ["controller.kind='baseline'", "controller.baseline_gains='high'"]),
               ("baseline_low", "baseline, low gains", ["controller.kind='baseline'", "controller.baseline_gains='low'"]),
               ("faithful_baseline", "faithful baseline", ["controller.kind='faithful_baseline'"]))


def _stiffness(ea: float) -> list:
    return [f"truth.tether.ea={ea!r}"]


def _lag(tau: float) -> list:
    """The rotor lag alone: thrust in [0, 40] N (rotors do not push), no torque limits, no winch lag."""
    return ["truth.actuators.enabled=true", f"truth.actuators.rotor_time_constant={tau!r}",
            "truth.actuators.winch_time_constant=0.0", "truth.actuators.torque_max=[1000.0, 1000.0, 1000.0]"]


def _wind(w20: float) -> list:
    sets = ["truth.wind.enabled=true", f"truth.wind.mean=[{w20!r}, 0.0, 0.0]"]
    if w20 > 0:
        sigma, L = mil_f_8785c_low_altitude(GUST_HEIGHT, w20)
        sets += ["truth.wind.turbulence='dryden'", f"truth.wind.sigma={[round(s, 6) for s in sigma]}",
                 f"truth.wind.length_scale={[round(x, 6) for x in L]}"]
    return sets


def _wind_state(w20: float) -> list:
    return _wind(w20) + ["sim.feedback='state'"]


def _accel_bias(b: float) -> list:
    """The rigid truth (no [truth.*] model: every controller runs), the link not allowed to push."""
    return ["truth.tether.kind='rigid'", "sim.on_slack='stop'", f"sensors.accelerometer.bias=[{b!r}, 0.0, 0.0]"]


#: factor -> (label, unit, values from the nominal outwards, --set items of a value, log axis: True, False or
#: "symlog", linear below the first nonzero value)
FACTORS = {
    "stiffness": ("tether axial stiffness EA", "N", (153650.0, 3e4, 1e4, 3e3, 1e3, 300.0, 100.0), _stiffness, True),
    "rotor_lag": ("rotor time constant", "s", (0.0, 0.01, 0.02, 0.05, 0.1, 0.2), _lag, False),
    "wind": ("wind W20 (mean along x, Dryden gusts)", "m/s", (0.0, 1.0, 2.0, 4.0, 6.0, 8.0), _wind, False),
    "wind_state": ("wind W20, state feedback", "m/s", (0.0, 1.0, 2.0, 4.0, 6.0, 8.0), _wind_state, False),
    "accel_bias": ("accelerometer bias along body x, rigid truth", "m/s^2",
                   (0.0, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1), _accel_bias, "symlog"),
}


class Setting(NamedTuple):
    factor: str
    value: float
    controller: str
    sets: list


def settings(duration: float | None = None) -> list[Setting]:
    """Every (factor, value, controller) setting. A bad `duration` is bad input (ConfigError, from the nominal
    configuration), not 198 settings "not run"."""
    extra = [f"sim.duration={duration!r}"] if duration is not None else []
    load_config(sets=NOMINAL + extra)
    return [Setting(f, v, c, NOMINAL + sets + FACTORS[f][3](v) + extra)
            for f in FACTORS for v in FACTORS[f][2] for c, _, sets in CONTROLLERS]


def _position_error(log: np.ndarray, settle: float) -> float | None:
    """max |r - r_d| after the settling time, r = l d(phi, delta) in the platform frame."""
    late = log[:, col("t")] >= settle
    return float(np.max(position_error(log[late]))) if late.any() else None


def not_run(s: Setting, reason: str) -> dict:
    """The row of a setting the schema refuses (no generated step for it): neither lost nor slack, not run."""
    return {"factor": s.factor, "value": s.value, "controller": s.controller, "status": f"not run: {reason}",
            "position_error": None, "tension_error": None, "slack_time": None, "slack_count": None,
            "max_snap_load": None, "saturation_events": None, "lost": None, "slack": None, "run": False}


def evaluate(s: Setting, result, settle: float) -> dict:
    """One row: the errors after settling, slack, saturation, and whether tracking is lost. On the rigid truth
    (sim.on_slack = stop) a run that stops because the link would push counts as slack."""
    if isinstance(result, Exception):
        return {"factor": s.factor, "value": s.value, "controller": s.controller, "status": str(result),
                "position_error": None, "tension_error": None, "slack_time": None, "slack_count": None,
                "max_snap_load": None, "saturation_events": None, "lost": True, "slack": False, "run": True}
    log = result.log
    late = log[:, col("t")] >= settle
    pos = _position_error(log, settle)
    ten = float(np.max(np.abs(log[late, col("f_L")] - log[late, col("f_L_d")]))) if late.any() else None
    m = result.metrics
    tether = m.get("tether", {})
    lost = (result.status != "ok" or pos is None or not math.isfinite(pos) or pos > POSITION_LIMIT
            or ten is None or ten > TENSION_LIMIT)
    return {"factor": s.factor, "value": s.value, "controller": s.controller, "status": result.status,
            "position_error": pos, "tension_error": ten, "slack_time": tether.get("slack_time"),
            "slack_count": tether.get("slack_count"), "max_snap_load": tether.get("max_snap_load"),
            "saturation_events": m.get("actuators", {}).get("events"), "lost": bool(lost),
            "slack": bool(tether.get("slack_count")) or result.status.startswith("slack"), "run": True}


def run_settings(items: list[Setting], progress=None) -> tuple[list[dict], float]:
    """Every setting through sim.batch.run_batch (the lane-batched kernels, one by one for the steps without
    one); a setting the schema refuses (e.g. a controller without a generated step on the truth models) gives a
    not-run row with the schema's message. (rows in the order of `items`, wall time [s])."""
    from ..sim.batch import run_batch

    t0 = time.perf_counter()
    rows: list = [None] * len(items)
    configs, index = [], []
    for i, s in enumerate(items):
        try:
            configs.append(load_config(sets=s.sets))
            index.append(i)
        except ConfigError as exc:
            rows[i] = not_run(s, str(exc))
    settle = float(configs[0]["metrics"]["settle_time"]) if configs else 0.0
    for j, res in run_batch(configs):
        rows[index[j]] = evaluate(items[index[j]], res, settle)
        if progress is not None:
            progress(sum(r is not None for r in rows), len(items))
    return rows, time.perf_counter() - t0


def boundaries(rows: list[dict]) -> list[dict]:
    """Per factor and controller: the first value (from the nominal outwards) where tracking is lost, and
    where the tether first goes slack (None: not within the scan), among the settings that ran; "run": whether
    any setting of the factor ran for the controller."""
    out = []
    for f, (label, unit, values, _, _) in FACTORS.items():
        for c, clabel, _ in CONTROLLERS:
            mine = {r["value"]: r for r in rows if r["factor"] == f and r["controller"] == c and r.get("run", True)}
            lost = next((v for v in values if v in mine and mine[v]["lost"]), None)
            slack = next((v for v in values if v in mine and mine[v]["slack"]), None)
            out.append({"factor": f, "controller": c, "lost_at": lost, "slack_at": slack,
                        "nominal_lost": bool(mine.get(values[0], {}).get("lost")), "run": bool(mine)})
    return out


def _fmt(v, spec=".3g") -> str:
    return "-" if v is None else format(v, spec)


def boundary_text(b: dict) -> tuple[str, str]:
    """(tracking lost, slack) of a boundaries() entry, as the report writes them."""
    unit = FACTORS[b["factor"]][1]
    if not b.get("run", True):
        return "not run", "not run"
    lost = ("nominal" if b["nominal_lost"] else
            "not in the scan" if b["lost_at"] is None else f"{b['lost_at']:g} {unit}")
    slack = "not in the scan" if b["slack_at"] is None else f"{b['slack_at']:g} {unit}"
    return lost, slack


def markdown(rows: list[dict], wall: float) -> str:
    ran = [r for r in rows if r.get("run", True)]
    reasons = sorted({r["status"] for r in rows if not r.get("run", True)})
    lines = ["# Robustness of the controllers to a truth that differs from their model", "",
             f"Nominal truth: the paper's task (case a) on the elastic tether (default 2 mm Dyneema), slack allowed; "
             f"the accelerometer-bias factor on the rigid truth, the link not allowed to push. "
             f"One factor at a time. Tracking lost: position error > {POSITION_LIMIT * 100:g} cm or tension error > "
             f"{TENSION_LIMIT:g} N after the settling time, or the run stopped. Extensions: "
             f"{', '.join(EXTENSION)}. {len(ran)} runs in {wall:.0f} s (lane-batched kernels; the steps without one "
             f"one by one); {len(rows) - len(ran)} settings not run.", ""]
    if reasons:
        lines += ["Not run (the schema refuses the setting):", ""] + [f"* {r}" for r in reasons] + [""]
    lines += ["## Where each controller loses tracking or goes slack", "",
              "| factor | controller | tracking lost at | slack at |", "|---|---|---|---|"]
    labels = {c: l for c, l, _ in CONTROLLERS}
    for b in boundaries(rows):
        lost, slack = boundary_text(b)
        lines.append(f"| {FACTORS[b['factor']][0]} | {labels[b['controller']]} | {lost} | {slack} |")
    lines += ["", "## Every run", "",
              "| factor | value | controller | status | position error [m] | tension error [N] | slack time [s] | "
              "max snap load [N] | saturation events |", "|---|---|---|---|---|---|---|---|---|"]
    for r in ran:
        lines.append(f"| {r['factor']} | {r['value']:g} | {r['controller']} | {r['status']} | "
                     f"{_fmt(r['position_error'])} | {_fmt(r['tension_error'])} | {_fmt(r['slack_time'])} | "
                     f"{_fmt(r['max_snap_load'])} | {_fmt(r['saturation_events'], 'd')} |")
    return "\n".join(lines) + "\n"


def figures(rows: list[dict], out_dir) -> list:
    """One PNG per factor: position and tension error against the factor, per controller."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    for f, (label, unit, values, _, logx) in FACTORS.items():
        fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        absent = [c for c, _, _ in CONTROLLERS
                  if not any(r["factor"] == f and r["controller"] == c and r.get("run", True) for r in rows)]
        for k, (c, clabel, _) in enumerate(CONTROLLERS):
            mine = sorted((r for r in rows if r["factor"] == f and r["controller"] == c and r.get("run", True)),
                          key=lambda r: r["value"])
            if not mine:
                continue
            x = np.array([r["value"] for r in mine], dtype=float)
            for ax, key in zip(axes, ("position_error", "tension_error")):
                y = np.array([np.nan if r[key] is None else r[key] for r in mine], dtype=float)
                line, = ax.plot(x, y, "o-", label=clabel, color=f"C{k}")     # one colour per controller
                slack = np.array([r["slack"] for r in mine])
                ax.plot(x[slack], np.where(np.isfinite(y[slack]), y[slack], 1.0), "s", mfc="none", ms=11,
                        color=line.get_color())
                stop = np.array([r["status"] != "ok" for r in mine])
                ax.plot(x[stop], np.where(np.isfinite(y[stop]), y[stop], 1.0), "x", ms=10, color=line.get_color())
        for ax, lim, name in zip(axes, (POSITION_LIMIT, TENSION_LIMIT), ("position error [m]", "tension error [N]")):
            ax.axhline(lim, color="k", ls="--", lw=0.8)
            ax.set_yscale("log")
            ax.set_ylabel(f"max {name}")
            ax.grid(True, which="both", alpha=0.3)
        if logx == "symlog":
            axes[1].set_xscale("symlog", linthresh=values[1])
            axes[1].set_xlim(-0.3 * values[1], 1.3 * values[-1])
        elif logx:
            axes[1].set_xscale("log")
        axes[1].set_xlabel(f"{label} [{unit}]")
        if axes[0].get_legend_handles_labels()[0]:          # none when every setting of the factor was not run
            axes[0].legend(fontsize=7, framealpha=0.6)
        axes[0].set_title(label + ("\nnot run (no generated step on this truth): " + ", ".join(absent)
                                   if absent else ""), fontsize=9 if absent else None)
        fig.text(0.01, 0.005, "squares: the tether went slack; crosses: the run stopped (at 1 if no error); "
                 "dashed: the limits", fontsize=7)
        fig.tight_layout()
        path = out_dir / f"robustness_{f}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def report_dir(out_dir, version: str = "") -> OutputDir:
    return OutputDir(out_dir, "robustness", version)


def write_report(out_dir, rows: list[dict], wall: float, plots: bool = True, version: str = ""):
    """robustness.md, robustness.json and the figures into out_dir (atomically)."""
    data = {"position_limit": POSITION_LIMIT, "tension_limit": TENSION_LIMIT, "wall_time": wall,
            "factors": {f: {"label": v[0], "unit": v[1], "values": list(v[2])} for f, v in FACTORS.items()},
            "controllers": [c for c, _, _ in CONTROLLERS], "boundaries": boundaries(rows), "runs": rows}
    text, md = summary_json(data), markdown(rows, wall)
    with report_dir(out_dir, version).writing() as tmp:
        (tmp / "robustness.json").write_text(text, encoding="utf-8")
        (tmp / "robustness.md").write_text(md, encoding="utf-8")
        if plots:
            figures(rows, tmp)
    return out_dir
