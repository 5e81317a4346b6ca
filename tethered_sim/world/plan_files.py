"""Trajectories read from a file: ``trajectory.kind = "waypoints"`` and ``"samples"``.

Columns (header names, any order): ``t`` [s], then either ``l, phi, delta`` (``trajectory.frame =
"joint"``: link length [m], elevation and azimuth [rad] as in the paper's d(phi, delta)) or ``x, y, z``
(``frame = "platform"``: the vehicle's position in the platform frame F_C [m], z up from the winch;
mapped to (l, phi, delta) by jets, which needs z > 0), then ``f_L`` [N] and optionally ``psi`` [rad],
the desired vehicle yaw minus the platform's yaw (default 0: the vehicle turns with the platform).

**waypoints** (TOML ``[[waypoint]]`` tables or CSV): few points the vehicle passes through at the given
times, at rest at the first and the last one.  Positions (l, phi, delta or x, y, z) are joined by the
interpolating spline of degree 9 whose derivatives 1..4 vanish at the ends; f_L and psi by the quintic
with derivatives 1..2 zero at the ends (:func:`~tethered_sim.world.splines.rest_spline`).  Why these:
the law needs the positions' derivatives up to the 4th and f_L, psi up to the 2nd to be continuous.
Minimum-snap splines (degree 7) are smooth between waypoints but only C^3 where the plan joins its
rest before the first and after the last waypoint (their snap does not vanish there), which would
make the nominal inputs jump; one order higher, the degree-9 spline minimizes the integral of the
squared 5th derivative, is C^8 between waypoints and joins the rest with derivatives 1..4 equal to
zero.  Two waypoints give exactly the degree-9 smoothstep of the built-in task.  For f_L and psi the
minimum-jerk quintic is the least that joins the rest C^2.  Before the first waypoint and after the
last the plan holds still.

**samples** (CSV): desired outputs sampled densely (typically at a fixed rate, e.g. from another
planner or a recorded flight), possibly noisy.  Every column is smoothed by the quintic smoothing
spline of :func:`~tethered_sim.world.splines.smoothing_spline` (C^4; gain 1/(1 + (f/f_c)^6) with the
cutoff f_c = ``trajectory.cutoff`` [Hz], 0 = a quarter of the sample rate) and differentiated
exactly.  The run must lie within the samples' time span (the end polynomials continue for
:data:`~tethered_sim.world.splines.EXTRAPOLATE` = 0.5 s to cover the simulator's padding).

Both go through the flat-map check of every planned trajectory before a run.
"""
from __future__ import annotations

import numpy as np

from ..errors import TrajectoryConfigError
from ..physics.rotations import link_direction
from .desired import ORDER, SAMPLE_BLOCK, Trajectory, joint_from_position
from .jets import Jet
from . import splines, tables

__all__ = ["FILE_KINDS", "SplineTrajectory", "load_plan"]

FILE_KINDS = ("waypoints", "samples")
FRAMES = {"joint": ("l", "phi", "delta"), "platform": ("x", "y", "z")}
COLUMNS = ("t", "l", "phi", "delta", "x", "y", "z", "f_L", "psi")
CHECK_POINTS = 64       # points per waypoint interval (or per sample) where z > 0 is checked
_FITS = tables.FitCache()


def clear_caches() -> None:
    _FITS.clear()


def _error(message: str) -> TrajectoryConfigError:
    return TrajectoryConfigError("file", message)


class SplineTrajectory(Trajectory):
    """Desired outputs from fitted curves: positions (3 channels, joint or platform frame), f_L, psi."""

    def __init__(self, kind: str, frame: str, position: splines.Curve, tension: splines.Curve,
                 yaw: splines.Curve, key):
        self.kind, self.frame = kind, frame
        self.position, self.tension, self.yaw = position, tension, yaw
        self._key = key
        self.t_first, self.t_last = position.t_first, position.t_last

    def memo_key(self):
        return self._key

    def _plan(self, t: np.ndarray):
        n = len(t)
        q, f_L, r_all, psi = np.empty((n, 3, ORDER + 1)), np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
        for lo in range(0, max(n, 1), SAMPLE_BLOCK):
            b = slice(lo, lo + SAMPLE_BLOCK)
            tb = t[b]
            pos = self.position.derivs(tb, ORDER)                  # (5, n, 3)
            if self.frame == "platform":
                _check_above(tb, pos[0, :, 2])
                r = Jet(pos)
                l, phi, delta = joint_from_position(r)
                q[b, 0], q[b, 1], q[b, 2] = l.derivs.T, phi.derivs.T, delta.derivs.T
                r_all[b] = pos[0]
            else:
                q[b] = np.transpose(pos, (1, 2, 0))
                l, phi, delta = pos[0, :, 0], pos[0, :, 1], pos[0, :, 2]
                r_all[b] = l[:, None] * link_direction(phi, delta).T
            f_L[b] = self.tension.derivs(tb, 2)[:, :, 0].T
            psi[b] = self.yaw.derivs(tb, 2)[:, :, 0].T
        return q, f_L, r_all, psi

    def __repr__(self) -> str:
        return f"SplineTrajectory({self.kind!r}, frame={self.frame!r}, t in [{self.t_first:g}, {self.t_last:g}] s)"


