"""The ship platform's attitude is the documented swell: roll and pitch sinusoids of their own periods."""
import numpy as np

from tethered_sim.world.platform import PLATFORM_DEFAULTS, make_platform


def test_ship_roll_and_pitch_are_their_sinusoids():
    c = PLATFORM_DEFAULTS["ship"]
    t = np.linspace(0.0, 30.0, 601)
    R = make_platform({"kind": "ship"}).sample(t).R          # Rz(heading) Ry(pitch) Rx(roll)
    roll, pitch = np.arctan2(R[:, 2, 1], R[:, 2, 2]), -np.arcsin(R[:, 2, 0])
    np.testing.assert_allclose(roll, c["roll_amplitude"] * np.sin(2 * np.pi * t / c["roll_period"]), atol=1e-12)
    np.testing.assert_allclose(pitch, c["pitch_amplitude"] * np.sin(2 * np.pi * t / c["pitch_period"]), atol=1e-12)
    assert c["roll_period"] != c["pitch_period"]
