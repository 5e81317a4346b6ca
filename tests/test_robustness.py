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
