"""Sec. V case f: the hierarchical baseline controller (hover, generated C vs CasADi, closed loop)."""
import numpy as np
import pytest

from tethered_sim import config, layout, sim
from tethered_sim.native import FastCall, evaluate
from tethered_sim.physics.baseline import HIGH_GAINS, LOW_GAINS, BaselineGains
from tethered_sim.layout import Params
from tethered_sim.physics.rotations import link_direction, rot_zyx
from tests import points

DEG = np.pi / 180


def _hover_inputs(l=2.0, f_L=3.0, psi=0.0, params=Params()):
    yd = np.zeros(21)
    yd[0], yd[5], yd[15], yd[18] = l, np.pi / 2, f_L, psi
    xb = np.zeros(22)
    xb[0], xb[1] = l, np.pi / 2
    xb[6:15] = rot_zyx(psi, 0.0, 0.0).ravel()
    plat = np.zeros(33)
    plat[0:9] = np.eye(3).ravel()
    return xb, plat, yd, params.vector()


@pytest.mark.parametrize("l, f_L, psi", [(2.0, 3.0, 0.0), (0.7, 0.5, 1.2), (4.0, 8.0, -2.5)])
def test_hover_static_platform(l, f_L, psi):
    """Vertical taut link, zero errors: u = (m_R g + f_L, 0, 0, 0, -f_L) for any gains."""
    par = Params(m_R=1.3)
    xb, plat, yd, pv = _hover_inputs(l, f_L, psi, par)
    gains = np.random.default_rng(0).uniform(0.5, 50.0, 21)
    gains[15:] = 0.0
    (u,) = evaluate("baseline", xb, plat, yd, gains, pv, [f_L])
    np.testing.assert_allclose(u, [par.m_R * par.g + f_L, 0, 0, 0, -f_L], rtol=1e-14, atol=1e-12)


def test_gains_vector_layout():
    g = BaselineGains(K_p=(1, 2, 3), K_d=(4, 5, 6), k_R=(7, 8, 9), k_w=(10, 11, 12), k_pl=13, k_dl=14, k_f=15)
    np.testing.assert_array_equal(g.vector(), np.r_[np.arange(1, 16), np.zeros(6)])
    for preset in (HIGH_GAINS, LOW_GAINS):
        v = preset.vector()
        assert v.shape == (21,) and np.all(v[:15] > 0) and np.all(v[15:] == 0)


def test_compiled_matches_casadi():
    """generated/baseline.c vs the uncompiled CasADi SX function at random points (moving platform)."""
    from derivation.baseline import baseline_function

    f = baseline_function()
    rng = np.random.default_rng(5)
    for _ in range(100):
        args = [points.x_bar(rng), points.platform(rng), points.yd(rng),
                np.r_[rng.uniform(0.5, 300.0, 15), np.zeros(6)], points.params(rng), [rng.uniform(0.1, 5.0)]]
        (c,) = evaluate("baseline", *args)
        s = np.asarray(f(*args)).ravel()
        assert np.max(np.abs(c - s)) <= 1e-12 * np.max(np.abs(s))


@pytest.fixture(scope="module")
def prepared():
    return sim.prepare(config.load_config(sets=["sim.duration=10", "sim.dt=0.002"]))


