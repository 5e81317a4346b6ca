"""Case c: the low-frequency premise rule and the linear prediction of the error from the ignored platform terms."""
import math

import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.paper import linear, premise
from tethered_sim.physics.control import Gains, poly_gains
from tethered_sim.world.platform import make_platform


def test_slowest_pole_comes_from_the_configuration():
    cfg = load_config(case="c")
    assert premise.slowest_pole(cfg) == 1.0                      # poles (-1..-4), (-1, -2); observer -30, -40
    assert premise.slowest_pole(load_config(sets=["controller.integral=true"], case="c")) == 0.5
    assert premise.slowest_pole(load_config(sets=["controller.poles_q=[-2.0, -3.0, -4.0, -5.0]",
                                                  "controller.poles_fpsi=[-3.0, -4.0]", "observer.epsilon=2.0"],
                                            case="c")) == 1.5     # the observer's -3 / 2 is the slowest


def test_low_frequency_road_meets_the_rule_and_is_the_same_road():
    cfg = load_config(case="c")
    k = premise.low_frequency_factor(cfg)
    assert k == pytest.approx(5 * (2 * math.pi / 3.0) / 1.0)      # the 3 s bumps are the fastest component
    slow = load_config(sets=premise.low_frequency_road(cfg), case="c")
    freqs = premise.road_frequencies(slow["platform"]["road"])
    assert set(freqs) == {"turn", "slope", "bump", "roll"}
    assert max(freqs.values()) <= premise.slowest_pole(slow) / premise.PREMISE_RATIO * (1 + 1e-12)
    # the same road driven k times more slowly: the slow platform at k t is the original at t
    t = np.linspace(0.0, 60.0, 41)
    a, b = make_platform(cfg["platform"]).sample(t), make_platform(slow["platform"]).sample(k * t)
    np.testing.assert_allclose(b.p, a.p, atol=1e-9)
    np.testing.assert_allclose(b.R, a.R, atol=1e-12)
    np.testing.assert_allclose(b.p_ddot, a.p_ddot / k**2, atol=1e-12)
    # a road that already meets the rule is left as it is
    calm = load_config(sets=["platform.road.bump_amplitude=0.0", "platform.road.roll_amplitude=0.0",
                             "platform.road.slope_period=40.0"], case="c")
    assert premise.low_frequency_factor(calm) == 1.0


def _forcing(n, **const):
    D = {k: np.zeros((3, n)) if k.startswith("q") else np.zeros(n)
         for k in ("q2", "q3", "q4", "f0", "f1", "f2", "p0", "p1", "p2")}
    for k, v in const.items():
        D[k][...] = v
    return D


def test_error_chains_reach_the_steady_states_of_the_linear_chain():
    g = Gains().vector()
    k = poly_gains([-1.0, -2.0, -3.0, -4.0])                       # s^4 + 10 s^3 + 35 s^2 + 50 s + 24
    n = 2 * 4000 + 1                                               # 40 s
    xi = linear.error_chains(_forcing(n, q4=0.24), g)
    assert xi[0, -1] == pytest.approx(-0.24 / k[3], rel=1e-6)      # xi'''' + ... + 24 xi = -D4
    xi = linear.error_chains(_forcing(n, q2=0.1), g)
    assert xi[1, -1] == pytest.approx(-k[1] * 0.1 / k[3], rel=1e-6)  # the model's q_ddot error, through k2 / k4
    xi = linear.error_chains(_forcing(n, f0=0.2), g)
    assert xi[3, -1] == pytest.approx(-0.2, rel=1e-6)              # f_L tracks the model's value: off by D0
    assert np.abs(xi[4]).max() == 0.0
    gi = Gains(integral=True).vector()                             # an integral removes a constant error
    assert abs(linear.error_chains(_forcing(2 * 8000 + 1, q4=0.24), gi)[0, -1]) < 1e-5
    # a sinusoidal forcing: the amplitude of the transfer function -1 / (s^4 + ...) at its frequency
    t = np.arange(n) * linear.STEP / 2
    w = 0.7
    D = _forcing(n)
    D["q4"][2] = np.sin(w * t)
    xi = linear.error_chains(D, g)
    s = 1j * w
    gain = abs(1 / (s**4 + k[0] * s**3 + k[1] * s**2 + k[2] * s + k[3]))
    assert np.abs(xi[2, -1000:]).max() == pytest.approx(gain, rel=1e-3)


def test_no_platform_acceleration_predicts_no_error():
    cfg = load_config(sets=["platform.kind='line'"], case="c")
    p = linear.predict(cfg, 10.0)
    assert p["position_max"] == 0.0 and p["tension_max"] == 0.0
    assert all(max(v) == 0.0 if isinstance(v, list) else v == 0.0 for v in p["forcing_max"].values())


def test_the_bumpy_road_forces_the_chains():
    p = linear.predict(load_config(case="c"), 10.0)
    assert p["position_max"] > 0.05                    # the premise is violated (the report compares it with the run)
    assert p["yaw_max"] == 0.0                         # yaw does not depend on the platform's accelerations
    assert linear.predict(load_config(case="a"), 10.0)["position_max"] == 0.0   # all derivatives known: no forcing


def test_tension_error_with_an_integral_settles_at_the_model_offset():
    """f_L's chain with its integral (s' = xi + D0, the law integrates its model's error): a constant D0 is not
    removed: at rest s' = 0 gives xi = -D0 (and then s = 0), whereas a constant D4 in a q chain is."""
    gi = Gains(integral=True).vector()
    xi = linear.error_chains(_forcing(2 * 8000 + 1, f0=0.2), gi)
    assert xi[3, -1] == pytest.approx(-0.2, rel=1e-6)


def test_error_chains_converge_at_rk4_order():
    """A smooth forcing (sin) integrated at h, h/2 and h/4: the successive differences shrink 16 times (RK4, 4th
    order, with the forcing at its stage times t, t + h/2, t + h; a stage at the wrong time is 2nd order)."""
    g = Gains().vector()
    w, T = 1.3, 20.0

    def run(h):
        n = int(round(T / h))
        t = np.arange(2 * n + 1) * h / 2
        D = _forcing(2 * n + 1)
        D["q4"][0] = np.sin(w * t)
        return linear.error_chains(D, g, h)[0]

    a, b, c = run(0.04), run(0.02), run(0.01)
    e1, e2 = np.abs(a - b[::2]).max(), np.abs(b - c[::2]).max()
    assert 12 < e1 / e2 < 20, (e1, e2)
