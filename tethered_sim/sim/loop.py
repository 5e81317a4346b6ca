"""The hot loop: one call of the generated chunk function (CHUNK fused RK4 steps) per chunk.

The inputs come block by block (tethered_sim.sim.inputs) and only the logged rows of the step
logs are kept (every log_every-th step), so the loop's memory is the log's plus one block's.
The loop exists once: `run_simulation`, the C export's reference run (which records every step's
state) and the benchmarks all call :func:`loop`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..layout import EXO
from ..native import FastCall
from .compiled import library_function
from .inputs import Block, block_steps
from .prepared import Prepared
from .truth import truth_stats

__all__ = ["Record", "Trace", "TraceBuffer", "loop"]


class Record:
    """Truth state x_k and controller state c_k before every step k (n_pad + 1 rows), for the C export
    (its memory grows with the duration: the export replays every step)."""

    def __init__(self, p: Prepared):
        self.x = np.zeros((p.n_pad + 1, p.layouts["x"].size))
        self.c = np.zeros((p.n_pad + 1, p.layouts["c"].size))
        self.x[0], self.c[0] = p.x0, p.c0


@dataclass
class Trace:
    """What a run keeps of its steps: the logged ones (every log_every-th, up to its stop step) and how
    it ended."""

    steps: np.ndarray                # (m,) logged steps
    logs: np.ndarray                 # (m, LOG.size) their step logs
    exo: np.ndarray                  # (m, EXO.size) their inputs at t_k
    stop_code: int                   # 0: ran to the end
    stop_step: int                   # n_steps, or the step it stopped at
    stop_diag: np.ndarray | None     # the diagnostics of the stop step
    truth: dict | None = None        # the truth models' statistics (sim.truth.TruthStats), from every step


class TraceBuffer:
    """Collects the logged rows of a run, block by block (room for every logged step is reserved
    up front, untouched memory costs nothing)."""

    def __init__(self, p: Prepared):
        self.every, self.n_steps = p.log_every, p.n_steps
        rows = -(-p.n_steps // self.every)
        self.logs = np.empty((rows, p.layouts["log"].size))
        self.exo = np.empty((rows, EXO.size))
        self.m = 0
        self.truth = truth_stats(p.cfg, p.layouts["log"], p.dt, p.nominal.r_W)

    def add(self, block: Block, logs: np.ndarray, stop: int) -> None:
        """The logged steps k0 <= k < stop of `block`, whose step logs are logs[k - k0]."""
        first = (-block.k0) % self.every
        local = np.arange(first, max(first, stop - block.k0), self.every)
        m = len(local)
        self.logs[self.m:self.m + m] = logs[local]
        self.exo[self.m:self.m + m] = block.E_int[local]
        self.m += m
        if self.truth is not None:                    # from every step, before the log keeps one in log_every
            self.truth.add(block.k0, logs[:max(0, stop - block.k0)])

    def trace(self, stop_code: int, stop_step: int, stop_diag=None) -> Trace:
        return Trace(np.arange(self.m) * self.every, self.logs[:self.m], self.exo[:self.m], stop_code, stop_step,
                     stop_diag, None if self.truth is None else self.truth.result())


def loop(p: Prepared, progress=None, record: Record | None = None) -> Trace:
    """Run the chunks over the inputs' blocks; returns the run's Trace.

    `progress(fraction)` is called about 100 times; `record` receives every step's state.
    """
    chunk, n_steps = p.chunk, p.n_steps
    f = FastCall(library_function(p.library, p.function) if p.library else p.function)
    L = p.layouts
    size = block_steps(chunk)
    logs = np.zeros((size, L["log"].size))
    codes = np.zeros(size)
    diags = np.zeros((size, L["diag"].size))
    f.bind_input(6, np.ascontiguousarray(np.tile(p.par, (chunk, 1))))
    f.bind_input(7, np.full(chunk, p.dt))
    sampled = p.sampled
    if sampled:
        f.bind_input(9, np.full(chunk, p.T_c))
    x_in, c_in = f.inp[0], f.inp[1]
    x_in[:] = p.x0
    c_in[:] = p.c0
    x_out, c_out = f.out[0].reshape(chunk, L["x"].size), f.out[1].reshape(chunk, L["c"].size)
    set_arg, set_res, ev = f.set_arg, f.set_res, f.eval
    buf = TraceBuffer(p)
    report_every = max(1, p.n_chunks // 100)
    stop_code, stop_step, stop_diag = 0, n_steps, None
    j = 0                                            # chunks run
    for block in p.inputs.blocks(size):
        E_int, E_half, errors, flags = block.E_int, block.E_half, block.errors, block.flags
        end = block.n
        for i in range(0, block.n, chunk):
            k = block.k0 + i
            set_arg(2, memoryview(E_int[i:i + chunk]))
            set_arg(3, memoryview(E_half[i:i + chunk]))
            set_arg(4, memoryview(E_int[i + 1:i + chunk + 1]))
            set_arg(5, memoryview(errors[i:i + chunk]))
            if sampled:
                set_arg(8, memoryview(flags[i:i + chunk]))
            if record is not None:
                set_arg(0, memoryview(record.x[k]))
                set_arg(1, memoryview(record.c[k]))
                set_res(0, memoryview(record.x[k + 1:k + chunk + 1]))
                set_res(1, memoryview(record.c[k + 1:k + chunk + 1]))
            set_res(2, memoryview(logs[i:i + chunk]))
            set_res(3, memoryview(codes[i:i + chunk]))
            set_res(4, memoryview(diags[i:i + chunk]))
            ev()
            j += 1
            if codes[i:min(i + chunk, n_steps - block.k0)].any():       # padding steps past the end are ignored
                s = i + int(np.flatnonzero(codes[i:i + chunk])[0])
                stop_code, stop_step, stop_diag = int(codes[s]), block.k0 + s, diags[s].copy()
                end = s + 1
                break
            if record is None:
                x_in[:] = x_out[-1]
                c_in[:] = c_out[-1]
            if progress is not None and (j - 1) % report_every == 0:
                progress(min(1.0, (k + chunk) / n_steps))
        buf.add(block, logs, min(block.k0 + end, n_steps))
        if stop_code:
            break
    if progress is not None:
        progress(1.0)
    return buf.trace(stop_code, stop_step, stop_diag)
