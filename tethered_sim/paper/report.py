"""Sec. V reproduced: run the paper's cases, check each of its claims against the recorded verdicts,
write figures and a report.

`tethered-sim cases --out DIR` (and `make figures`, `make check-paper`) runs every case of Sec. V and
the extension runs in parallel (`runs`, `extension_runs`), the diagnostics, the faithful baseline's gain
rule and case b's sign combinations (`scans`, `faithful`) and the linear predictions of case c
(`linear`), measures every claim (`claims`), compares each verdict with the recorded one (`verdicts`,
verdicts.toml) and writes DIR/report.md, DIR/report.json, the Fig. 3 style figures (`figures`) and each
run's log and summary under DIR/runs/<name>/.  This module ties them together; the names below are re-exported
so `tethered_sim.paper.report` stays the one entry point.
"""
from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ReportError
from ..provenance import provenance
from ..results.files import summary_json, write_csv
from ..results.outdir import OutputDir
from ..sim.extensions import enabled as extensions_enabled
from . import faithful, linear, premise
from .claims import (CLAIMS, CONVERGED, POSITION_SMALL, TENSION_SMALL, WORSE, YAW_SMALL, Claim,  # noqa: F401
                     check_claims, meets_target, usable)
from .extension_runs import SIGN_PARAMETERS, SIGN_SOURCES, sign_name, sign_tags
from .figures import plot_case_d_3d, plot_estimation, plot_tracking
from .measures import WINDOW, position_error, run_figures, status_kind, window_edges, windowed_max  # noqa: F401
from .runs import LOW_FREQUENCY_ROAD, RUNS, run_all, run_config  # noqa: F401
from .scans import (CAUSES, MASS_SCALES, NOISE_CONTROLLERS, NOISE_FACTORS, fmt, run_scans,  # noqa: F401
                    scan_settings, scans_markdown, table, tension_bias_prediction)
from .verdicts import apply_verdicts, cited_diagnostics, default_path, load_verdicts  # noqa: F401

LINEAR_PREFIX = "linear:"
GROUP_SUFFIX = "[signs]"    # NAME[signs]: the 16 sign combinations of a sign group, as one diagnostic


@dataclass
class Evaluation:
    """Everything the report shows, computed from the runs and the scans."""

    figs: dict                      # run name -> run_figures
    claims: list                    # of Claim, with expected / cause / checks filled
    predicted: dict                 # run or scan name -> linear prediction (case-c runs)
    problems: list                  # the gate's findings (empty: every verdict as recorded)
    scans: list = field(default_factory=list)
    verdicts_path: str = ""
    groups: dict = field(default_factory=dict)     # NAME[signs] -> group figures (sign_group)
    rule: dict | None = None                       # the faithful baseline's gain rule: {"rows", "pick"}
    noise_levels: dict = field(default_factory=dict)

    @property
    def diagnostics(self) -> dict:
        d = dict(self.figs)
        d.update(scan_figures(self.scans))
        d.update(self.groups)
        d.update({LINEAR_PREFIX + n: p for n, p in self.predicted.items()})
        return d


def scan_figures(scans: list) -> dict:
    """name -> figures of every scan row."""
    return {r["name"]: r.get("figures", {"status": r["status"], "status_kind": "rejected"}) for r in scans}


def sign_group(figs: dict, group: str) -> dict:
    """One diagnostic of the 16 sign combinations of `group`: how many meet the extension target, how many went
    slack, the largest errors of those that finished."""
    members = [figs[sign_name(group, t)] for t in sign_tags() if sign_name(group, t) in figs]
    done = [f for f in members if usable(f)]
    out = {"count": len(members), "target_count": sum(meets_target(f) for f in members),
           "slack_count": sum(f.get("status_kind") == "slack" for f in members),
           "status_kind": "ok" if members and len(done) == len(members) else "stopped"}
    if members:
        out["min_f_L"] = min(f["min_f_L"] for f in members if f.get("min_f_L") is not None)
    if done:
        out.update(position_max=max(f["position_max"] for f in done), tension_max=max(f["tension_max"] for f in done))
    return out


def claim_scans() -> set[str]:
    """The scan settings the claims read."""
    return {n for s in CLAIMS for n in s.scans}


