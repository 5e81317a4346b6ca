"""The truth models' set-up at run time (tethered_sim.sim.truth) and the wind (tethered_sim.world.wind) against
references written here: the winch torque limit in N m at the true drum, the tether's cross-flow drag from the
air density, drag coefficient and diameter, the step check at the axial mode's frequency from the two-mass
eigenproblem, and the Dryden gusts from their documented noise streams through the exact filter (the
Ornstein-Uhlenbeck discretization, derived here), started in the stationary distribution, on axes along the
horizontal mean wind, with the MIL-F-8785C scales at the height where its formulas are plain numbers."""
import math

import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.errors import PlanError
from tethered_sim.layout import PAR, PARAMS, TETHER_PARAMS, TRUTH_PARAMS
from tethered_sim.native import evaluate, manifest
from tethered_sim.sim import prepare, run_simulation
from tethered_sim.sim.truth import MAX_OMEGA_DT, check_step
from tethered_sim.world.wind import PAGE, STREAM, GustStream, mil_f_8785c_low_altitude, wind_axes

N_SEG = int(manifest()["constants"]["n_segments"])
FT = 0.3048


# ---- actuators and tether parameters -----------------------------------------------------------------------

def test_winch_torque_limit_is_a_torque_at_the_true_drum():
    """truth.actuators.winch_torque_max [N m] bounds the motor torque |tau_W| = |tau_W_bar,applied| r_W,true: with
    a limit below what holding the tension needs (~ f_L r_W) the applied torque sits at the limit."""
    limit = 0.08
    cfg = load_config(sets=["sim.duration=1.0", "truth.actuators.enabled=true", "truth.r_W_scale=1.25",
                            f"truth.actuators.winch_torque_max={limit}", "truth.actuators.winch_time_constant=0.0",
                            "sim.on_slack='continue'", "sim.feedback='state'"])
    r = run_simulation(cfg)
    r_true = cfg["winch"]["r_W"] * 1.25
    torque = np.abs(r.extra["tau_W_bar_applied"]) * r_true
    assert torque.max() == pytest.approx(limit, rel=1e-9)          # reached, never exceeded


def test_tether_drag_is_the_dynamic_pressure_on_the_projected_area():
    """A slack, straight, resting tether in a cross wind w: each segment of length s carries the drag
    1/2 rho C_d d s |w|^2 along w, half of it at each end (the vehicle's end: A)."""
    rho, cd, d = 1.1, 1.3, 0.004
    cfg = load_config(sets=["truth.tether.kind='segments'", "truth.wind.enabled=true", f"truth.wind.air_density={rho}",
                            f"truth.tether.drag_coefficient={cd}", f"truth.tether.diameter={d}", "sim.duration=0.1"])
    tether = PAR.split(prepare(cfg).par)["tether"]
    l0, wind = 3.0, np.array([0.0, 8.0, 0.0])
    s = l0 / N_SEG
    nodes = np.column_stack([np.arange(1, N_SEG) * s, np.zeros(N_SEG - 1), np.zeros(N_SEG - 1)]).ravel()
    A = np.array([l0, 0.0, 0.0])
    out = evaluate("segments_update", [1e-9], nodes, np.zeros(nodes.size), np.zeros(3), np.zeros(3), A, np.zeros(3),
                   np.zeros(3), np.zeros(9), [l0], [0.0], [0.0], [0.0], wind, tether, [0.0])
    F_A = np.ravel(out[6])
    np.testing.assert_allclose(F_A, 0.5 * (0.5 * rho * cd * d * s * 8.0**2) * np.array([0, 1, 0]), rtol=1e-6, atol=1e-12)


def _params_truth(m, J_W_bar):
    return TRUTH_PARAMS.pack(params=PARAMS.pack(m_R=m, J_R=[0.25] * 3, J_W_bar=J_W_bar, g=9.81), o=[0.0] * 3)


@pytest.mark.parametrize("m, J_W_bar", [(1.0, 3.75), (2.0, 0.5)])
def test_step_check_is_at_the_axial_modes_frequency(m, J_W_bar):
    """The vehicle (m, along the tether) and the drum (J_W_bar, in length units) joined by the spring EA / l: the
    axial mode's omega^2 is the non-zero eigenvalue of M^-1 K. The check refuses omega dt > MAX_OMEGA_DT."""
    l, dt = 2.0, 1e-3
    def omega(ea):
        k = ea / l
        lam = np.linalg.eigvals(np.diag([1 / m, 1 / J_W_bar]) @ np.array([[k, -k], [-k, k]]))
        return math.sqrt(max(lam.real))
    ea_edge = 153650.0 * (MAX_OMEGA_DT / (omega(153650.0) * dt)) ** 2     # omega dt = MAX_OMEGA_DT
    par = _params_truth(m, J_W_bar)
    for scale, refused in ((0.98, False), (1.02, True)):
        cfg = load_config(sets=["truth.tether.kind='elastic'", f"truth.tether.ea={ea_edge * scale}", f"sim.dt={dt}"])
        if refused:
            with pytest.raises(PlanError, match="axial mode"):
                check_step(cfg, l, par)
        else:
            check_step(cfg, l, par)


