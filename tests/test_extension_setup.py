"""The set-up of the Sec. V extensions at run time (tethered_sim.sim.extensions): each [controller] switch turns
on its own estimator and no other, the tension source is the documented one, and the estimators start where
the run starts (the winch observer at the tension the truth has at t0)."""
import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.sim import prepare, run_simulation
from tethered_sim.sim.log import col

SWITCHES = {"controller.mass_estimate": "mass_estimate", "controller.cartesian_integral": "cartesian_integral",
            "controller.torque_observer": "torque_observer", "controller.platform_imu": "platform_imu"}


@pytest.mark.parametrize("key", list(SWITCHES))
def test_each_switch_turns_on_its_own_estimator_only(key):
    p = prepare(load_config(sets=[f"{key}=true", "sim.duration=0.1"]))
    P = p.layouts["par"].split(p.par)
    on = {name for name in SWITCHES.values() if P[name][0] != 0}
    assert on == {SWITCHES[key]}
    assert P["load_cell"][0] == 0                                        # the default source: the winch observer


def test_tension_source_load_cell_is_the_switch_of_the_load_cell():
    p = prepare(load_config(sets=["controller.mass_estimate=true", "observer.tension_source='load_cell'",
                                  "sim.duration=0.1"]))
    assert p.layouts["par"].split(p.par)["load_cell"][0] == 1


@pytest.mark.parametrize("mode", ["continuous", "sampled"])
def test_winch_observer_starts_at_the_tension_of_the_truth(mode):
    """The run starts on its plan at rest (the flat map's state): the truth's tension at t0 is about the planned
    one when the truth is the model (case a), and the winch observer's tension estimate starts there: with an exact
    initial estimate (no initial.estimate_error) f_L_hat follows the true tension from the first row on."""
    exact = "initial.estimate_error=[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]"
    r = run_simulation(load_config(case="a", sets=["controller.mass_estimate=true", "sim.duration=0.05", exact,
                                                    f"sim.mode='{mode}'"]))
    f_true = r.log[:, col("f_L")]
    f_hat = r.extension["z_winch"][:, 2]
    assert f_true[0] > 0.3
    np.testing.assert_allclose(f_hat[:4], f_true[:4], atol=0.03)
