"""The public Python API (re-exported by ``tethered_sim``): simulate a configuration, run a sweep.

    import tethered_sim as ts
    cfg = ts.load_config(case="a", sets=["sim.duration=20"])
    res = ts.simulate(cfg)
    print(res.status, res.metrics["errors"]["l"]["rms"])
    df = res.to_dataframe()          # needs pandas: pip install 'tethered-sim[pandas]'
    res.save("results")

A configuration is a plain dict. One edited by hand goes through the same validation as the command
line (:func:`tethered_sim.config.validate`), so a typo is a :class:`~tethered_sim.errors.ConfigError`
naming the key, not a silent default.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from .config import validate
from .errors import ConfigError
from .provenance import provenance
from .results.files import write_results
from .sim import SimResult, run_simulation
from .sim.log import LOG_COLUMNS, col
from .world.desired import UserTrajectory
from .world.platform import UserPlatform

__all__ = ["Run", "SweepResult", "simulate", "sweep"]


def _pandas(what: str):
    try:
        import pandas
    except ImportError:
        raise ImportError(f"{what} needs pandas, an optional dependency: pip install 'tethered-sim[pandas]' "
                          "(or pip install pandas)") from None
    return pandas


class Run:
    """A finished simulation: its log (rows x LOG_COLUMNS), status, metrics and configuration."""

    def __init__(self, result: SimResult, config: dict, case: str = "a", objects: dict | None = None):
        self.result = result
        self.config = config
        self.case = case
        self.objects = dict(objects or {})   # {"trajectory": repr, "platform": repr} of user objects

    @property
    def log(self) -> np.ndarray:
        """The log, one row per logged step, columns :data:`LOG_COLUMNS` (SI units, radians)."""
        return self.result.log

    @property
    def status(self) -> str:
        """"ok", or why and when the run stopped (e.g. "slack link (f_L = -0.002 N <= 0) at t = 0.084 s")."""
        return self.result.status

    @property
    def ok(self) -> bool:
        return self.result.status == "ok"

    @property
    def metrics(self) -> dict:
        """RMS and max errors per output after the settling time, observer convergence time, min f_L,
        max f_R, wall and loop time (as in summary.json)."""
        return self.result.metrics

    @property
    def params(self) -> dict:
        """The physical parameters the truth used."""
        return self.result.params

    @property
    def stopped_at(self) -> float | None:
        return self.result.stopped_at

    def column(self, name: str) -> np.ndarray:
        """One column of the log by its name in LOG_COLUMNS."""
        if name not in LOG_COLUMNS:
            raise KeyError(f"no log column {name!r}; the columns are {', '.join(LOG_COLUMNS)}")
        return self.log[:, col(name)]

    def to_dataframe(self):
        """The log as a pandas DataFrame indexed by nothing, columns LOG_COLUMNS (needs pandas)."""
        pandas = _pandas("Run.to_dataframe()")
        return pandas.DataFrame(self.log, columns=list(LOG_COLUMNS))

    def summary(self) -> dict:
        """What summary.json holds."""
        r = self.result
        out = {"case": self.case, "status": r.status, "params": r.params, "config": self.config, "metrics": r.metrics,
               "provenance": provenance()}
        if self.objects:      # the config's [trajectory] / [platform] were not used: say what was
            out["objects"] = dict(self.objects)
        return out

    def save(self, out_dir, plots: bool = True) -> Path:
        """Write log.csv, summary.json and the plots into out_dir, as `tethered-sim run --out` does
        (atomically; a directory this tool did not write is refused with OutDirError)."""
        return write_results(out_dir, self.log, self.summary(), plots=plots, extra=self.result.extra)

    def __repr__(self) -> str:
        return f"<Run case {self.case}: {self.status}, {len(self.log)} log rows>"


def simulate(config: dict, progress: Callable[[float], None] | None = None, case: str = "a", *,
             controller=None, trajectory=None, platform=None) -> Run:
    """Run one configuration (a dict from :func:`load_config`, edited or not) and return its :class:`Run`.

    The configuration is validated first. A plan the flat map rejects raises PlanError (the time and the
    condition); a run that stops early (slack link, ...) is a Run whose status says why and when.
    `controller`: your own controller object (controller.kind = "python"; see tethered_sim.sim.external).
    ``trajectory``: an object with ``sample(t, platform_sample) -> DesiredSample`` used instead of the
    configured [trajectory] (e.g. a subclass of :class:`tethered_sim.world.desired.JetTrajectory`);
    ``platform``: an object with ``sample(t) -> PlatformSample`` used instead of [platform]. Their results
    are checked (shapes, finite values) and go through the same flat-map check of the plan.
    """
    if not isinstance(config, dict):
        raise ConfigError(f"configuration: expected a dict from load_config, got {type(config).__name__}")
    cfg = validate(config)
    objects = {name: repr(obj) for name, obj in (("trajectory", trajectory), ("platform", platform))
               if obj is not None}
    traj = None if trajectory is None else UserTrajectory(trajectory)
    plat = None if platform is None else UserPlatform(platform)
    return Run(run_simulation(cfg, progress=progress, controller=controller, platform=plat, trajectory=traj), cfg,
               case, objects)


class SweepResult:
    """A finished (or interrupted) Monte Carlo campaign: one row per run."""

    def __init__(self, campaign):
        self.campaign = campaign

    @property
    def rows(self) -> list[dict]:
        return self.campaign.rows

    @property
    def interrupted(self) -> bool:
        return self.campaign.interrupted

    def summary(self) -> dict:
        """Success rate, percentiles, worst and failed runs (what summary.json holds)."""
        from .campaign.summary import summarize

        return summarize(self.campaign)

    def to_dataframe(self):
        """runs.csv as a pandas DataFrame (needs pandas)."""
        pandas = _pandas("SweepResult.to_dataframe()")
        return pandas.DataFrame(self.rows, columns=self.campaign.columns)

    def save(self, out_dir, plots: bool = True) -> Path:
        """runs.csv, summary.json, summary.md and plots into out_dir, as `tethered-sim sweep --out` does."""
        from .campaign.summary import write_outputs

        return write_outputs(out_dir, self.campaign, plots=plots)

    def __repr__(self) -> str:
        c = self.campaign
        return f"<SweepResult {c.finished} of {c.runs} runs, {sum(r['status'] == 'ok' for r in c.rows)} ok>"


def sweep(spec, runs: int | None = None, workers: int = 1, seed: int | None = None, engine: str = "local",
          scheduler: str | None = None, on_row: Callable[[dict], None] | None = None) -> SweepResult:
    """Run a Monte Carlo campaign. `spec`: a sweep file's path, its parsed dict, or a SweepSpec.

    `runs` defaults to the file's `runs`, else 100. Ctrl-C keeps the finished runs (``interrupted``).
    """
    from .campaign.run import run_campaign
    from .campaign.spec import SweepSpec, load_sweep, parse_sweep

    if isinstance(spec, (str, Path)):
        spec = load_sweep(spec)
    elif isinstance(spec, dict):
        spec = parse_sweep(spec)
    elif not isinstance(spec, SweepSpec):
        raise ConfigError(f"sweep: expected a sweep file, a dict or a SweepSpec, got {type(spec).__name__}")
    n = runs if runs is not None else (spec.runs or 100)
    return SweepResult(run_campaign(spec, n, workers, seed, engine, scheduler, on_row=on_row))
