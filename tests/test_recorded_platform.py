"""platform.kind = "recorded": a motion log replayed through the smoothing spline.

The replay test records the analytic ship at 50 Hz (and 100 Hz, slow) from t = -5 s to 70 s, replays it
and compares the closed-loop results of the paper's task with those of the analytic ship.

Bound, fixed before measuring: noise-free samples of 0.1-0.2 Hz sinusoids make the spline's value
exact to rounding and its k-th derivative wrong by about A w^4 (h w)^2 (the quintic's 4th derivative
is piecewise linear) — for the heave, 0.2 (0.785)^4 (0.02 0.785)^2 / 12 ~ 2e-6 m/s^4 — so the
platform inputs agree within 1e-5 (v_C''' , w_C''' in their units; asserted first).  That error enters
the law's feed-forward of q^(4); the decoupled chains (poles -1..-4, static gain 1 / 24) turn a
4th-derivative error e into an output error of about e / 24 ~ 1e-7; with a factor 10 for the
transients and the observer, the outputs (l [m], phi, delta, psi [rad], f_L [N]) and the vehicle
position agree within 1e-6 — 30 times below the run's own tracking error (3.5e-5 m).
"""
import numpy as np
import pytest
from scipy.integrate import trapezoid

from tethered_sim.config import load_config
from tethered_sim.errors import PlatformConfigError
from tethered_sim.physics.rotations import R_to_quat
from tethered_sim.sim import run_simulation
from tethered_sim.sim.log import OUTPUTS, col
from tethered_sim.world import recorded, tables
from tethered_sim.world.platform import PLATFORM_DEFAULTS, make_platform

SHIP = make_platform({"kind": "ship"})
HEADER = ("t", "x", "y", "z", "qw", "qx", "qy", "qz")


def record(path, rate, t0=-5.0, t1=70.0, platform=SHIP, extra=()):
    """The platform sampled at `rate` [Hz] into a CSV (17 significant digits), optional velocity columns."""
    t = np.arange(round(t0 * rate), round(t1 * rate) + 1) / rate
    s = platform.sample(t)
    cols = [t, s.p, R_to_quat(s.R)]
    names = list(HEADER)
    if "v" in extra:
        cols.append(s.p_dot)
        names += ["vx", "vy", "vz"]
    if "w" in extra:
        cols.append(s.w[:, 0])
        names += ["wx", "wy", "wz"]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(names), comments="", fmt="%.17g")
    return str(path)


def replay(path, **params):
    return make_platform({"kind": "recorded", "recorded": {"file": str(path), **params}})


def test_replayed_inputs_match_the_analytic_platform(tmp_path):
    rec = replay(record(tmp_path / "ship.csv", 50))
    t = np.linspace(0, 60, 6001)
    a, b = SHIP.sample(t), rec.sample(t)
    for name in ("p", "p_dot", "R"):
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), rtol=0, atol=1e-10)
    np.testing.assert_allclose(b.p_ddot, a.p_ddot, rtol=0, atol=1e-8)
    np.testing.assert_allclose(b.v, a.v, rtol=0, atol=1e-5)
    np.testing.assert_allclose(b.w, a.w, rtol=0, atol=1e-5)
    np.testing.assert_allclose(b.yaw, a.yaw, rtol=0, atol=1e-10)


def _closed_loop_difference(tmp_path, rate):
    path = record(tmp_path / f"ship{rate}.csv", rate)
    a = run_simulation(load_config(sets=["platform.kind='ship'"]))
    b = run_simulation(load_config(sets=["platform.kind='recorded'", f"platform.recorded.file='{path}'"]))
    assert a.status == b.status == "ok"
    names = OUTPUTS + ("px", "py", "pz")
    return max(np.abs(a.log[:, col(n)] - b.log[:, col(n)]).max() for n in names), a


def test_replayed_ship_at_50_hz_gives_the_same_closed_loop(tmp_path):
    diff, a = _closed_loop_difference(tmp_path, 50)
    assert diff < 1e-6
    assert a.metrics["errors"]["l"]["max_abs"] > 30 * diff     # the bound is below the run's own error


@pytest.mark.slow
def test_replayed_ship_at_100_hz_gives_the_same_closed_loop(tmp_path):
    diff, _ = _closed_loop_difference(tmp_path, 100)
    assert diff < 1e-6


