"""Closed loop on the paper's task: exact tracking, observer convergence, sampled mode, determinism."""
import numpy as np
import pytest
from scipy.linalg import expm

from tethered_sim.native import evaluate
from tethered_sim.config import load_config
from tethered_sim.physics.control import poly_gains
from tethered_sim.sim.log import col
from tethered_sim.sim import prepare, run_simulation
from tests.reference import companion

OUTPUTS = ("l", "phi", "delta", "f_L", "psi")


def initial_output_errors(p):
    """(xi, xi_dot, ...) of every chain at t = 0 from the initial truth and compensator state."""
    x0, c0, e0 = p.x0, p.c0, p.E_int[0]
    q, q_dot, R = evaluate("relative", x0, e0[33:36], e0[36:39], e0[42:51], e0[51:54],
                           p.cfg["vehicle"]["link_offset"])
    x_bar = np.concatenate([q, q_dot, R, x0[10:13], c0[0:4]])
    _, _, y, y_dot, q3 = evaluate("decoupling", x_bar, e0[0:33], p.nominal.vector())
    (Y,) = evaluate("model", x_bar, e0[0:33], p.nominal.vector())
    yd = e0[54:75]
    ydq, ydf = yd[:15].reshape(3, 5), yd[15:].reshape(2, 3)
    e_q = [ydq[i, :4] - [y[i], y_dot[i], Y[i], q3[i]] for i in range(3)]
    e_f = [ydf[j, :2] - [y[3 + j], y_dot[3 + j]] for j in range(2)]
    return e_q + e_f


@pytest.fixture(scope="module")
def exact_run():
    cfg = load_config(sets=["sim.feedback=state", "sim.mode=continuous", "sim.duration=16",
                            "sim.log_every=100", "platform.kind=road",
                            "initial.q_error=[0.1, 0.0872664626, 0.0872664626]"])
    p = prepare(cfg)
    return p, run_simulation(cfg)


def test_exact_tracking_matches_linear_error_dynamics(exact_run):
    """State feedback, exact model, moving road platform: y_d - y solves the error ODE of the poles."""
    p, r = exact_run
    assert r.status == "ok"
    e0 = initial_output_errors(p)
    assert abs(e0[0][0]) == pytest.approx(0.1) and abs(e0[1][0]) == pytest.approx(np.radians(5))
    A4, A2 = companion(poly_gains([-1, -2, -3, -4])), companion(poly_gains([-1, -2]))
    t = r.log[:, col("t")]
    worst = 0.0
    for i, name in enumerate(OUTPUTS):
        err = r.log[:, col(name + "_d")] - r.log[:, col(name)]
        A = A4 if i < 3 else A2
        pred = np.array([(expm(A * tk) @ e0[i])[0] for tk in t])
        worst = max(worst, np.max(np.abs(err - pred)))
    assert worst < 1e-8, f"largest deviation from the linear error dynamics: {worst:.3g}"
    late = t >= 15.0
    for name in OUTPUTS:
        err = r.log[late, col(name + "_d")] - r.log[late, col(name)]
        assert np.max(np.abs(err)) <= 1e-6, name


@pytest.fixture(scope="module")
def paper_runs():
    base = ["sim.log_every=10"]
    return {mode: run_simulation(load_config(sets=base + [f"sim.mode={mode}"]))
            for mode in ("continuous", "sampled")}


def test_observer_converges_within_one_second(paper_runs):
    r = paper_runs["continuous"]
    assert r.status == "ok"
    conv = r.metrics["observer_convergence_time"]
    assert conv is not None and conv <= 1.0
    # and the estimate really started wrong
    assert abs(r.log[0, col("l_hat")] - r.log[0, col("l")]) == pytest.approx(0.05)


def test_sampled_mode_at_1kHz_stays_close_to_continuous(paper_runs):
    a, b = paper_runs["continuous"].log, paper_runs["sampled"].log
    assert paper_runs["sampled"].status == "ok" and a.shape == b.shape
    worst = max(np.max(np.abs(a[:, col(n)] - b[:, col(n)])) for n in OUTPUTS)
    assert worst <= 1e-3
    assert worst > 0        # the two modes are really different computations


