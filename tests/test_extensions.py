"""Extensions beyond the paper (issue 13): the estimators against plain-numpy references, their error dynamics
and noise figures, the kinematics they use against finite differences, the extended step off = the paper's,
and each extension removing the effect it targets in the diagnostic that isolates it."""
import numpy as np
import pytest

from tethered_sim import layout as L
from tethered_sim.config import load_config
from tethered_sim.native import evaluate
from tethered_sim.physics.rotations import J_q, link_direction
from tethered_sim.sim import run_simulation
from tethered_sim.sim import extensions as sim_ext
from tethered_sim.world.platform import make_platform
from tests.reference import random_rotation

E_Z = np.array([0.0, 0.0, 1.0])
RNG = np.random.default_rng(13)


# ---- plain-numpy references ------------------------------------------------------------------------

def winch_ref(z, w_2, tau, J, om):
    e = w_2 - z[0]
    return np.array([z[1] + 3 * om * e, (tau + z[2]) / J + 3 * om**2 * e, J * om**3 * e])


def torque_ref(w_hat, tau_d, gyro, tau_R, J, om):
    e = gyro - w_hat
    return (-np.cross(gyro, J * gyro) + tau_R + tau_d) / J + 2 * om * e, J * om**2 * e


def chain_ref(y, x, om):
    e = y - x[0]
    return np.array([x[1] + 3 * om * e, x[2] + 3 * om**2 * e, om**3 * e])


def chain_ref_n(y, x, om):
    """Chain observer of order n = len(x) with error polynomial (s + om)^n, written out from its coefficients."""
    n = len(x)
    coef = np.poly([-om] * n)[1:]                 # s^n + c_1 s^(n-1) + ... + c_n = (s + om)^n
    e = y - x[0]
    return np.array([(x[i + 1] if i + 1 < n else 0.0) + coef[i] * e for i in range(n)])


V_BLOCKS = ("v_C_dot", "v_C_ddot", "v_C_dddot", "v_C_d4")               # the one-beyond chains' states
W_BLOCKS = ("w_C", "w_C_dot", "w_C_ddot", "w_C_dddot", "w_C_d4")


def test_winch_observer_matches_numpy():
    for _ in range(50):
        args = [RNG.normal(0, 2, 3), RNG.uniform(0.5, 5), RNG.uniform(-5, 1), RNG.uniform(1, 6), RNG.uniform(5, 60)]
        (got,) = evaluate("winch_observer", *[np.atleast_1d(a) for a in args])
        np.testing.assert_allclose(got, winch_ref(*args), rtol=1e-13, atol=1e-12)


def test_torque_observer_matches_numpy():
    for _ in range(50):
        args = [RNG.normal(0, 1, 3), RNG.normal(0, 0.1, 3), RNG.normal(0, 1, 3), RNG.normal(0, 1, 3),
                RNG.uniform(0.1, 0.4, 3), RNG.uniform(5, 60)]
        got = evaluate("torque_observer", *args)
        for g, r in zip(got, torque_ref(*args)):
            np.testing.assert_allclose(g, r, rtol=1e-13, atol=1e-12)


def test_mass_from_tension_recovers_the_mass_of_a_consistent_force_balance():
    """w_5 = (f_R e_z - f_L s_1)/m: m* = m whenever the thrust along the link exceeds the tension (f_R s_1z > f_L)."""
    for _ in range(200):
        m, f_R, f_L = RNG.uniform(0.5, 3), RNG.uniform(5, 40), RNG.uniform(0.2, 5)
        s1 = RNG.normal(0, 1, 3)
        s1[2] = abs(s1[2]) + 0.3
        s1 /= np.linalg.norm(s1)
        w5 = (f_R * E_Z - f_L * s1) / m
        if f_R * s1[2] <= f_L:                   # the larger root would be the physical one
            continue
        (got,) = evaluate("mass_from_tension", [f_R], w5, [f_L], [1.0])
        assert got[0] == pytest.approx(m, rel=1e-10)
        assert np.linalg.norm(f_R * E_Z - got[0] * w5) == pytest.approx(f_L, rel=1e-10)


