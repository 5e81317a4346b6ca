"""The generated truth, model, flat map and step sensors against the independent numpy references.

tests/independent.py is written from the conventions (README), not from derivation/; test_generated
compares the C with the SymPy program (one corner of the triangle), these tests compare the C with
the equations (the other corners). Tolerances, and why:

* REL (1e-9): the same equations evaluated in double precision two ways (closed-form elimination in
  the C, a dense linear solve here); rounding is ~1e-14 times the condition number of the 7x7 (truth)
  or 4x4 (model) system, below 1e3 at these points. Any modelling difference is O(1) relative.
* integration (DOP853, rtol = atol = 1e-12 over a fraction of a second): the solver's global error is
  ~1e-11; compared at INTEGRATION_TOL = 1e-8 relative (max-norm over the state, floor 1).
* 5-point finite differences, step h: truncation h^4 f^(5)/30 (h^4 f^(6)/90 for second derivatives),
  rounding ~ eps |f| / h (/ h^2). The stated tolerances are a factor >= 100 above both.
"""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tests import independent as ref
from tests import points
from tethered_sim.native import evaluate
from tethered_sim.physics.flatness import flat_map
from tethered_sim.physics.model import accelerations
from tethered_sim.physics.plant import truth_dynamics

REL = 1e-9
INTEGRATION_TOL = 1e-8


def _rel_err(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1.0))


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _truth_point(rng, o):
    """A truth state with the link taut-ish above the winch, random attitude and rates, inputs, platform."""
    x = np.concatenate([rng.normal(0, 1.5, 3) + [0, 0, 3], rng.normal(0, 1, 3), _unit(rng.normal(size=4)),
                        rng.normal(0, 0.5, 3)])
    u = np.r_[rng.uniform(5, 20), rng.normal(0, 0.1, 3), rng.uniform(-5, 0)]
    P = ref.TruthParams(m=rng.uniform(0.5, 2), J=rng.uniform(0.1, 0.4, 3), J_W_bar=rng.uniform(1, 6), g=9.81,
                        o=np.asarray(o, dtype=float))
    return x, u, rng.normal(0, 1, 3), rng.normal(0, 1, 3), rng.normal(0, 1, 3), P


OFFSETS = [(0, 0, 0), (0, 0, -0.05), (0.04, 0, 0), (0, -0.03, 0), (0.02, -0.03, 0.05)]


# --------------------------------------------------------------------------- the references themselves

def test_reference_helpers_are_consistent():
    """Self-checks of the hand-written partials and rotations (so a reference bug cannot pass silently)."""
    rng = np.random.default_rng(0)
    h = 1e-4
    for _ in range(20):
        phi, delta = rng.uniform(-3, 3), rng.uniform(-1.2, 1.2)
        D = ref.direction_partials(phi, delta)
        d = ref.link_direction
        np.testing.assert_allclose(D["d"], d(phi, delta), atol=1e-15)
        # central differences: error h^2 |d'''| / 6 ~ 2e-9; tolerance 1e-7
        for key, base, step in (("p", "d", (h, 0)), ("t", "d", (0, h)), ("pp", "p", (h, 0)),
                                ("pt", "p", (0, h)), ("tt", "t", (0, h))):
            plus = ref.direction_partials(phi + step[0], delta + step[1])[base]
            minus = ref.direction_partials(phi - step[0], delta - step[1])[base]
            np.testing.assert_allclose(D[key], (plus - minus) / (2 * h), atol=1e-7, err_msg=key)
        np.testing.assert_allclose(ref.link_coordinates(2.5 * d(phi, delta)), [2.5, phi, delta], atol=1e-12)
        axis, angle = _unit(rng.normal(size=3)), rng.uniform(-3, 3)
        R = ref.axis_rotation(axis, angle)
        np.testing.assert_allclose(ref.quat_to_R(np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis]), R, atol=1e-14)
        np.testing.assert_allclose(ref.rotation_log(R), angle * axis, atol=1e-10)
        yaw, pitch = rng.uniform(-3, 3), rng.uniform(-1.4, 1.4)
        Rzyx = ref.axis_rotation([0, 0, 1], yaw) @ ref.axis_rotation([0, 1, 0], pitch) @ ref.axis_rotation(
            [1, 0, 0], rng.uniform(-3, 3))
        assert ref.yaw(Rzyx) == pytest.approx(yaw, abs=1e-12)


