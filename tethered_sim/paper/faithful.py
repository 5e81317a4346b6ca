"""Claim f with a faithful baseline: its gains by a rule fixed in advance, and the noise level at which each
controller goes slack or leaves the safe set.

The strong baseline (controller.kind = "baseline", derivation/baseline.py) has exact feed-forward of the platform
motion, the tension, the desired acceleration and the desired winch acceleration: it is stronger than the
paper's "standard hierarchical method". The faithful baseline (controller.kind = "faithful_baseline") is a
position PID and geometric attitude control with feed-forward of gravity and the desired tension only.

The gain rule (issue 13 section 2), written here before it was run:
  * candidates: GRID, the position bandwidth w_p [rad/s] (PID poles (s + w_p)^3, attitude 7.5 w_p, winch PD
    critically damped at w_p: tethered_sim.physics.baseline.FaithfulGains);
  * figure: the noise-free RMS position error |r_d - r| after metrics.settle_time in case a (the claims' measure),
    the run continuing past a slack link (sim.on_slack = "continue");
  * eligible: the run stays in the safe set (status ok: no thrust <= 0, singular configuration or non-finite
    state) and its figure is at most RULE_FACTOR = 2 times ours (the paper's law, case a);
  * chosen: the lowest eligible w_p ("the lowest gains"); none eligible is reported as the rule's result, and the
    f runs then use the grid's highest w_p that stays in the safe set (FAITHFUL_W_P, the configuration's default
    controller.faithful_bandwidth; the report checks that it is what the rule's runs give), as a labelled extra.

The noise scan is the report's (tethered_sim.paper.scans: every sensor noise of case d times 1 .. 50, sampled
mode, runs continue past slack). For each controller :func:`noise_levels` gives the lowest factor at which the
link goes slack (min f_L < 0 anywhere in the run, as claim f reads "the cable becomes even slack"), the lowest
with slack after the settling time (the take-off transient left out) and the lowest at which the run leaves the
safe set.

The settings are scan settings of the report (`tethered-sim cases`); examples/faithful_baseline.py runs only them.
"""
from __future__ import annotations

from ..config import load_config

__all__ = ["GRID", "RULE_FACTOR", "FAITHFUL_W_P", "CONTINUE", "faithful_sets", "rule_name", "rule_settings", "rule_rows", "choose",
           "consistency", "noise_levels", "rule_markdown", "noise_levels_markdown"]

GRID = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0)   # w_p [rad/s]
RULE_FACTOR = 2.0
#: w_p of the f runs of the faithful baseline: the configuration's default (the rule selects none: its highest safe w_p)
FAITHFUL_W_P = float(load_config()["controller"]["faithful_bandwidth"])
CONTINUE = ["sim.on_slack='continue'"]


def faithful_sets(w_p: float) -> list[str]:
    """--set items of the faithful baseline at bandwidth w_p."""
    return ["controller.kind='faithful_baseline'", f"controller.faithful_bandwidth={float(w_p)!r}"]


def rule_name(w_p: float | None) -> str:
    return "rule_ours" if w_p is None else f"rule_w{w_p:g}"


def rule_settings() -> list[tuple[str, str, float | None, str, list]]:
    """(name, label, w_p or None for ours, case, --set items) of the rule's runs: ours, then every grid point."""
    return [(rule_name(None), "ours (case a)", None, "a", CONTINUE)] + [
        (rule_name(w), f"faithful baseline, w_p = {w:g}", w, "a", faithful_sets(w) + CONTINUE) for w in GRID]


def rule_rows(figs: dict) -> list[dict]:
    """The rule's runs as choose() reads them, from the figures of the rule settings (name -> run figures)."""
    return [{"label": "ours" if w is None else "faithful", "w_p": w, "status": figs[name]["status"],
             "position_rms": figs[name].get("position_rms"), "position_max": figs[name].get("position_max"),
             "min_f_L": figs[name].get("min_f_L")} for name, _, w, _, _ in rule_settings()]


def choose(rows: list[dict]) -> dict:
    """The rule applied to the rule runs: {"ours": rms, "limit": 2 x ours, "chosen": w_p or None,
    "highest_safe": the highest w_p that stays in the safe set, or None}."""
    ours = next(r for r in rows if r["label"] == "ours")["position_rms"]
    limit = RULE_FACTOR * ours
    faithful = [r for r in rows if r["label"] == "faithful"]
    eligible = [r["w_p"] for r in faithful if r["status"] == "ok" and r.get("position_rms") is not None
                and r["position_rms"] <= limit]
    safe = [r["w_p"] for r in faithful if r["status"] == "ok"]
    return {"ours": ours, "limit": limit, "chosen": min(eligible) if eligible else None,
            "highest_safe": max(safe) if safe else None}


