"""Sweep throughput for `make bench`: measured runs per second of a campaign of identical runs."""
from __future__ import annotations

from tethered_sim.config import load_config
from tethered_sim.campaign.run import run_campaign
from tethered_sim.campaign.spec import SweepSpec


def sweep_throughput(runs: int, workers: int, sets=(), engine: str = "local", varies=()) -> float:
    """Measured runs per second of a campaign of `runs` runs (config: defaults + `sets`; identical runs
    unless `varies`, Vary entries of tethered_sim.campaign.spec, draws values per run).

    Wall time from starting the workers to the last result, local engine by default;
    raises RuntimeError if any run is not ok (a throughput of failing runs means nothing).
    """
    spec = SweepSpec(base=tuple(sets), varies=tuple(varies))
    load_config(None, spec.base, spec.case)          # bad sets fail here, with the key
    c = run_campaign(spec, runs, workers, seed=0, engine=engine)
    bad = [r for r in c.rows if r["status"] != "ok"]
    if bad or c.finished != runs:
        raise RuntimeError(f"sweep_throughput: {len(bad)} of {c.finished} runs not ok"
                           + (f", e.g. {bad[0]['status']}" if bad else ""))
    return c.finished / c.wall_time
