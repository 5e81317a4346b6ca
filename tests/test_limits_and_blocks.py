"""Input size limits and the controller's update times over blocks of inputs: a log above MAX_LOG_BYTES (bytes:
8 per value) and a configuration file above MAX_CONFIG_BYTES are refused, their limits themselves accepted; the
sampled mode's update flags sit at every n_c-th step of the run, whatever the blocks (n_c not dividing them)."""
import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.config.loader import MAX_CONFIG_BYTES
from tethered_sim.config.schema import LOG_WIDTH, MAX_LOG_BYTES
from tethered_sim.errors import ConfigError
from tethered_sim.layout import FLAGS
from tethered_sim.sim import prepare


@pytest.mark.parametrize("factor", [1.5, 4.0])
def test_a_log_above_the_byte_limit_is_refused(factor):
    """rows x LOG_WIDTH values of 8 bytes: a log of `factor` times MAX_LOG_BYTES is refused, naming the size."""
    rows = int(factor * MAX_LOG_BYTES / (LOG_WIDTH * 8))
    with pytest.raises(ConfigError, match=r"sim.log_every: the log would hold .* above the limit"):
        load_config(sets=[f"sim.duration={rows * 0.001}", "sim.log_every=1"])


def test_a_config_file_of_the_limit_is_read_and_one_byte_more_is_refused(tmp_path):
    head = b"[sim]\nduration = 1.0\n# "
    ok = tmp_path / "ok.toml"
    ok.write_bytes(head + b"x" * (MAX_CONFIG_BYTES - len(head) - 1) + b"\n")
    assert ok.stat().st_size == MAX_CONFIG_BYTES
    assert load_config(str(ok))["sim"]["duration"] == 1.0
    big = tmp_path / "big.toml"
    big.write_bytes(head + b"x" * (MAX_CONFIG_BYTES - len(head)) + b"\n")
    with pytest.raises(ConfigError, match=f"larger than {MAX_CONFIG_BYTES} bytes"):
        load_config(str(big))


@pytest.mark.parametrize("rate, n_c", [(125.0, 8), (1000.0 / 3.0, 3)])
def test_update_flags_are_every_n_c_steps_of_the_run_whatever_the_blocks(rate, n_c):
    p = prepare(load_config(sets=["sim.mode='sampled'", f"sim.control_rate={rate!r}", "sim.duration=1.0"]))
    upd = FLAGS.index("update")
    for size in (50, 150, 400):
        flags = np.concatenate([b.flags[:, upd].copy() for b in p.inputs.blocks(size)])
        want = (np.arange(len(flags)) % n_c == 0).astype(float)
        np.testing.assert_array_equal(flags, want, err_msg=f"blocks of {size}")
