"""Recorded verdicts of the Sec. V claims, and the gate of `tethered-sim cases --check`.

``verdicts.toml`` (package data; `--verdicts FILE` reads another) holds one ``[[claim]]`` per
(case, variant, claim) of :data:`tethered_sim.paper.claims.CLAIMS`:

    verdict = "holds" | "does not reproduce"
    cause = "..."                 # one sentence, required for "does not reproduce"
    diagnostic = "NAME"           # the diagnostic that isolates the cause, and
    shows = "METRIC OP VALUE"     # the measurable condition it must still show
    also = [{ diagnostic = "NAME", shows = "..." }, ...]   # optional further evidence

A diagnostic NAME is a run of the report (`runs.RUNS`), a scan or cause setting
(`scans.scan_settings()`), a sign group `GROUP[signs]` (the 16 sign combinations of case b with an
extension, `extension_runs.SIGN_SOURCES`), or `linear:NAME`, the linear prediction of the error from
the ignored platform terms for a case-c run (`linear.predict`).  METRIC is one of :data:`METRICS`, OP one of
< <= > >= == !=, VALUE a number (or, for ``status``, a word: ok, slack, thrust, singular, ...).

The gate fails (`problems` is not empty) when a measured verdict differs from the recorded one in
either direction, when a claim has no recorded verdict or a recorded verdict no claim, and when a
cited diagnostic is missing or no longer shows its condition.
"""
from __future__ import annotations

import operator
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from ..errors import VerdictsError
from .claims import VARIANTS, Claim

__all__ = ["HOLDS", "DOES_NOT_REPRODUCE", "METRICS", "Check", "Verdict", "default_path", "load_verdicts",
           "parse_condition", "apply_verdicts", "cited_diagnostics"]

HOLDS, DOES_NOT_REPRODUCE = "holds", "does not reproduce"
#: metric -> what it is (the keys of a run's figures, or of a linear prediction)
METRICS = {
    "status": "first word of the run status (ok, slack, thrust, singular, non-finite, rejected)",
    "position_max": "max |r_d - r| after settling [m]",
    "position_rms": "RMS |r_d - r| after settling [m]",
    "tension_max": "max |f_L,d - f_L| after settling [N]",
    "yaw_max": "max |psi_d - psi| after settling [rad]",
    "position_estimate_max": "max |r_hat - r| after settling [m]",
    "min_f_L": "min f_L over the run [N]",
    "window_rise": "largest ratio of a 5 s window maximum to the previous one, settle .. end",
    "circle_window_rise": "the same over the circling phase t_circ .. t_land",
    "circle_position_max": "max |r_d - r| over the circling phase t_circ .. t_land, after settling [m]",
    "landing_position_max": "max |r_d - r| over the landing t_land .. end, after settling [m]",
    "min_f_L_after": "min f_L after settling [N]",
    "target_count": "of a sign group NAME[signs]: how many of its runs meet the extension target",
    "slack_count": "of a sign group NAME[signs]: how many of its runs went slack",
}
_OPS = {"<=": operator.le, ">=": operator.ge, "==": operator.eq, "!=": operator.ne, "<": operator.lt,
        ">": operator.gt}
_FIGURE_KEY = {"status": "status_kind"}


@dataclass(frozen=True)
class Check:
    diagnostic: str
    shows: str              # the condition as written
    metric: str
    op: str
    value: object


@dataclass(frozen=True)
class Verdict:
    holds: bool
    cause: str
    checks: tuple           # of Check; the first is the diagnostic that isolates the cause


def default_path() -> Path:
    """The packaged verdicts.toml."""
    return Path(str(resources.files(__package__).joinpath("verdicts.toml")))


def parse_condition(text: str, where: str) -> tuple[str, str, object]:
    """'METRIC OP VALUE' -> (metric, op, value); raises VerdictsError naming `where`."""
    parts = str(text).split()
    if len(parts) != 3:
        raise VerdictsError(f"{where}: condition {text!r} is not 'METRIC OP VALUE'")
    metric, op, raw = parts
    if metric not in METRICS:
        raise VerdictsError(f"{where}: unknown metric {metric!r} (known: {', '.join(METRICS)})")
    if op not in _OPS:
        raise VerdictsError(f"{where}: unknown comparison {op!r} (known: {' '.join(_OPS)})")
    if metric == "status":
        if op not in ("==", "!="):
            raise VerdictsError(f"{where}: status compares with == or != only")
        return metric, op, raw
    try:
        return metric, op, float(raw)
    except ValueError:
        raise VerdictsError(f"{where}: {raw!r} is not a number") from None


def _check(entry: dict, where: str) -> Check:
    if not isinstance(entry, dict) or set(entry) != {"diagnostic", "shows"}:
        raise VerdictsError(f"{where}: needs exactly 'diagnostic' and 'shows'")
    if not isinstance(entry["diagnostic"], str) or not entry["diagnostic"]:
        raise VerdictsError(f"{where}: diagnostic must be a non-empty string")
    return Check(entry["diagnostic"], entry["shows"], *parse_condition(entry["shows"], where))