def closed_loop(p, gains: np.ndarray):
    """State-feedback closed loop on the truth dynamics, fixed-step RK4 (dt of p); per-step errors.

    Controller and truth are the generated functions (buffer fast path); the tension fed back,
    f_L_hat, is the truth's f_L at the start of the previous step (held over each step).
    Returns (t, errors (n, 6) = |r - r_d|, l, phi, delta, f_L, psi errors, f_L, f_R).
    """
    rel, ctl, tru = FastCall("relative"), FastCall("baseline"), FastCall("truth")
    ctl.inp[3][:] = gains
    ctl.inp[4][:] = p.nominal.vector()
    tru.inp[3][:] = np.r_[p.truth.vector(), np.zeros(3)]          # no link offset

    def f(x, e, f_L_hat):
        rel.inp[0][:] = x
        rel.inp[1][:], rel.inp[2][:], rel.inp[3][:], rel.inp[4][:] = e[33:36], e[36:39], e[42:51], e[51:54]
        rel()
        xb = ctl.inp[0]
        xb[0:3], xb[3:6], xb[6:15], xb[15:18] = rel.out[0], rel.out[1], rel.out[2], x[10:13]
        ctl.inp[1][:], ctl.inp[2][:], ctl.inp[5][0] = e[0:33], e[54:75], f_L_hat
        ctl()
        tru.inp[0][:], tru.inp[1][:], tru.inp[2][:] = x, ctl.out[0], e[33:42]
        tru()
        return tru.out[0].copy()

    dt, n = p.dt, p.n_steps
    x, f_L_hat = p.x0.copy(), p.E_int[0, 54 + 15]
    err, f_L, f_R = np.empty((n, 6)), np.empty(n), np.empty(n)
    for k in range(n):
        ea, eh, eb = p.E_int[k], p.E_half[k], p.E_int[k + 1]
        k1 = f(x, ea, f_L_hat)
        q, R, yd = rel.out[0], rel.out[2], ea[54:75]
        f_L[k], f_R[k] = tru.out[1][0], ctl.out[0][0]
        r, r_d = q[0] * link_direction(q[1], q[2]), yd[0] * link_direction(yd[5], yd[10])
        e_psi = np.arctan2(R[3], R[0]) - yd[18]
        err[k] = [np.linalg.norm(r - r_d), q[0] - yd[0], q[1] - yd[5], q[2] - yd[10], f_L[k] - yd[15],
                  np.arctan2(np.sin(e_psi), np.cos(e_psi))]
        k2 = f(x + dt / 2 * k1, eh, f_L_hat)
        k3 = f(x + dt / 2 * k2, eh, f_L_hat)
        k4 = f(x + dt * k3, eb, f_L_hat)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[6:10] /= np.linalg.norm(x[6:10])
        f_L_hat = f_L[k]
        if not np.all(np.isfinite(x)):
            raise AssertionError(f"non-finite state at t = {p.t[k]:.3f} s")
    return p.t[:n], np.abs(err), f_L, f_R


SETTLE = 5.0


@pytest.fixture(scope="module")
def errors_after_settling(prepared):
    """Max errors after SETTLE (|r - r_d|, l, phi, delta, f_L, psi) and min f_L, f_R per preset."""
    out = {}
    for name, gains in (("high", HIGH_GAINS), ("low", LOW_GAINS)):
        t, err, f_L, f_R = closed_loop(prepared, gains.vector())
        out[name] = (err[t >= SETTLE].max(axis=0), f_L.min(), f_R.min())
    return out


def test_high_gains_track(errors_after_settling):
    """High gains, state feedback: after 5 s position < 1e-2 m, l < 2e-3 m, angles < 1 deg, f_L < 0.1 N."""
    e, f_L_min, f_R_min = errors_after_settling["high"]
    assert f_L_min > 0 and f_R_min > 0
    assert e[0] < 1e-2, f"position error {e[0]:.3g} m"
    assert e[1] < 2e-3, f"l error {e[1]:.3g} m"
    assert max(e[2], e[3]) < 1 * DEG, f"phi/delta error {e[2] / DEG:.3g}/{e[3] / DEG:.3g} deg"
    assert e[5] < 1 * DEG, f"yaw error {e[5] / DEG:.3g} deg"
    assert e[4] < 0.1, f"tension error {e[4]:.3g} N"


def test_low_gains_stable_but_worse(errors_after_settling):
    """Lowered gains: stable with a taut link and bounded errors, but position error > 2e-2 m and > 5x high."""
    e, f_L_min, f_R_min = errors_after_settling["low"]
    high = errors_after_settling["high"][0]
    assert f_L_min > 0 and f_R_min > 0
    assert e[0] < 0.3 and e[5] < 10 * DEG                             # bounded
    assert e[0] > 2e-2 and e[0] > 5 * high[0], f"position error {e[0]:.3g} m vs high {high[0]:.3g} m"
    assert e[5] > high[5]


# ---- the faithful baseline (feed-forward of gravity and the desired tension only) ---------------------

def test_faithful_hover_static_platform():
    """Vertical taut link, zero errors and integral: u = (m_R g + f_L, 0, 0, 0, -f_L) for any gains."""
    from tethered_sim.physics.baseline import FaithfulGains

    par = Params(m_R=1.3)
    for l, f_L, psi in [(2.0, 3.0, 0.0), (0.7, 0.5, 1.2)]:
        xb, plat, yd, pv = _hover_inputs(l, f_L, psi, par)
        u, e = evaluate("faithful_baseline", xb, plat, yd, FaithfulGains.from_bandwidth(3.0).vector(), pv, [f_L],
                        np.zeros(3))
        np.testing.assert_allclose(u, [par.m_R * par.g + f_L, 0, 0, 0, -f_L], rtol=1e-14, atol=1e-12)
        np.testing.assert_array_equal(e, np.zeros(3))


