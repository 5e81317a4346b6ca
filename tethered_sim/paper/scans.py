"""Diagnostics next to the claims (they explain the verdicts; they are not claims): sensitivity scans
and one-factor changes that isolate the cause of a claim that does not reproduce; and the settings some
claims read: the faithful baseline's gain rule (faithful.py) and case b's 16 sign combinations with the
extension (extension_runs.py).

Every setting has a name; the recorded verdicts (verdicts.toml) cite them. Settings with a lane-batched
kernel run on it; the others (the extensions, the faithful baseline) on the scalar step in a process pool."""
from __future__ import annotations

import os
from typing import NamedTuple

from ..config import NOISE, load_config
from ..errors import TetheredSimError
from .extension_runs import IMU, SIGN_SOURCES, STATE, SWITCHES, sign_name, sign_sets, sign_tags
from .faithful import CONTINUE, FAITHFUL_W_P, faithful_sets, rule_settings
from .measures import run_figures
from .runs import worker_pool

__all__ = ["MASS_SCALES", "NOISE_FACTORS", "NOISE_CONTROLLERS", "CAUSES", "ScanSetting", "scan_settings",
           "run_scans", "fmt", "table", "scans_markdown", "tension_bias_prediction"]

MASS_SCALES = (0.95, 0.97, 0.98, 0.99, 0.995, 1.0, 1.005, 1.01, 1.02, 1.03, 1.05)
NOISE_FACTORS = (1, 2, 5, 10, 20, 50)
#: (name, label, case, --set items)
NOISE_CONTROLLERS = (("ours", "ours (case d)", "d", []),
                     ("faithful", f"faithful baseline, w_p = {FAITHFUL_W_P:g} (highest safe grid point)", "f",
                      faithful_sets(FAITHFUL_W_P)),
                     ("baseline_high", "strong baseline, high gains", "f", ["controller.baseline_gains=high"]),
                     ("baseline_low", "strong baseline, lowered gains", "f", ["controller.baseline_gains=low"]))