def test_mass_from_tension_at_hover_and_below_the_minimum_tension():
    (m,) = evaluate("mass_from_tension", [10.31], [0, 0, 9.81], [0.5], [7.0])
    assert m[0] == pytest.approx((10.31 - 0.5) / 9.81, rel=1e-14)
    (m,) = evaluate("mass_from_tension", [10.31], [0, 0, 9.81], [0.0], [7.0])     # no tension: the fallback
    assert m[0] == 7.0


def test_platform_observer_matches_numpy():
    Zl = L.layout("z_platform")
    for chains in (0, 1):
        for _ in range(50):
            z = RNG.normal(0, 1, Zl.size)
            acc, gyro, v, w = RNG.normal(0, 3, 3), RNG.normal(0, 0.3, 3), RNG.normal(0, 2, 3), RNG.normal(0, 0.3, 3)
            R = random_rotation(RNG)
            om, g = RNG.uniform(5, 60), 9.81
            got, sig = evaluate("platform_observer", z, acc, gyro, R.ravel(), v, w, [g], [om], [chains])
            a = acc - g * R.T @ E_Z - np.cross(w, v)
            np.testing.assert_allclose(sig, a, rtol=1e-13, atol=1e-13)
            Z = Zl.split(z)
            ref = np.zeros(Zl.size)
            out = Zl.split(ref)
            for k in range(3):
                if chains:          # 4 states on v_C_dot, 5 on omega_C
                    ya = chain_ref_n(a[k], [Z[b][k] for b in V_BLOCKS], om)
                    yw = chain_ref_n(gyro[k], [Z[b][k] for b in W_BLOCKS], om)
                    va, vw = V_BLOCKS, W_BLOCKS
                else:               # third-order chains; the states the one-beyond chains add stay (rate 0)
                    ya = chain_ref(a[k], [Z["v_C_dot"][k], Z["v_C_ddot"][k], Z["v_C_dddot"][k]], om)
                    yw = chain_ref(gyro[k], [Z["w_C"][k], Z["w_C_dot"][k], Z["w_C_ddot"][k]], om)
                    va, vw = V_BLOCKS[:3], W_BLOCKS[:3]
                for b, v_ in zip(va, ya):
                    out[b][k] = v_
                for b, v_ in zip(vw, yw):
                    out[b][k] = v_
            np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-10 if chains else 1e-12)


def test_cartesian_integral_is_the_position_error_and_J_q_inverse():
    for _ in range(50):
        q = np.array([RNG.uniform(0.5, 5), RNG.uniform(0.3, 2.8), RNG.uniform(-1, 1)])
        q_d = q + RNG.normal(0, 0.1, 3)
        s = RNG.normal(0, 1, 3)
        e, s_q = evaluate("cartesian_integral", q, q_d, s)
        np.testing.assert_allclose(e, q_d[0] * link_direction(q_d[1], q_d[2]) - q[0] * link_direction(q[1], q[2]),
                                   rtol=1e-12, atol=1e-13)
        np.testing.assert_allclose(s_q, np.linalg.solve(J_q(*q), s), rtol=1e-10, atol=1e-12)


# ---- error dynamics and noise ----------------------------------------------------------------------

def _jacobian(f, x, h=1e-6):
    return np.column_stack([(f(x + h * e) - f(x - h * e)) / (2 * h) for e in np.eye(len(x))])


