"""Statistics of the sensor errors (Table I w_2..w_7) and of the platform errors (w_1).

Each channel's error is bias + N(0, noise_std^2), a fresh draw at each of its own sample instants
and held in between. The bounds, at a false-alarm probability ALPHA = 1e-6 per check (about 700
checks here: below 1e-3 for the whole file by Bonferroni; with fixed seeds the outcome is
deterministic, the bound says why it is not tuned):

* mean of the held stream over n steps: the holds w_j (steps) of N independent draws give
  Var(mean) = sigma^2 sum(w_j^2) / (sum w_j)^2, i.e. sigma^2 / N_independent for equal holds (not
  sigma^2 / n: held samples are not independent); |mean - bias| <= z sigma_mean, z = Phi^-1(1 - ALPHA/2).
* std of the N independent draws: (N - 1) s^2 / sigma^2 ~ chi^2(N - 1): s^2 / sigma^2 within the
  ALPHA/2 and 1 - ALPHA/2 quantiles over (N - 1) (about 1 +- 0.03 for N = 10^5).
* independence: the sample correlation of N pairs of independent normal draws satisfies
  r sqrt(N - 2) / sqrt(1 - r^2) ~ Student t(N - 2); |r| <= t_c / sqrt(N - 2 + t_c^2).

The noise levels are chosen far from 1 so that a variance used as the standard deviation (or a std
squared) is off by a factor >= 20.
"""
import functools
from fractions import Fraction

import numpy as np
import pytest
from scipy import stats

from tests import independent as ref
from tethered_sim.config import default_config
from tethered_sim.world import sensors

ALPHA = 1e-6
Z = stats.norm.ppf(1 - ALPHA / 2)
DT = Fraction(1, 1000)
N_STEPS = 100_000

# name: (noise_std, bias, rate [Hz]); channels in the step's order
SPEC = {
    "encoder_l": (0.003, 0.01, 1000.0),
    "encoder_phi": (0.002, -0.004, 500.0),
    "encoder_delta": (0.0025, 0.002, 250.0),
    "accelerometer": (0.05, [0.1, -0.05, 0.02], 200.0),
    "gyroscope": (0.01, [0.003, -0.002, 0.001], 400.0),
    "magnetometer": (0.02, [0.01, 0.0, -0.01], 300.0),         # 1/(rate dt) not an integer: holds 3 or 4
}
CHANNELS = [(name, axis) for name, (_, bias, _) in SPEC.items() for axis in range(np.size(bias))]


def _cfg():
    cfg = default_config()["sensors"]
    for name, (std, bias, rate) in SPEC.items():
        cfg[name].update(noise_std=std, bias=bias, rate=rate)
    return cfg


@pytest.fixture(scope="module")
def streams():
    """errors (n, 12) for seeds 0, 1, 2."""
    sensors.clear_caches()
    return {seed: sensors.perturbations(_cfg(), N_STEPS, float(DT), seed)[0] for seed in (0, 1, 2)}