def needed_scans(verdicts: dict) -> set[str]:
    """The scan settings the claims read and the verdicts cite (a linear:NAME cites NAME's config, NAME[signs]
    the 16 members of its sign group), the faithful baseline's gain rule and the noise scan (claim f's noise
    levels of the three controllers)."""
    cited = {n.removeprefix(LINEAR_PREFIX) for n in cited_diagnostics(verdicts)}
    groups = {n.removesuffix(GROUP_SUFFIX) for n in cited if n.endswith(GROUP_SUFFIX)}
    cited = {n for n in cited if not n.endswith(GROUP_SUFFIX)} | {sign_name(g, t) for g in groups for t in sign_tags()}
    noise = {s.name for s in scan_settings() if s.scan == "noise"}
    return (cited | claim_scans() | noise | {n for n, *_ in faithful.rule_settings()}) - set(RUNS)


def diagnostic_names(scan_names) -> set[str]:
    """Every name a verdict may cite: the runs, the scans, the sign groups and linear:NAME of every case-c run."""
    names = set(RUNS) | set(scan_names) | {g + GROUP_SUFFIX for g, *_ in SIGN_SOURCES}
    return names | {LINEAR_PREFIX + n for n in names if n.startswith("c") and not n.endswith(GROUP_SUFFIX)}


def _predicts(cfg: dict) -> bool:
    """The law ignores platform derivatives, and no extension replaces them (the platform IMU's estimates)."""
    return (cfg["controller"]["kind"] == "decoupling" and int(cfg["controller"]["platform_derivatives"]) < 3
            and not extensions_enabled(cfg))


def predictions(configs: dict, settle: float) -> dict:
    """name -> linear.predict for every config whose law ignores platform derivatives (runs with the
    same motion, plan, model and gains share one prediction)."""
    out, memo = {}, {}
    for name, cfg in configs.items():
        if not _predicts(cfg):
            continue
        key = repr([cfg[k] for k in ("platform", "trajectory", "controller", "vehicle", "winch", "environment")]
                   + [cfg["sim"]["duration"]])
        if key not in memo:
            memo[key] = linear.predict(cfg, settle)
        out[name] = memo[key]
    return out


def evaluate(runs: dict, settle: float, scans: list | None = None, verdicts: dict | None = None,
             verdicts_path=None) -> Evaluation:
    """Figures, claims, linear predictions and the verdict comparison of one report."""
    scans = scans or []
    if verdicts is None:
        verdicts = load_verdicts(verdicts_path)
    figs = {n: run_figures(r, settle) for n, r in runs.items()}
    read = {**figs, **scan_figures(scans)}
    missing = sorted(claim_scans() - set(read))
    if missing:
        raise ReportError(f"the claims read scans that were not run: {', '.join(missing)}")
    claims = check_claims(read)
    configs = {n: r["config"] for n, r in runs.items()}
    configs.update({r["name"]: r["config"] for r in scans if "config" in r})
    ev = Evaluation(figs, claims, predictions(configs, settle), [], scans,
                    str(verdicts_path or default_path()))
    ev.groups = {g + GROUP_SUFFIX: sign_group(read, g) for g, *_ in SIGN_SOURCES}
    problems = []
    if all(n in read for n, *_ in faithful.rule_settings()):
        rows = faithful.rule_rows(read)
        ev.rule = {"rows": rows, "pick": faithful.choose(rows)}
        problem = faithful.consistency(ev.rule["pick"])
        problems += [problem] if problem else []
    ev.noise_levels = faithful.noise_levels([r for r in scans if r["scan"] == "noise"])
    ev.problems = apply_verdicts(claims, verdicts, ev.diagnostics) + problems
    return ev


# ---------------------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------------------

def _check_text(checks) -> str:
    return "; ".join(f"`{k['diagnostic']}`: {k['shows']} ({'yes' if k['ok'] else '**NO**'}, "
                     f"{fmt(k['value']) if not isinstance(k['value'], str) else k['value']})" for k in checks)


def claims_markdown(claims: list[Claim]) -> list[str]:
    lines = ["| case | variant | the paper says (extension rows: the target, with the switches) | we measure | threshold | holds | expected | "
             "cause (when it does not hold) | diagnostic: shows |", "|---|---|---|---|---|---|---|---|---|"]
    for c in claims:
        expected = "-" if c.expected is None else ("holds" if c.expected else "does not reproduce")
        flag = "" if c.expected is None or c.expected == c.holds else " (**differs**)"
        lines.append(f"| {c.case} | {c.variant} | {c.paper} | {c.measured} | {c.threshold} | "
                     f"{'yes' if c.holds else '**no**'} | {expected}{flag} | {c.cause} | {_check_text(c.checks)} |")
    return lines


