"""The claims of Sec. V, each a function of the derived figures of the runs it needs.

One claim row per (case, variant, claim):
* variant ``paper``: the paper's setting and the claim as Sec. V words it;
* ``faithful``: a setting or evaluation that the paper's own text fixes where our paper row departs
  from it (b' monotone decrease over the circling phase, where the desired tension is constant;
  c on a road that meets Sec. IV-B's low-frequency premise);
* ``extension``: our additions beyond the paper (issue 13 section 3, extension_runs.py): the paper's case with
  an extension's switches on (named in the row), measured against the target the issue sets for it, with the
  same thresholds.

Claim f has ``faithful`` rows too: the paper's four f claims for the faithful baseline (faithful.py: no
feed-forward beyond gravity and the desired tension, gains by a rule fixed in advance).

The thresholds that make "small" and "bounded" concrete are fixed here, from the physics of the
task (3 m link, 0.5-3 N tension, landing on a platform), and printed next to every claim; they
are not tuned to the results.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .extension_runs import SIGN_PARAMETERS, SIGN_SOURCES, SWITCHES, sign_name, sign_tags
from .faithful import FAITHFUL_W_P, GRID, RULE_FACTOR, choose, rule_rows, rule_settings
from .measures import EARLY, LATE, MONOTONE_TOLERANCE, WINDOW, rise

__all__ = ["POSITION_SMALL", "TENSION_SMALL", "YAW_SMALL", "CONVERGED", "WORSE", "ESTIMATION_NONZERO",
           "OBSERVER_FAST", "VARIANTS", "Claim", "ClaimSpec", "CLAIMS", "check_claims", "usable"]

POSITION_SMALL = 0.05       # m: a few centimetres, well inside a landing pad
TENSION_SMALL = 0.25        # N: half the lowest desired tension (0.5 N): the link stays taut
YAW_SMALL = np.radians(2)   # rad
CONVERGED = 0.01            # final tracking error below 1 % of its early value
WORSE = 1.25                # "measurably worse": 25 % larger RMS position error
ESTIMATION_NONZERO = 1e-6   # m: an estimation error above this is "an error" (b: "a small constant error")
OBSERVER_FAST = 1.0         # s: "less than one second"
VARIANTS = ("paper", "faithful", "extension")


@dataclass
class Claim:
    """One claim as measured; expected, cause and checks are filled from the recorded verdicts."""

    case: str
    variant: str
    claim: str                  # short key, unique within (case, variant)
    paper: str                  # what the paper says
    measured: str
    threshold: str
    holds: bool
    expected: bool | None = None
    cause: str = ""
    checks: list = field(default_factory=list)

    @property
    def key(self) -> tuple[str, str, str]:
        return self.case, self.variant, self.claim


@dataclass(frozen=True)
class ClaimSpec:
    case: str
    variant: str
    claim: str
    paper: str
    runs: tuple                 # runs that must have finished (status ok, figures after settling)
    measure: Callable           # figs -> (measured text, threshold text, holds)
    scans: tuple = ()           # further figures it reads (scan settings; they may have stopped)


def usable(fig: dict) -> bool:
    """The run finished and has samples after settling."""
    return fig.get("status") == "ok" and "position_max" in fig


# ---- one function per kind of claim: figures in, (measured, threshold, holds) out ---------------

def observer_convergence(fig):
    conv = fig.get("observer_convergence_time")
    measured = (f"estimation errors below 1 % of their initial values from t = {conv:g} s" if conv is not None
                else "the observer never converged")
    return measured, f"<= {OBSERVER_FAST:g} s", conv is not None and conv <= OBSERVER_FAST


def tracking_fidelity(fig):
    early, late = fig["early_max"], fig["late_max"]
    measured = (f"position error max {early:.2e} m in [{EARLY[0]:g}, {EARLY[1]:g}) s, "
                f"{late:.2e} m in the last {LATE:g} s")
    return measured, f"last <= {CONVERGED:.0%} of early", late <= CONVERGED * early


def estimation_small(fig):
    e = fig["position_estimate_max"]
    return (f"position estimate error max {e:.3g} m after settling", f"> {ESTIMATION_NONZERO:g} and <= {POSITION_SMALL} m",
            ESTIMATION_NONZERO < e <= POSITION_SMALL)


def monotone(windows, edges, where: str):
    r = rise(windows)
    measured = (f"maxima over [{edges[0]:g}, {edges[-1]:g}] s ({where}): "
                + ", ".join(f"{v:.2e}" for v in windows) + " m")
    return measured, f"non-increasing over {WINDOW:g} s windows", r is not None and r <= MONOTONE_TOLERANCE


def offset_remains(with_, without):
    a, b = without["windows"][-1], with_["windows"][-1]
    w = with_["window_edges"]
    return (f"last window [{w[-2]:g}, {w[-1]:g}] s max: without {a:.2e} m, with {b:.2e} m", "without > with", a > b)


_BOUNDED = {  # quantity -> (figure, factor to the printed unit, printed unit, threshold in SI)
    "position": ("position_max", 1.0, "m", POSITION_SMALL),
    "tension": ("tension_max", 1.0, "N", TENSION_SMALL),
    "yaw": ("yaw_max", 180.0 / np.pi, "deg", YAW_SMALL),
    "estimation": ("position_estimate_max", 1.0, "m", POSITION_SMALL),
}


def bounded(fig, quantity: str):
    key, scale, unit, limit = _BOUNDED[quantity]
    v = fig[key]
    measured = f"max {v * scale:.3g} {unit}"
    if quantity == "position":
        measured += f", RMS {fig['position_rms']:.3g} m"
    elif quantity == "estimation":
        measured = "position estimate error " + measured
    return measured, f"<= {limit * scale:g} {unit}", v <= limit


def tracks_without_noise(fig, ours):
    v = fig["position_max"]
    return (f"position error max {v:.3g} m (ours, case a: {ours['position_max']:.3g} m)", f"<= {POSITION_SMALL} m",
            v <= POSITION_SMALL)


def unstable(fig):
    return fig["status"], "run stops (unstable or slack)", fig["status"] != "ok"


def worse(fig, ours):
    ratio = fig["position_rms"] / ours["position_rms"]
    return f"RMS position error baseline / ours (case d) = {ratio:.3g}", f">= {WORSE}", ratio >= WORSE


def slack(fig):
    m = fig["min_f_L"]
    return f"min f_L = {m:.3g} N", "< 0 N", m < 0


def unstable_or_slack(fig):
    kind, m = fig["status_kind"], fig.get("min_f_L")
    measured = fig["status"] + (f", min f_L = {m:.3g} N" if m is not None else "")
    return measured, "leaves the safe set or goes slack (f_L < 0)", kind != "ok" or (m is not None and m < 0)


def no_slack(fig):
    return f"min f_L = {fig['min_f_L']:.3g} N over the run", "> 0 N over the whole run", fig["min_f_L"] > 0


def meets_target(fig) -> bool:
    """An extension target of case b: the run finishes without slack, position and tension within the thresholds."""
    return (usable(fig) and fig["min_f_L"] > 0 and fig["position_max"] <= POSITION_SMALL
            and fig["tension_max"] <= TENSION_SMALL)


_TARGET = f"finishes, no slack, position <= {POSITION_SMALL} m, tension <= {TENSION_SMALL} N"


def _target_text(fig) -> str:
    if not usable(fig):
        return fig["status"]
    return (f"min f_L {fig['min_f_L']:.3g} N, position max {fig['position_max']:.3g} m, "
            f"tension max {fig['tension_max']:.3g} N")


def target(fig):
    return _target_text(fig), _TARGET, meets_target(fig)


def sign_combinations(figs, group: str):
    """All 16 sign combinations of case b's 5 % errors meet the target."""
    tags = sign_tags()
    miss = [t for t in tags if not meets_target(figs[sign_name(group, t)])]
    done = [figs[sign_name(group, t)] for t in tags if usable(figs[sign_name(group, t)])]
    measured = f"{len(tags) - len(miss)} of {len(tags)} meet it"
    if done:
        measured += (f"; finished runs: min f_L >= {min(f['min_f_L'] for f in done):.3g} N, position max "
                     f"{min(f['position_max'] for f in done):.3g}-{max(f['position_max'] for f in done):.3g} m, "
                     f"tension max {min(f['tension_max'] for f in done):.3g}-"
                     f"{max(f['tension_max'] for f in done):.3g} N")
    if miss:
        measured += "; misses (" + ", ".join(SIGN_PARAMETERS) + "): " + "; ".join(
            f"{t}: {_target_text(figs[sign_name(group, t)])}" for t in miss)
    return measured, f"all {len(tags)}: {_TARGET}", not miss


