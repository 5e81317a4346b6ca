"""The recorded verdicts (tethered_sim/paper/verdicts.toml) and the gate of `tethered-sim cases --check`."""
import textwrap

import pytest

from tethered_sim.cli import main
from tethered_sim.errors import VerdictsError
from tethered_sim.paper import claims as C
from tethered_sim.paper import report
from tethered_sim.paper.verdicts import (DOES_NOT_REPRODUCE, HOLDS, apply_verdicts, cited_diagnostics,
                                         default_path, load_verdicts, parse_condition)


def test_packaged_file_records_every_claim_once():
    v = load_verdicts()
    assert set(v) == {(s.case, s.variant, s.claim) for s in C.CLAIMS}
    for key, verdict in v.items():
        if not verdict.holds:
            assert verdict.cause and verdict.checks, key


def test_every_cited_diagnostic_exists():
    scans = {s.name for s in report.scan_settings()}
    names = report.diagnostic_names(scans)
    for d in cited_diagnostics(load_verdicts()):
        assert d in names, d
    assert "linear:c_exact_to_second" in names and "b_ext[signs]" in names and "linear:b_ext[signs]" not in names
    needed = report.needed_scans(load_verdicts())
    assert needed <= scans
    assert report.claim_scans() <= needed and "b_ext_winch[-+-+]" in needed     # b_ext_winch[signs] is cited
    assert {n for n, *_ in report.faithful.rule_settings()} <= needed
    assert {s.name for s in report.scan_settings() if s.scan == "noise"} <= needed       # claim f's noise levels


def test_conditions():
    assert parse_condition("position_max <= 0.05", "x") == ("position_max", "<=", 0.05)
    assert parse_condition("status == slack", "x") == ("status", "==", "slack")
    for bad in ("position_max<=0.05", "speed > 1", "position_max ~ 1", "position_max > a", "status > 1"):
        with pytest.raises(VerdictsError):
            parse_condition(bad, "x")


def _claim(holds, case="c", variant="paper", claim="position"):
    return C.Claim(case, variant, claim, "the paper says", "measured", "threshold", holds)


def _write(tmp_path, text):
    p = tmp_path / "v.toml"
    p.write_text(textwrap.dedent(text))
    return p


FAILS = """
    [[claim]]
    case = "c"
    variant = "paper"
    claim = "position"
    verdict = "does not reproduce"
    cause = "premise violated"
    diagnostic = "c_flat_road"
    shows = "position_max <= 0.05"
    also = [{ diagnostic = "linear:c", shows = "position_max > 0.05" }]
"""
HOLDS_TEXT = FAILS.replace('verdict = "does not reproduce"', 'verdict = "holds"').split("    cause")[0]
DIAG = {"c_flat_road": {"position_max": 0.0003, "status_kind": "ok"}, "linear:c": {"position_max": 0.25}}


def test_as_recorded_has_no_problems(tmp_path):
    c = _claim(False)
    assert apply_verdicts([c], load_verdicts(_write(tmp_path, FAILS)), DIAG) == []
    assert c.expected is False and c.cause == "premise violated"
    assert [k["ok"] for k in c.checks] == [True, True] and c.checks[1]["value"] == 0.25
    c = _claim(True)
    assert apply_verdicts([c], load_verdicts(_write(tmp_path, HOLDS_TEXT)), DIAG) == []
    assert c.expected is True and c.cause == "" and c.checks == []


def test_a_verdict_that_changes_either_way_fails_the_gate(tmp_path):
    c = _claim(True)                               # now holds, recorded as not reproducing
    problems = apply_verdicts([c], load_verdicts(_write(tmp_path, FAILS)), DIAG)
    assert len(problems) == 1 and "holds now" in problems[0] and c.cause == ""
    c = _claim(False)                              # now fails, recorded as holding
    problems = apply_verdicts([c], load_verdicts(_write(tmp_path, HOLDS_TEXT)), DIAG)
    assert len(problems) == 1 and "does not hold now" in problems[0] and c.cause    # cause never empty on a failure


