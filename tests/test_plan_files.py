"""Trajectories from files (trajectory.kind = waypoints | samples) and a user's trajectory object."""
import math

import numpy as np
import pytest

import tethered_sim as ts
from tethered_sim.config import load_config
from tethered_sim.errors import PlanError, TrajectoryConfigError
from tethered_sim.sim import run_simulation
from tethered_sim.world import jets as J
from tethered_sim.world import tables
from tethered_sim.world.desired import DesiredSample, JetTrajectory
from tethered_sim.world.platform import make_platform
from tethered_sim.world.trajectory import make_trajectory

P = make_platform({"kind": "ship"})
WAYPOINTS = np.array([   # t, x, y, z, f_L, psi (platform frame)
    [0.0, 0.0, 0.0, 0.3, 0.5, 0.0],
    [6.0, 0.0, 0.0, 2.5, 2.0, 0.0],
    [11.0, 1.0, 0.5, 2.5, 2.5, 0.4],
    [16.0, -0.5, 1.0, 2.8, 2.5, 0.0],
    [24.0, 0.0, 0.0, 0.3, 0.5, 0.0],
])


def write_csv(path, names, rows):
    path.write_text(",".join(names) + "\n" + "".join(",".join(repr(float(v)) for v in r) + "\n" for r in rows))
    return str(path)


def write_toml(path, names, rows):
    text = "".join("[[waypoint]]\n" + "".join(f"{n} = {float(v)!r}\n" for n, v in zip(names, r)) + "\n" for r in rows)
    path.write_text(text)
    return str(path)


def plan(path, kind="waypoints", frame="platform", **extra):
    return make_trajectory({"kind": kind, "file": path, "frame": frame, **extra})


def sample(traj, t):
    t = np.asarray(t, dtype=float)
    return traj.sample(t, P.sample(t))


@pytest.fixture
def wp_csv(tmp_path):
    return write_csv(tmp_path / "wp.csv", ("t", "x", "y", "z", "f_L", "psi"), WAYPOINTS)


def test_waypoints_pass_through_the_points_and_rest_at_the_ends(wp_csv):
    tr = plan(wp_csv)
    s = sample(tr, WAYPOINTS[:, 0])
    np.testing.assert_allclose(s.r, WAYPOINTS[:, 1:4], atol=1e-12)
    np.testing.assert_allclose(s.f_L[:, 0], WAYPOINTS[:, 4], atol=1e-12)
    np.testing.assert_allclose(s.psi[:, 0] - P.sample(WAYPOINTS[:, 0]).yaw[:, 0], WAYPOINTS[:, 5], atol=1e-12)
    ends = sample(tr, [-3.0, 0.0, 24.0, 30.0])
    np.testing.assert_allclose(ends.q[:, :, 1:], 0.0, atol=1e-9)          # at rest, derivatives 1..4
    np.testing.assert_allclose(ends.f_L[:, 1:], 0.0, atol=1e-9)


def test_waypoints_are_C4_across_the_rest_joins_and_C2_in_tension(wp_csv):
    tr = plan(wp_csv)
    eps = 1e-6
    for b in (0.0, 24.0):
        left, right = sample(tr, [b - eps]), sample(tr, [b + eps])
        scale = np.abs(sample(tr, np.linspace(0, 24, 2001)).q).max(axis=0) + 1e-3
        assert (np.abs(right.q - left.q)[0] / scale).max() < 1e-4
        np.testing.assert_allclose(right.f_L, left.f_L, atol=1e-4)
    # a minimum-snap (degree 7) join would leave the snap at the ends O(1): here it vanishes
    s = sample(tr, [1e-9, 24.0 - 1e-9])
    assert np.abs(s.q[:, :, 4]).max() < 1e-5


def test_waypoint_derivatives_are_derivatives(wp_csv):
    tr = plan(wp_csv)
    t, h = np.linspace(0.5, 23.5, 97), 1e-3

    def fd(f):
        return (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h)

    s = sample(tr, t)
    for k in range(1, 5):
        approx = fd(lambda x: sample(tr, x).q[:, :, k - 1])
        np.testing.assert_allclose(s.q[:, :, k], approx, atol=1e-5 * np.abs(s.q[:, :, k]).max() + 1e-9)
    np.testing.assert_allclose(s.f_L[:, 2], fd(lambda x: sample(tr, x).f_L[:, 1]), atol=1e-6)