_STATE = ["sim.feedback='state'"]
_ONLY_MASS_OFF = ["truth.J_R_scale=1.0", "truth.r_W_scale=1.0", "truth.J_W_scale=1.0"]
_MASS_EXACT = ["truth.m_R_scale=1.0"]
_SMOOTH_ROAD = ["platform.road.bump_amplitude=0.0", "platform.road.roll_amplitude=0.0"]
_FLAT_ROAD = _SMOOTH_ROAD + ["platform.road.turn_amplitude=0.0", "platform.road.slope_amplitude=0.0"]
_EXACT_START = ["initial.estimate_error=[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]"]
_WORST = "-+-+"     # the sign combination of case b (m_R, J_R, r_W, J_W) with the largest error of the extension
#: One-factor changes that isolate the cause of a claim that does not reproduce:
#: (name, case of the claim, what changes, case preset, --set items).
CAUSES = (
    ("b_state", "b", "state feedback (no observer, no W_R)", "b", _STATE),
    ("b_state_only_mass", "b", "state feedback, only m_R off (J_R, r_W, J_W exact)", "b", _STATE + _ONLY_MASS_OFF),
    ("b_only_mass", "b", "observer, only m_R off (J_R, r_W, J_W exact)", "b", _ONLY_MASS_OFF),
    ("b_mass_exact_state", "b'", "state feedback (no observer)", "b", _MASS_EXACT + _STATE),
    ("b_mass_exact_only_r_W", "b'", "only r_W off (m_R, J_R, J_W exact)", "b",
     ["truth.m_R_scale=1.0", "truth.J_R_scale=1.0", "truth.J_W_scale=1.0"]),
    ("b_mass_exact_only_J_W", "b'", "only J_W off (m_R, J_R, r_W exact)", "b",
     ["truth.m_R_scale=1.0", "truth.J_R_scale=1.0", "truth.r_W_scale=1.0"]),
    ("c_state", "c", "state feedback (no observer)", "c", _STATE),
    ("c_no_bumps", "c", "road without bumps", "c", _SMOOTH_ROAD[:1]),
    ("c_no_bumps_roll", "c", "road without bumps and roll", "c", _SMOOTH_ROAD),
    ("c_flat_road", "c", "straight flat road (no platform accelerations)", "c", _FLAT_ROAD),
    ("e_state", "e", "state feedback (no observer)", "e", _STATE),
    ("e_offset_1cm", "e", "offset 1 cm", "e", ["vehicle.link_offset=[0.0, 0.0, -0.01]"]),
    ("e_offset_2cm", "e", "offset 2 cm", "e", ["vehicle.link_offset=[0.0, 0.0, -0.02]"]),
    ("e_integral", "e", "integral term on (as in case b)", "e", ["controller.integral=true"]),
    # the extension rows (claims.py, variant "extension") that do not reproduce
    ("b_ext_winch_only_mass", "b", "extension with the winch-encoder tension source, only m_R off", "b",
     SWITCHES["b_winch"] + _ONLY_MASS_OFF),
    ("b_ext_winch_exact_start", "b", "extension with the winch-encoder tension source, observer started at the true "
     "state (initial.estimate_error = 0)", "b", SWITCHES["b_winch"] + _EXACT_START),
    ("b_ext_winch_exact_start_only_mass", "b", "as b_ext_winch_exact_start, only m_R off", "b",
     SWITCHES["b_winch"] + _EXACT_START + _ONLY_MASS_OFF),
    (f"b_ext[{_WORST}]_r_W_exact", "b", f"extension (load cell), signs {_WORST}, r_W exact (J_W +5 % stays)", "b",
     SWITCHES["b"] + sign_sets(_WORST) + ["truth.r_W_scale=1.0"]),
    (f"b_ext[{_WORST}]_J_W_exact", "b", f"extension (load cell), signs {_WORST}, J_W exact (r_W -5 % stays)", "b",
     SWITCHES["b"] + sign_sets(_WORST) + ["truth.J_W_scale=1.0"]),
    ("c_exact_to_second", "c", "no IMU: the exact v_C_dot, v_C_ddot, w_C_dot, w_C_ddot, third derivatives zeroed "
     "(controller.platform_derivatives = 2)", "c", ["controller.platform_derivatives=2"]),
    # case c's extension with the previous estimator (the platform IMU's third-order chains), which missed by 0.8 mm
    ("c_ext_state", "c", "the platform IMU with third-order chains (the previous estimator), state feedback "
     "(no observer)", "c", IMU + STATE),
    ("c_ext_third_order", "c", "the platform IMU with third-order chains (the previous estimator)", "c", IMU),
    ("c_exact_to_third", "c", "no IMU: every platform derivative exact (controller.platform_derivatives = 3), "
     "what any estimator of them can reach", "c", ["controller.platform_derivatives=3"]),
    ("c_ext_one_beyond_state", "c", "extension (platform IMU, one-beyond chains), state feedback (no observer)", "c",
     SWITCHES["c"] + STATE),
    ("faithful_w8_exact_start", "f", "faithful baseline, w_p = 8, case a without initial errors, noise-free", "a",
     faithful_sets(8.0) + _EXACT_START + ["initial.q_error=[0.0, 0.0, 0.0]"] + CONTINUE),
)


class ScanSetting(NamedTuple):
    name: str       # unique; cited by verdicts.toml
    scan: str       # mass | noise | cause
    label: str
    value: object   # the scanned value (cause rows: the claim's case)
    case: str       # case preset
    sets: list      # --set items