# --------------------------------------------------------------------------- truth

@pytest.mark.parametrize("o", OFFSETS)
def test_truth_matches_the_newton_euler_reference(o):
    """x_dot, f_L and the accelerometer of the generated truth = the 7x7 Newton-Euler-winch solve (REL)."""
    rng = np.random.default_rng(1)
    for _ in range(30):
        x, u, pc, pcd, pcdd, P = _truth_point(rng, o)
        x_dot, f_L, acc = truth_dynamics(x, u, pc, pcd, pcdd, P.vector())
        r = ref.truth(x, u, pc, pcd, pcdd, P)
        assert _rel_err(x_dot, r["x_dot"]) < REL
        assert abs(f_L - r["f_L"]) < REL * max(1.0, abs(r["f_L"]))
        assert _rel_err(acc, r["acc"]) < REL


@pytest.mark.parametrize("o", OFFSETS[1:])
def test_offset_torque_at_rest(o):
    """w = 0, tau_R = 0: J w_dot = o x (-f_L R^T u) with u the unit vector winch -> A = p_R + R o.

    Several link directions (vehicle positions around the winch) and attitudes; the truth's own f_L
    is used, and is checked against the reference's. Tolerance REL relative to |f_L| |o|, the size of the
    torque, which is required to be a sizeable fraction of it (so the direction is really tested).
    """
    rng = np.random.default_rng(2)
    o = np.asarray(o, dtype=float)
    J = np.array([0.21, 0.25, 0.33])
    P = ref.TruthParams(m=1.1, J=J, J_W_bar=3.75, g=9.81, o=o)
    directions = [_unit(v) for v in ([1, 0, 1], [0, 1, 1], [-1, -0.5, 2], [0.3, -1, 0.4], [0, 0, 1])]
    tested = 0
    for n in directions:
        for _ in range(4):
            p_C = rng.normal(0, 1, 3)
            quat = _unit(rng.normal(size=4))
            R = ref.quat_to_R(quat)
            p = p_C + 2.0 * n - R @ o                       # A = p_C + 2 n: the link along n
            x = np.concatenate([p, rng.normal(0, 1, 3), quat, np.zeros(3)])
            u = np.array([rng.uniform(8, 15), 0.0, 0.0, 0.0, rng.uniform(-4, -1)])
            pcd, pcdd = rng.normal(0, 1, 3), rng.normal(0, 1, 3)
            x_dot, f_L, _ = truth_dynamics(x, u, p_C, pcd, pcdd, P.vector())
            torque = np.cross(o, -f_L * R.T @ n)
            scale = abs(f_L) * np.linalg.norm(o)
            if np.linalg.norm(torque) < 0.2 * scale:         # link nearly along o: no lever arm
                continue
            tested += 1
            np.testing.assert_allclose(J * x_dot[10:13], torque, rtol=0, atol=REL * scale,
                                       err_msg="J w_dot != o x (-f_L R^T u)")
            assert abs(f_L - ref.truth(x, u, p_C, pcd, pcdd, P)["f_L"]) < REL * max(1.0, abs(f_L))
    assert tested >= 10


