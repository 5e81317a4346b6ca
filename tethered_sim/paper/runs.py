"""The named runs of the Sec. V report: the paper's cases and the variants its claims need."""
from __future__ import annotations

import os
import signal
from concurrent.futures import ProcessPoolExecutor
from typing import NamedTuple

from ..campaign.engines import die_with_parent
from ..config import load_config
from .extension_runs import SWITCHES
from .faithful import CONTINUE, FAITHFUL_W_P, faithful_sets
from .premise import low_frequency_road

__all__ = ["RunSpec", "RUNS", "LOW_FREQUENCY_ROAD", "run_all", "run_config", "worker_pool"]


class RunSpec(NamedTuple):
    case: str       # case preset
    sets: list      # --set overrides on top of it
    label: str


#: case c's road driven slowly enough for Sec. IV-B's premise (tethered_sim.paper.premise: the rule and its number)
LOW_FREQUENCY_ROAD = low_frequency_road(load_config(case="c"))

RUNS: dict[str, RunSpec] = {
    "a": RunSpec("a", [], "a) initial position and estimation errors"),
    "b": RunSpec("b", [], "b) 5 % parametric variation, integral term"),
    "b_noint": RunSpec("b", ["controller.integral=false"], "b) 5 % parametric variation, no integral term"),
    # not the paper's setting: the same 5 % on J_R, r_W, J_W with the mass exact
    "b_mass_exact": RunSpec("b", ["truth.m_R_scale=1.0"], "b') as b, vehicle mass exact, integral term"),
    "b_mass_exact_noint": RunSpec("b", ["truth.m_R_scale=1.0", "controller.integral=false"],
                                  "b') as b, vehicle mass exact, no integral term"),
    "c": RunSpec("c", [], "c) platform known up to v_C, omega_C (the bumpy road)"),
    "c_low_frequency": RunSpec("c", LOW_FREQUENCY_ROAD,
                               "c) as c, on the low-frequency road (Sec. IV-B's premise)"),
    "d": RunSpec("d", [], "d) Gaussian sensor noise, sampled"),
    "e": RunSpec("e", [], "e) link attached 5 cm below the CoM"),
    "f_high_clean": RunSpec("a", ["controller.kind=baseline", "controller.baseline_gains=high"],
                            "f) baseline, high gains, no noise"),
    "f_high": RunSpec("f", ["controller.baseline_gains=high"], "f) baseline, high gains, noise of d"),
    "f_low": RunSpec("f", ["controller.baseline_gains=low", "sim.on_slack=continue"],
                     "f) baseline, lowered gains, noise of d (continues past slack)"),
    # the faithful baseline (no feed-forward beyond gravity and f_L_d) at the highest safe w_p of its gain rule,
    # which selects none (faithful.py; the report checks that FAITHFUL_W_P is the rule's outcome)
    "f_faithful": RunSpec("f", faithful_sets(FAITHFUL_W_P) + CONTINUE,
                          f"f) faithful baseline, w_p = {FAITHFUL_W_P:g} (highest safe grid point), noise of d "
                          "(continues past slack)"),
    # extensions beyond the paper (issue 13 section 3; extension_runs.py): the paper's case with the switches on
    "b_ext": RunSpec("b", SWITCHES["b"], "b) + mass estimate from the winch load cell + Cartesian integral"),
    "b_ext_winch": RunSpec("b", SWITCHES["b_winch"],
                           "b) + mass estimate from the winch-encoder tension observer + Cartesian integral"),
    "c_ext": RunSpec("c", SWITCHES["c"], "c) + platform IMU observer (the bumpy road)"),
    "e_ext": RunSpec("e", SWITCHES["e"], "e) + torque disturbance observer"),
}


def run_config(name: str) -> dict:
    """The resolved configuration of run `name`."""
    case, sets, _ = RUNS[name]
    return load_config(sets=sets, case=case)


def _run_one(name: str) -> dict:
    """Worker: simulate one named run (module-level so process pools can pickle it)."""
    from ..sim import run_simulation

    case, sets, _ = RUNS[name]
    cfg = run_config(name)
    r = run_simulation(cfg)
    return {"name": name, "case": case, "sets": sets, "log": r.log, "status": r.status,
            "metrics": r.metrics, "params": r.params, "config": cfg, "stopped_at": r.stopped_at}


def run_all(names=None, workers: int | None = None, progress=None) -> dict[str, dict]:
    """Run the named runs (default: all), in parallel on `workers` processes."""
    names = list(RUNS) if names is None else list(names)
    workers = workers or min(len(names), os.cpu_count() or 1)
    out = {}
    if workers <= 1:
        for n in names:
            out[n] = _run_one(n)
            if progress:
                progress(n)
        return out
    pool = worker_pool(workers)
    try:
        for res in pool.map(_run_one, names):
            out[res["name"]] = res
            if progress:
                progress(res["name"])
    except BaseException:                 # Ctrl-C, SIGTERM: drop the queued runs, do not wait for them
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()
    return out


def worker_pool(workers: int) -> ProcessPoolExecutor:
    """A process pool of the report: its workers ignore Ctrl-C and die with their parent. On Ctrl-C or
    SIGTERM, shut it down with wait=False, cancel_futures=True (drop the queued runs)."""
    return ProcessPoolExecutor(max_workers=workers, initializer=_init_worker, initargs=(os.getpid(),))


def _init_worker(parent: int) -> None:
    """A pool worker ignores Ctrl-C (the main process's business) and dies with its parent."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    die_with_parent(parent)
