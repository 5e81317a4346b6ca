"""PNG plots of a run log (paper Fig. 3 style), drawn off-screen with the Agg canvas.

Figures are built with the object API (no pyplot), so nothing depends on a display or on global
figure state (font sizes and styles are scoped with ``rc_context``).  Each figure is laid out once
with fixed margins (no constrained layout, whose solver redraws the figure several times) and
rendered once; long logs are decimated to at most :data:`MAX_POINTS` points per line by a min/max
envelope, which keeps every peak (a line wider than the figure's pixels shows nothing more).  Legends
have fixed places ("best" searches the data).

What plotting costs is matplotlib's per-artist work (creating Axes and Ticks, laying out and drawing
text, legends), not the data.  So :func:`make_plots` draws the 2D figures one after the other on one
reused Figure (its panels and their Tick objects are kept, only data, labels and legends are
redrawn), locators return only the ticks in view (matplotlib creates a Tick for every value a
locator returns), text is drawn without the FreeType auto-hinter, and on a machine with an idle
second CPU the figures are shared between this process and one forked worker.  The PNG files are
byte for byte the same whichever path drew them.

* ``outputs.png``: each output with its desired value, and beside it |y - y_d| on a log scale;
* ``estimates.png``: l, phi, delta, f_L with their estimates, and beside each |x_hat - x| on a log scale,
  with the error of its rate (of psi beside f_L): all eight estimated states;
* ``trajectory3d.png``: the paths in the world and the platform frame, the tether at a few instants
  with their times;
* ``inputs.png``: f_R, tau_R, tau_W_bar and f_L; y-limits from the 0.5-99.5 percentiles of each panel,
  so an initial spike (the torque at t = 0) does not squash the rest — the clipped peak is marked and
  labelled with its value and time.
"""

from __future__ import annotations

import functools
import gc
import itertools
import os
import pickle
import signal
import sys
import threading
import traceback
from pathlib import Path

import numpy as np
from matplotlib import rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import FixedLocator, FuncFormatter, Locator, LogLocator, MaxNLocator, NullLocator
from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the "3d" projection)

from ..physics.rotations import quat_to_R
from ..sim.log import col, error

__all__ = ["InView", "make_plots", "MAX_POINTS", "platform_frame_position", "plot_estimates", "PLOT_FILES",
           "plot_inputs", "plot_outputs", "plot_trajectory3d", "plot_workers", "RENDER_COST", "REUSE_FACTOR",
           "share"]

PLOT_FILES = ("outputs.png", "estimates.png", "trajectory3d.png", "inputs.png")
MAX_POINTS = 800           # points per drawn line (min/max envelope of the log: 400 bins, about one per pixel column)
TETHER_INSTANTS = 7        # tether lines drawn in the 3D figure
CLIP_PERCENTILES = (0.5, 99.5)
_DPI = 110
_FONT = 9

_UNITS = {"l": "m", "phi": "rad", "delta": "rad", "f_L": "N", "psi": "rad",
          "l_dot": "m/s", "phi_dot": "rad/s", "delta_dot": "rad/s"}
# plain text (no mathtext: parsing it costs about 10 ms per distinct label, most of a figure's time)
_SYMBOLS = {"l": "l", "phi": "φ", "delta": "δ", "f_L": "f_L", "psi": "ψ",
            "l_dot": "dl/dt", "phi_dot": "dφ/dt", "delta_dot": "dδ/dt"}


def _label(name: str) -> str:
    return f"{_SYMBOLS[name]} [{_UNITS[name]}]"


def _cols(log: np.ndarray, *names: str) -> np.ndarray:
    return log[:, [col(n) for n in names]]


def platform_frame_position(log: np.ndarray) -> np.ndarray:
    """Vehicle position in the platform frame, r = R_C^T (p_R - p_C), shape (n, 3)."""
    R_C = quat_to_R(_cols(log, "qcw", "qcx", "qcy", "qcz"))
    d = _cols(log, "px", "py", "pz") - _cols(log, "pcx", "pcy", "pcz")
    return np.einsum("nji,nj->ni", R_C, d)