@pytest.mark.parametrize("o", [(0, 0, -0.05), (0.02, -0.03, 0.05)])
def test_offset_tension_matches_reference_at_rest(o):
    """The same rest points: the tension itself (it depends on the torque through A_ddot) (REL)."""
    rng = np.random.default_rng(3)
    P = ref.TruthParams(m=1.1, J=np.array([0.21, 0.25, 0.33]), J_W_bar=3.75, g=9.81, o=np.asarray(o, float))
    for _ in range(20):
        x, u, pc, pcd, pcdd, _ = _truth_point(rng, o)
        x[10:13] = 0
        u[1:4] = 0
        _, f_L, _ = truth_dynamics(x, u, pc, pcd, pcdd, P.vector())
        assert abs(f_L - ref.truth(x, u, pc, pcd, pcdd, P)["f_L"]) < REL * max(1.0, abs(f_L))


@pytest.mark.parametrize("o", [(0, 0, 0), (0.02, -0.03, -0.05)])
def test_winch_equation_along_the_integrated_truth(o):
    """J_W_bar l_ddot = tau_W_bar + f_L, with l_ddot by finite differences of l = |p_R + R o - p_C| along
    the truth integrated by scipy (DOP853, rtol = atol = 1e-12), p_C(t) a cubic with exact derivatives.

    h = 0.01 s: stencil error h^4 l^(6) / 90 ~ 1e-10, solver error 1e-12 amplified by 30/(12 h^2) ~ 3e-8;
    compared at 1e-6 of |tau_W_bar| + |f_L| (the mutant-size error would be O(1)).
    """
    rng = np.random.default_rng(4)
    P = ref.TruthParams(m=1.0, J=np.array([0.25, 0.2, 0.3]), J_W_bar=3.75, g=9.81, o=np.asarray(o, float))
    c = rng.normal(0, 0.5, (4, 3))                                     # p_C(t) = sum c_k t^k

    def p_C(t, k=0):
        coef = [np.polynomial.polynomial.polyder(c[:, i], k) if k else c[:, i] for i in range(3)]
        return np.array([np.polynomial.polynomial.polyval(t, cf) for cf in coef])

    x0 = np.concatenate([c[0] + [1.0, 0.5, 2.5], rng.normal(0, 0.3, 3), _unit([1, 0.1, -0.2, 0.05]),
                         [0.3, -0.2, 0.4]])
    u = np.array([11.0, 0.01, -0.02, 0.015, -2.0])

    def rhs(t, x):
        return truth_dynamics(x, u, p_C(t), p_C(t, 1), p_C(t, 2), P.vector())[0]

    h = 0.01
    ts = np.arange(5) * h
    sol = solve_ivp(rhs, (0, ts[-1]), x0, method="DOP853", rtol=1e-12, atol=1e-12, t_eval=ts)
    assert sol.success
    ls = [ref.link_length(sol.y[:, i], p_C(t), P.o) for i, t in enumerate(ts)]
    l_ddot = ref.fd_second(lambda t: ls[int(round(t / h))], 2 * h, h)
    x_mid = sol.y[:, 2]
    _, f_L, _ = truth_dynamics(x_mid, u, p_C(2 * h), p_C(2 * h, 1), p_C(2 * h, 2), P.vector())
    assert abs(P.J_W_bar * l_ddot - (u[4] + f_L)) < 1e-6 * (abs(u[4]) + abs(f_L))


def _prepared(sets):
    from tethered_sim.config import load_config
    from tethered_sim.sim.prepared import prepare

    return prepare(load_config(sets=["sim.duration=0.2", *sets], case="a"))


RADIUS_SETS = ["truth.r_W_scale=1.25", "truth.J_W_scale=0.8", "truth.m_R_scale=1.03", "truth.J_R_scale=0.9",
               "vehicle.link_offset=[0.02, -0.01, -0.05]"]


def _true_params(p, o):
    tru = p.truth
    return ref.TruthParams(m=tru.m_R, J=np.array(tru.J_R), J_W_bar=tru.J_W / tru.r_W**2, g=tru.g,
                           o=np.asarray(o, float))


