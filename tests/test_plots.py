"""The run figures: legends everywhere, |error| on log scales, the tether in 3D, robust input limits,
decimation that keeps peaks; the sweep figures' labels and titles."""
import numpy as np
import pytest

from tethered_sim.results import plots
from tethered_sim.sim.log import LOG_COLUMNS, col, error

from .test_results import synthetic_log


def long_log(n=6001):
    log = synthetic_log(n=n, duration=60.0)
    t = log[:, col("t")]
    log[:, col("pz")] = 2.0 + 0.5 * np.sin(0.3 * t)
    log[:, col("px")] = 0.2 * t + np.cos(0.3 * t)
    log[:, col("pcx")] = 0.2 * t
    log[:, col("tau_x")] = 0.01 * np.sin(t)
    log[:, col("tau_x")][0] = 5.0                  # the t = 0 spike
    return log


@pytest.fixture(scope="module")
def log():
    return long_log()


def _axes2d(fig):
    return [ax for ax in fig.axes if ax.name != "3d"]


@pytest.mark.parametrize("draw", [plots.plot_outputs, plots.plot_estimates, plots.plot_trajectory3d,
                                  plots.plot_inputs])
def test_every_panel_has_a_legend(log, draw):
    fig = draw(log)
    assert fig.axes and all(ax.get_legend() is not None for ax in fig.axes)


def test_tracking_and_estimation_errors_on_log_scales(log):
    fig = plots.plot_outputs(log)
    logs = [ax for ax in fig.axes if ax.get_yscale() == "log"]
    assert len(logs) == 5                                         # one beside each output
    line = logs[0].get_lines()[0]                                  # |l_d - l|
    t, e = line.get_data()
    np.testing.assert_allclose(e, np.abs(np.interp(t, log[:, 0], error(log, "l_d", "l"))), rtol=1e-12)
    fig = plots.plot_estimates(log)
    logs = [ax for ax in fig.axes if ax.get_yscale() == "log"]
    assert len(logs) == 4 and sum(len(ax.get_lines()) for ax in logs) == 8     # all 8 estimated states


def test_lines_are_decimated_but_keep_the_peaks(log):
    fig = plots.plot_inputs(log)
    tau = fig.axes[1].get_lines()[0]
    t, y = tau.get_data()
    assert len(t) <= plots.MAX_POINTS and np.all(np.diff(t) > 0)
    assert y.max() == 5.0 and y.min() == log[:, col("tau_x")].min()


def test_envelope_keeps_minima_maxima_and_gaps():
    t = np.arange(10000.0)
    y = np.sin(t / 100)
    y[1234], y[7777] = 9.0, -9.0
    y[5000:5100] = np.nan
    tt, yy = plots.envelope(t, y, 400)
    assert len(tt) <= 400 and 9.0 in yy and -9.0 in yy and np.isnan(yy).any()
    short = plots.envelope(t[:300], y[:300], 400)
    assert np.array_equal(short[0], t[:300])


def test_input_limits_are_robust_and_the_spike_is_marked(log):
    fig = plots.plot_inputs(log)
    ax = fig.axes[1]
    lo, hi = ax.get_ylim()
    assert hi < 0.1 and lo > -0.1                                  # not squashed by the 5 N m spike
    labels = ax.get_legend_handles_labels()[1]
    assert any(s.startswith("clipped") and "5 N m at t = 0.00 s" in s for s in labels), labels


def test_3d_figure_draws_the_tether_and_time_marks(log):
    fig = plots.plot_trajectory3d(log)
    world = fig.axes[0]
    k = plots.tether_instants(log[:, 0])
    assert 3 <= len(k) <= plots.TETHER_INSTANTS
    tethers = [ln for ln in world.get_lines() if len(ln.get_data_3d()[0]) == 2]
    assert len(tethers) == len(k)
    x, y, z = tethers[-1].get_data_3d()
    i = k[-1]
    np.testing.assert_allclose([x[0], y[0], z[0]], log[i, [col("pcx"), col("pcy"), col("pcz")]])
    np.testing.assert_allclose([x[1], y[1], z[1]], log[i, [col("px"), col("py"), col("pz")]])
    marks = [tx.get_text().strip() for tx in world.texts]
    assert f"{log[i, 0]:.0f} s" in marks and len(marks) == len(k)


