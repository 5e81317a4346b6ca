"""`tethered-sim robustness`: one command writes the report; boundaries are the first failing scan values."""
import json

from tethered_sim.cli import main
from tethered_sim.paper import robustness


def test_robustness_command_writes_the_report(tmp_path):
    out = tmp_path / "rob"
    assert main(["robustness", "--out", str(out), "--duration", "0.5", "--no-plots"]) == 0
    data = json.loads((out / "robustness.json").read_text())
    n = sum(len(v["values"]) for v in data["factors"].values()) * len(data["controllers"])
    assert len(data["runs"]) == n and (out / "robustness.md").exists()
    assert {b["factor"] for b in data["boundaries"]} == set(robustness.FACTORS)


def test_boundaries_are_the_first_lost_and_slack_values():
    values = robustness.FACTORS["stiffness"][2]
    rows = [{"factor": "stiffness", "value": v, "controller": "ours", "lost": i >= 3, "slack": i >= 5}
            for i, v in enumerate(values)]
    b = next(x for x in robustness.boundaries(rows) if x["factor"] == "stiffness" and x["controller"] == "ours")
    assert b["lost_at"] == values[3] and b["slack_at"] == values[5] and not b["nominal_lost"]


def test_the_new_controllers_are_scanned_and_run_on_every_factor(tmp_path):
    """ours + extensions and the faithful baseline are in the scan and run on every factor: on the rigid truth
    (accel_bias) and on the [truth.*] models (their steps of derivation/step_ext.py build_truths); the not-run row
    (a setting the schema refuses) keeps its form (test_boundaries_of_the_extended_law_are_computed_the_same_way)."""
    out = tmp_path / "rob"
    assert main(["robustness", "--out", str(out), "--duration", "0.3", "--no-plots"]) == 0
    data = json.loads((out / "robustness.json").read_text())
    assert {"ours_ext", "faithful_baseline", "ours_integral"} <= set(data["controllers"])
    for c in ("ours_ext", "faithful_baseline"):
        rigid = [r for r in data["runs"] if r["controller"] == c and r["factor"] == "accel_bias"]
        assert len(rigid) == len(robustness.FACTORS["accel_bias"][2]) and all(r["run"] for r in rigid)
        assert all(isinstance(r["lost"], bool) and isinstance(r["slack"], bool) for r in rigid)
        b = next(x for x in data["boundaries"] if x["factor"] == "accel_bias" and x["controller"] == c)
        assert b["run"]
        mine = [r for r in data["runs"] if r["controller"] == c]
        assert {r["factor"] for r in mine} == set(robustness.FACTORS) and all(r["run"] for r in mine)
        assert all(x["run"] for x in data["boundaries"] if x["controller"] == c)


def test_boundaries_of_the_extended_law_are_computed_the_same_way():
    """The first lost / slack value among the settings that ran; a not-run setting is neither; a controller
    with no run has run = False and the report says "not run"."""
    values = robustness.FACTORS["accel_bias"][2]
    rows = [{"factor": "accel_bias", "value": v, "controller": "ours_ext", "lost": i >= 2, "slack": i >= 4, "run": True}
            for i, v in enumerate(values) if i != 1]
    rows.append(robustness.not_run(robustness.Setting("accel_bias", values[1], "ours_ext", []), "no step"))
    rows += [robustness.not_run(robustness.Setting("stiffness", v, "ours_ext", []), "no step")
             for v in robustness.FACTORS["stiffness"][2]]
    bs = {(x["factor"], x["controller"]): x for x in robustness.boundaries(rows)}
    b = bs["accel_bias", "ours_ext"]
    assert b["lost_at"] == values[2] and b["slack_at"] == values[4] and b["run"] and not b["nominal_lost"]
    s = bs["stiffness", "ours_ext"]
    assert not s["run"] and s["lost_at"] is None and robustness.boundary_text(s) == ("not run", "not run")
    assert robustness.boundary_text(b) == (f"{values[2]:g} m/s^2", f"{values[4]:g} m/s^2")


def test_a_biased_accelerometer_stops_the_extended_law_as_slack_on_the_rigid_truth():
    """accel_bias: the link would push within 0.1 s with a 0.1 m/s^2 bias (a stop, counted as slack and lost); the
    unbiased extended law runs (rows as evaluate() makes them from real runs)."""
    items = [s for s in robustness.settings(0.3) if s.factor == "accel_bias" and s.controller == "ours_ext"
             and s.value in (0.0, 0.1)]
    rows, _ = robustness.run_settings(items)
    by = {r["value"]: r for r in rows}
    assert by[0.1]["status"].startswith("slack") and by[0.1]["slack"] and by[0.1]["lost"]
    assert by[0.0]["status"] == "ok" and not by[0.0]["slack"]


def test_a_bad_duration_is_bad_input_before_any_run(tmp_path, capsys):
    """--duration -1 is refused with the key named and exit 2, nothing written (it once gave exit 0 and a
    report of 198 settings "not run")."""
    out = tmp_path / "rob"
    assert main(["robustness", "--out", str(out), "--duration", "-1"]) == 2
    assert "sim.duration" in capsys.readouterr().err and not out.exists()
