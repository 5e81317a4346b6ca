"""summarize() on synthetic rows with known answers: percentiles 5/50/95 over the ok runs only, worst runs.

Values 0, 1, ..., 100 (shuffled): with linear interpolation the p-th percentile is exactly p.
"""
import numpy as np

from tethered_sim.campaign import spec as sweep_spec
from tethered_sim.campaign.run import Campaign
from tethered_sim.campaign.summary import summarize


def test_percentiles_and_worst_of_known_rows():
    spec = sweep_spec.parse_sweep({"case": "a", "seed": 4, "report": {"worst_count": 3},
                                   "vary": [{"key": "truth.m_R_scale", "dist": "uniform", "low": 0.9, "high": 1.1}]})
    order = np.random.default_rng(0).permutation(101)
    rows = [{"index": int(i), "seed": 0, "status": "ok", "l_rms": float(v), "truth.m_R_scale": 1.0}
            for i, v in enumerate(order)]
    rows += [{"index": 101, "seed": 0, "status": "stopped: slack at t = 3 s", "l_rms": 1e6, "truth.m_R_scale": 1.0},
             {"index": 102, "seed": 0, "status": "error: boom", "l_rms": None, "truth.m_R_scale": 1.0}]
    tasks = {r["index"]: sweep_spec.make_task(spec, r["index"]) for r in rows}
    c = Campaign(spec=spec, seed=4, runs=len(rows), engine="local", workers=1, tasks=tasks, rows=rows,
                 interrupted=False, wall_time=2.0, deaths=[], columns=[])
    s = summarize(c)
    assert s["percentiles"]["l_rms"] == {"p5": 5.0, "p50": 50.0, "p95": 95.0, "n": 101}
    assert [w["l_rms"] for w in s["worst"]] == [100.0, 99.0, 98.0]
    assert (s["ok"], s["failed"]) == (101, 2) and s["status_counts"] == {"ok": 101, "stopped": 1, "error": 1}
    assert s["runs_per_second"] == len(rows) / 2.0