def test_rotation_and_derivatives_are_consistent(tmp_path):
    """dR/dt = R [w]x and v = R^T p_dot hold for the replayed motion, and the derivatives are derivatives."""
    rec = replay(record(tmp_path / "ship.csv", 20), cutoff=2.0)
    t, h = np.linspace(1, 59, 117), 1e-3
    s = rec.sample(t)
    fd = lambda f: (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h)
    Rdot = fd(lambda x: rec.sample(x).R)
    w = s.w[:, 0]
    skew = np.zeros((len(t), 3, 3))
    skew[:, 0, 1], skew[:, 0, 2], skew[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    skew -= np.transpose(skew, (0, 2, 1))
    np.testing.assert_allclose(Rdot, s.R @ skew, atol=1e-8)
    np.testing.assert_allclose(s.v[:, 0], np.einsum("nji,nj->ni", s.R, s.p_dot), atol=1e-12)
    for k in range(1, 4):
        np.testing.assert_allclose(s.v[:, k], fd(lambda x: rec.sample(x).v[:, k - 1]), atol=1e-6)
        np.testing.assert_allclose(s.w[:, k], fd(lambda x: rec.sample(x).w[:, k - 1]), atol=1e-6)


def test_sampling_does_not_depend_on_the_blocks(tmp_path):
    rec = replay(record(tmp_path / "ship.csv", 50))
    t = np.linspace(-1, 61, 10007)
    whole = rec._sample(t)
    parts = [rec._sample(t[i:i + 1000]) for i in range(0, len(t), 1000)]
    for name in ("p", "p_dot", "p_ddot", "R", "v", "w", "yaw"):
        np.testing.assert_array_equal(getattr(whole, name), np.concatenate([getattr(p, name) for p in parts]))


def test_a_turning_platform_keeps_a_continuous_yaw(tmp_path):
    """A record whose heading wraps through +-pi (expr platform circling) replays with a continuous yaw."""
    circling = make_platform({"kind": "expr", "expr": {"x": "20*cos(0.2*t)", "y": "20*sin(0.2*t)", "z": "0"}})
    rec = replay(record(tmp_path / "circle.csv", 20, -2, 62, circling))
    t = np.linspace(0, 60, 3001)
    a, b = circling.sample(t), rec.sample(t)
    np.testing.assert_allclose(b.R, a.R, atol=1e-9)
    np.testing.assert_allclose(b.yaw[:, 1:], a.yaw[:, 1:], atol=1e-6)
    assert np.all(np.abs(np.diff(b.yaw[:, 0])) < 0.01)


def noise_std(sigma, rate, cutoff, k, tau2=0.0):
    """Std of the k-th derivative of white noise (std sigma at `rate` Hz) through the smoother's gain
    1 / (1 + tau^2 w^2 + (f/f_c)^6) (tau^2 > 0: exact derivative samples given alongside)."""
    f = np.linspace(0.0, rate / 2, 200001)
    w = 2 * np.pi * f
    gain = 1.0 / (1.0 + tau2 * w ** 2 + (f / cutoff) ** 6)
    return sigma * np.sqrt(2.0 / rate * trapezoid(w ** (2 * k) * gain ** 2, f))


def _noisy_record(tmp_path, rate, sigma_p, sigma_q, seed):
    rng = np.random.default_rng(seed)
    t = np.arange(-5 * rate, 70 * rate + 1) / rate
    s = SHIP.sample(t)
    q = R_to_quat(s.R) + rng.normal(0, sigma_q, (len(t), 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    rows = np.column_stack([t, s.p + rng.normal(0, sigma_p, s.p.shape), q])
    np.savetxt(tmp_path / "noisy.csv", rows, delimiter=",", header=",".join(HEADER), comments="", fmt="%.17g")
    np.savetxt(tmp_path / "noisy_vw.csv", np.column_stack([rows, s.p_dot, s.w[:, 0]]), delimiter=",",
               header=",".join(HEADER + ("vx", "vy", "vz", "wx", "wy", "wz")), comments="", fmt="%.17g")


def test_noisy_data_is_smoothed_as_the_cutoff_says(tmp_path):
    """1 mm position noise at 100 Hz: with cutoff = 1 Hz the acceleration error is within 6 standard
    deviations of the smoothed noise's (the 6th-order low-pass of the docs), and the 4th derivatives,
    hopeless without smoothing, improve by more than 100 times."""
    _noisy_record(tmp_path, 100, 1e-3, 2e-4, 7)
    tt = np.linspace(5, 55, 2001)
    exact = SHIP.sample(tt)
    auto = replay(tmp_path / "noisy.csv").sample(tt)
    smooth = replay(tmp_path / "noisy.csv", cutoff=1.0).sample(tt)
    err = lambda r, name, i=None: np.abs((getattr(r, name) if i is None else getattr(r, name)[:, i])
                                         - (getattr(exact, name) if i is None else getattr(exact, name)[:, i])).max()
    assert err(smooth, "p_ddot") < 6 * noise_std(1e-3, 100, 1.0, 2)
    assert err(smooth, "v", 3) < 0.01 * err(auto, "v", 3)
    assert err(smooth, "w", 3) < 0.01 * err(auto, "w", 3)


def test_velocity_columns_are_used(tmp_path):
    """The same noisy record with exact velocity columns: velocities and rates improve (the theory of the
    docs' weighting, tau = 1 / (2 pi f_c), predicts the ratio; ignoring the columns would give 1)."""
    _noisy_record(tmp_path, 50, 1e-3, 5e-4, 1)
    tt = np.linspace(5, 55, 1001)
    exact = SHIP.sample(tt)
    fc = 2.0
    a = replay(tmp_path / "noisy.csv", cutoff=fc).sample(tt)
    b = replay(tmp_path / "noisy_vw.csv", cutoff=fc).sample(tt)
    ratio = noise_std(1, 50, fc, 1, (2 * np.pi * fc) ** -2) / noise_std(1, 50, fc, 1)
    for name in ("p_dot", "w"):
        ea = np.abs(getattr(a, name).reshape(len(tt), -1)[:, :3] - getattr(exact, name).reshape(len(tt), -1)[:, :3])
        eb = np.abs(getattr(b, name).reshape(len(tt), -1)[:, :3] - getattr(exact, name).reshape(len(tt), -1)[:, :3])
        rms_a, rms_b = np.sqrt((ea ** 2).mean()), np.sqrt((eb ** 2).mean())
        assert rms_b < 1.25 * ratio * rms_a < rms_a, (name, rms_a, rms_b, ratio)


def test_time_offset_and_span(tmp_path):
    path = record(tmp_path / "ship.csv", 20, 95.0, 170.0)          # a log whose clock starts at 95 s
    rec = replay(path, time_offset=100.0)
    np.testing.assert_allclose(rec.sample([0.0, 60.0]).p, SHIP.sample([100.0, 160.0]).p, atol=1e-9)
    rec.sample([70.05])                                             # within the documented extrapolation
    with pytest.raises(PlatformConfigError, match=r"platform.recorded.file: the record .* cover t in \[-5, 70\] s; "
                                                  r"t = 75 s is outside"):
        rec.sample([1.0, 75.0])


def test_example_record_runs_end_to_end(tmp_path, capsys):
    from tethered_sim.cli import main

    code = main(["run", "--no-plots", "--duration", "20", "--out", str(tmp_path / "run"),
                 "--set", "platform.kind=recorded", "--set", "platform.recorded.file=examples/ship_motion.csv",
                 "--set", "platform.recorded.cutoff=0.5"])
    assert code == 0, capsys.readouterr().err


def _csv(tmp_path, text, name="bad.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


GOOD = "0,0,0,0,1,0,0,0\n"


def _rows(n, row=GOOD):
    return "".join(row.replace("0,0,0,0,", f"{i * 0.1!r},0,0,0,", 1) for i in range(n))


@pytest.mark.parametrize("text, key, message", [
    ("t,x,y,z,qw,qx,qy\n" + "0,0,0,0,1,0,0\n" * 8, "platform.recorded.file", r"missing column 'qz'"),
    ("t,x,y,z,qw,qx,qy,qz\n" + _rows(4) + "0.25,0,0,0,1,0,0,0\n" + GOOD.replace("0,", "1,", 1) * 3,
     "platform.recorded.file", r"row 5 \(line 6\), column 't': time 0.25 s does not increase"),
    ("t,x,y,z,qw,qx,qy,qz\n" + _rows(6) + "0.6,0,0,0,0.9,0,0,0\n", "platform.recorded.file",
     r"row 7 \(line 8\), columns qw, qx, qy, qz: quaternion norm 0.9 is not 1"),
    ("t,x,y,z,qw,qx,qy,qz\n" + _rows(2) + "0.2,0,nan,0,1,0,0,0\n" + _rows(5), "platform.recorded.file",
     r"row 3 \(line 4\), column 'y': nan is not finite"),
    ("t,x,y,z,qw,qx,qy,qz,wx,wy\n" + "0,0,0,0,1,0,0,0,0,0\n" * 8, "platform.recorded.file",
     r"missing column 'wz' \(given: wx, wy; all three or none\)"),
    ("t,x,y,z,qw,qx,qy,qz\n" + _rows(8) + "0.8,0,0,0,0.7071068,0,0.7071068,0\n", "platform.recorded.file",
     r"row 9 \(line 10\), columns qw, qx, qy, qz: pitch 90.0 deg"),
    ("t,x,y,z,qw,qx,qy,qz\n" + _rows(3), "platform.recorded.file", r"3 rows; at least 6 are needed"),
    ("t,x,y,z,qw,qx,qy,qz\n" + _rows(8), "platform.recorded.cutoff", r"above the Nyquist frequency"),
])
def test_bad_records_name_the_row_and_column(tmp_path, text, key, message):
    cutoff = 100.0 if key.endswith("cutoff") else 0.0
    with pytest.raises(PlatformConfigError, match=message) as err:
        replay(_csv(tmp_path, text), cutoff=cutoff)
    assert err.value.key == key and "\n" not in str(err.value)


def test_large_file_refused_before_reading(tmp_path, monkeypatch):
    path = record(tmp_path / "ship.csv", 10)
    monkeypatch.setattr(tables, "MAX_FILE_BYTES", 1000)
    read = []
    monkeypatch.setattr(tables, "open", lambda *a, **k: read.append(a), raising=False)
    with pytest.raises(PlatformConfigError, match=r"MiB is larger than the limit"):
        replay(path)
    assert not read


@pytest.mark.parametrize("cfg, key", [
    ({"kind": "recorded"}, "platform.recorded.file"),
    ({"kind": "recorded", "recorded": {"file": 3}}, "platform.recorded.file"),
    ({"kind": "recorded", "recorded": {"file": "a.csv", "cutoff": -1.0}}, "platform.recorded.cutoff"),
    ({"kind": "recorded", "recorded": {"fil": "a.csv"}}, "platform.recorded.fil"),
    ({"kind": "recorded", "recorded": {"file": "/nonexistent.csv"}}, "platform.recorded.file"),
    ({"kind": "recorded", "recorded": {"file": "examples/waypoints.toml"}}, "platform.recorded.file"),
])
def test_bad_recorded_configs_name_the_key(cfg, key):
    with pytest.raises(PlatformConfigError) as err:
        make_platform(cfg)
    assert err.value.key == key


def test_other_kinds_do_not_read_the_file():
    make_platform({"kind": "road", "recorded": {"file": "/nonexistent.csv"}})   # typed, not read
    assert PLATFORM_DEFAULTS["recorded"] == {"file": "", "cutoff": 0.0, "time_offset": 0.0}


def test_a_record_is_fitted_once_per_content(tmp_path, monkeypatch):
    path = record(tmp_path / "ship.csv", 20)
    recorded.clear_caches()
    fits = []
    real = recorded._fit
    monkeypatch.setattr(recorded, "_fit", lambda *a: fits.append(1) or real(*a))
    replay(path)
    replay(path)
    assert len(fits) == 1


def test_rate_columns_give_the_euler_rates_of_a_rolling_pitching_turning_platform(tmp_path):
    """A platform that rolls, pitches and turns at once (every term of the Euler-rate map matters), recorded with
    noisy attitude and exact rate columns: each component of the replayed omega_C improves on the fit without
    the rates as the docs' weighting predicts (a wrong map from omega_C to the Euler rates would make it worse)."""
    turning = make_platform({"kind": "ship", "ship": {**PLATFORM_DEFAULTS["ship"], "roll_amplitude": 0.35,
                                                      "pitch_amplitude": 0.25}})
    rate, fc = 50, 2.0
    rng = np.random.default_rng(3)
    t = np.arange(-5 * rate, 70 * rate + 1) / rate
    s = turning.sample(t)
    heading = 0.3 * t                                           # turn at 0.3 rad/s about the world vertical
    c, sn = np.cos(heading), np.sin(heading)
    Rz = np.zeros((len(t), 3, 3))
    Rz[:, 0, 0], Rz[:, 0, 1], Rz[:, 1, 0], Rz[:, 1, 1], Rz[:, 2, 2] = c, -sn, sn, c, 1.0
    R = Rz @ s.R
    w = np.einsum("nji,nj->ni", s.R, np.tile([0.0, 0.0, 0.3], (len(t), 1))) + s.w[:, 0]   # R^T w_z + omega
    q = R_to_quat(R) + rng.normal(0, 5e-4, (len(t), 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    rows = np.column_stack([t, s.p, q])
    np.savetxt(tmp_path / "a.csv", rows, delimiter=",", header=",".join(HEADER), comments="", fmt="%.17g")
    np.savetxt(tmp_path / "b.csv", np.column_stack([rows, w]), delimiter=",",
               header=",".join(HEADER + ("wx", "wy", "wz")), comments="", fmt="%.17g")
    k = np.flatnonzero((t >= 5) & (t <= 55))[::2]
    tt, exact = t[k], w[k]
    a = replay(tmp_path / "a.csv", cutoff=fc).sample(tt).w[:, 0]
    b = replay(tmp_path / "b.csv", cutoff=fc).sample(tt).w[:, 0]
    ratio = noise_std(1, rate, fc, 1, (2 * np.pi * fc) ** -2) / noise_std(1, rate, fc, 1)
    for i in range(3):
        rms_a, rms_b = np.sqrt(np.mean((a[:, i] - exact[:, i]) ** 2)), np.sqrt(np.mean((b[:, i] - exact[:, i]) ** 2))
        assert rms_b < 1.25 * ratio * rms_a < rms_a, (i, rms_a, rms_b, ratio)
