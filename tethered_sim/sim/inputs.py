"""The exogenous inputs of a run, block by block: platform motion, plan, sensor errors and flags.

The loop and the lane-batched runner take the inputs of a block of steps at a time
(:meth:`RunInputs.blocks`): the exo rows at the steps t_k and the mid-steps t_k + dt/2 (the RK4
stage times), the platform as the controller knows it (measurement errors, known derivatives),
the sensor errors and the sample flags. Nothing of the whole run is kept, so memory does not grow
with the simulated duration; every value is a function of its time (or step) alone, with the
random streams drawn in order, so the blocks give the values of one block over the whole run
(:meth:`RunInputs.tables`, for the C export and tests).
"""
from __future__ import annotations

import ctypes
import functools
from dataclasses import dataclass
from typing import Iterator

import numpy as np

from ..errors import PlatformConfigError
from ..layout import EXO, FLAGS, PLATFORM, YD
from ..native import cdll, manifest
from ..world import sensors
from .truth import WindBlocks

__all__ = ["BLOCK_STEPS", "Block", "Kernel", "RunInputs", "Tables", "block_steps", "exo_rows", "truncate_platform"]

BLOCK_STEPS = 2000     # steps per block of inputs (rounded to whole chunks): ~3 MB of inputs

# the platform blocks of v_C and w_C by derivative order 0..3
_V_BLOCKS = ("v_C", "v_C_dot", "v_C_ddot", "v_C_dddot")
_PLATFORM_END = EXO["w_C"].stop          # exo columns of the platform's motion (platform .. w_C)
_W_BLOCKS = ("w_C", "w_C_dot", "w_C_ddot", "w_C_dddot")


def block_steps(chunk: int, steps: int = BLOCK_STEPS) -> int:
    """Steps per block: whole chunks, at least one."""
    return max(1, int(round(steps / chunk))) * chunk


def exo_rows(t: np.ndarray, platform, trajectory):
    """(N, EXO.size) step inputs at times t (platform, its world motion, true R_C and w_C, y_d)."""
    ps = platform.sample(t)
    ds = trajectory.sample(t, ps)
    n = len(t)
    rows = np.empty((n, EXO.size))
    plat = rows[:, EXO["platform"]]                    # the controller's platform (w_1) ...
    plat[:, PLATFORM["R_C"]] = ps.R.reshape(n, 9)
    for k in range(4):
        plat[:, PLATFORM[_V_BLOCKS[k]]] = ps.v[:, k]
        plat[:, PLATFORM[_W_BLOCKS[k]]] = ps.w[:, k]
    rows[:, EXO["p_C"]], rows[:, EXO["p_C_dot"]], rows[:, EXO["p_C_ddot"]] = ps.p, ps.p_dot, ps.p_ddot
    rows[:, EXO["R_C"]] = plat[:, PLATFORM["R_C"]]      # ... and the true R_C, w_C for the truth
    rows[:, EXO["w_C"]] = ps.w[:, 0, :]
    rows[:, EXO["wind"]] = 0.0                         # still air ([truth.wind]: RunInputs fills it per block)
    yd = rows[:, EXO["yd"]]
    yd[:, YD["l"]], yd[:, YD["phi"]], yd[:, YD["delta"]] = ds.q[:, 0], ds.q[:, 1], ds.q[:, 2]
    yd[:, YD["f_L"]], yd[:, YD["psi"]] = ds.f_L, ds.psi
    return rows, ps, ds


def truncate_platform(platform_rows: np.ndarray, known: int) -> np.ndarray:
    """A copy of platform rows (layout platform) keeping only v_C^(k), w_C^(k) for k <= known (case c)."""
    out = platform_rows.copy()
    for k in range(known + 1, 4):
        out[:, PLATFORM[_V_BLOCKS[k]]] = 0.0
        out[:, PLATFORM[_W_BLOCKS[k]]] = 0.0
    return out