def test_observer_error_dynamics_have_the_stated_poles():
    """Linear error dynamics (finite-difference Jacobian of the generated rates): triple pole at -w for the
    winch observer and each platform chain, double pole at -w per axis for the torque observer."""
    om, J = 30.0, 3.75
    A = _jacobian(lambda z: evaluate("winch_observer", z, [0.0], [0.0], [J], [om])[0], np.zeros(3))
    np.testing.assert_allclose(np.poly(A), np.poly([-om] * 3), rtol=1e-6)
    Jr = np.array([0.25, 0.3, 0.35])
    f = lambda y: np.concatenate(evaluate("torque_observer", y[:3], y[3:], np.zeros(3), np.zeros(3), Jr, [om]))
    np.testing.assert_allclose(np.poly(_jacobian(f, np.zeros(6))), np.poly([-om] * 6), rtol=1e-6)
    Zl = L.layout("z_platform")
    for chains, blocks in ((0, (V_BLOCKS[:3], W_BLOCKS[:3])), (1, (V_BLOCKS, W_BLOCKS))):
        g = lambda z: evaluate("platform_observer", z, np.zeros(3), np.zeros(3), np.eye(3).ravel(), np.zeros(3),
                               np.zeros(3), [0.0], [om], [chains])[0]
        A = _jacobian(g, np.zeros(Zl.size))
        used = set()
        for chain in blocks:            # each axis of each chain: (s + om)^n, n its number of states
            for k in range(3):
                idx = [Zl[b].start + k for b in chain]
                used |= set(idx)
                np.testing.assert_allclose(np.poly(A[np.ix_(idx, idx)]), np.poly([-om] * len(idx)), rtol=1e-6)
        # the chains are decoupled, and the states a chain does not have do not move
        for i in range(Zl.size):
            for j in range(Zl.size):
                same = any(i in c and j in c for c in ([Zl[b].start + k for b in ch] for ch in blocks for k in range(3)))
                if not same:
                    assert A[i, j] == 0.0, (chains, i, j)
        assert len(used) == (18 if chains == 0 else 27)


def _chain_gain(n, k, om, s):
    """H_nk(s): the chain observer's estimate of y^(k) over y^(k) (order n, error (s + om)^n), from its linear error
    dynamics: x_(k+1) = y^(k) - (s^(k+1) ... ) e  =>  H_nk = sum_{j > k} C(n, j) om^j s^(n - j) / (s + om)^n."""
    from math import comb

    return sum(comb(n, j) * om**j * s**(n - j) for j in range(k + 1, n + 1)) / (s + om)**n


@pytest.mark.parametrize("chains", [0, 1])
def test_platform_observer_on_an_analytic_motion_has_the_error_of_its_linear_error_dynamics(chains):
    """Cosine v_C_dot and omega_C (three frequencies, phases per axis; R_C = I, v_C = 0, g = 0, so the accel
    signal is the specific force): the generated observer, integrated by RK4 (signals exact at the stages), converges
    to the steady state its error dynamics predict, estimate of y^(k) = Re(H_nk(j W) (j W)^k A e^(j (W t + p))),
    for every state of both chains (the third-order chains: n = 3; the one-beyond chains: n = 4 on v_C_dot, 5 on
    omega_C). The predicted errors of the top two states of each chain are 1e-3 .. 0.3 of their derivatives, far
    above the 1e-5 the estimates match them to."""
    om, dt, T = 30.0, 1e-3, 2.0
    Zl = L.layout("z_platform")
    W = np.array([1.0, 2.1, 3.3])
    A_v, p_v = np.array([0.03, 0.02, 0.05]), np.array([0.3, 1.1, -0.7])
    A_w, p_w = np.array([0.05, 0.1, 0.08]), np.array([-0.4, 0.2, 0.9])
    sig = lambda t, A, p: A * np.cos(W * t + p)

    def rate(z, t):
        return evaluate("platform_observer", z, sig(t, A_v, p_v), sig(t, A_w, p_w), np.eye(3).ravel(), np.zeros(3),
                        np.zeros(3), [0.0], [om], [float(chains)])[0]

    z = np.zeros(Zl.size)
    z[Zl["v_C_dot"]], z[Zl["w_C"]] = sig(0.0, A_v, p_v), sig(0.0, A_w, p_w)
    n_steps = int(round(T / dt))
    for i in range(n_steps):
        t = i * dt
        k1 = rate(z, t)
        k2 = rate(z + dt / 2 * k1, t + dt / 2)
        k3 = rate(z + dt / 2 * k2, t + dt / 2)
        k4 = rate(z + dt * k3, t + dt)
        z = z + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    Z, t = Zl.split(z), n_steps * dt
    jw = 1j * W
    n_v, n_w = (4, 5) if chains else (3, 3)
    for blocks, n, A, p in ((V_BLOCKS, n_v, A_v, p_v), (W_BLOCKS, n_w, A_w, p_w)):
        for k, b in enumerate(blocks):
            exact = np.real(jw**k * A * np.exp(1j * (W * t + p)))
            if k >= n:                         # a state this chain does not have: it stays at its initial 0
                assert np.all(Z[b] == 0.0), b
                continue
            predicted = np.real(_chain_gain(n, k, om, jw) * jw**k * A * np.exp(1j * (W * t + p)))
            atol = 1e-5 * np.abs(jw**k * A).max()    # RK4 at om dt = 0.03: ~(om dt)^4 times the chain's gains
            if k >= n - 2:                     # the chain's top two states: an error far above the tolerance
                assert np.abs(predicted - exact).max() > 100 * atol, b
            np.testing.assert_allclose(Z[b], predicted, rtol=0, atol=atol, err_msg=b)