def test_two_waypoints_give_the_degree_9_smoothstep(tmp_path):
    rows = [[2.0, 0.3, 1.2, 0.0, 0.5], [7.0, 2.3, 1.5, 0.1, 2.5]]
    tr = plan(write_csv(tmp_path / "two.csv", ("t", "l", "phi", "delta", "f_L"), rows), frame="joint")
    t = np.linspace(0, 9, 301)
    s = sample(tr, t)
    blend = J.smoothstep((J.Jet.time(t, 4) - 2.0) / 5.0).derivs          # (5, N)
    for i, (y0, y1) in enumerate(((0.3, 2.3), (1.2, 1.5))):
        expected = (y1 - y0) * blend.T
        expected[:, 0] += y0
        np.testing.assert_allclose(s.q[:, i, :], expected, atol=1e-9)


def test_toml_and_csv_give_the_same_plan(tmp_path, wp_csv):
    names = ("t", "x", "y", "z", "f_L", "psi")
    a = sample(plan(wp_csv), np.linspace(-1, 25, 131))
    b = sample(plan(write_toml(tmp_path / "wp.toml", names, WAYPOINTS)), np.linspace(-1, 25, 131))
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.f_L, b.f_L)


def test_joint_frame_and_platform_frame_describe_the_same_path(tmp_path, wp_csv):
    t = np.linspace(0, 24, 601)
    s = sample(plan(wp_csv), t)
    l, phi, delta = s.q[:, 0, 0], s.q[:, 1, 0], s.q[:, 2, 0]
    d = np.stack([np.cos(delta) * np.cos(phi), -np.sin(delta), np.cos(delta) * np.sin(phi)], 1)
    np.testing.assert_allclose(l[:, None] * d, s.r, atol=1e-12)


def test_sampling_does_not_depend_on_the_blocks(wp_csv, tmp_path):
    t = np.linspace(-2, 26, 5003)
    rows = np.column_stack([t[::10], 0.2 * np.sin(t[::10]), 0 * t[::10], 2 + 0.1 * np.cos(t[::10]),
                            1 + 0 * t[::10]])
    samples = plan(write_csv(tmp_path / "s.csv", ("t", "x", "y", "z", "f_L"), rows), kind="samples")
    for tr in (plan(wp_csv), samples):
        tt = t[(t >= samples.t_first) & (t <= samples.t_last)]
        whole = tr._plan(tt)
        parts = [tr._plan(tt[i:i + 333]) for i in range(0, len(tt), 333)]
        for k in range(4):
            np.testing.assert_array_equal(whole[k], np.concatenate([p[k] for p in parts]))


def test_samples_smooth_and_differentiate_a_known_trajectory(tmp_path):
    task = make_trajectory({})
    t = np.arange(-2.0, 62.0 + 1e-9, 0.01)
    s = sample(task, t)
    rows = np.column_stack([t, s.q[:, 0, 0], s.q[:, 1, 0], s.q[:, 2, 0], s.f_L[:, 0]])
    tr = plan(write_csv(tmp_path / "task.csv", ("t", "l", "phi", "delta", "f_L"), rows), kind="samples",
              frame="joint")
    tt = np.linspace(0, 60, 2401)
    a, b = sample(task, tt), sample(tr, tt)
    # the task's 5th derivative jumps at its breakpoints, which no smoother reproduces: the 4th is
    # compared 0.3 s (3 / f_c) away from them
    away = np.min(np.abs(tt[:, None] - task.breakpoints[None]), axis=1) > 0.3
    for k in range(5):    # auto cutoff (10 Hz) on 100 Hz samples: derivatives close to the exact ones
        m = away if k == 4 else slice(None)
        scale = np.abs(a.q[:, :, k]).max()
        assert np.abs(b.q[m, :, k] - a.q[m, :, k]).max() < 1e-3 * scale, k
    np.testing.assert_allclose(b.f_L, a.f_L, atol=1e-4 * 3.0)