class Kernel:
    """A generated exogenous-input function (derivation/exo.py) at a block of times in one call: its lane
    kernel (generated/exo_batch.c) writes each output into its exo columns of the rows."""

    def __init__(self, name: str, params: np.ndarray):
        self.name = name
        self.params = np.ascontiguousarray(params, dtype=float)
        self._fn = _kernel_function(manifest()["functions"][name]["kernel"])

    def __call__(self, t: np.ndarray, rows: np.ndarray) -> None:
        """Fill the kernel's columns of rows (len(t), EXO.size) at times t."""
        t = np.ascontiguousarray(t, dtype=float)
        if rows.shape != (len(t), EXO.size) or not rows.flags.c_contiguous or rows.dtype != np.float64:
            raise ValueError(f"{self.name}: rows must be a C-contiguous float64 ({len(t)}, {EXO.size}) array")
        self._fn(len(t), t.ctypes.data, self.params.ctypes.data, rows.ctypes.data, EXO.size)


@functools.cache
def _kernel_function(symbol: str):
    fn = getattr(cdll(), symbol)
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_longlong, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_longlong]
    return fn


def kernels(platform, trajectory) -> tuple[Kernel, Kernel, Kernel] | None:
    """(platform, platform position only, plan) kernels when both the motion and the plan have generated
    functions, else None (the numpy path: their sample() methods)."""
    tg = trajectory.generated() if hasattr(trajectory, "generated") else None     # any object with sample()
    pg = platform.generated(tg[2]) if tg is not None and hasattr(platform, "generated") else None
    if pg is None:
        return None
    return Kernel(*pg), Kernel(pg[0] + "_position", pg[1]), Kernel(tg[0], tg[1])


@dataclass
class Block:
    """The inputs of steps k0 .. k0 + n - 1."""

    k0: int
    n: int
    E_int: np.ndarray              # (n + 1, EXO.size) at t_k0 .. t_{k0+n}
    E_half: np.ndarray             # (n, EXO.size) at t_k + dt/2
    errors: np.ndarray             # (n, NOISE.size) sensor errors
    flags: np.ndarray | None       # (n, FLAGS.size), sampled mode