def test_faithful_has_no_feed_forward_beyond_gravity_and_tension():
    """The platform's velocity, rate and their derivatives and the desired accelerations (y_d derivatives >= 2)
    do not change its output; the strong baseline's does change (its feed-forward)."""
    from tethered_sim.physics.baseline import FaithfulGains

    rng = np.random.default_rng(3)
    gains = FaithfulGains.from_bandwidth(2.0).vector()
    for _ in range(20):
        xb, plat, yd, pv = points.x_bar(rng), points.platform(rng), points.yd(rng), points.params(rng)
        s = rng.normal(0, 0.1, 3)
        plat2, yd2 = plat.copy(), yd.copy()
        plat2[9:] = rng.normal(0, 1, 24)                     # v_C, w_C and every derivative (R_C kept)
        for block in ("l", "phi", "delta"):
            yd2[layout.YD[block]][2:] = rng.normal(0, 1, 3)
        yd2[layout.YD["f_L"]][1:] = rng.normal(0, 1, 2)
        yd2[layout.YD["psi"]][1:] = rng.normal(0, 1, 2)
        a = evaluate("faithful_baseline", xb, plat, yd, gains, pv, [2.0], s)
        b = evaluate("faithful_baseline", xb, plat2, yd2, gains, pv, [2.0], s)
        np.testing.assert_array_equal(a[0], b[0])
        strong = [evaluate("baseline", xb, p, y, HIGH_GAINS.vector(), pv, [2.0])[0] for p, y in ((plat, yd), (plat2, yd2))]
        assert np.max(np.abs(strong[0] - strong[1])) > 1e-3


def test_faithful_compiled_matches_casadi():
    from derivation.baseline import faithful_function
    from tethered_sim.physics.baseline import FaithfulGains

    f = faithful_function()
    rng = np.random.default_rng(7)
    for _ in range(50):
        args = [points.x_bar(rng), points.platform(rng), points.yd(rng),
                FaithfulGains.from_bandwidth(rng.uniform(0.5, 10)).vector(), points.params(rng), [rng.uniform(0.1, 5)],
                rng.normal(0, 0.2, 3)]
        c = evaluate("faithful_baseline", *args)
        s = [np.asarray(v).ravel() for v in f(*args)]
        for cc, ss in zip(c, s):
            assert np.max(np.abs(cc - ss)) <= 1e-12 * max(1.0, np.max(np.abs(ss)))


def test_faithful_gain_family_and_rule_grid():
    from tethered_sim.paper import faithful
    from tethered_sim.physics.baseline import FAITHFUL_ATTITUDE_RATIO, FaithfulGains

    g = FaithfulGains.from_bandwidth(2.0, J_R=(0.2, 0.25, 0.3))
    # (s + 2)^3 = s^3 + 6 s^2 + 12 s + 8
    assert g.K_d == (6.0,) * 3 and g.K_p == (12.0,) * 3 and g.K_i == (8.0,) * 3
    np.testing.assert_allclose(g.k_R, np.array([0.2, 0.25, 0.3]) * (FAITHFUL_ATTITUDE_RATIO * 2.0) ** 2)
    assert faithful.GRID == tuple(sorted(faithful.GRID)) and faithful.RULE_FACTOR == 2.0
    rows = [{"label": "ours", "w_p": None, "status": "ok", "position_rms": 1e-3},
            {"label": "faithful", "w_p": 1.0, "status": "ok", "position_rms": 3e-3},
            {"label": "faithful", "w_p": 2.0, "status": "ok", "position_rms": 1.9e-3},
            {"label": "faithful", "w_p": 4.0, "status": "ok", "position_rms": 1e-3},
            {"label": "faithful", "w_p": 8.0, "status": "thrust f_R <= 0", "position_rms": None}]
    assert faithful.choose(rows)["chosen"] == 2.0
    rows[2]["position_rms"] = 2.1e-3
    assert faithful.choose(rows)["chosen"] == 4.0


def test_faithful_tension_feedback_pays_out_when_the_tension_is_too_high():
    """Winch J_W_bar l_ddot = tau_W_bar + f_L: the tension loop is negative feedback when a measured tension above
    the desired one makes the drum pay out (tau_W_bar + f_L grows): at hover, d tau_W_bar / d f_L_hat = +k_f."""
    from tethered_sim.physics.baseline import FaithfulGains

    par = Params(m_R=1.3)
    gains = FaithfulGains.from_bandwidth(3.0, k_f=2.5)
    xb, plat, yd, pv = _hover_inputs(2.0, 3.0, 0.0, par)
    tau = [evaluate("faithful_baseline", xb, plat, yd, gains.vector(), pv, [f], np.zeros(3))[0][4] for f in (2.8, 3.0, 3.2)]
    np.testing.assert_allclose(np.diff(tau), [0.2 * 2.5] * 2, rtol=1e-12)