def test_samples_with_noise_are_smoothed_by_the_cutoff(tmp_path):
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 30.0 + 1e-9, 0.01)
    z = 2.0 + 0.3 * np.sin(2 * np.pi * 0.1 * t)
    rows = np.column_stack([t, 0 * t, 0 * t, z + rng.normal(0, 1e-3, t.size), 1 + 0 * t])
    path = write_csv(tmp_path / "noisy.csv", ("t", "x", "y", "z", "f_L"), rows)
    tt = np.linspace(5, 25, 801)
    exact_acc = -0.3 * (2 * np.pi * 0.1) ** 2 * np.sin(2 * np.pi * 0.1 * tt)
    errs = {}
    for fc in (0.0, 1.0):
        s = sample(plan(path, kind="samples", cutoff=fc), tt)
        errs[fc] = np.abs(s.q[:, 0, 2] - exact_acc).max()       # l = z here: l'' vs the exact z''
    assert errs[1.0] < 0.1 * errs[0.0], errs
    assert errs[1.0] < 0.02


def test_samples_outside_their_span_are_refused_naming_the_time(tmp_path):
    t = np.arange(0.0, 10.0 + 1e-9, 0.05)
    rows = np.column_stack([t, 1 + 0 * t, 1.5 + 0 * t, 0 * t, 1 + 0 * t])
    tr = plan(write_csv(tmp_path / "s.csv", ("t", "l", "phi", "delta", "f_L"), rows), kind="samples",
              frame="joint")
    sample(tr, [10.05])                                   # within the documented extrapolation
    with pytest.raises(TrajectoryConfigError, match=r"cover t in \[0, 10\] s; t = 12 s is outside"):
        sample(tr, [1.0, 12.0])


def test_a_waypoint_plan_goes_through_the_flat_map_check(tmp_path):
    rows = WAYPOINTS.copy()
    rows[2, 4] = -0.2                                     # f_L < 0 at t = 11 s
    path = write_csv(tmp_path / "slack.csv", ("t", "x", "y", "z", "f_L", "psi"), rows)
    cfg = load_config(sets=["trajectory.kind='waypoints'", f"trajectory.file='{path}'",
                            "trajectory.frame='platform'", "sim.duration=20"])
    with pytest.raises(PlanError, match=r"infeasible at t = \d+\.\d+ s: desired tension f_L <= 0"):
        run_simulation(cfg)


def test_a_path_below_the_platform_plane_is_refused_at_load(tmp_path):
    rows = WAYPOINTS.copy()
    rows[2, 3] = 0.05                       # the spline dips below z = 0 on its way there
    rows[1, 3] = 0.1
    with pytest.raises(TrajectoryConfigError, match=r"trajectory.file: .*below the platform's x-y plane .* at t = "):
        plan(write_csv(tmp_path / "low.csv", ("t", "x", "y", "z", "f_L", "psi"), rows))


def test_waypoints_run_end_to_end_from_the_cli(tmp_path, capsys):
    from tethered_sim.cli import main

    path = write_csv(tmp_path / "wp.csv", ("t", "x", "y", "z", "f_L", "psi"), WAYPOINTS)
    out = tmp_path / "run"
    code = main(["run", "--no-plots", "--duration", "26", "--out", str(out), "--set", "trajectory.kind=waypoints",
                 "--set", f"trajectory.file={path}", "--set", "trajectory.frame=platform"])
    assert code == 0, capsys.readouterr().err
    from tethered_sim.results.files import read_log
    from tethered_sim.sim.log import col

    log = read_log(out / "log.csv")
    row = np.argmin(np.abs(log[:, col("t")] - 11.0))
    r_d = sample(plan(path), [11.0]).q[0, 0, 0]
    assert abs(log[row, col("l_d")] - r_d) < 1e-12       # the file's plan is what the run tracked
    assert abs(log[row, col("l")] - r_d) < 1e-3