class RunInputs:
    """The exogenous inputs of one run (n_pad steps of dt), computed block by block.

    `exact(t)` is the platform motion and the plan at times t (every derivative, no measurement
    error): what the truth moves with, the plan check and the initial state read.
    """

    def __init__(self, cfg: dict, platform, trajectory, n_pad: int, dt: float, n_c: int | None,
                 half_reads: tuple = tuple(EXO.names()), extra_sensors: bool = False):
        self.platform, self.trajectory = platform, trajectory
        self.n_pad, self.dt, self.n_c = int(n_pad), float(dt), n_c        # n_c: steps per update (sampled)
        self.known = int(cfg["controller"]["platform_derivatives"])
        self._sensors, self._platform_spec, self._seed = cfg["sensors"], cfg["sensors"]["platform"], cfg["sim"]["seed"]
        self.extra_sensors = extra_sensors    # the extended law's: its sensors' errors and flags after Table I's
        self.kernels = kernels(platform, trajectory)
        self._wind = cfg["truth"]["wind"] if cfg["truth"]["wind"]["enabled"] else None
        # a step that reads only the platform's position at mid-steps (sampled mode) gets only that there
        self.half_position_only = self.kernels is not None and set(half_reads) <= {"p_C", "p_C_dot", "p_C_ddot"}

    @property
    def sampled(self) -> bool:
        return self.n_c is not None

    def exact(self, t: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """(len(t), EXO.size): platform and plan at times t, the controller's platform exact (into `out`)."""
        t = np.asarray(t, dtype=float)
        if self.kernels is None:
            rows = exo_rows(t, self.platform, self.trajectory)[0]
            if out is None:
                return rows
            out[:] = rows
            return out
        platform, _, plan = self.kernels
        rows = np.empty((len(t), EXO.size)) if out is None else out
        rows[:, EXO["wind"]] = 0.0                       # still air (no kernel writes it)
        platform(t, rows)
        self._check_platform(t, rows)
        plan(t, rows)
        return rows

    def _check_platform(self, t: np.ndarray, rows: np.ndarray) -> None:
        """Refuse a motion the generated function cannot evaluate (parameters out of floating range), as the
        jets' sample() does: PlatformConfigError naming the kind, the block and the first such time."""
        motion = rows[:, :_PLATFORM_END]
        if np.isfinite(motion.sum()):                    # one pass; a non-finite entry makes the sum so
            return
        bad = ~np.isfinite(motion)
        k = int(np.argmax(bad.any(axis=1)))
        block = next(b for b in EXO.names() if bad[k, EXO[b]].any())
        raise PlatformConfigError(f"platform.{self.platform.kind}", f"non-finite {block} at t = {t[k]:g} s "
                                  "(the motion's parameters are out of the range its closed form can take)")

    def blocks(self, size: int) -> Iterator[Block]:
        """The blocks of `size` steps (a multiple of the chunk) in time order; each call starts afresh.

        A block's arrays are reused by the next block: use them (or copy) before taking the next."""
        noise = sensors.SensorErrors(self._sensors, self.dt, self._seed)
        extra = sensors.ExtraSensorErrors(self._sensors, self.dt, self._seed) if self.extra_sensors else None
        meas = sensors.PlatformErrors(self._platform_spec, self._seed)
        wind = None
        if self._wind is not None:                       # the air velocity: sim.truth, seeded like the sensors
            wind = WindBlocks(self._wind, self.dt, self._seed)
        size = min(size, self.n_pad)
        buf = np.zeros((2 * size + 1, EXO.size))            # rows at the steps, then at the mid-steps
        n_flags = FLAGS.size + (extra.size if extra else 0)
        flags = np.zeros((size, n_flags)) if self.sampled else None
        for k0 in range(0, self.n_pad, size):
            with np.errstate(all="ignore"):          # non-finite inputs are caught by the step's flags
                block = self._block(k0, min(size, self.n_pad - k0), size, buf, flags, noise, extra, meas)
            if wind is not None:
                wind.fill(k0, block.n, block.E_int, block.E_half)
            yield block

    def _block(self, k0: int, n: int, size: int, buf, flags, noise, extra, meas) -> Block:
        """The inputs of steps k0 .. k0 + n - 1 into the buffers (see blocks)."""
        rows = buf[:2 * n + 1]
        t = np.concatenate([np.arange(k0, k0 + n + 1) * self.dt, (np.arange(k0, k0 + n) + 0.5) * self.dt])
        if self.half_position_only:                 # mid-steps: p_C and two derivatives, the rest zero
            if n < size:
                rows[n + 1:] = 0.0                  # (the shorter last block's mid-steps held steps)
            self.exact(t[:n + 1], rows[:n + 1])
            self.kernels[1](t[n + 1:], rows[n + 1:])
            w1 = slice(0, n + 1)                            # the controller's platform: at the steps only
        else:
            self.exact(t, rows)
            w1 = slice(None)
        if meas.active or self.known < 3:                # the controller's copy of the platform differs
            plat = rows[w1, EXO["platform"]]
            if meas.active:
                plat = meas.apply(t[w1], plat)
            rows[w1, EXO["platform"]] = truncate_platform(plat, self.known)
        errors, fresh = noise.block(k0, k0 + n, flags=self.sampled)
        if extra:
            extra_errors, extra_fresh = extra.block(k0, k0 + n)
            errors = np.ascontiguousarray(np.hstack([errors, extra_errors]))
        f = None
        if self.sampled:
            f = flags[:n]
            f[:, FLAGS.index("update")] = 0.0
            f[(-k0) % self.n_c::self.n_c, FLAGS.index("update")] = 1.0
            f[:, FLAGS["fresh"]] = fresh
            if extra:
                f[:, FLAGS.size:] = extra_fresh
        return Block(k0, n, rows[:n + 1], rows[n + 1:], errors, f)

    def tables(self) -> "Tables":
        """The whole run's inputs at once, one block (memory grows with the duration: the C export, tests)."""
        (b,) = self.blocks(self.n_pad)
        return Tables(self, b.E_int, b.E_half, b.errors, b.flags)


class Tables:
    """A run's inputs as whole-run arrays (materialized from a RunInputs, possibly edited by a test)."""

    def __init__(self, source: RunInputs, E_int, E_half, errors, flags):
        self.source = source
        self.E_int, self.E_half, self.errors, self.flags = E_int, E_half, errors, flags

    @property
    def sampled(self) -> bool:
        return self.flags is not None

    def exact(self, t: np.ndarray) -> np.ndarray:
        return self.source.exact(t)

    def blocks(self, size: int) -> Iterator[Block]:
        n_pad = len(self.E_half)
        for k0 in range(0, n_pad, size):
            n = min(size, n_pad - k0)
            yield Block(k0, n, self.E_int[k0:k0 + n + 1], self.E_half[k0:k0 + n], self.errors[k0:k0 + n],
                        None if self.flags is None else self.flags[k0:k0 + n])

    def tables(self) -> "Tables":
        return self
