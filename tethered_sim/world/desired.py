"""Desired outputs y_d = (l, phi, delta, f_L, psi): the sample type and the interface of a trajectory.

Every trajectory — the paper's task, waypoints, samples, or a user's object passed to
``tethered_sim.simulate(cfg, trajectory=obj)`` — has one method::

    sample(t, platform_sample) -> DesiredSample

``t`` is a 1-D array of times [s]; ``platform_sample`` is the platform's
:class:`~tethered_sim.world.platform.PlatformSample` at the same times (its yaw, for the desired
vehicle yaw).  The result holds (l, phi, delta) with derivatives 0..4, f_L and psi with
derivatives 0..2 at every time; values at a time may not depend on the other times asked for (the
simulator may ask block by block).  :meth:`DesiredSample.from_outputs` builds one from arrays;
:class:`JetTrajectory` builds one from a position r(t) in the platform frame written with time jets
(:mod:`tethered_sim.world.jets`: exact derivatives), as the built-in task does.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import PlanError, TrajectoryConfigError
from ..physics.rotations import link_direction
from . import jets as J
from .jets import Jet
from .memo import SampleMemo

__all__ = ["DesiredSample", "JetTrajectory", "ORDER", "Trajectory", "UserTrajectory", "joint_from_position"]

ORDER = 4    # derivatives of q carried
SAMPLE_BLOCK = 8192  # samples per block in JetTrajectory._plan (performance only)
PLAN_MEMO = SampleMemo()  # the last plans sampled (a sweep repeats the same plan on the same grid)


@dataclass(frozen=True)
class DesiredSample:
    """Desired outputs at N times; angles in F_C as in the paper's d(phi, delta)."""

    t: np.ndarray    # (N,) [s]
    q: np.ndarray    # (N,3,5): (l, phi, delta) x derivative order 0..4  [m, rad]
    f_L: np.ndarray  # (N,3): tension and 1st, 2nd derivative [N]
    psi: np.ndarray  # (N,3): vehicle yaw and 1st, 2nd derivative [rad] (platform yaw + offset)
    r: np.ndarray    # (N,3): position in F_C, r = l d(phi, delta) [m]

    @classmethod
    def from_outputs(cls, t, q, f_L, psi) -> "DesiredSample":
        """A sample from q (N,3,5), f_L (N,3), psi (N,3) at times t (N,); r follows from q."""
        t = np.array(t, dtype=float, ndmin=1)
        q, f_L, psi = (np.asarray(a, dtype=float) for a in (q, f_L, psi))
        l, phi, delta = q[:, 0, 0], q[:, 1, 0], q[:, 2, 0]
        r = l[:, None] * link_direction(phi, delta).T
        return cls(t=t, q=q, f_L=f_L, psi=psi, r=r)


def joint_from_position(r: Jet) -> tuple[Jet, Jet, Jet]:
    """(l, phi, delta) jets of a position jet r (N,3) in F_C: l = |r|, phi = atan2(r_z, r_x),
    delta = atan2(-r_y, sqrt(r_x^2 + r_z^2)) (regular while r_z > 0)."""
    rx, ry, rz = r[0], r[1], r[2]
    l = J.norm(r)
    phi = J.atan2(rz, rx)
    delta = J.atan2(-ry, J.sqrt(rx * rx + rz * rz))
    return l, phi, delta


class Trajectory:
    """Base of the built-in trajectories: :meth:`sample` from :meth:`_plan` (what depends on the plan
    only, memoized per grid when :meth:`memo_key` is not None) and the platform's yaw."""

    def memo_key(self):
        """What determines the plan (None: do not memoize)."""
        return None

    def _plan(self, t: np.ndarray):
        """(q (N,3,5), f_L (N,3), r (N,3), psi offset (N,3) or (3,)) at times t."""
        raise NotImplementedError

    def sample(self, t, platform_sample) -> DesiredSample:
        """Desired outputs at times t (N,) [s]; ``platform_sample`` must be at the same times."""
        t = np.array(t, dtype=float, ndmin=1)
        if platform_sample.t.shape != t.shape or not np.array_equal(platform_sample.t, t):
            raise ValueError("platform_sample was taken at different times than t")
        key = self.memo_key()
        hit = PLAN_MEMO.get(key, t)
        if hit is None:
            hit = self._plan(t)
            for a in hit:
                a.flags.writeable = False     # shared with the memo: read-only, not copied
            PLAN_MEMO.put(key, t, hit)
        q, f_L, r_all, psi_offset = hit
        return DesiredSample(t=t, q=q, f_L=f_L, psi=platform_sample.yaw + psi_offset, r=r_all)


