"""The [trajectory] section: the desired outputs of a run, ``trajectory.kind``:

* ``"task"`` (default) — the paper's task (Sec. V), below;
* ``"waypoints"`` / ``"samples"`` — read from ``trajectory.file``
  (:mod:`tethered_sim.world.plan_files`: columns, splines and why).

A user's own object with ``sample(t, platform_sample)`` (:mod:`tethered_sim.world.desired`) can also
be passed to ``tethered_sim.simulate(cfg, trajectory=obj)``.

The task: take off from the platform, circle above it, land.

The vehicle position is planned in the platform frame F_C as
r(t) = [rho(t) cos th(t), rho(t) sin th(t), z(t)] with th = 2 pi (t - t_circ) / circle_period,
where the circle radius rho and the height z are blended with the C^4 smoothstep:

* take-off [t0, t_circ]: z climbs l_min -> altitude over the first 60 % of the window,
  rho grows 0 -> radius over the last 60 % (climb first, then spread out);
* circle [t_circ, t_land]: rho = radius, z = altitude;
* landing [t_land, t_land + landing_duration]: rho shrinks over the first 60 %,
  z descends over the last 60 %;
* before t0 / after landing: rest at r = [0, 0, l_min] (vertical link, l = l_min > 0).

One formula covers all phases, so r is C^4 everywhere and q = (l, phi, delta) follows
through jets: l = |r|, phi = atan2(r_z, r_x), delta = atan2(-r_y, sqrt(r_x^2 + r_z^2)),
regular because r_z >= l_min > 0.  Since rho/z never exceeds radius/altitude, the
largest |delta| of the whole task is atan(radius / altitude).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from . import jets as J
from . import plan_files
from .desired import PLAN_MEMO, DesiredSample, JetTrajectory, Trajectory, UserTrajectory
from .jets import Jet
from ..errors import TrajectoryConfigError
from ..layout import layout

__all__ = ["DesiredSample", "JetTrajectory", "TaskTrajectory", "Trajectory", "TrajectoryConfigError",
           "TRAJECTORY_DEFAULTS", "TRAJECTORY_DOCS", "TRAJECTORY_KINDS", "UserTrajectory", "make_trajectory",
           "MAX_DELTA"]

TRAJECTORY_KINDS = ("task", *plan_files.FILE_KINDS)
_COMMON = {  # key: (default, "unit, meaning"), the keys of every kind
    "kind": ("task", "task | waypoints | samples: the take-off/circle/land task below, or trajectory.file"),
    "file": ("", "waypoints (TOML [[waypoint]] or CSV) or samples (CSV) file, relative to the working "
                 "directory; columns t, l|x, phi|y, delta|z, f_L [, psi]"),
    "frame": ("joint", "joint | platform: the file's positions are l, phi, delta, or x, y, z in the platform frame"),
    "cutoff": (0.0, "Hz, samples only: smoothing cutoff (gain 1/2 there); 0 = a quarter of the sample rate, <= 10 Hz"),
}
_FRAMES = tuple(plan_files.FRAMES)
_SPEC = {  # the task's keys: (default, "unit, meaning")
    "t0": (0.0, "s, take-off starts"),
    "t_circ": (10.0, "s, take-off ends and circling above the platform starts"),
    "t_land": (45.0, "s, circling ends and landing starts"),
    "landing_duration": (10.0, "s, duration of the landing"),
    "l_min": (0.3, "m, link length at rest on the platform (l = 0 is singular)"),
    "altitude": (3.0, "m, circle height above O_C along z_C"),
    "radius": (1.5, "m, circle radius in the platform x-y plane"),
    "circle_period": (12.0, "s, one revolution, counter-clockwise about z_C"),
    "f_L_low": (0.5, "N, link tension at rest (before take-off, after landing)"),
    "f_L_high": (3.0, "N, link tension while circling"),
    "yaw_offset": (0.0, "rad, desired vehicle yaw minus platform yaw"),
}
TASK_DEFAULTS: dict = {k: v for k, (v, _) in _SPEC.items()}
TRAJECTORY_DEFAULTS: dict = {**{k: v for k, (v, _) in _COMMON.items()}, **TASK_DEFAULTS}
TRAJECTORY_DOCS: dict = {
    "trajectory": "desired outputs: the take-off, circling and landing of the paper (Sec. V) in the "
                  "platform frame, or waypoints or samples from a file",
    **{f"trajectory.{k}": d for k, (_, d) in {**_COMMON, **_SPEC}.items()},
}
MAX_DELTA = math.radians(80.0)  # [rad] bound on |delta|, far from the singularity at pi/2
STAGE = 0.6  # fraction of a take-off/landing window used by each of the climb and spread blends


def clear_caches() -> None:
    """Forget the cached plan samples and the fitted trajectory files."""
    PLAN_MEMO.clear()
    plan_files.clear_caches()


class TaskTrajectory(JetTrajectory):
    """Take-off / circle / land plan; ``sample(t, platform_sample)`` evaluates it."""

    def __init__(self, params: dict):
        self.params = dict(params)
        p = self.params
        self.t_end = p["t_land"] + p["landing_duration"]
        up, down = p["t_circ"] - p["t0"], p["landing_duration"]
        # (start, duration) of the four blends of the height z and the radius rho
        self._climb = (p["t0"], STAGE * up)
        self._spread = (p["t_circ"] - STAGE * up, STAGE * up)
        self._shrink = (p["t_land"], STAGE * down)
        self._descend = (self.t_end - STAGE * down, STAGE * down)

    @property
    def breakpoints(self) -> np.ndarray:
        """Times where pieces of the plan join (all C^4, derivative 5 may jump) [s]."""
        b = {self.params["t0"], self.params["t_circ"], self.params["t_land"], self.t_end}
        for s, d in (self._climb, self._spread, self._shrink, self._descend):
            b.update((s, s + d))
        return np.array(sorted(b))

    def position(self, tj: Jet) -> Jet:
        """Desired position r in F_C as a (N,3) jet of the time jet ``tj``."""
        p = self.params

        def blend(window):
            start, duration = window
            return J.smoothstep((tj - start) / duration)

        rho = p["radius"] * (blend(self._spread) - blend(self._shrink))
        z = p["l_min"] + (p["altitude"] - p["l_min"]) * (blend(self._climb) - blend(self._descend))
        th = (tj - p["t_circ"]) * (2.0 * math.pi / p["circle_period"])
        s, c = J.sincos(th)
        return J.stack([rho * c, rho * s, z])

    def tension(self, tj: Jet) -> Jet:
        """Desired f_L [N]: low -> high over take-off, high while circling, back to low over landing."""
        p = self.params
        up = J.smoothstep((tj - p["t0"]) / (p["t_circ"] - p["t0"]))
        down = J.smoothstep((tj - p["t_land"]) / p["landing_duration"])
        return p["f_L_low"] + (p["f_L_high"] - p["f_L_low"]) * (up - down)

    def yaw_offset(self, tj: Jet) -> float:
        return self.params["yaw_offset"]

    def memo_key(self):
        """What determines the plan (None: do not memoize; a subclass may plan differently)."""
        if type(self) is not TaskTrajectory:
            return None
        return ("trajectory", tuple(sorted((k, repr(v)) for k, v in self.params.items())))

    def generated(self) -> tuple[str, np.ndarray, float] | None:
        """(name, parameter vector, yaw offset) of the plan's generated function (derivation/exo.py, the same
        plan in closed form: what runs use; the platform's writes psi with the yaw offset), or None for a
        subclass (sample() only)."""
        if type(self) is not TaskTrajectory:
            return None
        p = self.params
        windows = {"climb": self._climb, "spread": self._spread, "shrink": self._shrink, "descend": self._descend,
                   "up": (p["t0"], p["t_circ"] - p["t0"]), "down": (p["t_land"], p["landing_duration"])}
        blocks = {f"{name}_{k}": v for name, (start, duration) in windows.items()
                  for k, v in (("start", start), ("duration", duration), ("inv_duration", 1.0 / duration))}
        blocks.update(radius=p["radius"], l_min=p["l_min"], height=p["altitude"] - p["l_min"], t_circ=p["t_circ"],
                      w_circ=2.0 * math.pi / p["circle_period"], f_L_low=p["f_L_low"],
                      f_L_rise=p["f_L_high"] - p["f_L_low"])
        return "plan_task", layout("plan_task").pack(**blocks), p["yaw_offset"]

    def __repr__(self) -> str:
        return f"TaskTrajectory({self.params!r})"


def _validate_common(cfg: Mapping) -> dict:
    """kind, file, frame, cutoff: checked by type and choice (the file is read by make_trajectory)."""
    c = {k: v for k, (v, _) in _COMMON.items()}
    c.update({k: v for k, v in cfg.items() if k in _COMMON})
    if not isinstance(c["kind"], str) or c["kind"] not in TRAJECTORY_KINDS:
        raise TrajectoryConfigError("kind", f"must be one of {', '.join(TRAJECTORY_KINDS)}, got {c['kind']!r}")
    if not isinstance(c["file"], str):
        raise TrajectoryConfigError("file", f"must be a path (a string), got {c['file']!r}")
    if c["kind"] != "task" and not c["file"]:
        raise TrajectoryConfigError("file", f"required when trajectory.kind = {c['kind']!r}")
    if not isinstance(c["frame"], str) or c["frame"] not in _FRAMES:
        raise TrajectoryConfigError("frame", f"must be one of {', '.join(_FRAMES)}, got {c['frame']!r}")
    v = c["cutoff"]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
        raise TrajectoryConfigError("cutoff", f"must be a number >= 0 (0: automatic), got {v!r}")
    c["cutoff"] = float(v)
    return c


def _validate(cfg: Mapping) -> dict:
    """The task's parameters (numbers), checked; every key of the table is known."""
    if not isinstance(cfg, Mapping):
        raise TrajectoryConfigError((), f"[trajectory] must be a table, got {type(cfg).__name__}")
    p = dict(TASK_DEFAULTS)
    for k, v in cfg.items():
        if k in _COMMON:
            continue
        if k not in TASK_DEFAULTS:
            raise TrajectoryConfigError(k, f"unknown key (allowed: {', '.join(TRAJECTORY_DEFAULTS)})")
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise TrajectoryConfigError(k, f"must be a finite number, got {v!r}")
        p[k] = float(v)
    if not p["t0"] < p["t_circ"] < p["t_land"]:
        raise TrajectoryConfigError(("t0", "t_circ", "t_land"),
                                    f"need t0 < t_circ < t_land (got {p['t0']}, {p['t_circ']}, {p['t_land']})")
    for k in ("landing_duration", "circle_period", "l_min", "f_L_low", "f_L_high"):
        if not p[k] > 0:
            raise TrajectoryConfigError(k, f"must be > 0 (got {p[k]})")
    if not p["altitude"] > p["l_min"]:
        raise TrajectoryConfigError(("altitude", "l_min"),
                                    f"need altitude > l_min (got {p['altitude']} <= {p['l_min']})")
    if not p["radius"] >= 0:
        raise TrajectoryConfigError("radius", f"must be >= 0 (got {p['radius']})")
    max_delta = math.atan2(p["radius"], p["altitude"])
    if not max_delta < MAX_DELTA:
        raise TrajectoryConfigError(("radius", "altitude"),
                                    f"max |delta| = atan(radius/altitude) = {math.degrees(max_delta):.1f} deg "
                                    f"must be < {math.degrees(MAX_DELTA):.0f} deg")
    return p


def make_trajectory(cfg: Mapping | None = None) -> Trajectory:
    """Build the plan from the [trajectory] table (missing keys take TRAJECTORY_DEFAULTS).

    The task's keys are checked whatever the kind (typos surface early); a waypoints or samples file
    is read and fitted here (once per content: a second call with the same file reuses the fit).
    """
    cfg = {} if cfg is None else cfg
    task = _validate(cfg)
    common = _validate_common(cfg)
    if common["kind"] == "task":
        return TaskTrajectory(task)
    return plan_files.load_plan(common["kind"], common["file"], common["frame"], common["cutoff"])
