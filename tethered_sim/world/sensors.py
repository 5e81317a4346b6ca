"""Table I sensors: additive errors (bias + seeded Gaussian noise) held at each sensor's rate.

The fused step adds these errors to the ideal measurements it computes from the
truth: w_2 = l (winch encoder), w_3 = phi, w_4 = delta (gimbal encoders),
w_5 accelerometer R_R^T (p_ddot + g e_z), w_6 gyroscope w_R, w_7 magnetometer
R_R^T h^W. The platform state w_1 (R_C, v_C, w_C) gets its own errors, applied to
the controller's copy of the platform motion (platform_errors). In sampled mode each
channel is refreshed only at its own rate (the sample flags); in continuous mode the
on-board sensor rates are ignored.
"""
from __future__ import annotations

import numpy as np

from ..layout import MEAS, PLATFORM

# (config name, channel count, first channel) of each sensor: the blocks of the step's meas layout
SENSORS = tuple((name, MEAS[name].stop - MEAS[name].start, MEAS[name].start) for name in MEAS.names())
N_CHANNELS = MEAS.size


def sample_steps(rate: float, n_steps: int, dt: float) -> np.ndarray:
    """Boolean (n_steps,): True at steps where a sensor of `rate` Hz takes a new sample (step 0 always)."""
    return _sample_steps(float(rate), 0, int(n_steps), float(dt))


def _sample_steps(rate: float, k0: int, k1: int, dt: float) -> np.ndarray:
    """Boolean (k1 - k0,): fresh samples at steps k0..k1-1 (the same values whatever the blocks)."""
    k = np.arange(max(k0 - 1, 0), k1)
    tick = np.floor(k * dt * rate + 1e-9)
    if k0 > 0:
        return tick[1:] > tick[:-1]
    fresh = np.empty(k1, dtype=bool)
    fresh[:1] = True
    fresh[1:] = tick[1:] > tick[:-1]
    return fresh


def rates(cfg_sensors: dict) -> tuple:
    """Sampling rates [Hz] of the sensors, in SENSORS order (the key of sample_flags)."""
    return tuple(float(cfg_sensors[name]["rate"]) for name, _, _ in SENSORS)


def sample_flags(rates: tuple, n_steps: int, dt: float, k0: int = 0) -> np.ndarray:
    """(n_steps, 12) fresh-sample flags of the channels at steps k0 .. k0 + n_steps - 1 for per-sensor
    `rates` (SENSORS order)."""
    fresh = np.zeros((n_steps, N_CHANNELS), dtype=bool)
    for rate, (_, n, first) in zip(rates, SENSORS):
        fresh[:, first:first + n] = _sample_steps(float(rate), int(k0), int(k0) + int(n_steps), float(dt))[:, None]
    return fresh


def clear_caches() -> None:
    """Nothing is cached here any more (errors and flags are computed block by block); kept for the API."""


