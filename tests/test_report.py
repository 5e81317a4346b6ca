"""Sec. V report: the full `tethered-sim cases` run, its report, and the gate on the recorded verdicts.

The claims logic itself is tested on synthetic logs in test_claims.py, the verdicts file and the
gate's comparison in test_verdicts.py, the premise and the linear prediction in test_linear.py."""
import json
import re

import pytest

from tethered_sim.cli import main
from tethered_sim.config import load_config
from tethered_sim.paper import report
from tethered_sim.paper.verdicts import default_path
from tethered_sim.sim.log import col


def test_scan_settings():
    rows = report.scan_settings()
    assert len({r.name for r in rows}) == len(rows)                     # names are unique: verdicts cite them
    mass = [r for r in rows if r.scan == "mass"]
    assert [r.value for r in mass] == list(report.MASS_SCALES) and all(r.case == "b" for r in mass)
    noise = [r for r in rows if r.scan == "noise"]
    one = [r for r in noise if r.value == 1]
    assert len(one) == len(report.NOISE_CONTROLLERS)
    d, ten = one[0].sets, next(r for r in noise if r.value == 10).sets
    assert "sensors.accelerometer.noise_std=0.03" in d and "sensors.accelerometer.noise_std=0.3" in ten
    assert all("sim.on_slack=continue" in r.sets for r in noise)


def test_cause_settings_are_valid_configs():
    causes = [r for r in report.scan_settings() if r.scan == "cause"]
    assert len(causes) == len(report.CAUSES) and {r.value for r in causes} == {"b", "b'", "c", "e", "f"}
    for r in causes:
        cfg = load_config(sets=r.sets, case=r.case)          # raises on a misspelled key
        assert cfg != load_config(case=r.case), r.name       # and changes something


def test_sign_and_rule_settings():
    rows = report.scan_settings()
    signs = [r for r in rows if r.scan == "signs"]
    assert len(signs) == 32 and {r.label for r in signs} == {"load cell", "winch encoder"}
    paper_b = load_config(case="b")["truth"]
    one = next(r for r in signs if r.name == "b_ext[-++-]")          # case b's own signs
    assert load_config(sets=one.sets, case="b")["truth"] == paper_b
    assert load_config(sets=one.sets, case="b") == report.run_config("b_ext")
    worst = load_config(sets=next(r for r in signs if r.name == "b_ext_winch[-+-+]").sets, case="b")
    assert (worst["truth"]["r_W_scale"], worst["truth"]["J_W_scale"]) == (0.95, 1.05)
    assert worst["observer"]["tension_source"] == "winch" and worst["controller"]["mass_estimate"]
    rule = [r for r in rows if r.scan == "rule"]
    assert [r.value for r in rule] == [None, *report.faithful.GRID]
    for r in rule:
        cfg = load_config(sets=r.sets, case=r.case)
        assert cfg["sim"]["on_slack"] == "continue" and cfg["sensors"] == load_config()["sensors"]   # noise-free a
        assert cfg["controller"]["kind"] == ("decoupling" if r.value is None else "faithful_baseline")
    noise = {r.name: load_config(sets=r.sets, case=r.case) for r in rows if r.scan == "noise"}
    assert noise["noise_x1_faithful"]["controller"]["faithful_bandwidth"] == report.faithful.FAITHFUL_W_P
    assert noise["noise_x1_faithful"] == report.run_config("f_faithful")     # f_faithful is the x1 row


def _fig(status="ok", pos=0.01, tension=0.01, min_f_L=0.5, min_after=None):
    f = {"status": status, "status_kind": status.split()[0], "min_f_L": min_f_L,
         "min_f_L_after": min_f_L if min_after is None else min_after}
    if status == "ok":
        f.update(position_max=pos, tension_max=tension, position_rms=pos / 2)
    return f


def test_sign_group_counts():
    figs = {report.sign_name("b_ext", t): _fig() for t in report.sign_tags()}
    figs["b_ext[-+-+]"] = _fig(pos=0.053)
    figs["b_ext[+++-]"] = _fig("slack link (f_L = -0.01 N <= 0) at t = 0.09 s", min_f_L=-0.01)
    g = report.sign_group(figs, "b_ext")
    assert (g["count"], g["target_count"], g["slack_count"], g["status_kind"]) == (16, 14, 1, "stopped")
    assert g["position_max"] == 0.053 and g["min_f_L"] == -0.01