def rule_chooses(figs):
    pick, rows = choose(rule_rows(figs)), rule_rows(figs)
    grid = ", ".join(f"{r['w_p']:g}: " + (f"{r['position_rms']:.3g} m" if r["status"] == "ok"
                                           else r["status"].split(" <=")[0].split(" (")[0])
                     for r in rows if r["w_p"] is not None)
    chosen = "no gains" if pick["chosen"] is None else f"w_p = {pick['chosen']:g} rad/s"
    measured = (f"the rule selects {chosen}: ours {pick['ours']:.3g} m RMS, limit {pick['limit']:.3g} m; "
                f"faithful RMS by w_p [rad/s]: {grid}")
    return measured, f"a w_p of the grid with RMS <= {RULE_FACTOR:g}x ours, in the safe set", pick["chosen"] is not None


def at_rule_outcome(figs, run: str):
    """Instability at the rule's gains; with none selected there is nothing to test."""
    if choose(rule_rows(figs))["chosen"] is None:
        return ("the gain rule selected no gains (f/faithful/setup): no high gains that track well to test",
                "run at the rule's gains leaves the safe set or goes slack", False)
    return unstable_or_slack(figs[run])


# ---- the table of claims ------------------------------------------------------------------------

_B = "b) 5 % parametric variation: "
_B_MONO = "monotonically decreasing tracking error thanks to the integral term"
_WHAT = {"c": "error very small and always bounded under a reasonable threshold",
         "d": "estimate slightly noisy, errors bounded within small values",
         "e": "tracking error bounded below a small threshold"}


