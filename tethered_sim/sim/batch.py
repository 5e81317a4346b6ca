"""Many runs at once on the lane-batched kernels of generated/batch.c (SIMD across runs).

The kernel advances LANES independent simulations by one chunk per call, each
lane with its own configuration, seed and time.  When a lane's run ends
(finished or stopped) the lane takes the next run of the queue, so runs that
stop early cost only what they ran.  Every lane repeats the scalar step's
operations in the same order, so each result equals ``run_simulation`` of
the same config bit for bit (tests/test_batch.py): a sweep row can be re-run
alone with ``tethered-sim run``.

``wall_time`` and ``loop_time`` of a batched result are the wall time the run
held its lane, shared with the other lanes.
"""
from __future__ import annotations

import ctypes
import functools
import time
from collections import deque
from typing import Iterable, Iterator

import numpy as np

from ..layout import step_layouts
from ..native import cdll
from . import prepared as sim
from .inputs import block_steps
from .loop import TraceBuffer
from .result import SimResult, finish

_IN_ROWS = ("exo_int", "exo_half", "noise", "flags")     # per-run inputs, one row per step
_ROW_LAYOUT = {"exo_int": "exo_a", "exo_half": "exo_b", "noise": "noise", "flags": "flags", "log": "log"}


@functools.cache
def lanes() -> int:
    """Runs per kernel call (LANES of derivation/batch.py)."""
    return int(cdll().tethered_batch_lanes())


def _kernel(step: str):
    try:
        fn = getattr(cdll(), "tethered_batch_" + step)
    except AttributeError:
        raise KeyError(f"no lane-batched kernel for step {step!r}: run `make generate`") from None
    fn.restype = ctypes.c_int
    return fn


class _Lane:
    """One run on a lane: its inputs (block by block), its block's step logs and its logged rows (its
    progress: step_k of the lane)."""

    def __init__(self, index: int, p: sim.Prepared, wall0: float, size: int):
        self.index, self.p, self.wall0 = index, p, wall0
        self.t_loop = time.perf_counter()
        self.blocks = p.inputs.blocks(size)
        self.log = np.empty((size, p.layouts["log"].size))
        self.trace = TraceBuffer(p)
        self.block = None
        self.next_block()

    def next_block(self) -> None:
        """Move to the run's next block of inputs; base: row 0 of each of its arrays."""
        self.block = b = next(self.blocks)
        rows = {"exo_int": b.E_int, "exo_half": b.E_half, "noise": b.errors, "flags": b.flags, "log": self.log}
        self.base = {k: (a.ctypes.data if a is not None else 0) for k, a in rows.items()}

    def keep(self, stop: int) -> None:
        """Keep the logged rows of the current block before step `stop`."""
        self.trace.add(self.block, self.log, min(stop, self.p.n_steps))

    def finish(self, stop_code: int, stop_step: int, stop_diag=None) -> SimResult | Exception:
        """The run's result; an exception in the results (a bug) is this run's outcome, not the batch's."""
        try:
            return finish(self.p, self.trace.trace(stop_code, stop_step, stop_diag),
                          self.wall0, time.perf_counter() - self.t_loop)
        except Exception as exc:
            return exc


def run_batch(cfgs: Iterable[dict]) -> Iterator[tuple[int, SimResult | Exception]]:
    """Run validated configs; yields (position, SimResult) as runs end, or (position, exception)
    for a run rejected before its loop (InputError, SingularityError, ...: what run_simulation raises)
    or whose results could not be computed.

    Configs that need different kernels (mode, controller kind) run one kernel group after another;
    steps without a lane-batched kernel (your own controller: Python or compiled) run one by one.
    """
    groups: dict[str, deque] = {}
    for i, cfg in enumerate(cfgs):
        groups.setdefault(sim.step_name(cfg), deque()).append((i, cfg))
    for step, queue in groups.items():
        if has_kernel(step):
            yield from _run_group(step, queue)
        else:
            yield from _run_one_by_one(queue)


def has_kernel(step: str) -> bool:
    """Whether generated/batch.c has a lane-batched kernel for the step."""
    return hasattr(cdll(), "tethered_batch_" + step)


def _run_one_by_one(queue: deque) -> Iterator[tuple[int, SimResult | Exception]]:
    from . import run_simulation        # the package's entry point (a module above this one's siblings)

    for i, cfg in queue:
        try:
            yield i, run_simulation(cfg)
        except Exception as exc:          # as run_batch's lanes: a failing run is that run's outcome
            yield i, exc