def envelope(t: np.ndarray, y: np.ndarray, max_points: int = MAX_POINTS):
    """(t, y) decimated to at most max_points: the min and the max of each of max_points/2 bins, in
    time order, so every peak survives (NaN gaps too, where a bin holds nothing else)."""
    n = len(t)
    if n <= max_points:
        return t, y
    bins = max_points // 2
    k = -(-n // bins)
    yp = np.concatenate([y, np.full(bins * k - n, np.nan)]).reshape(bins, k)
    nan = np.isnan(yp)
    base = np.arange(bins) * k
    lo = base + np.where(nan, np.inf, yp).argmin(axis=1)
    hi = base + np.where(nan, -np.inf, yp).argmax(axis=1)
    idx = np.minimum(np.sort(np.stack([lo, hi], 1), axis=1).ravel(), n - 1)
    idx = idx[np.r_[True, np.diff(idx) > 0]]
    return t[idx], y[idx]


def _line(ax, t, y, *args, **kwargs):
    tt, yy = envelope(t, y)
    return ax.plot(tt, yy, *args, **kwargs)


def _decade(value: float, _pos=None) -> str:
    return f"1e{round(np.log10(value)):d}" if value > 0 else ""


class InView(Locator):
    """The ticks of ``base`` that lie in the axis' view interval.

    Matplotlib creates a Tick (five artists: the costliest object of a panel) for every value a locator
    returns, and draws only those in view; MaxNLocator and LogLocator return one or two beyond each end.
    The test of "in view" is matplotlib's own (in the scale's coordinates, with a 1e-10 tolerance)."""

    def __init__(self, base: Locator):
        self.base = base

    def set_axis(self, axis):
        super().set_axis(axis)
        self.base.set_axis(axis)

    def tick_values(self, vmin, vmax):
        return self.base.tick_values(vmin, vmax)

    def __call__(self):
        locs = np.asarray(self.base(), dtype=float)
        if self.axis is None or not locs.size:
            return locs
        lo, hi = sorted(self.axis.get_view_interval())
        tr = self.axis.get_transform()
        with np.errstate(all="ignore"):
            a, b = tr.transform(np.array([lo, hi]))
            x = tr.transform(locs)
        tol = 1e-10 * abs(b - a)
        return locs[(x >= min(a, b) - tol) & (x <= max(a, b) + tol)]


def _abs_error_line(ax, t, err, label: str, color: str = "C3"):
    """|err| on a log axis; exact zeros are gaps, the lower limit at most 12 decades below the peak."""
    a = np.abs(err)
    pos = a[a > 0]
    a = np.where(a > 0, a, np.nan)
    _line(ax, t, a, color=color, lw=0.9, label=label)
    ax.set_yscale("log")
    # decades only, as plain text: minor ticks and mathtext labels cost most of a log panel's drawing
    ax.yaxis.set_major_locator(InView(LogLocator(numticks=4)))
    ax.yaxis.set_minor_locator(NullLocator())
    ax.yaxis.set_major_formatter(FuncFormatter(_decade))
    if pos.size:
        top = float(pos.max())
        ax.set_ylim(max(float(pos.min()), top * 1e-12) / 2, top * 2)


# Font sizes, tick counts and legend style set once per figure (scoped by rc_context, nothing global
# changes) rather than per axes through tick_params, which is slow.
_RC = {"font.size": _FONT, "axes.labelsize": _FONT, "axes.titlesize": _FONT + 1, "xtick.labelsize": _FONT - 1,
       "ytick.labelsize": _FONT - 1, "legend.fontsize": _FONT - 2, "legend.handlelength": 1.6,
       "legend.borderpad": 0.3, "legend.labelspacing": 0.25,
       "grid.alpha": 0.3, "axes.grid": True, "lines.linewidth": 1.0, "text.hinting": "no_hinting"}


def _styled(draw):
    """Build the figure under the module's rc settings (tick sizes, grid, legend style are read when
    the artists are created)."""
    @functools.wraps(draw)
    def wrapper(*args, **kwargs):
        with rc_context(_RC):
            return draw(*args, **kwargs)

    return wrapper


def _figure(width: float, height: float, reuse: Figure | None = None):
    """A new figure, or `reuse` (a figure of the 2D run plots, already saved) resized."""
    if reuse is not None:
        reuse.set_size_inches(width, height)
        return reuse
    fig = Figure(figsize=(width, height), dpi=_DPI)
    FigureCanvasAgg(fig)
    return fig


def _wipe(ax) -> None:
    """Empty a panel of a figure being reused: its data, legend, labels and scale go, the Axes and its
    Tick objects (the costliest parts of a panel to create) stay."""
    for artist in (*ax.lines, *ax.collections, *ax.texts, *ax.patches):
        artist.remove()
    if ax.get_legend() is not None:
        ax.get_legend().remove()
    ax.set_yscale("linear")
    ax.set_title("")
    ax.set_xlabel("")
    ax.set_ylabel("")
    ax.relim()
    ax.set_ylim(0.0, 1.0, auto=True)            # a new panel's limits: a panel left without data keeps them
    ax.set_visible(True)


def _grid(fig, rows: int, cols: int, t: np.ndarray, top: float = 0.93):
    """Panels over the time span of t: time ticks on the bottom row only; the other rows get their
    vertical grid lines as one line collection (ticks are the costliest artists of a panel)."""
    gs = fig.add_gridspec(rows, cols, left=0.075, right=0.985, bottom=0.06, top=top, wspace=0.28, hspace=0.12)
    old = list(fig.axes)                        # a reused figure: its panels in creation (row-major) order
    axes = np.empty((rows, cols), dtype=object)
    for k in range(rows * cols):
        if k < len(old):
            _wipe(old[k])
            old[k].set_subplotspec(gs[divmod(k, cols)])
            axes[divmod(k, cols)] = old[k]
        else:
            axes[divmod(k, cols)] = fig.add_subplot(gs[divmod(k, cols)])
    for ax in old[rows * cols:]:
        ax.set_visible(False)
    t0, t1 = (float(t[0]), float(t[-1])) if len(t) and t[-1] > t[0] else (0.0, 1.0)
    ticks = [v for v in MaxNLocator(6).tick_values(t0, t1) if t0 <= v <= t1]
    for r, ax in enumerate(axes.ravel()):
        ax.set_xlim(t0, t1)
        ax.yaxis.set_major_locator(InView(MaxNLocator(4)))
        if r < (rows - 1) * cols:
            ax.xaxis.set_major_locator(NullLocator())
            ax.vlines(ticks, 0, 1, transform=ax.get_xaxis_transform(), colors="0.5", alpha=0.3, lw=0.8)
        else:
            ax.xaxis.set_major_locator(FixedLocator(ticks))
            ax.set_xlabel("t [s]")
    return axes


def _value_and_error_rows(axes, log, rows, ref_suffix: str, value_labels, error_ylabel: str, err_of) -> None:
    """One row per (name, also): the name against its reference, and beside it a log panel with the
    |errors| of the name and of the names in ``also`` (each labelled with its unit)."""
    t = log[:, col("t")]
    for (ax_v, ax_e), (name, *also) in zip(axes, rows):
        _line(ax_v, t, log[:, col(name)], color="C0", lw=1.0, label=value_labels[0])
        _line(ax_v, t, log[:, col(name + ref_suffix)], "--", color="C1", lw=1.0, label=value_labels[1])
        ax_v.set_ylabel(_label(name))
        ax_v.legend(loc="upper right", ncol=2)
        for n, color in zip((name, *also), ("C3", "C4")):
            _abs_error_line(ax_e, t, err_of(n), _label(n), color)
        ax_e.set_ylabel(error_ylabel)
        ax_e.legend(loc="upper right", ncol=1 + len(also))


def _value_error_figure(log, rows, size, ref_suffix, value_labels, error_ylabel, err_of, titles, suptitle, reuse):
    fig = _figure(*size, reuse=reuse)
    axes = _grid(fig, len(rows), 2, log[:, col("t")])
    _value_and_error_rows(axes, log, rows, ref_suffix, value_labels, error_ylabel, err_of)
    _column_titles(axes, titles)
    fig.suptitle(suptitle, fontsize=_FONT + 3)
    return fig


@_styled
def plot_outputs(log: np.ndarray, reuse: Figure | None = None) -> Figure:
    """(1) The five outputs against their desired values, |y_d - y| beside each (Fig. 3a).

    ``reuse``: a figure returned by plot_outputs, plot_estimates or plot_inputs and already saved, drawn
    over (its panels and their ticks are kept: cheaper than a new figure); the result is the same."""
    return _value_error_figure(log, [("l",), ("phi",), ("delta",), ("f_L",), ("psi",)], (11.0, 9.0), "_d",
                               ("actual", "desired"), "|desired − actual|", lambda n: error(log, f"{n}_d", n),
                               ("outputs and desired values", "tracking error (log scale)"),
                               "Outputs vs desired trajectories", reuse)


@_styled
def plot_estimates(log: np.ndarray, reuse: Figure | None = None) -> Figure:
    """(2) Observer estimates against the truth (Fig. 3b): l, phi, delta and f_L (its estimate is w_8)
    with their estimates, and beside each the log |x_hat - x| of it and of its rate (of psi beside f_L).
    ``reuse``: as for plot_outputs."""
    return _value_error_figure(log, [("l", "l_dot"), ("phi", "phi_dot"), ("delta", "delta_dot"), ("f_L", "psi")],
                               (11.0, 7.6), "_hat", ("true", "estimate"), "|estimate − true|",
                               lambda n: error(log, f"{n}_hat", n),
                               ("truth and estimate", "estimation error (log scale), with the rates and ψ"),
                               "State estimates vs truth (f_L estimate: w_8)", reuse)


def _column_titles(axes, titles) -> None:
    for ax, title in zip(axes[0], titles):
        ax.set_title(title, y=1.0, pad=4)   # y given: no automatic placement pass


def _equal_3d(ax, *points: np.ndarray) -> None:
    pts = np.vstack(points)
    lo, hi = np.nanmin(pts, axis=0), np.nanmax(pts, axis=0)
    centre, half = (lo + hi) / 2, max(float(np.max(hi - lo)) / 2, 1e-3)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))


