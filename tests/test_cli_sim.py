"""`tethered-sim run` end to end on the real simulator: bad input, determinism, results."""
import json

import pytest

from tethered_sim.cli import main


def run(tmp_path, *args, out="out"):
    target = tmp_path / out
    return main(["run", "--out", str(target), "--no-plots", *args]), target


@pytest.mark.parametrize("args, message", [
    (["--set", "vehicle.mass=2"], "vehicle.mass"),
    (["--set", "vehicle.m_R=heavy"], "vehicle.m_R"),
    (["--set", "vehicle.m_R=-1"], "vehicle.m_R"),
    (["--set", "vehicle.J_R=[0.25,-0.1,0.25]"], "vehicle.J_R"),
    (["--set", "trajectory.t_circ=50"], "t_circ"),
    (["--set", "trajectory.f_L_low=-0.5"], "trajectory.f_L_low"),
    (["--set", "trajectory.l_min=0"], "trajectory.l_min"),
    (["--set", "initial.q_error=[-0.5,0,0]"], "initial.q_error"),
    (["--set", "limits.delta_max=0.2"], "infeasible at t = "),
    (["--set", "platform.kind=expr", "--set", "platform.expr.z=-5*sin(3*t)", "--set", "limits.thrust_max=1e3"],
     "thrust must point downwards"),
    (["--set", "limits.thrust_max=10"], "thrust above limits.thrust_max"),
    (["--dt", "-0.001"], "sim.dt"),
])
def test_bad_input_exits_2_and_writes_nothing(tmp_path, capsys, args, message):
    code, out = run(tmp_path, *args)         # all of these fail before the loop starts
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert message in err and len(err.splitlines()) == 1, err
    assert not out.exists()


def test_same_config_and_seed_give_byte_identical_logs(tmp_path):
    noisy = ["--duration", "3", "--mode", "sampled", "--seed", "7",
             "--set", "sensors.accelerometer.noise_std=0.001", "--set", "sensors.gyroscope.noise_std=0.001",
             "--set", "sensors.encoder_phi.noise_std=0.0001"]
    assert run(tmp_path, *noisy, out="a")[0] == 0
    assert run(tmp_path, *noisy, out="b")[0] == 0
    assert run(tmp_path, *noisy[:-6], "--seed", "8", *noisy[6:], out="c")[0] == 0
    a, b, c = ((tmp_path / d / "log.csv").read_bytes() for d in "abc")
    assert a == b
    assert a != c                                    # the seed matters


def test_results_summary(tmp_path):
    code, out = run(tmp_path, "--duration", "12")
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["case"] == "a"
    assert summary["params"]["m_R"] == 1.0 and summary["params"]["J_W"] == 0.15
    assert summary["config"]["sim"]["duration"] == 12.0
    m = summary["metrics"]
    assert m["observer_convergence_time"] <= 1.0
    assert m["errors"]["l"]["max_abs"] < 1e-3
    header = (out / "log.csv").read_text().splitlines()[0].split(",")
    assert header[:9] == ["t", "l", "phi", "delta", "l_dot", "phi_dot", "delta_dot", "f_L", "psi"]


def test_early_stop_exits_1_with_results(tmp_path):
    code, out = run(tmp_path, "--duration", "9", "--mode", "sampled", "--set", "sim.control_rate=20")
    assert code == 1
    assert json.loads((out / "summary.json").read_text())["status"].startswith("slack link")