def premise_markdown(runs: dict, ev: Evaluation) -> list[str]:
    """Case c: the premise rule with its numbers, and the linear prediction next to each c run."""
    cfg = run_config("c")
    pole, k = premise.slowest_pole(cfg), premise.low_frequency_factor(cfg)
    freqs = premise.road_frequencies(cfg["platform"]["road"])
    lines = ["## Case c: the low-frequency premise and the linear prediction", "",
             f"Rule (fixed in `tethered_sim/paper/premise.py` before it was run): every road component at most "
             f"1/{premise.PREMISE_RATIO:g} of the slowest closed-loop pole, here {pole:g} rad/s (from the "
             f"controller and observer configuration), i.e. <= {pole / premise.PREMISE_RATIO:.3g} rad/s. "
             "Case c's road: " + ", ".join(f"{n} {w:.3g} rad/s" for n, w in freqs.items())
             + f". The low-frequency road is the same road driven k = {k:.4g} times more slowly: "
             + ", ".join(f"`{s}`" for s in LOW_FREQUENCY_ROAD) + ".", "",
             "Linear prediction: the error chains of (17)-(18) driven by the difference between the true and the "
             "model quantities the law computes with the platform derivatives zeroed (`tethered_sim/paper/linear.py`), "
             "along the nominal trajectory, from zero error. Measured: the closed-loop run.", ""]
    rows = [(n, RUNS[n].label, ev.figs[n]) for n in runs if n in ev.predicted]
    rows += [(r["name"], f"c, {r['label']} (`{r['name']}`)", r.get("figures", {})) for r in ev.scans
             if r["name"] in ev.predicted]
    return lines + table(
        "Predicted (linear) and measured errors after settling:",
        ["run", "predicted pos. max [m]", "measured pos. max [m]", "predicted pos. RMS [m]", "measured pos. RMS [m]",
         "predicted f_L max [N]", "measured f_L max [N]"],
        [[label, fmt(ev.predicted[n]["position_max"]), fmt(f.get("position_max")), fmt(ev.predicted[n]["position_rms"]),
          fmt(f.get("position_rms")), fmt(ev.predicted[n]["tension_max"]), fmt(f.get("tension_max"))]
         for n, label, f in rows])


def _short_status(status: str) -> str:
    """'slack link (f_L = ... N <= 0) at t = 0.086 s' -> 'slack at t = 0.086 s'; 'ok' stays."""
    m = re.search(r"at t = [0-9.]+ s", status)
    return f"{status_kind(status)} {m.group(0)}" if m else status


def extensions_markdown(ev: Evaluation) -> list[str]:
    """The extension rows' runs and case b's 16 sign combinations for both tension sources."""
    figs = ev.diagnostics
    lines = ["## Extensions beyond the paper (variant `extension`)", "",
             "Each `extension` row is the paper's case with an extension's switches on (named in the row; "
             "`tethered_sim/paper/extension_runs.py`), measured against the target issue 13 sets for it with the "
             "claims' thresholds. Runs: " + ", ".join(f"`{n}` ({RUNS[n].label}: `--case {RUNS[n].case}` " +
                                                       " ".join(f"`--set {x}`" for x in RUNS[n].sets) + ")"
                                                       for n in ("b_ext", "b_ext_winch", "c_ext", "e_ext")) + ".", ""]
    tags = sign_tags()
    head = ["signs (" + ", ".join(SIGN_PARAMETERS) + ")"]
    cells = {t: [f"`{t}`"] for t in tags}
    for group, source, _ in SIGN_SOURCES:
        head += [f"{source}: status", "pos. max [m]", "landing pos. max [m]", "f_L max err. [N]", "min f_L [N]",
                 "meets"]
        for t in tags:
            f = figs.get(sign_name(group, t), {})
            cells[t] += [_short_status(f.get("status", "-")), fmt(f.get("position_max")),
                         fmt(f.get("landing_position_max")), fmt(f.get("tension_max")), fmt(f.get("min_f_L")),
                         "yes" if f and meets_target(f) else "no"]
    counts = "; ".join(f"{source}: {ev.groups.get(g + GROUP_SUFFIX, {}).get('target_count', '-')} of {len(tags)} "
                       f"meet the target, {ev.groups.get(g + GROUP_SUFFIX, {}).get('slack_count', '-')} slack"
                       for g, source, _ in SIGN_SOURCES)
    return lines + table(
        "Case b with the extension (mass estimate + Cartesian integral) for all 16 sign combinations of the 5 % errors "
        f"of m_R, J_R, r_W, J_W (scalar step, in the process pool), with the tension from the load cell (`b_ext[...]`) "
        f"and from the winch-encoder observer (`b_ext_winch[...]`); target: {POSITION_SMALL} m, {TENSION_SMALL} N "
        f"after settling, no slack. {counts}.", head, [cells[t] for t in tags])


