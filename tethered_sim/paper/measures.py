"""Derived figures of a run log, as the claims measure them: position error, windows, maxima after settling."""
from __future__ import annotations

import numpy as np

from ..physics.rotations import link_direction
from ..sim.log import col, error
from ..sim.metrics import metrics

__all__ = ["WINDOW", "MONOTONE_TOLERANCE", "EARLY", "LATE", "position_error", "window_edges", "windowed_max", "rise",
           "run_figures", "status_kind"]

WINDOW = 5.0                 # s, width of the windows of the windowed maxima
MONOTONE_TOLERANCE = 1.0001  # a window may exceed the one before by 0.01 % (round-off) and still count as not rising
EARLY = (1.0, 6.0)           # s, the early interval of claim a's "high fidelity" (after the observer converged)
LATE = 10.0                  # s, claim a's late interval: the last LATE seconds of the run (sim.duration)


def position_error(log, which="desired"):
    """|r_d - r| (which="desired") or |r_hat - r| (which="estimate") in the platform frame [m]."""
    r = log[:, [col("l")]] * link_direction(log[:, col("phi")], log[:, col("delta")]).T
    suffix = "_d" if which == "desired" else "_hat"
    o = log[:, [col("l" + suffix)]] * link_direction(log[:, col("phi" + suffix)], log[:, col("delta" + suffix)]).T
    return np.linalg.norm(o - r, axis=1)


def window_edges(start: float, stop: float, width: float = WINDOW) -> np.ndarray:
    """Edges of equal windows that tile [start, stop] exactly: round((stop - start) / width) of them
    (at least one), so the grid is aligned to both ends (5 s windows when the span is a multiple of 5 s)."""
    if not stop > start:
        return np.array([float(start)])             # an empty span: no window
    n = max(1, int(round((stop - start) / width)))
    return np.linspace(start, stop, n + 1)


def windowed_max(t, e, edges) -> list[float]:
    """Maximum of e over each window [edges[k], edges[k+1]); the last window includes its end.
    Windows without a sample (a run that stopped early) are left out."""
    out = []
    for k, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        inside = (t >= lo) & ((t <= hi) if k == len(edges) - 2 else (t < hi))
        if np.any(inside):
            out.append(float(np.max(e[inside])))
    return out


def rise(windows) -> float | None:
    """Largest ratio of a window maximum to the one before (> MONOTONE_TOLERANCE: the maxima rise)."""
    w = list(windows)
    if len(w) < 2:
        return None
    return max(b / a if a > 0 else (np.inf if b > 0 else 1.0) for a, b in zip(w, w[1:]))


def _max_in(t, e, lo, hi) -> float | None:
    inside = (t >= lo) & (t < hi)
    return float(e[inside].max()) if inside.any() else None


def status_kind(status: str) -> str:
    """The first word of a run status: ok, slack, thrust, singular, non-finite, rejected."""
    return status.split()[0].rstrip(":") if status else ""


def run_figures(run: dict, settle: float) -> dict:
    """Derived figures of one run (a dict with log, status and config): errors after settling,
    windowed maxima over the whole run (settle .. sim.duration) and over the circling phase
    (trajectory.t_circ .. t_land, clipped to after settling), and the position error maxima over the circling
    phase and over the landing (t_land .. end, after settling)."""
    log = run["log"]
    t = log[:, col("t")]
    after = t >= settle
    cfg = run["config"]
    traj, end = cfg["trajectory"], float(cfg["sim"]["duration"])
    fig = {"status": run["status"], "status_kind": status_kind(run["status"]),
           "duration": float(t[-1]) if len(t) else 0.0, "min_f_L": float(log[:, col("f_L")].min()) if len(t) else None,
           "observer_convergence_time": metrics(log, settle, cfg["metrics"]["observer_tolerance"])[
               "observer_convergence_time"] if len(t) else None}
    if not after.any():
        return fig
    e_pos = position_error(log)
    e_est = position_error(log, "estimate")
    e_f = np.abs(log[:, col("f_L_d")] - log[:, col("f_L")])
    e_psi = np.abs(error(log, "psi_d", "psi"))
    e_fhat = np.abs(log[:, col("f_L_hat")] - log[:, col("f_L")])
    fig.update(
        position_rms=float(np.sqrt(np.mean(e_pos[after] ** 2))), position_max=float(e_pos[after].max()),
        tension_max=float(e_f[after].max()), yaw_max=float(e_psi[after].max()),
        position_estimate_max=float(e_est[after].max()), tension_estimate_max=float(e_fhat[after].max()),
        min_f_L_after=float(log[after, col("f_L")].min()),
        max_f_R=float(log[:, col("f_R")].max()),
        early_max=_max_in(t, e_pos, *EARLY), late_max=_max_in(t, e_pos, end - LATE, np.inf),
        window_edges=window_edges(settle, end).tolist(),
        circle_window_edges=window_edges(max(settle, traj["t_circ"]), traj["t_land"]).tolist(),
    )
    t_land = float(traj["t_land"])
    fig["circle_position_max"] = _max_in(t, e_pos, max(settle, float(traj["t_circ"])), t_land)
    fig["landing_position_max"] = _max_in(t, e_pos, max(settle, t_land), np.inf)
    fig["windows"] = windowed_max(t, e_pos, fig["window_edges"])
    fig["circle_windows"] = windowed_max(t, e_pos, fig["circle_window_edges"])
    fig["window_rise"], fig["circle_window_rise"] = rise(fig["windows"]), rise(fig["circle_windows"])
    return fig