def test_step_converts_the_winch_torque_for_the_true_radius():
    """The step's truth gets the torque the controller commanded, on the true drum.

    The controller commands tau_W_bar (nominal) = tau_W / r_W,nom, i.e. the motor torque
    tau_W = r_W,nom tau_W_bar. On a drum of radius r_W,true and inertia J_W,true (l = r_W,true theta):
    J_W,true theta_ddot = tau_W + r_W,true f_L, i.e. (J_W,true / r_W,true^2) l_ddot = tau_W / r_W,true + f_L.
    The fused step (stage) at a prepared state with every truth scale and an offset: x_dot and f_L equal
    the reference fed with these true parameters (REL).
    """
    p = _prepared(RADIUS_SETS)
    rng = np.random.default_rng(5)
    nom, tru = p.nominal, p.truth
    assert tru.r_W != nom.r_W and tru.J_W != nom.J_W
    P = _true_params(p, p.cfg["vehicle"]["link_offset"])
    exo = p.E_int[0]
    for k in range(5):
        x, c = p.x0.copy(), p.c0.copy()
        if k:
            x[10:13] += rng.normal(0, 0.3, 3)                 # spin the vehicle
            c[2] += rng.normal(0, 1.0)                        # another winch command
        x_dot, _, log, _, u = (np.asarray(a).ravel() for a in evaluate("stage", x, c, exo, np.zeros(12), p.par))
        tau_W = nom.r_W * u[4]                                # the motor torque the controller asked for
        u_true = np.r_[u[0:4], tau_W / tru.r_W]
        r = ref.truth(x, u_true, exo[33:36], exo[36:39], exo[39:42], P)
        assert _rel_err(x_dot, r["x_dot"]) < REL
        assert abs(log[19] - r["f_L"]) < REL * max(1.0, abs(r["f_L"]))          # log: x (13), q, q_dot, f_L
        # the drum's torque balance written physically
        l_ddot = r["u"] @ (r["p_ddot"] + r["R"] @ (np.cross(r["w_dot"], P.o)
                                                   + np.cross(x[10:13], np.cross(x[10:13], P.o)))
                           - exo[39:42]) + _l_ddot_velocity_term(x, exo, r, P.o)
        theta_ddot = l_ddot / tru.r_W
        assert tru.J_W * theta_ddot == pytest.approx(tau_W + tru.r_W * r["f_L"], rel=1e-9, abs=1e-9)


def _l_ddot_velocity_term(x, exo, r, o):
    rel_dot = x[3:6] + r["R"] @ np.cross(x[10:13], o) - exo[36:39]
    return (rel_dot @ rel_dot - r["l_dot"] ** 2) / r["l"]


# --------------------------------------------------------------------------- accelerometer

@pytest.mark.parametrize("o", OFFSETS)
def test_accelerometer_is_the_specific_force_at_O_R(o):
    """acc = R^T (p_ddot_R + g e_z) = (f_R e_z - f_L R^T u) / m: thrust and tension only (REL).

    The accelerometer sits at O_R (the CoM): the offset changes the tension and its direction u
    (towards A), not the place of the sensor. With an offset the specific force at A differs by
    w_dot x o + w x (w x o); the points are required to make that difference large, so a sensor moved
    to A would fail.
    """
    rng = np.random.default_rng(6)
    for _ in range(20):
        x, u, pc, pcd, pcdd, P = _truth_point(rng, o)
        x_dot, f_L, acc = truth_dynamics(x, u, pc, pcd, pcdd, P.vector())
        R = ref.quat_to_R(x[6:10])
        uL = _unit(x[0:3] + R @ P.o - pc)
        forces = (u[0] * ref.E_Z - f_L * R.T @ uL) / P.m
        assert _rel_err(acc, forces) < REL
        assert _rel_err(acc, R.T @ (x_dot[3:6] + P.g * ref.E_Z)) < REL
        if np.any(P.o):
            w, w_dot = x[10:13], x_dot[10:13]
            at_A = acc + np.cross(w_dot, P.o) + np.cross(w, np.cross(w, P.o))
            assert np.max(np.abs(at_A - acc)) > 1e3 * REL * max(1.0, np.max(np.abs(acc)))


