"""The fused continuous-mode step integrates the closed loop (truth, observer, compensator) with RK4.

Independent of the golden logs: the final state after T = 0.4 s of case a at dt = 8, 4, 2 ms against
dt = 0.5 ms. A 4th-order method divides the error by 2^4 = 16 per halving of dt (measured: 20.6 and
18.1, pre-asymptotic with the high-gain observer); the bound [10, 32] asks for an observed order
between 3.3 and 5. A scheme of order 2 (e.g. RK4 with its stage weights permuted) gives 4.
"""
import numpy as np

from tethered_sim.config import load_config
from tethered_sim.sim.loop import Record, loop
from tethered_sim.sim.prepared import prepare


def _final_state(dt: float, duration: float = 0.4) -> np.ndarray:
    cfg = load_config(sets=[f"sim.duration={duration}", f"sim.dt={dt}"], case="a")
    p = prepare(cfg)
    rec = Record(p)
    loop(p, record=rec)
    return np.r_[rec.x[p.n_steps], rec.c[p.n_steps][0:10]]     # truth, compensator, observer


def test_continuous_step_is_fourth_order():
    ref = _final_state(0.0005)
    errors = [np.max(np.abs(_final_state(dt) - ref)) for dt in (0.008, 0.004, 0.002)]
    ratios = [errors[i] / errors[i + 1] for i in range(2)]
    assert all(10 < r < 32 for r in ratios), (errors, ratios)