def test_example_waypoints_file_runs():
    cfg = load_config(sets=["trajectory.kind='waypoints'", "trajectory.file='examples/waypoints.toml'",
                            "trajectory.frame='platform'"])
    res = run_simulation(cfg)
    assert res.status == "ok" and res.metrics["errors"]["l"]["max_abs"] < 1e-3


def test_a_changed_file_is_read_again(tmp_path):
    path = tmp_path / "wp.csv"
    write_csv(path, ("t", "x", "y", "z", "f_L"), WAYPOINTS[:, :5])
    a = sample(plan(str(path)), [11.0]).r
    rows = WAYPOINTS[:, :5].copy()
    rows[2, 1] = 0.7
    write_csv(path, ("t", "x", "y", "z", "f_L"), rows)
    b = sample(plan(str(path)), [11.0]).r
    assert abs(a[0, 0] - 1.0) < 1e-12 and abs(b[0, 0] - 0.7) < 1e-12


@pytest.mark.parametrize("name, text, message", [(("bad.csv",) + case) for case in [
    ("t,x,y,z,f_L\n0,0,0,0.3,0.5\n1,0,0,abc,0.5\n", r"row 2 \(line 3\), column 'z': 'abc' is not a number"),
    ("t,x,y,z,f_L\n0,0,0,0.3,0.5\n1,0,0,nan,0.5\n", r"row 2 \(line 3\), column 'z': nan is not finite"),
    ("t,x,y,z,f_L\n0,0,0,0.3,0.5\n0,0,0,1,0.5\n", r"row 2 \(line 3\), column 't': time 0.0 s does not increase"),
    ("# comment\nt,x,y,z,f_L\n0,0,0,0.3,0.5\n2,0,0\n", r"row 2 \(line 4\): 3 values, the header has 5 columns"),
    ("t,x,y,z\n0,0,0,0.3\n1,0,0,1\n", r"missing column 'f_L'"),
    ("t,x,y,zz,f_L\n0,0,0,0.3,0.5\n", r"unknown column 'zz'"),
    ("t,x,y,z,f_L,x\n0,0,0,0.3,0.5,0\n", r"column 'x' appears twice"),
    ("t,l,phi,delta,f_L\n0,1,1,0,0.5\n1,1,1,0,0.5\n", r"missing column 'x' .*set trajectory.frame = 'joint'"),
    ("t,x,y,z,f_L\n0,0,0,0.3,0.5\n", r"1 rows; at least 2 are needed"),
    ("", r"empty"),
]] + [(("bad.toml",) + case) for case in [
    ('[[waypoint]]\nt = 0.0\nx = 0\ny = 0\nz = 0.3\nf_L = 0.5\n[[waypoint]]\nt = 1.0\nx = 0\ny = 0\nf_L = 1\n',
     r"waypoint 2: missing key 'z'"),
    ('[[waypoint]]\nt = 0.0\nx = 0\ny = 0\nz = 0.3\nf_L = "high"\n', r"waypoint 1, key 'f_L': expected a number"),
    ('t = [1, 2]\n', r"unknown key 't'"),
    ('[[waypoint]\n', r"invalid TOML"),
]])
def test_bad_waypoint_files_name_the_row_and_column(tmp_path, name, text, message):
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(TrajectoryConfigError, match=message) as err:
        plan(str(path))
    assert str(err.value).startswith("trajectory.file: ") and "\n" not in str(err.value)


def test_large_files_and_directories_are_refused_before_reading(tmp_path, monkeypatch):
    path = write_csv(tmp_path / "wp.csv", ("t", "x", "y", "z", "f_L", "psi"), WAYPOINTS)
    monkeypatch.setattr(tables, "MAX_FILE_BYTES", 64)
    opened = []
    monkeypatch.setattr("builtins.open", lambda *a, **k: opened.append(a) or (_ for _ in ()).throw(AssertionError))
    with pytest.raises(TrajectoryConfigError, match=r"larger than the limit"):
        plan(path)
    assert not opened                                  # refused from its size, never opened
    monkeypatch.undo()
    with pytest.raises(TrajectoryConfigError, match=r"not a regular file"):
        plan(str(tmp_path))