# ---- wind -----------------------------------------------------------------------------------------------

def test_gust_u_component_is_the_documented_stream_through_the_exact_filter():
    """Mean wind along x: e_u = x, so the world x gust is the u gust alone. Its filter x' = -a x + n (a = V / L_u,
    white noise of intensity pi), y = K a x with K = sigma_u sqrt(2 L_u / (pi V)): exactly discretized over h
    (Ornstein-Uhlenbeck) x_{k+1} = e^{-a h} x_k + sqrt(pi (1 - e^{-2 a h}) / (2 a)) n_k, from x_0 in the stationary
    distribution N(0, pi / (2 a)); n_k the first column of the pages default_rng([seed, STREAM, page]), x_0 from
    default_rng([seed, STREAM + 1, 0]) (the module's documented streams). Over a page boundary."""
    sigma, L, V, h, seed = [1.2, 0.9, 0.6], [40.0, 30.0, 20.0], 5.0, 0.01, 7
    n = PAGE + 900
    got = GustStream(sigma, L, [V, 0.0, 0.0], h, seed).next(n)[:, 0]
    a = V / L[0]
    K = sigma[0] * math.sqrt(2 * L[0] / (math.pi * V))
    x = math.sqrt(math.pi / (2 * a)) * np.random.default_rng([seed, STREAM + 1, 0]).standard_normal(5)[0]
    noise = np.concatenate([np.random.default_rng([seed, STREAM, p]).standard_normal((PAGE, 5))[:, 0]
                            for p in range(n // PAGE + 1)])
    phi, q = math.exp(-a * h), math.sqrt(math.pi * (1 - math.exp(-2 * a * h)) / (2 * a))
    want = np.empty(n)
    for k in range(n):
        want[k] = K * a * x
        x = phi * x + q * noise[k]
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-12)


def test_gusts_start_in_their_stationary_distribution():
    """The first sample of every component has the model's variance sigma^2 (a filter started at rest would give
    0): sample variance over 1500 seeds within 5 standard errors (sqrt(2 / n) relative)."""
    sigma, L, V = [1.5, 1.0, 0.5], [60.0, 40.0, 15.0], 6.0
    n = 1500
    first = np.array([GustStream(sigma, L, [V, 0.0, 0.0], 0.005, s).next(1)[0] for s in range(n)])
    var = first.var(axis=0)
    np.testing.assert_allclose(var, np.square(sigma), rtol=5 * math.sqrt(2 / n))


def test_gust_axes_follow_the_horizontal_mean_wind():
    """e_u the horizontal direction of the mean wind (its vertical part carries no turbulence), e_w vertical,
    e_v = e_z x e_u: a right-handed orthonormal frame."""
    mean = np.array([3.0, 4.0, 1.5])
    E = wind_axes(mean)
    np.testing.assert_allclose(E @ E.T, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(E[0], [0.6, 0.8, 0.0], atol=1e-15)
    np.testing.assert_allclose(E[2], [0.0, 0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(np.cross(E[0], E[1]), E[2], atol=1e-15)


def test_mil_f_8785c_scales_at_1000_ft_and_at_the_clip():
    """At h = 1000 ft the low-altitude model's denominator 0.177 + 0.000823 h is 1: sigma_u = sigma_v = sigma_w =
    0.1 W20 and L_u = L_v = L_w = 1000 ft = 304.8 m. Below 10 ft the height is clipped to 10 ft."""
    sig, L = mil_f_8785c_low_altitude(1000 * FT, 12.0)
    np.testing.assert_allclose(sig, [1.2] * 3, rtol=1e-12)
    np.testing.assert_allclose(L, [304.8] * 3, rtol=1e-12)
    sig, L = mil_f_8785c_low_altitude(0.5, 10.0)
    base = 0.177 + 0.000823 * 10.0
    np.testing.assert_allclose(L, [10.0 / base**1.2 * FT] * 2 + [10.0 * FT], rtol=1e-12)
    np.testing.assert_allclose(sig, [1.0 / base**0.4] * 2 + [1.0], rtol=1e-12)
