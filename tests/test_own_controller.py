"""Your own controller (issue: bring your own mission): in Python in the loop, or compiled into the fused step.

Checks: a Python controller that calls the generated baseline law reproduces the fused baseline run bit for
bit (so the external loop adds nothing of its own); the example law (examples/controllers/pd_law.py) runs
compiled and in Python with equal logs; both run from the command line; bad controllers fail with one line.
"""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import tethered_sim as ts
from tethered_sim import native
from tethered_sim.cli import main
from tethered_sim.physics.baseline import HIGH_GAINS

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "controllers" / "pd_law.py"
SAMPLED = ["sim.duration=3.0", "sim.mode='sampled'", "metrics.settle_time=1.0"]


def _example():
    import importlib.util

    spec = importlib.util.spec_from_file_location("pd_law_example", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    """The example law generated into the fused step (needs the derivation toolchain of a checkout)."""
    out = tmp_path_factory.mktemp("pd_controller")
    r = subprocess.run([sys.executable, "-m", "derivation.user_controller", str(EXAMPLE), "--out", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert (out / "user_step.c").read_text().startswith("/* GENERATED FILE -- DO NOT EDIT.")
    return out


def test_python_controller_calling_the_generated_baseline_is_the_baseline_run():
    law, gains = native.function("baseline"), HIGH_GAINS.vector()

    def controller(inp):
        return np.asarray(law(inp.x_bar, inp.platform, inp.yd, gains, inp.params, inp.f_L_hat)).ravel()

    mine = ts.simulate(ts.load_config(case="d", sets=SAMPLED + ["controller.kind='python'",
                                                                "controller.baseline_gains='high'"]),
                       controller=controller)
    fused = ts.simulate(ts.load_config(case="f", sets=SAMPLED + ["controller.baseline_gains='high'"]))
    assert mine.status == fused.status == "ok"
    assert np.array_equal(mine.log, fused.log)       # same sensors (noise of d), observer, truth, hold


def test_the_controller_reads_the_documented_inputs():
    seen = []

    def controller(inp):
        seen.append(inp)
        return np.array([9.81 + 0.5, 0.0, 0.0, 0.0, -0.5])

    ts.simulate(ts.load_config(sets=["sim.duration=0.01", "sim.mode='sampled'", "controller.kind='python'",
                                     "sim.feedback='state'"]), controller=controller)
    assert len(seen) == 10 and [i.t for i in seen[:3]] == pytest.approx([0.0, 0.001, 0.002])
    first = seen[0]
    l0 = 0.3 + 0.1                                              # l_min + initial.q_error[0]
    assert first.q[0] == pytest.approx(l0) and first.R_R.shape == (3, 3)
    assert first.desired("f_L")[0] == pytest.approx(0.5) and first.desired("l").shape == (5,)
    assert first.plat("R_C").shape == (9,) and first.params[0] == 1.0


def test_example_law_compiled_and_in_python_agree(library):
    sets = SAMPLED + ["sim.duration=10.0"]
    compiled = ts.simulate(ts.load_config(sets=sets + ["controller.kind='compiled'", f"controller.library={str(library)!r}"]))
    python = ts.simulate(ts.load_config(sets=sets + ["controller.kind='python'"]), controller=_example().make())
    assert compiled.status == python.status == "ok"
    np.testing.assert_allclose(python.log, compiled.log, rtol=1e-12, atol=1e-12)
    assert compiled.metrics["min_f_L"] > 0                  # it flies the task without a slack link


@pytest.mark.slow
def test_both_paths_from_the_command_line(tmp_path, library, capsys):
    base = ["run", "--mode", "sampled", "--duration", "2", "--no-plots"]
    assert main(base + ["--out", str(tmp_path / "py"), "--set", "controller.kind='python'",
                        "--set", f"controller.python='{EXAMPLE}:make'"]) == 0
    assert main(base + ["--out", str(tmp_path / "c"), "--set", "controller.kind='compiled'",
                        "--set", f"controller.library='{library}'"]) == 0
    a = (tmp_path / "py" / "log.csv").read_text().splitlines()
    b = (tmp_path / "c" / "log.csv").read_text().splitlines()
    assert len(a) == len(b) == 201
    worst = max(abs(float(x) - float(y)) for ra, rb in zip(a[1:], b[1:]) for x, y in zip(ra.split(","), rb.split(",")))
    assert worst < 1e-9


@pytest.mark.parametrize("sets, message", [
    (["controller.kind='python'"], "controller.python"),                                   # nothing to run
    (["controller.kind='python'", "controller.python='nofile.py:make'"], "no such file"),
    (["controller.kind='python'", f"controller.python='{EXAMPLE}'"], "FILE.py:NAME"),
    (["controller.kind='python'", f"controller.python='{EXAMPLE}:nothing'"], "no callable 'nothing'"),
    (["controller.kind='compiled'", "controller.library='/nonexistent'"], "manifest.json"),
])
def test_bad_controllers_are_one_line_errors(tmp_path, capsys, sets, message):
    argv = ["run", "--mode", "sampled", "--duration", "0.1", "--no-plots", "--out", str(tmp_path / "r")]
    for s in sets:
        argv += ["--set", s]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert not (tmp_path / "r").exists()


def test_python_controller_needs_the_sampled_mode():
    with pytest.raises(ts.ConfigError, match='sim.mode = "sampled"'):
        ts.load_config(sets=["controller.kind='python'"])


@pytest.mark.parametrize("output", [[1.0, 2.0], [math.nan] * 5, "five"])
def test_a_bad_controller_output_names_the_time(output):
    cfg = ts.load_config(sets=["sim.duration=0.1", "sim.mode='sampled'", "controller.kind='python'"])
    with pytest.raises(ts.TetheredSimError, match=r"at t = 0\.0000 s: expected 5 finite numbers"):
        ts.simulate(cfg, controller=lambda inp: output)


def test_a_library_of_other_layouts_is_refused(tmp_path, library):
    import json
    import shutil

    other = tmp_path / "other"
    shutil.copytree(library, other, ignore=shutil.ignore_patterns("build"))
    man = json.loads((other / "manifest.json").read_text())
    man["layouts"]["x"]["blocks"].append(["extra", 1])
    (other / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(ts.ConfigError, match="other vector layouts"):
        ts.simulate(ts.load_config(sets=SAMPLED + ["controller.kind='compiled'", f"controller.library={str(other)!r}"]))


def test_a_sympy_law_is_translated_like_a_casadi_one(tmp_path):
    """The SymPy path of derivation/user_controller: the same law in both forms gives the same function."""
    import casadi as ca

    from derivation.user_controller import law_function

    (tmp_path / "a.py").write_text(
        "import casadi as ca\n"
        "def law(x, f, p, yd, par):\n"
        "    return ca.vertcat(par[0] * par[5] + f, ca.sin(x[1]) * x[0], x[2] ** 2, yd[0] - x[0], -f)\n")
    (tmp_path / "b.py").write_text(
        "import sympy as sp\n"
        "def sympy_law(x, f, p, yd, par):\n"
        "    return [par[0] * par[5] + f[0], sp.sin(x[1]) * x[0], x[2] ** 2, yd[0] - x[0], -f[0]]\n")
    fa, fb = law_function(tmp_path / "a.py"), law_function(tmp_path / "b.py")
    rng = np.random.default_rng(0)
    args = [rng.normal(size=fa.nnz_in(i)) for i in range(fa.n_in())]
    np.testing.assert_allclose(np.asarray(fa(*args)), np.asarray(fb(*args)), rtol=1e-15)
    assert isinstance(fb, ca.Function)


def test_the_controller_time_is_the_runs_across_input_blocks():
    """Over more than one block of inputs (2000 steps), the controller is called every 1/sim.control_rate s at
    t = n / control_rate, its n-th call counted from the start of the run."""
    seen = []

    def controller(inp):
        seen.append(inp.t)
        return np.array([9.81 + 0.5, 0.0, 0.0, 0.0, -0.5])

    ts.simulate(ts.load_config(sets=["sim.duration=2.5", "sim.mode='sampled'", "controller.kind='python'",
                                     "sim.feedback='state'", "sim.control_rate=100", "sim.on_slack='continue'"]),
                controller=controller)
    assert len(seen) == 250
    np.testing.assert_allclose(seen, np.arange(250) / 100.0, rtol=0, atol=1e-12)


def test_user_controller_refuses_files_it_did_not_write_and_bad_laws(tmp_path):
    """`python -m derivation.user_controller` replaces only its own user_step.c / manifest.json; a user's file
    of that name is refused (exit 2, untouched), as is a LAW.py without a law (exit 2, nothing written)."""
    def gen(law, out):
        return subprocess.run([sys.executable, "-m", "derivation.user_controller", str(law), "--out", str(out)],
                              cwd=ROOT, capture_output=True, text=True, timeout=300)

    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "manifest.json").write_text("my notes\n")
    r = gen(EXAMPLE, mine)
    assert r.returncode == 2 and "did not write" in r.stderr and "Traceback" not in r.stderr
    assert (mine / "manifest.json").read_text() == "my notes\n" and not (mine / "user_step.c").exists()
    bad = tmp_path / "bad.py"
    bad.write_text("x = 1\n")
    r = gen(bad, tmp_path / "out")
    assert r.returncode == 2 and "defines neither" in r.stderr and not (tmp_path / "out").exists()