def _bounded_specs(case, variant, run, quantities=("position", "tension", "yaw", "estimation"), note=""):
    return [ClaimSpec(case, variant, q, f"{_WHAT[case]} ({q}){note}", (run,), lambda f, q=q, r=run: bounded(f[r], q))
            for q in quantities]


def _switches(key: str) -> str:
    return " [" + ", ".join(f"`{s}`" for s in SWITCHES[key]) + "]"


_EXT = "extension target (issue 13): "
_B_EXT = _EXT + "case b (5 % on m_R, J_R, r_W, J_W), observer in the loop, "
_RULE_SCANS = tuple(name for name, *_ in rule_settings())
_F = f"faithful baseline at w_p = {FAITHFUL_W_P:g} (the f runs' w_p: the highest safe grid point, as the rule selects none): "


def _b_extension_specs():
    load_cell, winch = SIGN_SOURCES[0][0], SIGN_SOURCES[1][0]
    return [
        ClaimSpec("b", "extension", "no_slack", _B_EXT + "no slack" + _switches("b"), ("b_ext",),
                  lambda f: no_slack(f["b_ext"])),
        ClaimSpec("b", "extension", "position", _B_EXT + f"position after 10 s <= {POSITION_SMALL} m" + _switches("b"),
                  ("b_ext",), lambda f: bounded(f["b_ext"], "position")),
        ClaimSpec("b", "extension", "tension", _B_EXT + f"tension after 10 s <= {TENSION_SMALL} N" + _switches("b"),
                  ("b_ext",), lambda f: bounded(f["b_ext"], "tension")),
        ClaimSpec("b", "extension", "sign_combinations", _B_EXT + "both signs: all 16 sign combinations of the 5 % "
                  "errors meet the target" + _switches("b"), (), lambda f: sign_combinations(f, load_cell),
                  tuple(sign_name(load_cell, t) for t in sign_tags())),
        ClaimSpec("b", "extension", "winch_source", _B_EXT + "no slack, position and tension, with the tension from "
                  "the winch-encoder observer instead of the load cell" + _switches("b_winch"), (),
                  lambda f: target(f["b_ext_winch"])),
    ]