def faithful_markdown(ev: Evaluation) -> list[str]:
    """Claim f with three controllers: the faithful baseline's gain rule and the noise level at which each
    controller goes slack or leaves the safe set."""
    lines = ["## Claim f with three controllers", "",
             "Three controllers under case d's sensor noise times 1 .. 50: ours (the paper's law), the faithful "
             "baseline (`controller.kind = \"faithful_baseline\"`: position PID and geometric attitude control, "
             "feed-forward of gravity and the desired tension only) and the strong baseline (`controller.kind = "
             "\"baseline\"`, high and lowered gains). **The strong baseline is stronger than the paper's**: it has "
             "exact feed-forward of the platform motion, the tension and the desired accelerations and shares the "
             "observer and attitude filter with our law; the `paper` rows of f are measured with it, the `faithful` "
             "rows with the faithful baseline.", ""]
    if ev.rule is not None:
        lines += faithful.rule_markdown(ev.rule["rows"], ev.rule["pick"])
    pick = ev.rule["pick"] if ev.rule is not None else {"chosen": None}
    if ev.noise_levels:
        lines += ["Noise level at which each controller goes slack or leaves the safe set (runs continue past "
                  "slack; `noise_x<k>_<controller>` in the diagnostics below; slack: min f_L < 0 anywhere in the "
                  "run, after settling: from t = settle time on; the safe set: no thrust <= 0, singular configuration "
                  "or non-finite state):", "", *faithful.noise_levels_markdown(ev.noise_levels, pick)]
    return lines