def test_make_plots_writes_the_files(tmp_path, log):
    paths = plots.make_plots(log, tmp_path)
    assert [p.name for p in paths] == list(plots.PLOT_FILES)
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in paths)


def test_plots_leave_no_global_style_behind(log):
    import matplotlib

    before = dict(matplotlib.rcParams)
    plots.plot_outputs(log)
    assert dict(matplotlib.rcParams) == before


def fake_campaign(n=24):
    from types import SimpleNamespace

    from tethered_sim.campaign.columns import METRIC_COLUMNS

    rng = np.random.default_rng(0)
    rows = []
    for i in range(n):
        row = {m: float(rng.uniform(0.01, 1.0)) for m in METRIC_COLUMNS}
        row.update(status="ok" if i % 6 else "stopped: slack link at t = 0.1 s", index=i,
                   **{"truth.m_R_scale": float(rng.uniform(0.99, 1.01)), "observer.epsilon": [0.05, 0.1][i % 2]})
        rows.append(row)
    varies = [SimpleNamespace(label="truth.m_R_scale"), SimpleNamespace(label="observer.epsilon")]
    return SimpleNamespace(rows=rows, finished=n, runs=n, spec=SimpleNamespace(varies=varies))


@pytest.mark.parametrize("which", ["histogram_figure", "scatter_figure"])
def test_sweep_figures_label_units_and_keep_the_title_clear(which):
    from tethered_sim.campaign import plots as sweep_plots

    fig = getattr(sweep_plots, which)(fake_campaign())
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    title = fig._suptitle.get_window_extent(renderer)
    panels = [ax for ax in fig.axes if ax.get_visible()]
    top = max(ax.get_tightbbox(renderer).y1 for ax in panels)
    assert title.y0 >= top, (title, top)                       # the title overlaps no panel
    for ax in panels:
        assert ax.get_ylabel() and ax.get_xlabel()
        assert ax.xaxis.label.get_fontsize() >= 8 and min(t.get_fontsize() for t in ax.get_yticklabels()) >= 7
    units = [ax.get_ylabel() if which == "scatter_figure" else ax.get_xlabel() for ax in panels]
    assert any(u.endswith("[m]") for u in units) and any(u.endswith("[rad]") for u in units)


# --- the cost of plotting: ticks only in view, figures shared among processes ------------------------

@pytest.mark.parametrize("scale, lim, base, edges", [
    ("linear", (0.37, 3.31), lambda: plots.MaxNLocator(4), False),
    ("linear", (0.0, 4.0), lambda: plots.MaxNLocator(4), True),        # ticks exactly on both limits
    ("linear", (1e-12, 4.0 - 1e-12), lambda: plots.MaxNLocator(4), True),  # a hair (in tolerance) outside
    ("log", (3e-13, 0.2), lambda: plots.LogLocator(numticks=4), False),
    ("log", (1e-12, 1.0), lambda: plots.LogLocator(numticks=4), True),    # decades exactly on both limits
])
def test_in_view_locator_keeps_exactly_the_ticks_matplotlib_draws(scale, lim, base, edges):
    from matplotlib.figure import Figure

    def drawn(locator):
        fig = Figure()
        ax = fig.subplots()
        ax.set_yscale(scale)
        ax.set_ylim(*lim)
        ax.yaxis.set_major_locator(locator)
        return ax.yaxis.get_majorticklocs(), [t.get_loc() for t in ax.yaxis._update_ticks()
                                              if t in ax.yaxis.majorTicks]

    all_locs, drawn_base = drawn(base())
    kept, drawn_kept = drawn(plots.InView(base()))
    np.testing.assert_array_equal(kept, drawn_base)      # exactly the ticks matplotlib draws ...
    np.testing.assert_array_equal(drawn_kept, drawn_base)
    if edges:                                            # ... the limits included
        np.testing.assert_allclose([kept[0], kept[-1]], [round(lim[0]), round(lim[1])] if scale == "linear"
                                   else lim, atol=1e-30)
    else:
        assert len(all_locs) > len(kept)                 # the base locator returned ticks out of view


