"""The plan check's limits in their units: the winch torque |tau_W| = |tau_W_bar| r_W [N m], the thrust [N]."""
import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.errors import PlanError
from tethered_sim.sim.prepared import check_plan, exo_rows, nominal_params
from tethered_sim.world.platform import make_platform
from tethered_sim.world.trajectory import make_trajectory


@pytest.fixture(scope="module")
def plan():
    cfg = load_config(case="a")
    t = np.arange(0.0, 60.0, 0.05)
    rows, _, _ = exo_rows(t, make_platform(cfg["platform"]), make_trajectory(cfg["trajectory"]))
    params = nominal_params(cfg)
    u = check_plan(rows[:, 54:75], rows[:, 0:33], t, params, cfg["limits"])
    return rows, t, params, cfg["limits"], u


@pytest.mark.parametrize("which, column, times_radius, message", [
    ("winch_torque_max", 4, True, "winch torque"), ("thrust_max", 0, False, "thrust")])
def test_limit_is_enforced_in_its_own_units(plan, which, column, times_radius, message):
    """Passes at 1.01 times the plan's peak (in the limit's units), fails at 0.99 times it."""
    rows, t, params, limits, u = plan
    assert params.r_W != 1.0
    peak = np.max(np.abs(u[:, column])) * (params.r_W if times_radius else 1.0)
    check_plan(rows[:, 54:75], rows[:, 0:33], t, params, {**limits, which: 1.01 * peak})
    with pytest.raises(PlanError, match=message):
        check_plan(rows[:, 54:75], rows[:, 0:33], t, params, {**limits, which: 0.99 * peak})