def load_verdicts(path=None) -> dict[tuple, Verdict]:
    """(case, variant, claim) -> Verdict from `path` (default: the packaged file)."""
    path = default_path() if path is None else Path(path)
    try:
        data = tomllib.loads(path.read_text("utf-8"))
    except OSError as exc:
        raise VerdictsError(f"verdicts file {str(path)!r}: cannot read it: {exc.strerror or exc}") from exc
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise VerdictsError(f"verdicts file {str(path)!r}: invalid TOML: {exc}") from exc
    if set(data) != {"claim"} or not isinstance(data["claim"], list):
        raise VerdictsError(f"verdicts file {str(path)!r}: needs [[claim]] entries and nothing else")
    out = {}
    for i, e in enumerate(data["claim"]):
        key = (e.get("case"), e.get("variant"), e.get("claim"))
        where = f"{path}: claim {i + 1} ({'/'.join(map(str, key))})"
        allowed = {"case", "variant", "claim", "verdict", "cause", "diagnostic", "shows", "also"}
        if set(e) - allowed:
            raise VerdictsError(f"{where}: unknown keys {sorted(set(e) - allowed)}")
        if not all(isinstance(k, str) and k for k in key):
            raise VerdictsError(f"{where}: case, variant and claim must be non-empty strings")
        if key[1] not in VARIANTS:
            raise VerdictsError(f"{where}: variant must be one of {', '.join(VARIANTS)}")
        if key in out:
            raise VerdictsError(f"{where}: recorded twice")
        verdict = e.get("verdict")
        if verdict == HOLDS:
            if set(e) & {"cause", "diagnostic", "shows", "also"}:
                raise VerdictsError(f"{where}: a claim that holds has no cause or diagnostic")
            out[key] = Verdict(True, "", ())
        elif verdict == DOES_NOT_REPRODUCE:
            cause = e.get("cause")
            if not isinstance(cause, str) or not cause.strip():
                raise VerdictsError(f"{where}: 'does not reproduce' needs a cause (one sentence)")
            if "diagnostic" not in e or "shows" not in e:
                raise VerdictsError(f"{where}: 'does not reproduce' needs a diagnostic and what it shows")
            also = e.get("also", [])
            if not isinstance(also, list):
                raise VerdictsError(f"{where}: also must be a list of {{diagnostic, shows}}")
            checks = [_check({"diagnostic": e["diagnostic"], "shows": e["shows"]}, where)]
            checks += [_check(a, f"{where} also[{j}]") for j, a in enumerate(also)]
            out[key] = Verdict(False, " ".join(cause.split()), tuple(checks))
        else:
            raise VerdictsError(f"{where}: verdict must be {HOLDS!r} or {DOES_NOT_REPRODUCE!r}, got {verdict!r}")
    return out


def cited_diagnostics(verdicts: dict) -> set[str]:
    """Every diagnostic name the verdicts cite."""
    return {c.diagnostic for v in verdicts.values() for c in v.checks}


def _evaluate(check: Check, diagnostics: dict) -> dict:
    out = {"diagnostic": check.diagnostic, "shows": check.shows, "value": None, "ok": False}
    fig = diagnostics.get(check.diagnostic)
    if fig is None:
        out["problem"] = "not run"
        return out
    value = fig.get(_FIGURE_KEY.get(check.metric, check.metric))
    out["value"] = value
    if value is None:
        out["problem"] = f"no {check.metric} (did the run stop before settling?)"
        return out
    out["ok"] = bool(_OPS[check.op](value, check.value))
    return out


def apply_verdicts(claims: list[Claim], verdicts: dict, diagnostics: dict) -> list[str]:
    """Fill expected, cause and checks of every claim from `verdicts`; return the gate's problems.

    `diagnostics`: name -> figures (a run's run_figures, or a linear prediction) of every
    diagnostic that was run."""
    problems = []
    seen = set()
    for c in claims:
        name = "/".join(c.key)
        seen.add(c.key)
        v = verdicts.get(c.key)
        if v is None:
            c.expected = None
            c.cause = "" if c.holds else "no verdict recorded"
            problems.append(f"{name}: no recorded verdict (measured: {'holds' if c.holds else 'does not hold'})")
            continue
        c.expected = v.holds
        if c.holds:
            c.cause = ""
            if not v.holds:
                problems.append(f"{name}: holds now, recorded as '{DOES_NOT_REPRODUCE}' ({v.cause})")
        else:
            c.cause = v.cause if not v.holds else "unexpected: recorded as holding"
            if v.holds:
                problems.append(f"{name}: does not hold now ({c.measured}), recorded as '{HOLDS}'")
        c.checks = [_evaluate(k, diagnostics) for k in v.checks]
        for k in c.checks:
            if not k["ok"]:
                why = k.get("problem") or f"{k['shows']} is false (value {k['value']})"
                problems.append(f"{name}: diagnostic {k['diagnostic']} no longer shows its cause: {why}")
    for key in sorted(set(verdicts) - seen):
        problems.append(f"{'/'.join(key)}: recorded verdict for a claim the report does not measure")
    return problems