def _discrete_noise_std(rate, n_state, sigma, T, steps=400_000, seed=0):
    """Std of the last state of a linear observer x' = A x + b n driven by white noise n (std sigma, held T)."""
    from scipy.linalg import expm

    A, b = rate
    Ad = expm(A * T)
    bd = np.linalg.solve(A, (Ad - np.eye(n_state)) @ b)
    rng = np.random.default_rng(seed)
    x, out = np.zeros(n_state), np.empty(steps)
    for k, n in enumerate(sigma * rng.standard_normal(steps)):
        x = Ad @ x + bd * n
        out[k] = x[-1]
    return out[steps // 10:].std()


@pytest.mark.slow
def test_noise_figures_of_the_parameter_rule():
    """The std formulas behind the 30 rad/s rule (derivation/extensions.py), against a discrete simulation with
    case d's noise: winch observer 0.018 N from the encoder, torque observer 4.5e-4 N m from the gyroscope."""
    om, T = 30.0, 1e-3
    J = 0.15 / 0.2**2
    A = np.array([[-3 * om, 1, 0], [-3 * om**2, 0, 1 / J], [-J * om**3, 0, 0]])
    std = _discrete_noise_std((A, np.array([3 * om, 3 * om**2, J * om**3])), 3, 7e-5, T)
    formula = 7e-5 * J * np.sqrt(3 * T / 16) * om**2.5
    assert formula == pytest.approx(0.0177, abs=5e-4) and std == pytest.approx(formula, rel=0.1)
    Jr = 0.25
    A = np.array([[-2 * om, 1 / Jr], [-Jr * om**2, 0]])
    std = _discrete_noise_std((A, np.array([2 * om, Jr * om**2])), 2, 7e-4, T)
    formula = 7e-4 * Jr * np.sqrt(T / 4) * om**1.5
    assert formula == pytest.approx(4.5e-4, rel=0.02) and std == pytest.approx(formula, rel=0.1)


# ---- kinematics: symbolic vs finite differences -----------------------------------------------------

def test_platform_kinematics_symbolic_identity():
    from derivation.extensions import derive_platform_kinematics

    k = derive_platform_kinematics()          # raises if the derivative differs from the IMU form
    assert k.v_C_dot.shape == (3, 1)


def test_v_C_dot_from_the_imu_against_finite_differences_of_v_C():
    """The road platform: f_C - g R_C^T e_z - w_C x v_C from its exact specific force equals the finite
    difference of its v_C and the exact v_C_dot of its jets."""
    P = make_platform({"kind": "road"})
    t, h, g = np.linspace(1.0, 40.0, 25), 1e-3, 9.81
    s = P.sample(t)
    f_C = np.einsum("nji,nj->ni", s.R, s.p_ddot + g * E_Z)
    imu = np.array([evaluate("platform_observer", np.zeros(L.layout("z_platform").size), f_C[k], s.w[k, 0],
                             s.R[k].ravel(), s.v[k, 0], s.w[k, 0], [g], [30.0], [0.0])[1] for k in range(len(t))])
    v = lambda tt: P.sample(tt).v[:, 0]
    fd = (-v(t + 2 * h) + 8 * v(t + h) - 8 * v(t - h) + v(t - 2 * h)) / (12 * h)
    np.testing.assert_allclose(imu, s.v[:, 1], atol=1e-12)
    np.testing.assert_allclose(imu, fd, atol=1e-8)


# ---- the extended step and the configuration ---------------------------------------------------------

def test_switches_off_by_default_and_the_paper_step_runs():
    from tethered_sim.sim import step_name

    cfg = load_config()
    assert not sim_ext.enabled(cfg)
    for case in "abcdef":
        assert step_name(load_config(case=case)) in ("continuous", "sampled", "sampled_baseline")
    assert step_name(load_config(sets=["controller.torque_observer=true"])) == "continuous_ext"
    assert step_name(load_config(sets=["controller.kind='faithful_baseline'"])) == "continuous_faithful"


def test_extensions_need_the_papers_law():
    from tethered_sim.errors import ConfigError

    for key in ("mass_estimate", "cartesian_integral", "torque_observer", "platform_imu"):
        with pytest.raises(ConfigError, match=f"controller.{key}: the extensions apply"):
            load_config(sets=["controller.kind='baseline'", f"controller.{key}=true"])
    with pytest.raises(ConfigError, match="observer.tension_source"):
        load_config(sets=["observer.tension_source='strain'"])


def test_extended_layouts_are_the_papers_with_blocks_appended():
    for ext, base in (("c_ext", "c"), ("meas_ext", "meas"), ("noise_ext", "noise"), ("par_ext", "par"),
                      ("log_ext", "log")):
        e, b = L.layout(ext), L.layout(base)
        assert e.blocks[:len(b.blocks)] == b.blocks and e.size > b.size, ext
    assert L.layout("flags_ext").size == 1 + L.layout("meas_ext").size


@pytest.mark.parametrize("case, sets", [("a", ["sim.duration=2.0"]), ("a", ["sim.duration=2.0", "sim.mode='sampled'"]),
                                        ("d", ["sim.duration=2.0"]), ("e", ["sim.duration=1.0"])])
def test_extended_step_with_every_switch_off_is_the_papers_bit_for_bit(case, sets, monkeypatch):
    cfg = load_config(case=case, sets=sets)
    paper = run_simulation(cfg)
    monkeypatch.setattr(sim_ext, "enabled", lambda c: True)     # the extended step, every switch off
    from tethered_sim.sim import step_name
    assert step_name(cfg).endswith("_ext")
    ext = run_simulation(cfg)
    assert ext.extension is not None and paper.extension is None
    assert np.array_equal(paper.log, ext.log)


def test_extra_sensors_hold_their_samples_and_keep_the_other_streams():
    from tethered_sim.world import sensors

    cfg = load_config(sets=["sensors.load_cell.noise_std=0.01", "sensors.load_cell.rate=80.0",
                            "sensors.platform_imu.accel_noise_std=0.03", "sensors.platform_imu.gyro_bias=[0.1, 0.0, 0.0]"])
    err, fresh = sensors.extra_perturbations(cfg["sensors"], 1000, 1e-3, 3)
    assert err.shape == fresh.shape == (1000, 7)
    assert fresh[:, 0].sum() == 80 and fresh[:, 1:].all()
    assert len(np.unique(err[:, 0])) == 80 and np.all(err[:, 4:7] == [0.1, 0.0, 0.0])
    assert err[:, 0].std() == pytest.approx(0.01, rel=0.3)
    d = load_config(case="d")["sensors"]
    base, _ = sensors.perturbations(d, 1000, 1e-3, 3)
    again, _ = sensors.perturbations({**d, "load_cell": cfg["sensors"]["load_cell"],
                                      "platform_imu": cfg["sensors"]["platform_imu"]}, 1000, 1e-3, 3)
    assert base.any() and np.array_equal(base, again)


# ---- each extension removes the effect it targets (the diagnostics; slow) -------------------

def _run(case, sets):
    from tethered_sim.paper.measures import run_figures

    cfg = load_config(case=case, sets=sets)
    r = run_simulation(cfg)
    return r, run_figures({"log": r.log, "status": r.status, "config": cfg}, cfg["metrics"]["settle_time"])


@pytest.mark.slow
def test_mass_estimate_removes_the_tension_bias_of_a_mass_error():
    """Case b with state feedback: the law's model tension is biased by J_W_bar/(m + J_W_bar) g dm = 0.39 N; with
    the mass estimate from a load cell the bias goes and the estimate converges to the true mass; from the winch
    observer it converges to the mass the radius-scaled tension implies."""
    _, off = _run("b", ["sim.feedback='state'"])
    r, on = _run("b", ["sim.feedback='state'", "controller.mass_estimate=true", "observer.tension_source='load_cell'"])
    assert off["tension_max"] > 0.35 and on["tension_max"] < 0.1
    assert r.extension["m_hat"][-1, 0] == pytest.approx(r.params["m_R"], rel=1e-3)
    r, winch = _run("b", ["sim.feedback='state'", "controller.mass_estimate=true"])
    assert winch["tension_max"] < off["tension_max"] / 1.5
    assert abs(r.extension["m_hat"][-1, 0] - r.params["m_R"]) < 0.01


@pytest.mark.slow
def test_torque_observer_removes_the_offset_error():
    _, off = _run("e", ["sim.feedback='state'"])
    r, on = _run("e", ["sim.feedback='state'", "controller.torque_observer=true"])
    assert off["position_max"] > 0.1 and on["position_max"] < off["position_max"] / 10
    assert on["tension_max"] < off["tension_max"] / 10
    assert np.linalg.norm(r.extension["tau_d"][-1]) > 0


@pytest.mark.slow
def test_platform_imu_closes_most_of_the_bumpy_road_gap():
    """Case c: straight flat road 3e-4 m, bumpy road 0.26 m with the derivatives zeroed; the IMU observer removes
    most of the gap, and on the flat road (no platform accelerations) it changes nothing measurable."""
    _, bumpy = _run("c", [])
    _, bumpy_imu = _run("c", ["controller.platform_imu=true"])
    flat_road = ["platform.road.bump_amplitude=0.0", "platform.road.roll_amplitude=0.0",
                 "platform.road.turn_amplitude=0.0", "platform.road.slope_amplitude=0.0"]
    _, flat = _run("c", flat_road)
    _, flat_imu = _run("c", flat_road + ["controller.platform_imu=true"])
    assert bumpy_imu["position_max"] < bumpy["position_max"] / 4
    assert flat_imu["position_max"] == pytest.approx(flat["position_max"], rel=1e-3, abs=1e-6)
    # the one-beyond chains: the errors of the estimates the law reads drop from first to second order in W/w
    # (W/w = 0.07 for the 2.1 rad/s bumps), and omega_C_dddot is estimated
    beyond = ["controller.platform_imu=true", "observer.platform_observer_chains='one_beyond'"]
    _, bumpy_beyond = _run("c", beyond)
    _, flat_beyond = _run("c", flat_road + beyond)
    assert bumpy_beyond["position_max"] < bumpy_imu["position_max"] / 10
    assert flat_beyond["position_max"] == pytest.approx(flat["position_max"], rel=1e-3, abs=1e-6)


def test_batch_runs_the_variants_one_by_one_with_the_same_results():
    from tethered_sim.sim.batch import has_kernel, run_batch

    cfgs = [load_config(case="e", sets=["sim.duration=0.5", "controller.torque_observer=true"]),
            load_config(case="a", sets=["sim.duration=0.5", "controller.kind='faithful_baseline'",
                                        "controller.faithful_bandwidth=1.0"]),
            load_config(case="a", sets=["sim.duration=0.5"])]
    assert not has_kernel("continuous_ext") and has_kernel("continuous")
    got = dict(run_batch(cfgs))
    for i, cfg in enumerate(cfgs):
        assert np.array_equal(got[i].log, run_simulation(cfg).log)


def test_export_refuses_the_extensions():
    from tethered_sim.errors import ConfigError
    from tethered_sim.export import export_config

    for key in ("mass_estimate", "cartesian_integral", "torque_observer", "platform_imu"):
        with pytest.raises(ConfigError, match=f"controller.{key}: the extensions beyond the paper are not exported"):
            export_config(sets=[f"controller.{key}=true"])
    with pytest.raises(ConfigError, match="controller.kind"):
        export_config(sets=["controller.kind='faithful_baseline'"])