class JetTrajectory(Trajectory):
    """A plan given by jets of time: subclass and define :meth:`position` (r in F_C, with r_z > 0) and
    :meth:`tension`; :meth:`yaw_offset` (desired vehicle yaw minus platform yaw) defaults to 0."""

    def position(self, tj: Jet) -> Jet:
        """Desired position r in F_C [m] as a (N,3) jet of the time jet ``tj``."""
        raise NotImplementedError

    def tension(self, tj: Jet) -> Jet:
        """Desired tension f_L [N] as a scalar jet of the time jet ``tj`` (order 2)."""
        raise NotImplementedError

    def yaw_offset(self, tj: Jet):
        """Desired vehicle yaw minus platform yaw [rad]: a number or a scalar jet (order 2)."""
        return 0.0

    def _psi_offset(self, t: np.ndarray) -> np.ndarray:
        off = self.yaw_offset(Jet.time(t, 2))
        if isinstance(off, Jet):
            return off.derivs.T
        return np.array([float(off), 0.0, 0.0])

    def _plan(self, t: np.ndarray):
        n = len(t)
        q, f_L, r_all = np.empty((n, 3, ORDER + 1)), np.empty((n, 3)), np.empty((n, 3))
        # per-sample quantities, evaluated block by block (same numbers, working set in cache)
        for lo in range(0, max(n, 1), SAMPLE_BLOCK):
            b = slice(lo, lo + SAMPLE_BLOCK)
            tj = Jet.time(t[b], ORDER)
            r = self.position(tj)
            rz = r[2].value
            if not np.all(rz > 0.0):
                k = int(np.argmin(rz > 0.0))
                raise PlanError(f"planned trajectory infeasible at t = {t[b][k]:.3f} s: desired position "
                                f"r_z = {rz[k]:.4g} m <= 0 (the vehicle must stay above the platform's x-y plane)")
            l, phi, delta = joint_from_position(r)
            q[b, 0], q[b, 1], q[b, 2] = l.derivs.T, phi.derivs.T, delta.derivs.T
            f_L[b] = self.tension(Jet.time(t[b], 2)).derivs.T
            r_all[b] = r.value
        return q, f_L, r_all, self._psi_offset(t)


class UserTrajectory:
    """A user's trajectory object (anything with ``sample(t, platform_sample)``), its results checked:
    a DesiredSample (or an object with q, f_L, psi) of the documented shapes, finite."""

    def __init__(self, obj):
        if not callable(getattr(obj, "sample", None)):
            raise TrajectoryConfigError((), f"a trajectory object needs a method sample(t, platform_sample); "
                                            f"{type(obj).__name__} has none")
        self.obj = obj

    def memo_key(self):
        return None

    def sample(self, t, platform_sample) -> DesiredSample:
        t = np.array(t, dtype=float, ndmin=1)
        out = self.obj.sample(t, platform_sample)
        name = type(self.obj).__name__
        n = len(t)
        arrays = {}
        for field, shape in (("q", (n, 3, ORDER + 1)), ("f_L", (n, 3)), ("psi", (n, 3))):
            a = getattr(out, field, None)
            if a is None:
                raise TrajectoryConfigError((), f"{name}.sample() returned {type(out).__name__} without {field!r}")
            a = np.asarray(a, dtype=float)
            if a.shape != shape:
                raise TrajectoryConfigError((), f"{name}.sample(): {field} has shape {a.shape}, expected {shape}")
            bad = ~np.isfinite(a.reshape(n, -1)).all(axis=1)
            if bad.any():
                raise TrajectoryConfigError((), f"{name}.sample(): {field} is not finite at t = {t[bad][0]:g} s")
            arrays[field] = a
        if isinstance(out, DesiredSample) and np.array_equal(out.t, t):
            return out
        return DesiredSample.from_outputs(t, arrays["q"], arrays["f_L"], arrays["psi"])

    def __repr__(self) -> str:
        return f"UserTrajectory({self.obj!r})"