def test_share_covers_every_figure_once_and_balances():
    for workers in (1, 2, 3, 4, 9):
        groups = plots.share(plots.PLOT_FILES, workers)
        assert len(groups) == min(workers, len(plots.PLOT_FILES))
        assert sorted(n for g in groups for n in g) == sorted(plots.PLOT_FILES)
    a, b = (plots._share_cost(g) for g in plots.share(plots.PLOT_FILES, 2))
    assert a >= b and b / a > 0.85                       # the heaviest share stays in the calling process


def test_worker_processes_write_the_same_files(tmp_path, log):
    one, two = tmp_path / "one", tmp_path / "two"
    one.mkdir(), two.mkdir()
    pid = __import__("os").getpid()
    seen = []
    render = plots._render

    def spy(log_, out, names):                             # which process draws which figure
        seen.append((__import__("os").getpid() == pid, tuple(names)))
        render(log_, out, names)

    plots.make_plots(log, one, workers=1)
    import unittest.mock
    with unittest.mock.patch.object(plots, "_render", spy):
        plots.make_plots(log, two, workers=2)
    assert seen == [(True, tuple(plots.share(plots.PLOT_FILES, 2)[0]))]  # the other share ran elsewhere
    for name in plots.PLOT_FILES:
        assert (one / name).read_bytes() == (two / name).read_bytes(), name


@pytest.mark.parametrize("first, then", [("plot_outputs", "plot_estimates"), ("plot_estimates", "plot_outputs"),
                                         ("plot_outputs", "plot_inputs"), ("plot_inputs", "plot_estimates")])
def test_a_reused_figure_gives_the_same_png_as_a_new_one(tmp_path, log, first, then):
    old = getattr(plots, first)(log)
    plots.save(old, tmp_path / "first.png")
    plots.save(getattr(plots, then)(log, reuse=old), tmp_path / "reused.png")
    plots.save(getattr(plots, then)(log), tmp_path / "new.png")
    assert (tmp_path / "reused.png").read_bytes() == (tmp_path / "new.png").read_bytes()


def test_an_error_in_a_worker_is_raised_in_the_caller(tmp_path, log, monkeypatch):
    import gc
    import os

    worker_share = plots.share(plots.PLOT_FILES, 2)[1]
    name = plots._DRAW[worker_share[-1]]

    def broken(log_, reuse=None):
        raise ValueError(f"cannot draw in process {os.getpid()}")

    monkeypatch.setattr(plots, name, broken)
    forked, fork = [], os.fork

    def recording_fork():
        pid = fork()
        if pid:
            forked.append(pid)
        return pid

    monkeypatch.setattr(os, "fork", recording_fork)
    with pytest.raises(ValueError, match="cannot draw in process") as caught:
        plots.make_plots(log, tmp_path, workers=2)
    assert str(os.getpid()) not in str(caught.value)                  # it came from the worker
    assert any("plot worker" in n for n in getattr(caught.value, "__notes__", []))
    assert gc.isenabled()
    assert len(forked) == 1
    with pytest.raises(ChildProcessError):                            # the worker was waited for (reaped)
        os.waitpid(forked[0], os.WNOHANG)


def test_no_worker_processes_beside_other_threads():
    import threading

    stop = threading.Event()
    thread = threading.Thread(target=stop.wait)
    thread.start()
    try:
        assert plots.plot_workers() == 1
    finally:
        stop.set()
        thread.join()