def test_step_measurements_equal_the_reference_sensors():
    """The sampled step's fresh measurements (c_next[20:32]) = ideal sensors + the errors passed in.

    Encoders: (l, phi, delta) of A in the true platform frame; accelerometer: the specific force at
    O_R under the input applied at the previous step (u_prev = compensator f_R, held tau_R,
    compensator tau_W_bar converted for the true radius); gyroscope w_R; magnetometer R_R^T h^W (REL).
    """
    p = _prepared(RADIUS_SETS)
    rng = np.random.default_rng(7)
    P = _true_params(p, p.cfg["vehicle"]["link_offset"])
    h_W = np.asarray(p.cfg["environment"]["h_W"])
    exo = p.E_int[0]
    R_C, p_C = exo[42:51].reshape(3, 3), exo[33:36]
    for k in range(5):
        x, c = p.x0.copy(), p.c0.copy()
        x[10:13] += rng.normal(0, 0.3, 3)
        c[0] += rng.normal(0, 0.5)
        c[2] += rng.normal(0, 0.5)
        c[16:19] += rng.normal(0, 0.05, 3)
        noise = rng.normal(0, 0.01, 12) if k else np.zeros(12)
        flags = np.ones(13)
        c_next = np.asarray(evaluate("sample_update", x, c, exo, noise, p.par, flags, [p.dt])[0]).ravel()
        u_prev = np.r_[c[0], c[16:19], c[2] * p.nominal.r_W / p.truth.r_W]
        r = ref.truth(x, u_prev, p_C, exo[36:39], exo[39:42], P)
        R = r["R"]
        q = ref.link_coordinates(R_C.T @ (x[0:3] + R @ P.o - p_C))
        ideal = np.concatenate([q, (u_prev[0] * ref.E_Z - r["f_L"] * R.T @ r["u"]) / P.m, x[10:13], R.T @ h_W])
        assert _rel_err(c_next[20:32], ideal + noise) < REL


# --------------------------------------------------------------------------- the model and the flat map

def test_model_matches_the_reference():
    """Generated model (9) = the 4x4 Newton + winch solve in link coordinates (REL), moving platform."""
    rng = np.random.default_rng(8)
    for _ in range(100):
        xb, plat, par = points.x_bar(rng), points.platform(rng), points.params(rng)
        q_ddot, f_L = accelerations(xb, plat, par)
        rq, rf = ref.model(xb, plat, par)
        assert _rel_err(np.r_[q_ddot, f_L], np.r_[rq, rf]) < REL


PARAMS = np.array([1.0, 0.25, 0.2, 0.3, 3.75, 9.81])      # m_R, J_R, J_W_bar, g


@pytest.fixture(scope="module")
def plan():
    return ref.Plan(), ref.Platform()


def _flat(plan_platform, t):
    pl, pf = plan_platform
    x_bar, u, u_bar = flat_map(pl.yd(t), pf.vector(t), PARAMS)
    return x_bar, u, u_bar


def test_flat_map_state_is_consistent_with_the_model(plan):
    """At each t: x_bar's (q, q_dot) = y_d's; the reference model at x_bar gives q_ddot_d and f_L_d;
    yaw(R_R) = psi_d; u repeats f_R and tau_W_bar of x_bar (REL)."""
    pl, pf = plan
    for t in np.linspace(0, 6, 13):
        yd = pl.yd(t)
        x_bar, u, _ = _flat(plan, t)
        q = yd[:15].reshape(3, 5)
        np.testing.assert_allclose(x_bar[0:6], np.r_[q[:, 0], q[:, 1]], rtol=0, atol=1e-15)
        q_ddot, f_L = ref.model(x_bar, pf.vector(t), PARAMS)
        assert _rel_err(np.r_[q_ddot, f_L], np.r_[q[:, 2], yd[15]]) < REL
        R = x_bar[6:15].reshape(3, 3)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-13)
        assert np.angle(np.exp(1j * (ref.yaw(R) - yd[18]))) == pytest.approx(0, abs=1e-12)
        assert u[0] == x_bar[18] and u[4] == x_bar[20]