def scan_settings() -> list[ScanSetting]:
    """Every scan and diagnostic setting."""
    out = [ScanSetting(f"mass_{m}", "mass", "case b, truth.m_R_scale", m, "b", [f"truth.m_R_scale={m}"])
           for m in MASS_SCALES]
    for factor in NOISE_FACTORS:
        noise = [f"sensors.{name}.{k}={v * factor!r}" for name, spec in NOISE.items()
                 for k, v in spec.items() if k.endswith("noise_std")]
        for key, label, case, sets in NOISE_CONTROLLERS:
            out.append(ScanSetting(f"noise_x{factor}_{key}", "noise", label, factor, case,
                                   noise + sets + ["sim.on_slack=continue"]))
    out += [ScanSetting(name, "cause", label, claim_case, case, sets) for name, claim_case, label, case, sets in CAUSES]
    out += [ScanSetting(name, "rule", label, w_p, case, sets) for name, label, w_p, case, sets in rule_settings()]
    out += [ScanSetting(sign_name(group, tag), "signs", source, tag, "b", sets + sign_sets(tag))
            for group, source, sets in SIGN_SOURCES for tag in sign_tags()]
    return out


def _outcome(r, cfg: dict, settle: float) -> dict:
    """The figures part of a scan row from a SimResult or the exception that rejected the run."""
    if isinstance(r, Exception):
        return {"status": f"rejected: {r}", "figures": {"status": f"rejected: {r}", "status_kind": "rejected"}}
    f = run_figures({"log": r.log, "status": r.status, "config": cfg}, settle)
    return {"status": r.status, "stopped_at": r.stopped_at, "min_f_L": r.metrics["min_f_L"], "figures": f,
            **{k: f.get(k) for k in ("position_rms", "position_max", "tension_max")}}


def _scalar_outcome(cfg: dict, settle: float) -> dict:
    """Worker: one setting without a lane-batched kernel on the scalar step; figures only (no log)."""
    from ..sim import run_simulation

    try:
        r = run_simulation(cfg)
    except TetheredSimError as exc:
        r = exc
    return _outcome(r, cfg, settle)


def run_scans(settle: float, only=None, workers: int | None = None) -> list[dict]:
    """Run the settings (all, or those named in `only`); one row of figures per setting, with its resolved
    config. Settings with a lane-batched kernel run at once on it; the others (the extensions, the faithful
    baseline) on the scalar step in a pool of `workers` processes (default: one per core) meanwhile."""
    from ..sim.batch import has_kernel, run_batch
    from ..sim.prepared import step_name

    settings = [s for s in scan_settings() if only is None or s.name in only]
    configs = [load_config(sets=s.sets, case=s.case) for s in settings]
    scalar = [i for i, c in enumerate(configs) if not has_kernel(step_name(c))]
    batched = [i for i in range(len(configs)) if i not in set(scalar)]
    workers = min(len(scalar), workers or os.cpu_count() or 1)
    outcome = {}
    pool = worker_pool(workers) if workers > 1 else None
    try:
        futures = {i: pool.submit(_scalar_outcome, configs[i], settle) for i in scalar} if pool else {}
        if batched:
            for j, r in run_batch([configs[i] for i in batched]):
                outcome[batched[j]] = _outcome(r, configs[batched[j]], settle)
        for i in scalar:
            outcome[i] = futures[i].result() if pool else _scalar_outcome(configs[i], settle)
    except BaseException:                 # Ctrl-C, SIGTERM: drop the queued runs, do not wait for them
        if pool:
            pool.shutdown(wait=False, cancel_futures=True)
        raise
    if pool:
        pool.shutdown()
    return [{**s._asdict(), "config": configs[i], **outcome[i]} for i, s in enumerate(settings)]


def fmt(v, spec=".3g") -> str:
    """A number for a markdown table ('-' for none)."""
    return "-" if v is None else format(v, spec)


def table(intro: str, header: list[str], rows: list[list]) -> list[str]:
    """A markdown table after an introductory paragraph (nothing when there are no rows)."""
    if not rows:
        return []
    return [intro, "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header),
            *["| " + " | ".join(str(c) for c in r) + " |" for r in rows], ""]