def test_slack_link_stops_the_run_with_its_time():
    """A 20 Hz sampled loop is too slow for the high-gain observer: the link goes slack near t = 8 s."""
    sets = ["sim.mode=sampled", "sim.control_rate=20", "sim.duration=9", "sim.log_every=1"]
    r = run_simulation(load_config(sets=sets))
    assert r.status.startswith("slack link (f_L = -") and " at t = " in r.status
    assert 5.0 < r.stopped_at < 9.0
    assert np.isfinite(r.log).all() and r.log[-1, col("t")] <= r.stopped_at
    assert r.log[:, col("f_L")].min() > 0
    r2 = run_simulation(load_config(sets=sets + ["sim.on_slack=continue"]))
    assert r2.stopped_at > r.stopped_at             # went on past the slack instant ...
    assert r2.log[:, col("f_L")].min() < 0          # ... recording the negative f_L


def test_non_finite_value_stops_the_run_with_its_time():
    """A NaN sensor sample (a broken accelerometer at t = 0.5 s) stops the run: no NaN is logged."""
    cfg = load_config(sets=["sim.duration=2", "sim.log_every=1"])
    p = prepare(cfg)
    p.errors = p.errors.copy()                      # prepared arrays are read-only (shared between runs)
    p.errors[500, 3] = np.nan
    from tethered_sim.sim import loop
    trace = loop(p)
    assert trace.stop_code & 8 and trace.stop_step == 500
    assert list(trace.steps) == list(range(501))                  # sim.log_every = 1: up to the stop step
    assert np.isfinite(trace.logs[:500]).all() and not np.isfinite(trace.logs[500]).all()


def test_platform_measurement_errors_reach_only_the_controller():
    sets = ["sim.duration=1", "sensors.platform.velocity_noise_std=0.05",
            "sensors.platform.attitude_noise_std=0.01", "sensors.platform.rate=100"]
    noisy, clean = prepare(load_config(sets=sets)), prepare(load_config(sets=["sim.duration=1"]))
    np.testing.assert_array_equal(noisy.E_int[:, 33:], clean.E_int[:, 33:])        # truth's platform exact
    dv = noisy.E_int[:, 9:12] - clean.E_int[:, 9:12]
    assert 0.02 < dv.std() < 0.08
    assert np.all(dv[:10] == dv[0])                                                 # held at 100 Hz
    R = noisy.E_int[:, 0:9].reshape(-1, 3, 3)
    np.testing.assert_allclose(R @ R.transpose(0, 2, 1), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)
    again = prepare(load_config(sets=sets))
    np.testing.assert_array_equal(again.E_half, noisy.E_half)                       # seeded


def test_cached_set_up_gives_the_cold_result(monkeypatch):
    """Runs of the same motion and plan share the plan check (sweeps); a cold run gives the same log."""
    from tethered_sim import sim
    from tethered_sim.sim import prepared
    checks = []
    real = prepared.check_plan_blocks
    monkeypatch.setattr(prepared, "check_plan_blocks", lambda *a: checks.append(1) or real(*a))
    cfg = load_config(sets=["sim.duration=1.0", "sim.log_every=1", "sensors.gyroscope.noise_std=0.001"])
    sim.clear_caches()
    cold = run_simulation(cfg)
    warm = run_simulation(cfg)
    assert len(checks) == 1                                # the second run used the passed check
    other = run_simulation(load_config(sets=["sim.duration=1.0", "sim.log_every=1",
                                             "sensors.gyroscope.noise_std=0.001", "sim.seed=1"]))
    assert len(checks) == 1                                # the seed is not part of the plan
    assert np.array_equal(cold.log, warm.log) and not np.array_equal(cold.log, other.log)
    sim.clear_caches()
    run_simulation(cfg)
    assert len(checks) == 2