@functools.lru_cache(maxsize=None)
def _sample_steps(rate: float, n: int) -> np.ndarray:
    """Steps that take a fresh sample: sample j (at t_j = j / rate) is read at the first step k with
    k dt >= t_j, k = ceil(j / (rate dt)) in exact integer arithmetic (rate = a / b, dt = 1 / 1000)."""
    r = Fraction(rate).limit_denominator(10**6)
    num, den = r.denominator * DT.denominator, r.numerator          # 1 / (rate dt) = num / den
    k = -(-np.arange(n * den // num + 2, dtype=np.int64) * num // den)
    return k[k < n]


def _samples(stream, column, rate):
    """The independent draws of one channel (its values at its sample steps) and the hold lengths."""
    steps = _sample_steps(rate, len(stream))
    holds = np.diff(np.r_[steps, len(stream)])
    return stream[steps, column], steps, holds


def _corr_bound(n):
    t_c = stats.t.ppf(1 - ALPHA / 2, n - 2)
    return t_c / np.sqrt(n - 2 + t_c**2)


def _assert_uncorrelated(draws: dict) -> None:
    """Every pair of the draw sequences (truncated to the shortest) has |r| within the bound."""
    keys = sorted(draws)
    n = min(d.size for d in draws.values())
    r = np.corrcoef(np.array([draws[k][:n] for k in keys]))
    bound = _corr_bound(n)
    i, j = np.triu_indices(len(keys), 1)
    bad = np.abs(r[i, j]) > bound
    assert not bad.any(), [(keys[a], keys[b], round(r[a, b], 4)) for a, b in zip(i[bad], j[bad])][:5]


@pytest.mark.parametrize("name, axis", CHANNELS)
def test_each_channel_holds_at_its_own_rate(streams, name, axis):
    """The error changes exactly at the channel's sample steps and is constant in between; the hold
    lengths are 1/(rate dt) steps (3 or 4 for 300 Hz at 1 kHz, 10/3 on average)."""
    std, _, rate = SPEC[name]
    column = dict(zip(CHANNELS, range(12)))[(name, axis)]
    e = streams[0][:, column]
    _, steps, holds = _samples(streams[0], column, rate)
    changes = np.flatnonzero(np.diff(e) != 0) + 1
    np.testing.assert_array_equal(changes, steps[1:])
    per = Fraction(1) / (Fraction(rate).limit_denominator(10**6) * DT)
    expected = {int(per)} if per.denominator == 1 else {int(per), int(per) + 1}
    assert set(holds[:-1]) == expected
    assert holds[:-1].mean() == pytest.approx(float(per), rel=1e-3)
    fresh = sensors.sample_flags(sensors.rates(_cfg()), N_STEPS, float(DT))[:, column]
    np.testing.assert_array_equal(np.flatnonzero(fresh), steps)


@pytest.mark.parametrize("name, axis", CHANNELS)
def test_mean_is_the_bias_and_std_the_noise(streams, name, axis):
    std, bias, rate = SPEC[name]
    column = dict(zip(CHANNELS, range(12)))[(name, axis)]
    b = np.ravel(bias)[axis]
    for seed, stream in streams.items():
        draws, _, holds = _samples(stream, column, rate)
        n = draws.size
        # mean of the held stream (what the controller sees over time)
        sigma_mean = std * np.sqrt(np.sum(holds.astype(float) ** 2)) / holds.sum()
        assert abs(stream[:, column].mean() - b) <= Z * sigma_mean, (seed, stream[:, column].mean(), b)
        # std of the independent draws
        ratio = np.var(draws - b, ddof=1) / std**2
        lo, hi = stats.chi2.ppf([ALPHA / 2, 1 - ALPHA / 2], n - 1) / (n - 1)
        assert lo <= ratio <= hi, f"seed {seed}: s^2/sigma^2 = {ratio:.4g} outside [{lo:.4g}, {hi:.4g}]"


def test_channels_and_seeds_give_independent_streams(streams):
    """Every pair of channels, in one seed and across seeds 0, 1, 2, is uncorrelated; a seed repeats."""
    draws = {(seed, c): _samples(s, c, SPEC[CHANNELS[c][0]][2])[0] for seed, s in streams.items() for c in range(12)}
    _assert_uncorrelated(draws)
    again = sensors.perturbations(_cfg(), N_STEPS, float(DT), 1)[0]
    np.testing.assert_array_equal(again, streams[1])


def test_one_sensors_noise_level_leaves_the_others_draws():
    """Each sensor draws from its own stream: changing the gyroscope's noise changes only its channels."""
    cfg = _cfg()
    base = sensors.perturbations(cfg, 2000, float(DT), 5)[0]
    cfg["gyroscope"]["noise_std"] = 0.5
    other = sensors.perturbations(cfg, 2000, float(DT), 5)[0]
    np.testing.assert_array_equal(np.delete(other, [6, 7, 8], axis=1), np.delete(base, [6, 7, 8], axis=1))
    bias = np.asarray(cfg["gyroscope"]["bias"])
    np.testing.assert_allclose(other[:, 6:9] - bias, (base[:, 6:9] - bias) * (0.5 / 0.01), rtol=1e-9)


# --------------------------------------------------------------------------- platform (w_1)

PLATFORM = {"attitude_noise_std": 0.004, "velocity_noise_std": 0.03, "rate_noise_std": 0.006,
            "velocity_bias": [0.02, -0.01, 0.005], "rate_bias": [-0.002, 0.001, 0.003], "rate": 250.0}
N_PLATFORM = 40_000


def _platform_rows(n):
    rng = np.random.default_rng(0)
    R_C = ref.axis_rotation([0.3, -0.5, 0.8], 0.9)
    row = np.concatenate([R_C.ravel(), rng.normal(0, 1, 24)])
    return np.tile(row, (n, 1))


@pytest.fixture(scope="module")
def platform_streams():
    """The step grid and its midpoints (as the simulator samples it), for seeds 0, 1, 2."""
    t = np.r_[np.arange(N_PLATFORM + 1), np.arange(N_PLATFORM) + 0.5] * float(DT)
    rows = _platform_rows(len(t))
    out = {}
    for seed in (0, 1, 2):
        meas = sensors.platform_errors(PLATFORM, t, seed, rows)
        R, Rm = rows[:, 0:9].reshape(-1, 3, 3), meas[:, 0:9].reshape(-1, 3, 3)
        first = _platform_first(t)                                              # rows are constant
        att = np.zeros((len(t), 3))
        att[first] = [ref.rotation_log(R[i].T @ Rm[i]) for i in first]          # body side: R_m = R exp(n)
        att = att[first][_platform_sample_index(t)]                             # held like the rest
        np.testing.assert_array_equal(meas[:, 12:21], rows[:, 12:21])          # derivatives passed exact
        np.testing.assert_array_equal(meas[:, 24:33], rows[:, 24:33])
        out[seed] = np.column_stack([att, meas[:, 9:12] - rows[:, 9:12], meas[:, 21:24] - rows[:, 21:24]])
        out[seed, "R_C"] = meas[:, 0:9]
    return t, out


def _platform_sample(t):
    return np.floor(t * PLATFORM["rate"] + 1e-9).astype(int)


def _platform_first(t):
    """Index of the first time of each platform sample."""
    return np.unique(_platform_sample(t), return_index=True)[1]


def _platform_sample_index(t):
    """Which sample each time belongs to (0, 1, ...)."""
    return np.searchsorted(np.unique(_platform_sample(t)), _platform_sample(t))


PLATFORM_CHANNELS = [("attitude_noise_std", None, a) for a in range(3)] + \
    [("velocity_noise_std", "velocity_bias", a) for a in range(3)] + [("rate_noise_std", "rate_bias", a) for a in range(3)]


def test_platform_errors_hold_at_the_platform_rate(platform_streams):
    """One draw per sample of `rate`: every time with the same floor(t rate) has the same error."""
    t, out = platform_streams
    e, first = np.column_stack([out[0, "R_C"], out[0][:, 3:9]]), _platform_first(t)
    np.testing.assert_array_equal(e, e[first][_platform_sample_index(t)])
    assert np.all(np.abs(np.diff(e[first], axis=0)) > 0)          # a new draw at every sample


@pytest.mark.parametrize("k", range(9))
def test_platform_error_statistics(platform_streams, k):
    t, out = platform_streams
    std_key, bias_key, axis = PLATFORM_CHANNELS[k]
    std = PLATFORM[std_key]
    bias = 0.0 if bias_key is None else PLATFORM[bias_key][axis]
    first = _platform_first(t)
    for seed in (0, 1, 2):
        draws = out[seed][first, k]
        n = draws.size
        assert abs(draws.mean() - bias) <= Z * std / np.sqrt(n), (seed, draws.mean(), bias)
        ratio = np.var(draws - bias, ddof=1) / std**2
        lo, hi = stats.chi2.ppf([ALPHA / 2, 1 - ALPHA / 2], n - 1) / (n - 1)
        assert lo <= ratio <= hi, f"{std_key}[{axis}] seed {seed}: s^2/sigma^2 = {ratio:.4g}"


def test_platform_streams_are_independent_of_each_other_and_of_the_sensors(platform_streams, streams):
    t, out = platform_streams
    first = _platform_first(t)
    draws = {("platform", seed, k): out[seed][first, k] for seed in (0, 1, 2) for k in range(9)}
    draws.update({("sensor", seed, c): _samples(s, c, SPEC[CHANNELS[c][0]][2])[0]
                  for seed, s in streams.items() for c in range(12)})
    _assert_uncorrelated(draws)


# --------------------------------------------------------------------------- the step's held measurements

def test_sampled_step_holds_each_measurement_at_its_sensor_rate():
    """In sampled mode the measurements the controller holds (c[20:32]) change exactly at each channel's
    own sample steps (noise makes every fresh sample differ), every 1000/rate steps."""
    from tethered_sim.config import load_config
    from tethered_sim.sim.loop import Record, loop
    from tethered_sim.sim.prepared import prepare

    sets = ["sim.duration=0.3", "sim.mode='sampled'", "sim.control_rate=1000.0"]
    rates = {"encoder_l": 1000.0, "encoder_phi": 500.0, "encoder_delta": 250.0, "accelerometer": 200.0,
             "gyroscope": 125.0, "magnetometer": 100.0}
    for name, rate in rates.items():
        sets += [f"sensors.{name}.rate={rate}", f"sensors.{name}.noise_std=1e-4"]
    p = prepare(load_config(sets=sets, case="a"))
    rec = Record(p)
    loop(p, record=rec)
    held = rec.c[1:p.n_steps + 1, 20:32]                 # after step k's update
    for c, (name, axis) in enumerate(CHANNELS):
        steps = _sample_steps(rates[name], p.n_steps)
        changes = np.flatnonzero(np.diff(held[:, c]) != 0) + 1
        np.testing.assert_array_equal(changes, steps[1:], err_msg=f"{name}[{axis}]")
        assert set(np.diff(steps)) == {int(1000 / rates[name])}


def test_no_two_streams_share_draws(streams, platform_streams):
    """Each (seed, sensor) and (seed, platform) stream is its own generator: no pair of consecutive
    draws (in generation order, normalized to N(0, 1), on a 1e-9 grid) appears in two streams.

    A correlation at equal index misses streams that share a generator at another offset or stride
    (e.g. the platform's 9 draws per sample reusing a sensor's stream); shared generators would share
    almost every pair. For independent streams the expected number of coinciding pairs is below
    (3e5)^2 (2e-9 x 0.3)^2 ~ 3e-5.
    """
    seqs = {}
    for seed, e in streams.items():
        for idx, (name, n, first) in enumerate(sensors.SENSORS):
            std, bias, rate = SPEC[name]
            steps = _sample_steps(rate, len(e))
            seqs["sensor", seed, name] = ((e[steps, first:first + n] - np.ravel(bias)) / std).ravel()
    t, out = platform_streams
    stds = np.repeat([PLATFORM["attitude_noise_std"], PLATFORM["velocity_noise_std"], PLATFORM["rate_noise_std"]], 3)
    biases = np.r_[0, 0, 0, PLATFORM["velocity_bias"], PLATFORM["rate_bias"]]
    for seed in (0, 1, 2):
        seqs["platform", seed] = ((out[seed][_platform_first(t)] - biases) / stds).ravel()
    keys = sorted(seqs, key=str)
    pairs = [np.round(np.c_[seqs[k][:-1], seqs[k][1:]] * 1e9).astype(np.int64) for k in keys]
    allp, label = np.concatenate(pairs), np.repeat(np.arange(len(keys)), [len(q) for q in pairs])
    order = np.lexsort((allp[:, 1], allp[:, 0]))
    allp, label = allp[order], label[order]
    shared = np.all(allp[1:] == allp[:-1], axis=1) & (label[1:] != label[:-1])
    found = {(keys[a], keys[b]) for a, b in zip(label[:-1][shared], label[1:][shared])}
    assert not found, f"{shared.sum()} pairs of draws shared by: {sorted(found, key=str)[:4]}"