def tether_instants(t: np.ndarray, count: int = TETHER_INSTANTS) -> np.ndarray:
    """Row indices of `count` instants spread evenly over the log (first and last included)."""
    return np.unique(np.round(np.linspace(0, len(t) - 1, min(count, len(t)))).astype(int))


def _stride(n: int, max_points: int = MAX_POINTS) -> slice:
    return slice(None, None, max(1, -(-n // max_points)))


@_styled
def plot_trajectory3d(log: np.ndarray) -> Figure:
    """(3) Vehicle and platform paths in the world frame and the vehicle path in the platform frame,
    with the tether drawn at a few instants and their times marked (Fig. 3c)."""
    t = log[:, col("t")]
    p_R = _cols(log, "px", "py", "pz")
    p_C = _cols(log, "pcx", "pcy", "pcz")
    r = platform_frame_position(log)
    k = tether_instants(t)
    s = _stride(len(t))
    fig = _figure(12.0, 5.8)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.03, top=0.88, wspace=0.05)
    world = fig.add_subplot(1, 2, 1, projection="3d")
    local = fig.add_subplot(1, 2, 2, projection="3d")
    for ax, vehicle, base, title in ((world, p_R, p_C, "World frame"),
                                     (local, r, np.zeros_like(r), "Platform frame")):
        ax.plot(*vehicle[s].T, color="C0", lw=1.0,
                label="vehicle p_R" if ax is world else "vehicle R_Cᵀ(p_R − p_C)")
        if ax is world:
            ax.plot(*base[s].T, color="C1", lw=1.0, label="platform (winch) p_C")
        for j, i in enumerate(k):
            ax.plot(*np.stack([base[i], vehicle[i]]).T, color="0.35", lw=1.2,
                    label="tether at the marked times" if j == 0 else None)
            ax.text(*vehicle[i], f" {t[i]:.0f} s", fontsize=_FONT - 2, color="0.2")
        ax.scatter(*vehicle[k].T, s=12, color="C0")
        ax.scatter(*base[k].T, s=14, marker="s", color="C1", label="winch at the marked times")
        _equal_3d(ax, vehicle, base)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(InView(MaxNLocator(5)))
        ax.set_title(title, y=1.0, pad=4)
        for setter, axis in ((ax.set_xlabel, "x"), (ax.set_ylabel, "y"), (ax.set_zlabel, "z")):
            setter(f"{axis} [m]")
        ax.legend(loc="lower left", bbox_to_anchor=(0.0, -0.04))
    fig.suptitle("3D trajectories", fontsize=_FONT + 3)
    return fig


def robust_limits(values: np.ndarray, percentiles=CLIP_PERCENTILES, pad: float = 0.15):
    """(lo, hi) y-limits holding all but the extreme percentiles of `values` (all columns), padded."""
    v = values[np.isfinite(values)]
    if not v.size:
        return -1.0, 1.0
    lo, hi = np.percentile(v, percentiles)
    span = hi - lo
    if span <= 0:
        span = max(abs(hi), 1.0) * 0.1
    return lo - pad * span, hi + pad * span


def _mark_clipped(ax, t, series, lo, hi, unit: str) -> None:
    """Markers on the panel's edge where a series leaves [lo, hi]; one legend entry names the largest
    excursion (which series, its value and time)."""
    worst = None
    for label, y, color in series:
        for mask, edge, marker in ((y > hi, hi, "^"), (y < lo, lo, "v")):
            if not mask.any():
                continue
            pts = np.flatnonzero(mask)
            i = int(pts[np.argmax(np.abs(y[pts]))])
            if worst is None or abs(y[i]) > abs(worst[1]):
                worst = (label, float(y[i]), float(t[i]))
            pts = pts[:: max(1, len(pts) // 50)]
            ax.plot(t[pts], np.full(len(pts), edge), marker, color=color, ms=5, clip_on=False, ls="none")
    if worst is not None:
        label, value, when = worst
        ax.plot([], [], "^", color="0.3", ms=5, ls="none",
                label=f"clipped (▲▼): peak {label} = {value:.3g} {unit} at t = {when:.2f} s")


@_styled
def plot_inputs(log: np.ndarray, reuse: Figure | None = None) -> Figure:
    """(4) Inputs f_R, tau_R, tau_W_bar and the link tension f_L against the f_L = 0 (slack) line; each
    panel's y-range holds the 0.5-99.5 percentiles, an excursion beyond it (the t = 0 spike) is marked.
    ``reuse``: as for plot_outputs."""
    t = log[:, col("t")]
    fig = _figure(9.0, 8.4, reuse=reuse)
    axes = _grid(fig, 4, 1, t)[:, 0]
    panels = [
        (axes[0], [("f_R", "f_R thrust", "C0", "-")], "N"),
        (axes[1], [("tau_x", "τ_x", "C0", "-"), ("tau_y", "τ_y", "C1", "-"),
                   ("tau_z", "τ_z", "C2", "-")], "N m"),
        (axes[2], [("tau_W_bar", "winch τ_W / r_W", "C0", "-")], "N"),
        (axes[3], [("f_L", "f_L", "C0", "-"), ("f_L_d", "f_L desired", "C1", "--")], "N"),
    ]
    ylabels = ("f_R [N]", "τ_R [N m]", "τ_W / r_W [N]", "f_L [N]")
    for (ax, lines, unit), ylabel in zip(panels, ylabels):
        data = _cols(log, *(n for n, *_ in lines))
        lo, hi = robust_limits(data)
        if ax is axes[3]:
            lo, hi = min(lo, -0.05 * hi), hi
            ax.axhline(0.0, color="k", linewidth=0.8, linestyle=":", label="f_L = 0 (slack)")
        for (name, label, color, style), y in zip(lines, data.T):
            _line(ax, t, y, style, color=color, lw=1.0, label=label)
        _mark_clipped(ax, t, [(label, y, color) for (_, label, color, _), y in zip(lines, data.T)], lo, hi, unit)
        ax.set_ylim(lo, hi)
        ax.set_ylabel(ylabel)
        ax.legend(loc="upper right", ncol=2)
    fig.suptitle("Inputs and link tension", fontsize=_FONT + 3)
    return fig


#: CPU seconds of each figure of the default 60 s run (build and render, measured on a new figure) and
#: the fraction a 2D figure costs when drawn over the previous one (reuse): the weights by which
#: make_plots shares the figures among its processes
RENDER_COST = {"outputs.png": 0.27, "estimates.png": 0.25, "trajectory3d.png": 0.18, "inputs.png": 0.14}
REUSE_FACTOR = 0.8
_DRAW = {"outputs.png": "plot_outputs", "estimates.png": "plot_estimates", "trajectory3d.png": "plot_trajectory3d",
         "inputs.png": "plot_inputs"}


def plot_workers() -> int:
    """Processes make_plots draws in by default: 2 where a second CPU is likely idle and forking is cheap
    and safe (Linux, this process runs one Python thread, two or more CPUs are available to it and the
    1-minute load average is below their number less one half), else 1.  On a busy machine a second
    process only adds the cost of forking (the files are the same either way)."""
    if not (sys.platform.startswith("linux") and hasattr(os, "fork")) or threading.active_count() != 1:
        return 1
    try:
        cpus = len(os.sched_getaffinity(0))
        load = os.getloadavg()[0]
    except (AttributeError, OSError):
        return 1
    return 2 if cpus >= 2 and load < cpus - 0.5 else 1


def _share_cost(group) -> float:
    """RENDER_COST of a group drawn in order, every 2D figure after the first one over the previous."""
    flat = [RENDER_COST.get(n, 0.0) for n in group if n != "trajectory3d.png"]
    return sum(RENDER_COST.get(n, 0.0) for n in group) - (1.0 - REUSE_FACTOR) * sum(flat[1:])


def share(names, workers: int) -> list[list[str]]:
    """The figures split into min(workers, len(names)) groups so that the costliest group (by
    _share_cost) is as cheap as possible, heaviest group first; within a group, PLOT_FILES order."""
    names = list(names)
    k = max(1, min(int(workers), len(names)))
    best = None
    for owner in itertools.product(range(k), repeat=len(names)):     # 4 figures: at most 256 ways
        if len(set(owner)) < k:
            continue
        groups = [[n for n, o in zip(names, owner) if o == g] for g in range(k)]
        costs = [_share_cost(g) for g in groups]
        key = (max(costs), -min(costs))
        if best is None or key < best[0]:
            best = (key, sorted(zip(costs, groups), key=lambda cg: -cg[0]))
    return [g for _, g in best[1]]


def _render(log: np.ndarray, out: Path, names) -> None:
    """Draw and save the figures `names`; the 2D ones one after the other on one reused figure."""
    flat = None
    for name in names:
        draw = globals()[_DRAW[name]]
        if name == "trajectory3d.png":
            save(draw(log), out / name)
        else:
            flat = draw(log, reuse=flat)
            save(flat, out / name)


class _Worker:
    """One forked process running fn(); join() waits for it and raises its exception, if any (pickled
    through a pipe, with the worker's traceback as a note)."""

    def __init__(self, fn):
        read, write = os.pipe()
        pid = os.fork()
        if pid == 0:                                            # the worker: never returns
            status = 1
            try:
                os.close(read)
                try:
                    fn()
                    payload, status = b"", 0
                except BaseException as exc:                  # noqa: BLE001  (sent to the parent)
                    payload = _pickled(exc)
                with os.fdopen(write, "wb") as pipe:
                    pipe.write(payload)
            finally:
                os._exit(status)                               # no atexit handlers, no inherited buffers flushed
        os.close(write)
        self.pid, self.fd = pid, read

    def join(self) -> None:
        with os.fdopen(self.fd, "rb") as pipe:
            payload = pipe.read()
        _, status = os.waitpid(self.pid, 0)
        if payload:
            raise pickle.loads(payload)
        if status:
            raise RuntimeError(f"plot worker {self.pid} ended with wait status {status}")

    def kill(self) -> None:
        try:
            os.kill(self.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def _pickled(exc: BaseException) -> bytes:
    note = "in a plot worker process:\n" + "".join(traceback.format_exception(exc))
    try:
        exc.add_note(note)
        return pickle.dumps(exc)
    except Exception:                                          # noqa: BLE001  (an exception that does not pickle)
        return pickle.dumps(RuntimeError(f"{type(exc).__name__}: {exc} ({note})"))


def make_plots(log: np.ndarray, out_dir, workers: int | None = None) -> list[Path]:
    """Write the four PNGs (PLOT_FILES) of `log` into out_dir; return their paths.

    The figures are shared among `workers` processes (default :func:`plot_workers`: 2 on Linux with
    two CPUs): this process draws the heaviest share, forked workers the others, each figure built and
    rendered once; the files are the same whatever the number of processes.  An error in a worker is
    raised here, after every worker has ended.

    Python's cyclic garbage collector is paused while the figures are built and drawn (matplotlib
    allocates tens of thousands of small objects, and each collection walks them all: about 10 % of
    the time) and restored afterwards, also on an error.
    """
    log = np.asarray(log, dtype=float)
    out = Path(out_dir)
    groups = share(PLOT_FILES, plot_workers() if workers is None else int(workers))
    was_enabled = gc.isenabled()
    gc.disable()                                                # before forking: the workers inherit it
    workers_ = []
    try:
        for group in groups[1:]:
            workers_.append(_Worker(functools.partial(_render, log, out, group)))
        _render(log, out, groups[0])
    except BaseException:
        for w in workers_:
            w.kill()
        raise
    finally:
        try:
            errors = []
            for w in workers_:
                try:
                    w.join()
                except BaseException as exc:                  # noqa: BLE001  (raised below)
                    errors.append(exc)
        finally:
            if was_enabled:
                gc.enable()
    if errors:
        raise errors[0]
    return [out / name for name in PLOT_FILES]


def save(fig: Figure, path) -> None:
    """Render once into a PNG (zlib level 1: within 15 % of the default size, a third of its time)."""
    with rc_context(_RC):
        fig.savefig(path, dpi=_DPI, pil_kwargs={"compress_level": 1})