@pytest.mark.parametrize("cfg, keys", [
    ({"kind": "spline"}, ("kind",)),
    ({"kind": "waypoints"}, ("file",)),
    ({"kind": "waypoints", "file": 3}, ("file",)),
    ({"kind": "samples", "file": "x.csv", "frame": "world"}, ("frame",)),
    ({"cutoff": -1.0}, ("cutoff",)),
    ({"kind": "waypoints", "file": "/nonexistent/wp.csv"}, ("file",)),
])
def test_bad_trajectory_keys_are_named(cfg, keys):
    with pytest.raises(TrajectoryConfigError) as err:
        make_trajectory(cfg)
    assert err.value.keys == keys


def test_config_documents_the_new_keys():
    from tethered_sim.config import default_config_text

    text = default_config_text()
    for key in ("kind = \"task\"", "file = \"\"", "frame = \"joint\"", "cutoff = 0.0"):
        assert key in text
    assert "[platform.recorded]" in text


class Figure8(JetTrajectory):
    """A user's plan in the platform frame, written with jets (exact derivatives)."""

    def position(self, tj):
        s = J.smoothstep(tj / 8.0)
        th = tj * (2 * math.pi / 16.0)
        return J.stack([1.0 * s * J.sin(th), 0.6 * s * J.sin(2 * th), 0.3 + 2.2 * s])

    def tension(self, tj):
        return 0.5 + 1.5 * J.smoothstep(tj / 8.0)


def test_a_user_trajectory_object_runs_through_the_api():
    cfg = ts.load_config(sets=["sim.duration=20"])
    run = ts.simulate(cfg, trajectory=Figure8())
    assert run.ok and "Figure8" in run.summary()["objects"]["trajectory"]
    t = run.column("t")
    s = sample(Figure8(), t)
    np.testing.assert_allclose(run.column("l_d"), s.q[:, 0, 0], rtol=0, atol=1e-12)
    assert run.metrics["errors"]["l"]["max_abs"] < 1e-3


class Outputs:
    """A user's plan without jets: arrays of y_d and derivatives (here a constant hover)."""

    def __init__(self, shape=(3, 5)):
        self.shape = shape

    def sample(self, t, platform_sample):
        n = len(t)
        q = np.zeros((n, *self.shape))
        q[:, 0, 0], q[:, 1, 0] = 2.0, 1.4
        f_L = np.zeros((n, 3))
        f_L[:, 0] = 1.0
        return DesiredSample.from_outputs(t, q, f_L, platform_sample.yaw) if self.shape == (3, 5) else \
            type("S", (), {"q": q, "f_L": f_L, "psi": platform_sample.yaw})()


def test_user_objects_are_checked():
    cfg = ts.load_config(sets=["sim.duration=2"])
    assert ts.simulate(cfg, trajectory=Outputs()).ok
    with pytest.raises(TrajectoryConfigError, match=r"q has shape \(\d+, 3, 4\), expected \(\d+, 3, 5\)"):
        ts.simulate(cfg, trajectory=Outputs((3, 4)))
    with pytest.raises(TrajectoryConfigError, match=r"needs a method sample"):
        ts.simulate(cfg, trajectory=object())


def test_before_the_first_and_after_the_last_waypoint_the_plan_holds_exactly_still(wp_csv):
    """Outside the waypoints' span the plan holds the end values: every derivative is exactly zero (not just
    small: the spline's own end derivatives are zero only to rounding)."""
    s = sample(plan(wp_csv), [-3.0, -1e-3, 24.001, 30.0])
    assert np.all(s.q[:, :, 1:] == 0.0) and np.all(s.f_L[:, 1:] == 0.0)
    np.testing.assert_allclose(s.r[[0, 1]], np.tile(WAYPOINTS[0, 1:4], (2, 1)), atol=1e-12)
    np.testing.assert_allclose(s.r[[2, 3]], np.tile(WAYPOINTS[-1, 1:4], (2, 1)), atol=1e-12)
