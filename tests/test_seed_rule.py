"""The sweep's seed rule against the documented formula, computed here (not with run_seed).

README (Seeds and re-runs) and run_seed's docstring: run i of campaign seed c gets the seed
SeedSequence(c, spawn_key=(i,)), 63 bits; that seed draws the run's values, in the order of the
[[vary]] entries, and is its sim.seed. The 63 bits: the first 64 bits the SeedSequence generates (two
32-bit words, the first the high one) without the lowest bit, as the README's example run shows
(run 1 of the campaign seed 2016 has sim.seed = 5858581021958907594).
"""
from pathlib import Path

import numpy as np
import pytest

from tethered_sim.campaign import spec as sweep_spec

README = Path(__file__).resolve().parent.parent / "README.md"


def documented_seed(campaign_seed: int, i: int) -> int:
    hi, lo = np.random.SeedSequence(campaign_seed, spawn_key=(i,)).generate_state(2, np.uint32)
    return (int(hi) * 2**32 + int(lo)) // 2


def test_readme_example_seed():
    assert "--set sim.seed=5858581021958907594" in README.read_text()
    assert documented_seed(2016, 1) == 5858581021958907594


@pytest.mark.parametrize("campaign", [0, 1, 7, 2016, 2**32 + 5, 2**62 + 11])
def test_run_seed_is_the_documented_formula(campaign):
    for i in (0, 1, 2, 3, 17, 999, 123456):
        s = sweep_spec.run_seed(campaign, i)
        assert s == documented_seed(campaign, i), (campaign, i)
        assert isinstance(s, int) and 0 <= s < 2**63


def test_seeds_do_not_collide_across_runs_and_campaigns():
    """No seed repeats over 4 campaigns x 500 runs (a seed + index or index-only rule would)."""
    seeds = [sweep_spec.run_seed(c, i) for c in range(4) for i in range(500)]
    assert len(set(seeds)) == len(seeds)


def _spec(seed=2016):
    return sweep_spec.parse_sweep({
        "case": "a", "seed": seed,
        "vary": [{"key": "truth.m_R_scale", "dist": "uniform", "low": 0.95, "high": 1.05},
                 {"key": "initial.q_error", "index": 0, "dist": "normal", "mean": 0.1, "std": 0.05},
                 {"key": "sensors.gyroscope.noise_std", "dist": "loguniform", "low": 1e-4, "high": 1e-2}]})


@pytest.mark.parametrize("override", [None, 3])
def test_task_draws_its_values_and_sim_seed_from_the_documented_seed(override):
    spec = _spec()
    campaign = spec.seed if override is None else override
    for i in (0, 1, 5):
        task = sweep_spec.make_task(spec, i, override)
        seed = documented_seed(campaign, i)
        assert task.seed == seed
        assert task.sets[-1] == f"sim.seed={seed}"
        rng = np.random.default_rng(seed)
        expected = [rng.uniform(0.95, 1.05), rng.normal(0.1, 0.05), np.exp(rng.uniform(np.log(1e-4), np.log(1e-2)))]
        labels = ["truth.m_R_scale", "initial.q_error[0]", "sensors.gyroscope.noise_std"]
        assert [label for label, _ in task.values] == labels
        np.testing.assert_allclose([v for _, v in task.values], expected, rtol=1e-15)
