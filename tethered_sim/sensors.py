"""Table I sensors: additive errors (bias + seeded Gaussian noise) held at each sensor's rate.

The fused step adds these errors to the ideal measurements it computes from the
truth: w_2 = l (winch encoder), w_3 = phi, w_4 = delta (gimbal encoders),
w_5 accelerometer R_R^T (p_ddot + g e_z), w_6 gyroscope w_R, w_7 magnetometer
R_R^T h^W. The platform state w_1 is taken as exact (up to the derivative
truncation of case c). In sampled mode each channel is refreshed only at its
own rate (the sample flags); in continuous mode rates are ignored.
"""
from __future__ import annotations

import numpy as np

# (config name, channel count, first channel) in the step's 12-channel layout
SENSORS = (("encoder_l", 1, 0), ("encoder_phi", 1, 1), ("encoder_delta", 1, 2),
           ("accelerometer", 3, 3), ("gyroscope", 3, 6), ("magnetometer", 3, 9))
N_CHANNELS = 12


def sample_steps(rate: float, n_steps: int, dt: float) -> np.ndarray:
    """Boolean (n_steps,): True at steps where a sensor of `rate` Hz takes a new sample (step 0 always)."""
    k = np.arange(n_steps)
    tick = np.floor(k * dt * rate + 1e-9)
    fresh = np.empty(n_steps, dtype=bool)
    fresh[0] = True
    fresh[1:] = tick[1:] > tick[:-1]
    return fresh


def perturbations(cfg_sensors: dict, n_steps: int, dt: float, seed: int):
    """(errors (n_steps, 12), fresh (n_steps, 12)) for the [sensors] config; reproducible per seed.

    Each sensor draws from its own stream (seed, index), so changing one sensor's
    noise leaves the others' samples unchanged.
    """
    errors = np.zeros((n_steps, N_CHANNELS))
    fresh = np.zeros((n_steps, N_CHANNELS), dtype=bool)
    for idx, (name, n, first) in enumerate(SENSORS):
        spec = cfg_sensors[name]
        f = sample_steps(float(spec["rate"]), n_steps, dt)
        rng = np.random.default_rng([int(seed), idx])
        n_samples = int(f.sum())
        draws = float(spec["noise_std"]) * rng.standard_normal((n_samples, n))
        held = draws[np.cumsum(f) - 1]                       # zero-order hold between samples
        errors[:, first:first + n] = held + np.asarray(spec["bias"], dtype=float)
        fresh[:, first:first + n] = f[:, None]
    return errors, fresh