def scans_markdown(rows: list[dict], predicted: dict | None = None) -> list[str]:
    """The scans section of report.md; `predicted` (run name -> linear prediction) adds the
    predicted errors to the rows that have one."""
    predicted = predicted or {}
    of = {scan: [r for r in rows if r["scan"] == scan] for scan in ("mass", "noise", "cause")}
    lines = ["## Diagnostics: sensitivity scans and cause isolation (not claims)", ""]
    lines += table(
        "Case b with only the vehicle mass varied (J_R, r_W, J_W stay 5 % off; integral term on): the attitude "
        "reconstruction W_R uses the nominal mass, so a mass error adds f_R (1 - m/m_true) along the thrust axis "
        "to the tension vector it reads.",
        ["name", "truth.m_R_scale", "status", "pos. RMS [m]", "pos. max [m]", "f_L max err. [N]", "min f_L [N]"],
        [[f"`{r['name']}`", r["value"], r["status"], fmt(r.get("position_rms")), fmt(r.get("position_max")),
          fmt(r.get("tension_max")), fmt(r.get("min_f_L"))] for r in of["mass"]])
    lines += table(
        "Every sensor noise of case d scaled by a factor, for our law, the faithful baseline and both gain sets of "
        "the strong baseline (all continue past slack, so min f_L < 0 marks a slack link):",
        ["name", "noise factor", "controller", "status", "pos. RMS [m]", "pos. max [m]", "min f_L [N]"],
        [[f"`{r['name']}`", r["value"], r["label"], r["status"], fmt(r.get("position_rms")),
          fmt(r.get("position_max")), fmt(r.get("min_f_L"))] for r in of["noise"]])
    cells = []
    for r in of["cause"]:
        f, p = r.get("figures", {}), predicted.get(r["name"], {})
        cells.append([f"`{r['name']}`", r["value"], r["label"], r["status"], fmt(r.get("position_rms")),
                      fmt(r.get("position_max")), fmt(p.get("position_max")), fmt(r.get("tension_max")),
                      fmt(p.get("tension_max")),
                      f"{fmt(f.get('window_rise'), '.4g')} / {fmt(f.get('circle_window_rise'), '.4g')}",
                      fmt(r.get("min_f_L"))])
    lines += table(
        "One change at a time to a case whose claims do not reproduce, to isolate the cause (errors after "
        "settling as in the claims; window rise: the largest ratio of a 5 s window maximum to the one before, "
        "over the whole run / over the circling phase, > 1 where the maxima rise). State-feedback rows separate "
        "the law from the observer; in b', one parameter error at a time; in c, the road rows remove the "
        "platform accelerations the controller is told are zero, one kind at a time (the straight flat road "
        "leaves none, so c becomes case a), with the linear prediction of the error from the ignored platform "
        "terms (`linear:NAME`) next to the measured one; in e, the offset rows show how the error scales with "
        "the offset.",
        ["name", "claim", "change", "status", "pos. RMS [m]", "pos. max [m]", "predicted pos. max [m]",
         "f_L max err. [N]", "predicted f_L max [N]", "window rise (run / circle)", "min f_L [N]"], cells)
    if of["cause"]:
        lines += [f"For b: in hover on a vertical link the law's model gives f_L = (J_W_bar (f_R - m_R g) - "
                  f"m_R tau_W_bar) / (m_R + J_W_bar), so a mass error biases the tension it tracks by "
                  f"J_W_bar / (m_R + J_W_bar) g |dm| = {tension_bias_prediction():.3g} N with the mass of case b, "
                  "whatever the observer (compare the state-feedback rows).", ""]
    return lines


def tension_bias_prediction(case: str = "b") -> float:
    """Tension bias [N] of the law's model from the vehicle-mass error of `case` (hover, vertical link)."""
    cfg = load_config(case=case)
    m, g = cfg["vehicle"]["m_R"], cfg["environment"]["g"]
    J_bar = cfg["winch"]["J_W"] / cfg["winch"]["r_W"] ** 2
    return J_bar / (m + J_bar) * g * abs(cfg["truth"]["m_R_scale"] - 1.0) * m