class SensorErrors:
    """The sensor errors (bias + seeded noise held between samples) and fresh-sample flags of one run,
    computed block by block of steps: consecutive blocks give the values of one big block.

    Each sensor draws from its own stream (seed, index), so changing one sensor's noise leaves the
    others' samples unchanged; a block draws only the samples it needs, and holds the last sample
    of the previous block until its own first one.
    """

    def __init__(self, cfg_sensors: dict, dt: float, seed: int):
        self.rates, self.dt = rates(cfg_sensors), float(dt)
        self._channels = []                       # (first, n, std, bias or None, generator, rate)
        for idx, (name, n, first) in enumerate(SENSORS):
            spec = cfg_sensors[name]
            std, bias = float(spec["noise_std"]), np.asarray(spec["bias"], dtype=float)
            if std > 0 or bias.any():
                rng = np.random.default_rng([int(seed), idx]) if std > 0 else None
                self._channels.append((first, n, std, bias if bias.any() else None, rng, self.rates[idx]))
        self._held: dict[int, np.ndarray] = {}    # first channel -> the last noise sample drawn
        self._next = 0                            # the next step: blocks come in order

    @property
    def error_free(self) -> bool:
        return not self._channels

    def block(self, k0: int, k1: int, flags: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
        """(errors (k1 - k0, 12), fresh (k1 - k0, 12) bool, or None unless `flags`) at steps k0..k1-1; k0 is
        where the last block ended."""
        if k0 != self._next:
            raise ValueError(f"sensor blocks must be consecutive: expected step {self._next}, got {k0}")
        self._next = k1
        fresh = sample_flags(self.rates, k1 - k0, self.dt, k0) if flags else None
        errors = np.zeros((k1 - k0, N_CHANNELS))
        for first, n, std, bias, rng, rate in self._channels:
            if rng is not None:                   # noise-free channels draw nothing
                f = fresh[:, first] if flags else _sample_steps(rate, k0, k1, self.dt)
                draws = std * rng.standard_normal((int(f.sum()), n))
                held = self._held.get(first, np.zeros((0, n)))
                pool = np.concatenate([held, draws])
                errors[:, first:first + n] = pool[np.cumsum(f) - 1 + len(held)]   # zero-order hold
                if len(pool):
                    self._held[first] = pool[-1:]
            if bias is not None:
                errors[:, first:first + n] += bias
        return errors, fresh


def perturbations(cfg_sensors: dict, n_steps: int, dt: float, seed: int):
    """(errors (n_steps, 12), fresh (n_steps, 12)) for the [sensors] config; reproducible per seed
    (one block of :class:`SensorErrors`)."""
    return SensorErrors(cfg_sensors, dt, seed).block(0, int(n_steps))


def _rotation(v: np.ndarray) -> np.ndarray:
    """exp([v]x) for rows of rotation vectors v (n, 3) (Rodrigues)."""
    th = np.linalg.norm(v, axis=1)
    k = np.where(th[:, None] > 0, v / np.maximum(th, 1e-300)[:, None], 0.0)
    K = np.zeros((len(v), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    K = K - K.transpose(0, 2, 1)
    s, c = np.sin(th)[:, None, None], np.cos(th)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


class PlatformErrors:
    """The errors of w_1 (the controller's copy of the platform vectors, layout platform) of one run.

    R_C is perturbed by a small rotation exp([n]x) (body side), v_C and omega_C by additive bias +
    noise; every error is held between the samples of `spec["rate"]` (sample i covers
    floor(t rate + 1e-9) = i + origin). Times may come in any order within a call, but across calls
    no sample before the earliest of the previous call: the draws are kept only from there on, so
    blocks of a run in time order cost the memory of one block.
    """

    def __init__(self, spec: dict, seed: int, origin: int = 0):
        self.rate = float(spec["rate"])
        self.sa, self.sv, self.sw = (float(spec[k]) for k in ("attitude_noise_std", "velocity_noise_std",
                                                              "rate_noise_std"))
        self.bv, self.bw = np.asarray(spec["velocity_bias"], float), np.asarray(spec["rate_bias"], float)
        self.active = not (self.sa == self.sv == self.sw == 0 and not self.bv.any() and not self.bw.any())
        self._rng = np.random.default_rng([int(seed), len(SENSORS)])
        self._origin = int(origin)
        self._lo, self._draws = 0, np.zeros((0, 9))      # draws of samples _lo .. _lo + len - 1

    def apply(self, t: np.ndarray, platform_rows: np.ndarray) -> np.ndarray:
        """The rows (n, 33) at times t with the errors applied (a new array)."""
        out = np.array(platform_rows, dtype=float)
        n = len(t)
        if n == 0:
            return out
        sample = np.floor(t * self.rate + 1e-9).astype(np.int64) - self._origin
        lo, hi = int(sample.min()), int(sample.max())
        if lo < self._lo:
            raise ValueError(f"platform error samples must not go back in time: sample {lo} < {self._lo}")
        have = self._lo + len(self._draws)
        if hi >= have:
            self._draws = np.concatenate([self._draws, self._rng.standard_normal((hi + 1 - have, 9))])
        self._draws = self._draws[lo - self._lo:]
        self._lo = lo
        draws = self._draws[sample - lo]
        if self.sa > 0:
            R = out[:, PLATFORM["R_C"]].reshape(n, 3, 3) @ _rotation(self.sa * draws[:, 0:3])
            out[:, PLATFORM["R_C"]] = R.reshape(n, 9)
        out[:, PLATFORM["v_C"]] += self.sv * draws[:, 3:6] + self.bv
        out[:, PLATFORM["w_C"]] += self.sw * draws[:, 6:9] + self.bw
        return out


def platform_errors(spec: dict, t: np.ndarray, seed: int, platform_rows: np.ndarray) -> np.ndarray | None:
    """The controller's copy of the platform vectors (n, 33) with the errors of w_1 applied (None: no
    error), sample indices counted from the earliest of t (one call of :class:`PlatformErrors`)."""
    t = np.asarray(t, dtype=float)
    origin = int(np.floor(t * float(spec["rate"]) + 1e-9).astype(np.int64).min()) if len(t) else 0
    errors = PlatformErrors(spec, seed, origin)
    return errors.apply(t, platform_rows) if errors.active else None


# ---- the extensions' sensors (issue 13): winch load cell, platform IMU --------------------------
# (config table, key of the noise std, key of the bias, channel count), in the order of the meas_extra
# blocks the extended law's step appends to meas. Streams (seed, 7 + index): the Table I sensors and w_1
# keep their samples.
EXTRA_SENSORS = (("load_cell", "noise_std", "bias", 1), ("platform_imu", "accel_noise_std", "accel_bias", 3),
                 ("platform_imu", "gyro_noise_std", "gyro_bias", 3))
_EXTRA_STREAM = len(SENSORS) + 1


def extra_rates(cfg_sensors: dict) -> tuple:
    """Sampling rates [Hz] of the extensions' sensor channels (EXTRA_SENSORS order)."""
    return tuple(float(cfg_sensors[table]["rate"]) for table, _, _, _ in EXTRA_SENSORS)


class ExtraSensorErrors:
    """The errors and fresh-sample flags of the extensions' sensors, block by block of steps, as
    :class:`SensorErrors` does for Table I's (consecutive blocks give the values of one big block)."""

    def __init__(self, cfg_sensors: dict, dt: float, seed: int):
        self.dt = float(dt)
        self._channels = []                   # (first, n, rate, std, bias, generator or None)
        first = 0
        for idx, (table, std_key, bias_key, n) in enumerate(EXTRA_SENSORS):
            spec = cfg_sensors[table]
            std = float(spec[std_key])
            rng = np.random.default_rng([int(seed), _EXTRA_STREAM + idx]) if std > 0 else None
            self._channels.append((first, n, float(spec["rate"]), std, np.asarray(spec[bias_key], dtype=float), rng))
            first += n
        self.size = first
        self._held: dict[int, np.ndarray] = {}
        self._next = 0

    def block(self, k0: int, k1: int) -> tuple[np.ndarray, np.ndarray]:
        """(errors (k1 - k0, 7), fresh (k1 - k0, 7) bool) at steps k0..k1-1; k0 is where the last block ended."""
        if k0 != self._next:
            raise ValueError(f"sensor blocks must be consecutive: expected step {self._next}, got {k0}")
        self._next = k1
        errors, fresh = np.zeros((k1 - k0, self.size)), np.zeros((k1 - k0, self.size), dtype=bool)
        for first, n, rate, std, bias, rng in self._channels:
            f = _sample_steps(rate, k0, k1, self.dt)
            fresh[:, first:first + n] = f[:, None]
            if rng is not None:
                draws = std * rng.standard_normal((int(f.sum()), n))
                held = self._held.get(first, np.zeros((0, n)))
                pool = np.concatenate([held, draws])
                errors[:, first:first + n] = pool[np.cumsum(f) - 1 + len(held)]   # zero-order hold between samples
                if len(pool):
                    self._held[first] = pool[-1:]
            errors[:, first:first + n] += bias
        return errors, fresh


def extra_perturbations(cfg_sensors: dict, n_steps: int, dt: float, seed: int):
    """(errors (n_steps, 7), fresh (n_steps, 7)) of the extensions' sensors, as perturbations() does for Table I's
    (one block of :class:`ExtraSensorErrors`)."""
    return ExtraSensorErrors(cfg_sensors, dt, seed).block(0, int(n_steps))