def test_faithful_rule_outcome_is_checked_against_the_f_runs():
    from tethered_sim.paper import faithful

    w = faithful.FAITHFUL_W_P
    assert faithful.consistency({"chosen": None, "highest_safe": w}) is None
    assert faithful.consistency({"chosen": w, "highest_safe": 16.0}) is None
    assert "gain rule's outcome is w_p = 2" in faithful.consistency({"chosen": 2.0, "highest_safe": 16.0})
    assert "w_p = 16" in faithful.consistency({"chosen": None, "highest_safe": 16.0})
    assert "no safe grid point" in faithful.consistency({"chosen": None, "highest_safe": None})


def test_noise_levels():
    from tethered_sim.paper import faithful

    rows = [{"label": "A", "value": k, "figures": _fig(min_f_L=m, min_after=a)}
            for k, m, a in ((1, 0.3, 0.4), (10, -0.1, 0.2), (50, -0.2, -0.1))]
    rows += [{"label": "B", "value": k, "figures": _fig(status=s)} for k, s in ((1, "ok"), (10, "thrust f_R <= 0"))]
    lv = faithful.noise_levels(rows[::-1])                                    # order of the rows does not matter
    assert (lv["A"]["slack"], lv["A"]["slack_after_settle"], lv["A"]["leaves_safe_set"]) == (10, 50, None)
    assert (lv["B"]["slack"], lv["B"]["leaves_safe_set"]) == (None, 10)
    md = "\n".join(faithful.noise_levels_markdown(lv, {"chosen": None}))
    assert "| A | x10 | x50 | never |" in md and "| B | never | never | x10 |" in md


def test_claims_need_their_scans():
    from tethered_sim.errors import ReportError

    with pytest.raises(ReportError, match="b_ext\\["):
        report.evaluate({}, 10.0, [])


def test_tension_bias_prediction():
    # m_R = 1 kg, J_W_bar = 0.15 / 0.2^2 = 3.75 kg, 5 % mass error: 3.75 / 4.75 * 9.81 * 0.05
    assert report.tension_bias_prediction() == pytest.approx(3.75 / 4.75 * 9.81 * 0.05, rel=1e-12)


def test_runs_are_valid_and_c_low_frequency_is_the_premise_road():
    for name in report.RUNS:
        report.run_config(name)
    assert report.RUNS["c_low_frequency"].sets == report.LOW_FREQUENCY_ROAD


def _edit_claim(text: str, key: tuple, new_block: str | None = None, replace=None) -> str:
    """The verdicts text with the [[claim]] block of `key` replaced (or edited by `replace` pairs)."""
    blocks = text.split("[[claim]]")
    for i, b in enumerate(blocks):
        if all(re.search(rf'^{k} = "{re.escape(v)}"$', b, re.M) for k, v in zip(("case", "variant", "claim"), key)):
            if new_block is not None:
                blocks[i] = new_block
            for old, new in replace or ():
                assert old in blocks[i], old
                blocks[i] = blocks[i].replace(old, new)
            return "[[claim]]".join(blocks)
    raise AssertionError(f"no block {key}")


@pytest.fixture(scope="module")
def cases_run(tmp_path_factory):
    """One real `tethered-sim cases --check` run; its runs and scans are kept for the gate tests."""
    kept = {}
    run_all, run_scans = report.run_all, report.run_scans
    mp = pytest.MonkeyPatch()
    mp.setattr(report, "run_all", lambda **kw: kept.setdefault("runs", run_all(**kw)))
    mp.setattr(report, "run_scans", lambda settle, only=None, workers=None: kept.setdefault(
        "scans", run_scans(settle, only, workers)))
    out = tmp_path_factory.mktemp("cases") / "fig"
    status = main(["cases", "--out", str(out), "--check"])
    mp.undo()
    return status, out, kept


