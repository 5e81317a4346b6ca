"""The result of a run: its log, status and metrics, from the loop's step logs."""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import NonFiniteError
from .log import assemble_log
from .metrics import metrics as compute_metrics
from ..layout import CODES, DIAG
from . import truth as truth_models
from .extensions import extension_log
from .loop import Trace
from .prepared import Prepared

__all__ = ["SimResult", "finish", "status_text"]


@dataclass
class SimResult:
    log: np.ndarray                  # (rows, len(LOG_COLUMNS))
    status: str                      # "ok" or the stop reason with its time
    params: dict                     # physical parameters the truth used
    metrics: dict
    wall_time: float
    stopped_at: float | None = None
    extension: dict | None = None    # the extended law's estimator states at the log rows (tethered_sim.sim.extensions)
    extra: dict = field(default_factory=dict)   # the truth models' log columns {name: (rows,)}, after LOG_COLUMNS


def status_text(code: int, diag: np.ndarray, t: float) -> str:
    parts = []
    d = {name: float(v[0]) for name, v in DIAG.split(np.asarray(diag, dtype=float)).items()} if code else {}
    if code & CODES["nonfinite"]:
        parts.append("non-finite state")
    if code & CODES["singular"]:
        parts.append(f"singular configuration (l = {d['l']:.4g} m, cos(delta) = {d['cos_delta']:.3g}, "
                     f"w_8 = {d['w_8']:.3g} N, |s_1 x h| = {d['s1_x_h']:.3g})")
    if code & CODES["thrust"]:
        parts.append(f"thrust f_R = {d['f_R']:.4g} N <= 0")
    if code & CODES["slack"]:
        parts.append(f"slack link (f_L = {d['f_L']:.4g} N <= 0)")
    return "; ".join(parts) + f" at t = {t:.3f} s"


@np.errstate(all="ignore")     # metrics of a diverging run: inf is a value, not a warning
def finish(p: Prepared, trace: Trace, wall0: float, loop_time: float) -> SimResult:
    """The result of a run from the loop's trace: its logged rows and how it ended (also used by
    tethered_sim.batch)."""
    cfg = p.cfg
    stop_code, stop_step = trace.stop_code, trace.stop_step
    # rows before the failing step are finite (the step flags non-finite values); keep its row if finite
    keep = trace.steps < stop_step
    if stop_code and len(trace.steps) and trace.steps[-1] == stop_step:
        keep[-1] = bool(np.isfinite(trace.logs[-1]).all())
    status = "ok" if not stop_code else status_text(stop_code, trace.stop_diag, stop_step * p.dt)
    if not keep.any():                 # the very first step failed: nothing finite to log
        raise NonFiniteError(f"{status}: the first step gives no finite state to log "
                             "(a configured value is out of the range the model can take)")
    log = assemble_log(trace.steps[keep] * p.dt, trace.logs[keep], trace.exo[keep])
    m = compute_metrics(log, settle_time=cfg["metrics"]["settle_time"],
                        observer_tolerance=cfg["metrics"]["observer_tolerance"])
    wall = time.perf_counter() - wall0
    m.update(trace.truth or {})              # the truth models' statistics, from every step (sim.truth)
    m["wall_time"] = wall
    m["loop_time"] = loop_time
    tru = p.truth
    params = {"m_R": tru.m_R, "J_R": list(tru.J_R), "r_W": tru.r_W, "J_W": tru.J_W, "g": tru.g,
              "link_offset": list(cfg["vehicle"]["link_offset"])}
    return SimResult(log, status, params, m, wall,
                     stopped_at=None if not stop_code else float(stop_step * p.dt),
                     extension=extension_log(trace.logs[keep], p.layouts["log"]),
                     extra=truth_models.extra_log(cfg, p.layouts["log"], trace.logs[keep]))