def _run_group(step: str, queue: deque) -> Iterator[tuple[int, SimResult | Exception]]:
    L, chunk = lanes(), sim.chunk_size()
    size = block_steps(chunk)
    fn = _kernel(step)
    sampled = step.startswith("sampled")
    lay = step_layouts("chunk_" + step)
    x, c, par = np.zeros((L, lay["x"].size)), np.zeros((L, lay["c"].size)), np.zeros((L, lay["par"].size))
    dt, T_c = np.ones(L), np.ones(L)
    code, diag = np.zeros((L, chunk)), np.zeros((L, chunk, lay["diag"].size))   # every lane's codes of this call
    idle_log = np.zeros((chunk, lay["log"].size))
    lane_ix = np.arange(L, dtype=np.uint64)

    def rows_of(a: np.ndarray) -> np.ndarray:
        return a.ctypes.data + lane_ix * np.uint64(a[0].nbytes)

    ptr = {"x": rows_of(x), "c": rows_of(c), "par": rows_of(par), "code": rows_of(code), "diag": rows_of(diag)}
    base = {k: np.zeros(L, dtype=np.uint64) for k in (*_IN_ROWS, "log")}   # row 0 of each lane's arrays
    stride = {k: np.uint64(lay[_ROW_LAYOUT[k]].size * 8 if _ROW_LAYOUT[k] in lay else 0) for k in base}
    step_k = np.zeros(L, dtype=np.uint64)                                  # each lane's next step
    k0 = np.zeros(L, dtype=np.uint64)                                      # ... its block's first step
    log_stride = np.full(L, stride["log"])                                 # 0 for an idle lane
    ptr.update({k: np.zeros(L, dtype=np.uint64) for k in base})
    args = [ptr[k].ctypes.data for k in ("x", "c", "exo_int", "exo_half", "noise", "par")]
    args.append(dt.ctypes.data)
    if sampled:
        args += [ptr["flags"].ctypes.data, T_c.ctypes.data]
    args += [ptr[k].ctypes.data for k in ("log", "code", "diag")]
    args = [ctypes.c_longlong(chunk)] + [ctypes.c_void_p(a) for a in args]
    lane: list[_Lane | None] = [None] * L
    rejected: list = []

    def take(l: int) -> _Lane | None:
        """Put the next run that prepares successfully on lane l (None when the queue is empty)."""
        while queue:
            i, cfg = queue.popleft()
            wall0 = time.perf_counter()
            try:
                p = sim.prepare(cfg)
            except Exception as exc:          # rejected before the loop, as run_simulation would raise
                rejected.append((i, exc))
                continue
            run = _Lane(i, p, wall0, size)
            x[l], c[l], par[l], dt[l], T_c[l] = p.x0, p.c0, p.par, p.dt, p.T_c
            point(l, run)
            step_k[l], log_stride[l] = 0, stride["log"]
            return run
        return None

    def point(l: int, run: _Lane) -> None:
        """Lane l reads and writes the arrays of its run's current block."""
        for k in base:
            base[k][l] = run.base[k]
        k0[l] = run.block.k0

    def idle(l: int, src: int) -> None:
        """Lane l repeats lane src's run (same inputs and state) into a scratch log."""
        x[l], c[l], par[l], dt[l], T_c[l] = x[src], c[src], par[src], dt[src], T_c[src]
        for k in _IN_ROWS:
            base[k][l] = base[k][src]
        base["log"][l], log_stride[l], step_k[l], k0[l] = idle_log.ctypes.data, 0, step_k[src], k0[src]

    for l in range(L):
        lane[l] = take(l)
    yield from rejected
    rejected.clear()
    while any(r is not None for r in lane):
        src = next(j for j, r in enumerate(lane) if r is not None)
        for l, r in enumerate(lane):
            if r is None:                 # re-pointed every call: its source run may end
                idle(l, src)
        offset = step_k - k0                  # rows into each lane's block
        for k in _IN_ROWS:
            np.add(base[k], offset * stride[k], out=ptr[k])
        np.add(base["log"], offset * log_stride, out=ptr["log"])
        fn(*args)
        stopped = set()
        for l in np.flatnonzero(code.any(axis=1)).tolist():
            r = lane[l]
            if r is None:
                continue
            i, k = int(np.flatnonzero(code[l])[0]), int(step_k[l])
            if k + i < r.p.n_steps:                   # padding steps past the end are ignored
                stopped.add(l)
                r.keep(k + i + 1)
                yield r.index, r.finish(int(code[l, i]), k + i, diag[l, i].copy())
        step_k += np.uint64(chunk)
        for l, r in enumerate(lane):
            if r is None:
                continue
            if l not in stopped:
                k = int(step_k[l])
                if k < r.p.n_steps:
                    if k == r.block.k0 + r.block.n:          # the block is done: the next one
                        r.keep(k)
                        r.next_block()
                        point(l, r)
                    continue
                r.keep(k)
                yield r.index, r.finish(0, r.p.n_steps)
            lane[l] = take(l)
            yield from rejected
            rejected.clear()