@pytest.mark.slow
def test_cases_report_matches_the_recorded_verdicts(cases_run, capsys):
    status, out, _ = cases_run
    data = json.loads((out / "report.json").read_text())
    assert data["verdicts"]["problems"] == [] and status == 0           # make check-paper passes
    assert set(data["runs"]) == set(report.RUNS)
    keys = [(c["case"], c["variant"], c["claim"]) for c in data["claims"]]
    assert len(keys) == len(set(keys)) == len(report.CLAIMS)
    for c in data["claims"]:
        assert {"case", "variant", "claim", "measured", "threshold", "holds", "expected", "cause"} <= set(c)
        assert c["variant"] in ("paper", "faithful", "extension")
        assert isinstance(c["holds"], bool) and isinstance(c["expected"], bool)
        assert bool(c["cause"]) == (not c["holds"]), c["key"]
        assert all(k["ok"] for k in c["checks"]), c["key"]
    md = (out / "report.md").read_text()
    for c in data["claims"]:
        if not c["holds"]:
            assert c["cause"][:40] in md
    for f in ("fig3a_tracking.png", "fig3b_estimation.png", "fig3c_case_d.png", "report.md"):
        assert (out / f).stat().st_size > 1000
    assert "## Diagnostics" in md and "## Case c: the low-frequency premise" in md
    # the extension rows for b, c and e, the faithful rows for b', c and f, with their switches named
    rows = {(c["case"], c["variant"], c["claim"]): c for c in data["claims"]}
    assert {k[0] for k in rows if k[1] == "extension"} == {"b", "c", "e"}
    assert {k[0] for k in rows if k[1] == "faithful"} == {"b'", "c", "f"}
    assert "observer.tension_source='load_cell'" in rows[("b", "extension", "position")]["paper"]
    assert "controller.platform_imu=true" in rows[("c", "extension", "position")]["paper"]
    assert "## Extensions beyond the paper" in md and "## Claim f with three controllers" in md
    assert "The strong baseline is stronger than the paper's" in md.replace("**", "")
    # f: the noise level of all three controllers (the faithful one at the highest safe grid point)
    levels = data["noise_levels"]
    assert len(levels) == len(report.NOISE_CONTROLLERS)
    assert all({"slack", "slack_after_settle", "leaves_safe_set"} <= set(v) for v in levels.values())
    assert data["faithful_rule"]["w_p_of_the_f_runs"] == report.faithful.FAITHFUL_W_P
    assert data["sign_groups"]["b_ext[signs]"]["count"] == 16


@pytest.mark.slow
def test_cases_linear_prediction_matches_the_measured_c_errors(cases_run):
    _, out, _ = cases_run
    data = json.loads((out / "report.json").read_text())
    measured = {n: r["figures"] for n, r in data["runs"].items()}
    measured.update({r["name"]: r["figures"] for r in data["scans"]})
    assert {"c", "c_low_frequency", "c_state", "c_no_bumps", "c_no_bumps_roll", "c_flat_road"} <= set(data["predicted"])
    # first order: case a's initial errors, the observer and second-order terms are not in the prediction
    for name, p in data["predicted"].items():
        m = measured[name]
        assert p["position_max"] == pytest.approx(m["position_max"], rel=0.10, abs=1e-3), name
        assert p["tension_max"] == pytest.approx(m["tension_max"], rel=0.10, abs=1e-3), name


@pytest.mark.slow
def test_cases_scans(cases_run):
    _, out, _ = cases_run
    data = json.loads((out / "report.json").read_text())
    scans = {r["name"]: r for r in data["scans"]}
    assert len(scans) == len(report.scan_settings())
    # b with state feedback: the tension bias is the one the law's model predicts for the mass error
    assert scans["b_state"]["status"] == "ok"
    assert scans["b_state"]["tension_max"] == pytest.approx(report.tension_bias_prediction(), rel=0.1)
    exact, b_mass_exact = scans["mass_1.0"], data["runs"]["b_mass_exact"]["figures"]
    assert exact["status"] == "ok" and exact["position_max"] == b_mass_exact["position_max"]  # the same run