def test_flat_map_derivative_orders_by_finite_differences(plan):
    """Along the trajectory the map returns: d/dt R = R [w]x, J w_dot + w x J w = tau_R, d/dt f_R = f_R_dot,
    d/dt f_R_dot = u_bar f_R_ddot, d/dt tau_W_bar = tau_W_bar_dot, d/dt tau_W_bar_dot = u_bar[4].

    5-point stencil, h = 1e-3 s: truncation h^4 |f^(5)| / 30 ~ 1e-12 (signals of ~1 rad/s), rounding
    ~1e-16 |f| / h ~ 1e-12; compared at 1e-7 of max(1, |value|) (a wrong order is O(0.1-1)).
    """
    h, tol = 1e-3, 1e-7
    J = PARAMS[1:4]
    for t in (0.3, 1.7, 3.1, 4.6):
        x_bar, u, u_bar = _flat(plan, t)
        d = ref.fd_derivative(lambda s: _flat(plan, s)[0], t, h)
        R, w = x_bar[6:15].reshape(3, 3), x_bar[15:18]
        checks = {
            "R_dot = R [w]x": (d[6:15], (R @ ref.skew(w)).ravel()),
            "tau_R = J w_dot + w x J w": (J * d[15:18] + np.cross(w, J * w), u[1:4]),
            "f_R_dot": (d[18], x_bar[19]),
            "f_R_ddot": (d[19], u_bar[0]),
            "tau_W_bar_dot": (d[20], x_bar[21]),
            "tau_W_bar_ddot": (d[21], u_bar[4]),
            "q_dot": (d[0:3], x_bar[3:6]),
        }
        for name, (fd, value) in checks.items():
            err = np.max(np.abs(np.asarray(fd) - value)) / max(1.0, np.max(np.abs(value)))
            assert err < tol, f"t = {t}: {name}: {err:.3g}"
        np.testing.assert_allclose(u_bar[1:4], u[1:4], rtol=0, atol=1e-15)


def _flat_ode(plan_platform):
    """x_bar_dot along the reference model (q), the rigid body (R_R, w_R) and the compensator
    (f_R, tau_W_bar double integrators), driven by the flat map's own inputs at t."""
    pl, pf = plan_platform
    J = PARAMS[1:4]

    def rhs(t, xb):
        _, u, u_bar = flat_map(pl.yd(t), pf.vector(t), PARAMS)
        q_ddot, _ = ref.model(xb, pf.vector(t), PARAMS)
        R, w = xb[6:15].reshape(3, 3), xb[15:18]
        w_dot = (u[1:4] - np.cross(w, J * w)) / J
        return np.concatenate([xb[3:6], q_ddot, (R @ ref.skew(w)).ravel(), w_dot,
                               [xb[19], u_bar[0], xb[21], u_bar[4]]])

    return rhs


@pytest.mark.parametrize("t0", [0.2, 2.5])
def test_flat_map_state_evolves_into_its_own_next_state(plan, t0):
    """Integrating the reference model from the map's x_bar(t0), driven by the map's u(t), u_bar(t),
    reproduces the map's x_bar(t0 + T) (T = 0.5 s; DOP853 rtol = atol = 1e-12; INTEGRATION_TOL)."""
    T = 0.5
    x0, _, _ = _flat(plan, t0)
    sol = solve_ivp(_flat_ode(plan), (t0, t0 + T), x0, method="DOP853", rtol=1e-12, atol=1e-12)
    assert sol.success
    x1, _, _ = _flat(plan, t0 + T)
    err = np.abs(sol.y[:, -1] - x1) / np.maximum(1.0, np.abs(x1))
    assert err.max() < INTEGRATION_TOL, f"component {int(err.argmax())}: {err.max():.3g}"