def report_markdown(runs, ev: Evaluation, settle, wall) -> str:
    lines = ["# Sec. V of Tognon, Dash, Franchi (RA-L 2016), reproduced", "",
             f"Generated by `tethered-sim cases` in {wall:.0f} s. Errors are measured after t = {settle:g} s "
             "(metrics.settle_time). Position errors are |r_d - r| in the platform frame, r = l d(phi, delta).",
             "", "## Runs", "",
             "| run | status | pos. RMS [m] | pos. max [m] | l max [m] | phi max [rad] | delta max [rad] | "
             "f_L max [N] | psi max [rad] | obs. conv. [s] | min f_L [N] | max f_R [N] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, run in runs.items():
        f, m = ev.figs[name], run["metrics"]
        e = m["errors"]
        lines.append(f"| {RUNS[name].label} | {run['status']} | {fmt(f.get('position_rms'))} | "
                     f"{fmt(f.get('position_max'))} | {fmt(e['l']['max_abs'])} | {fmt(e['phi']['max_abs'])} | "
                     f"{fmt(e['delta']['max_abs'])} | {fmt(e['f_L']['max_abs'])} | {fmt(e['psi']['max_abs'])} | "
                     f"{fmt(m['observer_convergence_time'])} | {fmt(m['min_f_L'])} | {fmt(m['max_f_R'])} |")
    lines += ["", "Overrides of each run: `tethered-sim run --case X --set ...` with", "",
              *[f"- `{n}`: `--case {c}` " + " ".join(f"`--set {s}`" for s in sets) for n, (c, sets, _) in RUNS.items()],
              "", "## The paper's claims", "",
              f"Thresholds: position {POSITION_SMALL} m, tension {TENSION_SMALL} N (half the lowest desired "
              f"tension), yaw {np.degrees(YAW_SMALL):g} deg, convergence to {CONVERGED:.0%}, "
              f"'measurably worse' = {WORSE}x; windows of {WINDOW:g} s tiling each interval. Variants: `paper` "
              "as Sec. V words it; `faithful` where the paper's own text fixes the setting (b' over the circling "
              "phase, c on a road that meets Sec. IV-B's premise, f with the faithful baseline); `extension`: the "
              "paper's case with an extension beyond the paper switched on, against its target (the switches in "
              "the row). Expected: the verdict recorded in "
              f"`{Path(ev.verdicts_path).name}`, with the cause of each claim that does not reproduce and the "
              "diagnostic that isolates it (with the condition it must still show).", "",
              *claims_markdown(ev.claims)]
    n_ok = sum(c.holds for c in ev.claims)
    n_as = sum(c.expected is not None and c.expected == c.holds for c in ev.claims)
    lines += ["", f"{n_ok} of {len(ev.claims)} claims hold; {n_as} of {len(ev.claims)} verdicts as recorded.", ""]
    if ev.problems:
        lines += ["Differences from the recorded verdicts (`tethered-sim cases --check` fails):", "",
                  *[f"- {p}" for p in ev.problems], ""]
    lines += premise_markdown(runs, ev)
    lines += extensions_markdown(ev)
    lines += faithful_markdown(ev)
    if ev.scans:
        lines += scans_markdown(ev.scans, ev.predicted)
    lines += ["## Figures", "", "- `fig3a_tracking.png`: output tracking errors per case",
              "- `fig3b_estimation.png`: estimation errors per case",
              "- `fig3c_case_d.png`: case d trajectories in the world and the platform frame", ""]
    return "\n".join(lines)


def report_dir(out_dir, version: str = "") -> OutputDir:
    """The output directory of `tethered-sim cases` (check it before the runs)."""
    return OutputDir(out_dir, "cases", version)


def _claim_json(c: Claim) -> dict:
    d = asdict(c)
    d["key"] = "/".join(c.key)
    return d


def write_report(out_dir, runs: dict, settle: float, wall: float, scans: list[dict] | None = None,
                 verdicts: dict | None = None, verdicts_path=None) -> tuple[Path, Evaluation]:
    """Evaluate and write DIR (atomically): report.md, report.json, figures, runs/<name>/{log.csv,summary.json}."""
    ev = evaluate(runs, settle, scans, verdicts, verdicts_path)
    with report_dir(out_dir).writing() as tmp:
        for name, run in runs.items():
            d = tmp / "runs" / name
            d.mkdir(parents=True)
            write_csv(d / "log.csv", run["log"])
            (d / "summary.json").write_text(summary_json(
                {"case": run["case"], "sets": run["sets"], "status": run["status"], "params": run["params"],
                 "config": run["config"], "metrics": run["metrics"], "provenance": provenance()}))
        plot_tracking(runs, tmp / "fig3a_tracking.png")
        plot_estimation(runs, tmp / "fig3b_estimation.png")
        plot_case_d_3d(runs["d"], tmp / "fig3c_case_d.png")
        (tmp / "report.md").write_text(report_markdown(runs, ev, settle, wall))
        (tmp / "report.json").write_text(summary_json({
            "thresholds": {"position_m": POSITION_SMALL, "tension_N": TENSION_SMALL,
                           "yaw_rad": float(YAW_SMALL), "converged_fraction": CONVERGED, "worse_ratio": WORSE,
                           "window_s": WINDOW},
            "runs": {n: {"label": RUNS[n].label, "case": r["case"], "sets": r["sets"], "status": r["status"],
                         "metrics": r["metrics"], "figures": ev.figs[n]} for n, r in runs.items()},
            "claims": [_claim_json(c) for c in ev.claims],
            "claims_holding": sum(c.holds for c in ev.claims), "claims_total": len(ev.claims),
            "verdicts": {"file": ev.verdicts_path, "as_recorded": not ev.problems, "problems": ev.problems},
            "premise": {"rule": f"every road component <= slowest closed-loop pole / {premise.PREMISE_RATIO:g}",
                        "slowest_pole_rad_s": premise.slowest_pole(run_config("c")),
                        "ratio": premise.PREMISE_RATIO, "factor": premise.low_frequency_factor(run_config("c")),
                        "low_frequency_road": LOW_FREQUENCY_ROAD},
            "predicted": ev.predicted,
            "sign_groups": ev.groups,
            "faithful_rule": ev.rule and {"grid": list(faithful.GRID), "factor": faithful.RULE_FACTOR,
                                          "w_p_of_the_f_runs": faithful.FAITHFUL_W_P, **ev.rule},
            "noise_levels": ev.noise_levels,
            "scans": [{k: v for k, v in r.items() if k != "config"} for r in ev.scans],
            "provenance": provenance()}))
    return Path(out_dir), ev