@pytest.mark.slow
def test_gate_fails_when_a_verdict_or_a_diagnostic_changes(cases_run, tmp_path, monkeypatch, capsys):
    _, _, kept = cases_run
    monkeypatch.setattr(report, "run_all", lambda **kw: kept["runs"])          # the same runs, not re-simulated
    monkeypatch.setattr(report, "run_scans", lambda settle, only=None, workers=None: kept["scans"])
    text = default_path().read_text()

    def check(edited: str) -> int:
        path = tmp_path / "verdicts.toml"
        path.write_text(edited)
        out = tmp_path / "out"
        return main(["cases", "--out", str(out), "--check", "--verdicts", str(path)])

    assert check(text) == 0                                                    # the unchanged copy passes
    capsys.readouterr()
    # in one copy: a claim that does not reproduce recorded as holding, a claim that holds recorded as
    # not reproducing, and a diagnostic condition that no longer holds
    edited = _edit_claim(text, ("c", "paper", "position"),
                         '\ncase = "c"\nvariant = "paper"\nclaim = "position"\nverdict = "holds"\n\n')
    edited = _edit_claim(edited, ("d", "paper", "position"), replace=[(
        'verdict = "holds"', 'verdict = "does not reproduce"\ncause = "noise"\n'
                             'diagnostic = "d"\nshows = "position_max <= 0.05"')])
    edited = _edit_claim(edited, ("e", "paper", "position"), replace=[(
        'shows = "position_max > 0.05"', 'shows = "position_max > 1.0"')])
    # and the new rows: an extension row that holds recorded as not reproducing, a faithful row that does not
    # reproduce recorded as holding
    edited = _edit_claim(edited, ("e", "extension", "position"), replace=[(
        'verdict = "holds"', 'verdict = "does not reproduce"\ncause = "offset"\n'
                             'diagnostic = "e_ext"\nshows = "position_max <= 0.05"')])
    edited = _edit_claim(edited, ("f", "faithful", "setup"),
                         '\ncase = "f"\nvariant = "faithful"\nclaim = "setup"\nverdict = "holds"\n\n')
    path = tmp_path / "edited.toml"
    path.write_text(edited)
    # without --check: written, status 0, the differences printed and recorded
    assert main(["cases", "--out", str(tmp_path / "out2"), "--verdicts", str(path)]) == 0
    problems = json.loads((tmp_path / "out2" / "report.json").read_text())["verdicts"]["problems"]
    assert len(problems) == 5, problems
    assert check(edited) == 1
    printed = capsys.readouterr().out
    assert "c/paper/position: does not hold now" in printed            # recorded as holding
    assert "d/paper/position: holds now" in printed                    # recorded as not reproducing
    assert "e/paper/position: diagnostic e_state no longer shows its cause" in printed
    assert "e/extension/position: holds now" in printed
    assert "f/faithful/setup: does not hold now" in printed
    # each flip alone fails the gate too
    for key in (("b", "extension", "tension"), ("c", "faithful", "position")):
        one = _edit_claim(text, key, replace=[('verdict = "holds"', 'verdict = "does not reproduce"\ncause = "x"\n'
                                                                    'diagnostic = "d"\nshows = "position_max <= 1"')])
        assert check(one) == 1, key


@pytest.mark.slow
def test_run_scans_only_runs_the_named_settings():
    rows = report.run_scans(10.0, only={"c_flat_road"})
    assert [r["name"] for r in rows] == ["c_flat_road"] and rows[0]["status"] == "ok"
    assert rows[0]["figures"]["position_max"] <= 0.05


def test_run_scans_runs_the_settings_without_a_kernel_in_a_pool():
    """The faithful baseline has no lane-batched kernel: its settings run on the scalar step in the process pool
    (here two that leave the safe set at once), with the same figures as a run of their config."""
    from tethered_sim.sim import run_simulation

    names = {"rule_w12", "rule_w16"}
    rows = report.run_scans(10.0, only=names, workers=2)
    assert {r["name"] for r in rows} == names and all(r["figures"]["status_kind"] == "thrust" for r in rows)
    for r in rows:
        alone = run_simulation(r["config"])
        assert r["status"] == alone.status and r["figures"]["min_f_L"] == float(alone.log[:, col("f_L")].min())
    assert report.run_scans(10.0, only=names, workers=1)[0]["status"] == rows[0]["status"]