def _check_above(t: np.ndarray, z: np.ndarray) -> None:
    if not np.all(z > 0.0):
        k = int(np.argmin(z > 0.0))
        raise _error(f"the planned position goes below the platform's x-y plane (z = {z[k]:.4g} m) at "
                     f"t = {t[k]:.4g} s; phi = atan2(z, x) needs z > 0")


def load_plan(kind: str, path: str, frame: str, cutoff: float) -> SplineTrajectory:
    """The trajectory of a waypoints or samples file (fitted once per content and parameters)."""
    data = tables.read_bytes(path, _error)
    key = (kind, tables.digest(data), frame, repr(float(cutoff)))
    return _FITS.get(key, lambda: _fit(kind, path, data, frame, cutoff, key))


def _fit(kind: str, path: str, data: bytes, frame: str, cutoff: float, key) -> SplineTrajectory:
    if kind == "samples" and path.lower().endswith(".toml"):
        raise _error(f"{path!r}: samples are read from a CSV file (waypoints may be TOML)")
    table = tables.parse_table(path, data, COLUMNS, _error, toml_rows="waypoint")
    names = FRAMES[frame]
    other = FRAMES["platform" if frame == "joint" else "joint"]
    hint = ""
    if all(table.has(n) for n in other):
        hint = f" (trajectory.frame = {frame!r}; the file has {', '.join(other)}: set trajectory.frame = " \
               f"{'platform' if frame == 'joint' else 'joint'!r})"
    tables.require(table, ("t", *names, "f_L"), _error, hint)
    extra = [n for n in other if table.has(n)]
    if extra:
        raise _error(f"{path!r}: column {extra[0]!r} does not belong to trajectory.frame = {frame!r} "
                     f"(columns {', '.join(names)})")
    t = tables.check_times(table, _error, 2 if kind == "waypoints" else splines.SMOOTH_DEGREE + 1)
    pos = np.column_stack([table[n] for n in names])
    f_L = table["f_L"]
    psi = table["psi"] if table.has("psi") else np.zeros_like(t)
    if kind == "waypoints":
        make = [(pos, 4), (f_L, 2), (psi, 2)]
        curves = [splines.Curve(splines.rest_spline(t, y, rest), t[0], t[-1], "hold", _error)
                  for y, rest in make]
        grid = _dense(t, CHECK_POINTS)
    else:
        limit = splines.nyquist(t)
        fc = cutoff or splines.auto_cutoff(t)
        if fc > limit:
            raise TrajectoryConfigError("cutoff", f"{fc:g} Hz is above the Nyquist frequency of {path!r} "
                                                  f"({limit:g} Hz, half its median sample rate)")
        what = f"the samples of {path!r}"
        curves = [splines.Curve(splines.smoothing_spline(t, y, fc), t[0], t[-1], "refuse", _error,
                                splines.EXTRAPOLATE, what) for y in (pos, f_L, psi)]
        grid = _dense(t, 2)
    if frame == "platform":
        _check_above(grid, curves[0].derivs(grid, 0)[0, :, 2])
    return SplineTrajectory(kind, frame, *curves, key)


def _dense(t: np.ndarray, per_interval: int) -> np.ndarray:
    """t and per_interval - 1 points inside every interval."""
    s = np.linspace(0.0, 1.0, per_interval, endpoint=False)
    return np.r_[(t[:-1, None] + np.diff(t)[:, None] * s[None, :]).ravel(), t[-1]]