def _f_faithful_specs():
    return [
        ClaimSpec("f", "faithful", "setup", "(set-up) to track well the baseline needs very high gains: the gain rule "
                  f"(lowest w_p whose noise-free RMS is within {RULE_FACTOR:g}x ours, grid {GRID[0]:g}-{GRID[-1]:g} rad/s)",
                  (), rule_chooses, _RULE_SCANS),
        ClaimSpec("f", "faithful", "instability", "very high gains cause instability with the noise of case d "
                  "(at the rule's gains)", (), lambda f: at_rule_outcome(f, "f_faithful"), _RULE_SCANS),
        ClaimSpec("f", "faithful", "instability_highest_safe", "(extra row, not the rule's choice) " + _F +
                  "instability with the noise of case d", (), lambda f: unstable_or_slack(f["f_faithful"])),
        ClaimSpec("f", "faithful", "lowered_tracking", _F + "lowered gains: not enough for good tracking",
                  ("f_faithful", "d"), lambda f: worse(f["f_faithful"], f["d"])),
        ClaimSpec("f", "faithful", "slack", _F + "the cable becomes even slack (f_L < 0)", ("f_faithful",),
                  lambda f: slack(f["f_faithful"])),
    ]


def _b_specs(case, run, noint):
    return [
        ClaimSpec(case, "paper", "estimation", _B + "a small constant error in the estimation of the state", (run,),
                  lambda f: estimation_small(f[run])),
        ClaimSpec(case, "paper", "monotone", _B + _B_MONO, (run,),
                  lambda f: monotone(f[run]["windows"], f[run]["window_edges"], "after settling, to the end")),
        ClaimSpec(case, "paper", "offset_without_integral", _B + "(without the integral term a constant offset remains)",
                  (run, noint), lambda f: offset_remains(f[run], f[noint])),
    ]


CLAIMS: tuple[ClaimSpec, ...] = (
    ClaimSpec("a", "paper", "observer_convergence", "after the convergence of the observer (less than one second)",
              (), lambda f: observer_convergence(f["a"])),
    ClaimSpec("a", "paper", "tracking", "the outputs follow the desired trajectories with high fidelity", ("a",),
              lambda f: tracking_fidelity(f["a"])),
    *_b_specs("b", "b", "b_noint"),
    *_b_specs("b'", "b_mass_exact", "b_mass_exact_noint"),
    ClaimSpec("b'", "faithful", "monotone", _B + _B_MONO + " (over the circling phase, constant desired tension)",
              ("b_mass_exact",), lambda f: monotone(f["b_mass_exact"]["circle_windows"],
                                                    f["b_mass_exact"]["circle_window_edges"], "circling phase")),
    *_b_extension_specs(),
    *_bounded_specs("c", "paper", "c"),
    *_bounded_specs("c", "faithful", "c_low_frequency"),
    *_bounded_specs("c", "extension", "c_ext", note=" on the bumpy road; " + _EXT + "case c holds" + _switches("c")),
    *_bounded_specs("d", "paper", "d"),
    *_bounded_specs("e", "paper", "e"),
    *_bounded_specs("e", "extension", "e_ext", ("position", "tension"),
                    note="; " + _EXT + "case e holds after 10 s" + _switches("e")),
    ClaimSpec("f", "paper", "setup", "(set-up) high-gain baseline tracks well without noise", ("f_high_clean", "a"),
              lambda f: tracks_without_noise(f["f_high_clean"], f["a"])),
    ClaimSpec("f", "paper", "instability", "high gains cause instability in the presence of the noise of case d", (),
              lambda f: unstable(f["f_high"])),
    ClaimSpec("f", "paper", "lowered_tracking", "lowered gains: not enough for good tracking", ("f_low", "d"),
              lambda f: worse(f["f_low"], f["d"])),
    ClaimSpec("f", "paper", "slack", "the cable becomes even slack (f_L < 0)", ("f_low",),
              lambda f: slack(f["f_low"])),
    *_f_faithful_specs(),
)


def check_claims(figs: dict) -> list[Claim]:
    """Every claim of CLAIMS measured on `figs` (run name -> run_figures); a claim whose runs did
    not finish does not hold, and says which run stopped and why."""
    out = []
    for s in CLAIMS:
        stopped = [n for n in s.runs if not usable(figs[n])]
        if stopped:
            measured = "; ".join(f"run {n}: " + (figs[n]["status"] if figs[n]["status"] != "ok"
                                                  else "no samples after settling") for n in stopped)
            out.append(Claim(s.case, s.variant, s.claim, s.paper, measured, "run finishes", False))
            continue
        measured, threshold, holds = s.measure(figs)
        out.append(Claim(s.case, s.variant, s.claim, s.paper, measured, threshold, bool(holds)))
    return out