def consistency(pick: dict) -> str | None:
    """A problem when the f runs' w_p (FAITHFUL_W_P) is not the rule's outcome (its choice, or with none chosen
    its highest safe w_p); None when it is."""
    want = pick["chosen"] if pick["chosen"] is not None else pick["highest_safe"]
    if want == FAITHFUL_W_P:
        return None
    return (f"faithful baseline: the f runs use w_p = {FAITHFUL_W_P:g} rad/s (controller.faithful_bandwidth), but the "
            f"gain rule's outcome is {'w_p = %g' % want if want is not None else 'no safe grid point'}"
            f" ({'chosen' if pick['chosen'] is not None else 'none chosen; highest safe'})")


def noise_levels(rows: list[dict]) -> dict:
    """Per controller (scan rows of kind noise, by label, in order): the lowest noise factor with slack anywhere in
    the run, with slack after settling, and with the safe set left (None: never up to the largest factor)."""
    out = {}
    for label in dict.fromkeys(r["label"] for r in rows):
        mine = sorted((r for r in rows if r["label"] == label), key=lambda r: r["value"])
        fig = [r.get("figures", {}) for r in mine]

        def first(test):
            hits = [r["value"] for r, f in zip(mine, fig) if test(r, f)]
            return min(hits) if hits else None

        out[label] = {"factors": [r["value"] for r in mine],
                      "slack": first(lambda r, f: f.get("min_f_L") is not None and f["min_f_L"] < 0),
                      "slack_after_settle": first(lambda r, f: f.get("min_f_L_after") is not None and f["min_f_L_after"] < 0),
                      "leaves_safe_set": first(lambda r, f: f.get("status_kind") != "ok"),
                      "position_rms": [f.get("position_rms") for f in fig]}
    return out


def _fmt(v, spec=".3g"):
    return "-" if v is None else format(v, spec)


def rule_markdown(rows: list[dict], pick: dict) -> list[str]:
    """The rule's table and its outcome, as markdown lines."""
    chosen = (f"w_p = {pick['chosen']:g} rad/s" if pick["chosen"] is not None else
              "**no gains** (no grid point is eligible)")
    lines = [f"Gain rule (`tethered_sim/paper/faithful.py`, fixed before it was run): the lowest w_p of the grid "
             f"{GRID[0]:g} .. {GRID[-1]:g} rad/s whose noise-free case-a RMS position error is within "
             f"{RULE_FACTOR:g}x ours and that stays in the safe set. Ours: {_fmt(pick['ours'])} m, limit "
             f"{_fmt(pick['limit'])} m. The rule selects {chosen}.", "",
             "| controller | w_p [rad/s] | status | pos. RMS [m] | pos. max [m] | min f_L [N] | eligible |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        ok = r["status"] == "ok" and r.get("position_rms") is not None and r["position_rms"] <= pick["limit"]
        lines.append(f"| {r['label']} | {_fmt(r['w_p'])} | {r['status']} | {_fmt(r.get('position_rms'))} | "
                     f"{_fmt(r.get('position_max'))} | {_fmt(r.get('min_f_L'))} | "
                     f"{'-' if r['w_p'] is None else ('yes' if ok else 'no')} |")
    if pick["chosen"] is None:
        lines += ["", f"With no gains selected, the faithful rows of claim f are measured at the highest w_p that stays "
                      f"in the safe set, w_p = {_fmt(pick['highest_safe'], 'g')} rad/s, as a labelled extra (not the "
                      "rule's choice)."]
    return lines + [""]


def noise_levels_markdown(levels: dict, pick: dict) -> list[str]:
    """The noise level at which each controller goes slack or leaves the safe set, as markdown lines."""
    def lvl(v):
        return "never" if v is None else f"x{v:g}"

    lines = ["| controller | slack (min f_L < 0) from | slack after settling from | leaves the safe set from | "
             "pos. RMS at the lowest / highest factor [m] |", "|---|---|---|---|---|"]
    for label, s in levels.items():
        rms = s["position_rms"]
        lines.append(f"| {label} | {lvl(s['slack'])} | {lvl(s['slack_after_settle'])} | {lvl(s['leaves_safe_set'])} | "
                     f"{_fmt(rms[0])} / {_fmt(rms[-1])} |")
        if label.startswith("ours") and pick["chosen"] is None:
            lines.append("| faithful baseline at the rule's outcome | no gains selected: not run | - | - | - |")
    return lines + [""]