def test_a_diagnostic_that_no_longer_shows_its_cause_fails_the_gate(tmp_path):
    v = load_verdicts(_write(tmp_path, FAILS))
    for diag, what in (({**DIAG, "c_flat_road": {"position_max": 0.06}}, "position_max <= 0.05 is false"),
                       ({"linear:c": DIAG["linear:c"]}, "not run"),
                       ({**DIAG, "c_flat_road": {"status_kind": "slack"}}, "no position_max")):
        problems = apply_verdicts([_claim(False)], v, diag)
        assert len(problems) == 1 and "c_flat_road" in problems[0] and what in problems[0]


def test_missing_and_stale_verdicts_fail_the_gate(tmp_path):
    problems = apply_verdicts([_claim(True, claim="tension")], load_verdicts(_write(tmp_path, FAILS)), DIAG)
    assert any("c/paper/tension: no recorded verdict" in p for p in problems)
    assert any("c/paper/position: recorded verdict for a claim the report does not measure" in p for p in problems)


@pytest.mark.parametrize("edit,message", [
    (('verdict = "does not reproduce"', 'verdict = "fails"'), "verdict must be"),
    (('cause = "premise violated"', 'cause = " "'), "needs a cause"),
    (('shows = "position_max <= 0.05"', 'shows = "position <= 0.05"'), "unknown metric"),
    (('variant = "paper"', 'variant = "other"'), "variant must be"),
    (('diagnostic = "c_flat_road"\n', ''), "needs a diagnostic"),
    (('claim = "position"', 'claim = "position"\n    reason = "x"'), "unknown keys"),
])
def test_malformed_files_are_rejected(tmp_path, edit, message):
    with pytest.raises(VerdictsError, match=message):
        load_verdicts(_write(tmp_path, FAILS.replace(*edit)))
    with pytest.raises(VerdictsError, match="recorded twice"):
        load_verdicts(_write(tmp_path, FAILS + FAILS))
    with pytest.raises(VerdictsError, match="a claim that holds has no cause"):
        load_verdicts(_write(tmp_path, FAILS.replace(DOES_NOT_REPRODUCE, HOLDS)))


def test_cli_rejects_a_bad_verdicts_file_before_running(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(report, "run_all", lambda **kw: pytest.fail("ran the cases"))
    bad = _write(tmp_path, FAILS.replace("position_max <=", "position_max =<"))
    assert main(["cases", "--out", str(tmp_path / "out"), "--verdicts", str(bad)]) == 2
    assert "unknown comparison" in capsys.readouterr().err
    assert main(["cases", "--out", str(tmp_path / "out"), "--verdicts", str(tmp_path / "none.toml")]) == 2
    assert not (tmp_path / "out").exists()


def test_default_path_is_package_data():
    assert default_path().name == "verdicts.toml" and default_path().is_file()


def _gate(tmp_path, shows, figures):
    text = FAILS.replace('shows = "position_max <= 0.05"', f'shows = "{shows}"').replace(
        '    also = [{ diagnostic = "linear:c", shows = "position_max > 0.05" }]\n', "")
    return apply_verdicts([_claim(False)], load_verdicts(_write(tmp_path, text)), {"c_flat_road": figures})


@pytest.mark.parametrize("op, value, holds", [
    ("<", 0.05, False), ("<", 0.0499, True), ("<=", 0.05, True), ("<=", 0.0501, False),
    (">", 0.05, False), (">", 0.0501, True), (">=", 0.05, True), (">=", 0.0499, False),
    ("==", 0.05, True), ("==", 0.0501, False), ("!=", 0.05, False), ("!=", 0.0501, True)])
def test_each_comparison_at_its_boundary(tmp_path, op, value, holds):
    """`METRIC OP VALUE` is Python's comparison of the diagnostic's value with VALUE, the boundary included or not
    as the operator says (a diagnostic whose condition is false fails the gate)."""
    problems = _gate(tmp_path, f"position_max {op} 0.05", {"position_max": value})
    assert (problems == []) == holds, problems


def test_status_conditions_compare_the_first_word_of_the_status(tmp_path):
    """`status == slack` reads the status's first word (the run's status text goes on: 'slack at t = ...')."""
    fig = {"status": "slack at t = 12.3 s (f_L = -0.01 N)", "status_kind": "slack"}
    assert _gate(tmp_path, "status == slack", fig) == []
    assert _gate(tmp_path, "status != ok", fig) == []
    assert _gate(tmp_path, "status == ok", fig) != []
