"""Adversarial inputs and faults against the command line: what a hostile or careless user does.

The rules every case checks (README, "What the tool promises"):

* exit status 0, 1 or 2 only; never a traceback, never a warning on stderr;
* exit 2 prints one line naming the key, the time or the condition, and writes nothing: the whole
  tree around the command is the same before and after (snapshot of names, sizes and contents);
* a directory is replaced only when this tool wrote it and nothing else is in it;
* Ctrl-C and SIGTERM exit 1 without a traceback (a sweep first writes its finished runs), and no
  worker process outlives the command, whatever killed it.

The table of bad inputs runs in this process (cli.main), the signal and kill cases as real
processes. A property-based fuzz (hypothesis) sets random values on random config keys.
"""
from __future__ import annotations

import contextlib
import hashlib
import http.server
import io
import json
import math
import os
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import textwrap
import threading
import time
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pytest

from tethered_sim import cli
from tethered_sim.config import default_config_text, load_config, toml_value
from tethered_sim.config.loader import MAX_CONFIG_BYTES
from tethered_sim.config.schema import LOG_WIDTH, MAX_LOG_BYTES
from tethered_sim.errors import OutDirError, SweepError
from tethered_sim.results import outdir
from tethered_sim.results.outdir import MARKER, OutputDir
from tethered_sim.sim.log import LOG_COLUMNS
from tethered_sim.campaign import engines, spec as sweep_spec

ROOT = Path(__file__).resolve().parents[1]
PROG = [sys.executable, "-m", "tethered_sim.cli"]
SHORT = ["--duration", "0.3", "--set", "metrics.settle_time=0.1", "--no-plots"]
SWEEP = textwrap.dedent("""\
    case = "a"
    [base]
    "sim.duration" = 0.3
    "metrics.settle_time" = 0.1
    [[vary]]
    key = "vehicle.m_R"
    dist = "uniform"
    low = 0.95
    high = 1.05
    """)


# ------------------------------------------------------------------------------------ helpers

def snapshot(root: Path) -> dict:
    """Every entry under root (hidden ones too): kind, size and content hash, or link target."""
    out = {}
    for top, dirs, files in os.walk(root):
        for name in dirs + files:
            path = Path(top) / name
            rel = path.relative_to(root).as_posix()
            st = path.lstat()
            if path.is_symlink():
                out[rel] = ("link", os.readlink(path))
            elif path.is_dir():
                out[rel] = ("dir",)
            elif path.is_file():
                out[rel] = ("file", st.st_size, hashlib.sha256(path.read_bytes()).hexdigest())
            else:
                out[rel] = ("other", st.st_mode)
    return out


@dataclass
class Outcome:
    status: int
    out: str
    err: str
    warnings: list


def run_cli(argv: list[str]) -> Outcome:
    """cli.main in this process; any exception that escapes is a bug (it would be a traceback)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
            warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        status = cli.main([str(a) for a in argv])
    return Outcome(status, out.getvalue(), err.getvalue(),
                   [f"{w.filename}:{w.lineno}: {w.message}" for w in caught])


def run_process(argv, timeout: float = 120, **kw) -> subprocess.CompletedProcess:
    return subprocess.run(PROG + [str(a) for a in argv], capture_output=True, text=True, timeout=timeout, **kw)


def assert_clean_refusal(o, fragment: str, usage: bool = False) -> None:
    """One line `tethered-sim: error: ...` holding `fragment`; argparse's own errors (usage=True) are
    its synopsis and then one line `tethered-sim CMD: error: ...`."""
    err = o.err if isinstance(o, Outcome) else o.stderr
    assert "Traceback" not in err
    lines = err.splitlines()
    if usage:
        assert lines[0].startswith("usage: tethered-sim") and ": error: " in lines[-1] and fragment in lines[-1], err
        return
    assert len(lines) == 1, err
    assert lines[0].startswith("tethered-sim: error: ") and fragment in lines[0], lines[0]


def write_export_like(path: Path, files: dict) -> None:
    """An output directory of kind `export` written by the tool's own helper (as `export` does)."""
    with OutputDir(path, "export").writing() as tmp:
        for rel, text in files.items():
            (tmp / rel).parent.mkdir(parents=True, exist_ok=True)
            (tmp / rel).write_text(text)


def deep_list(n: int) -> str:
    return "[" * n + "]" * n


# ------------------------------------------------------------------------------------ the table

@dataclass
class Case:
    id: str
    argv: list
    status: int
    fragment: str
    setup: Callable[[Path], None] = lambda root: None
    max_seconds: float | None = None      # refused before any computation
    usage: bool = False                   # refused by argparse (its synopsis, then the error line)


def _proj(root):          # the reproducer: `cases` deleted a whole tree holding a report.json
    (root / "proj" / "chapters").mkdir(parents=True)
    (root / "proj" / "report.json").write_text("{}")
    (root / "proj" / "thesis.tex").write_text("x")


def _pics(root):
    (root / "pics").mkdir()
    (root / "pics" / "photo.png").write_bytes(b"\x89PNG the user's photo")


def _log_only(root):
    (root / "old").mkdir()
    (root / "old" / "log.csv").write_text("t,l\n0,1\n")
    (root / "old" / "summary.json").write_text("{}")


def _edited_export(root):
    write_export_like(root / "tc", {"README.md": "exported", "data/task.bin": "x"})
    (root / "tc" / "README.md").write_text("my notes")


def _export_with_user_file(root):
    write_export_like(root / "tc", {"README.md": "exported"})
    (root / "tc" / "build").mkdir()
    (root / "tc" / "build" / "tc_example").write_text("built by make")


def _sweep_output(root):
    with OutputDir(root / "sw", "sweep").writing() as tmp:
        (tmp / "runs.csv").write_text("index\n")


def _marker_link(root):
    (root / "m").mkdir()
    (root / "m" / MARKER).symlink_to("/dev/zero")
    (root / "m" / "log.csv").write_text("x")


def _foreign_marker(root):
    (root / "m").mkdir()
    (root / "m" / MARKER).write_text(json.dumps({"tool": "tethered-sim", "files": "all of them"}))
    (root / "m" / "thesis.tex").write_text("x")


def _file(root):
    (root / "afile").write_text("mine")


def _link(root):
    (root / "target").mkdir()
    (root / "target" / "notes.txt").write_text("mine")
    (root / "alink").symlink_to("target")


def _sweep_file(text):
    def setup(root):
        (root / "sweep.toml").write_text(text)
    return setup


def _config_file(name, data: bytes):
    def setup(root):
        (root / name).write_bytes(data)
    return setup


EXPR_DEEP = "-" * 1000 + "t"
CASES = [
    # data loss: refused before anything runs, the tree untouched
    Case("cases-into-a-tree", ["cases", "--out", "proj"], 2, "refusing", _proj, max_seconds=10),
    Case("run-into-pictures", ["run", *SHORT, "--out", "pics"], 2, "'photo.png'", _pics, max_seconds=10),
    Case("run-into-log-only-dir", ["run", *SHORT, "--out", "old"], 2, "was not written by tethered-sim",
         _log_only, max_seconds=10),
    Case("sweep-into-pictures", ["sweep", "--config", "sweep.toml", "--runs", "2", "--out", "pics"], 2,
         "'photo.png'", lambda r: (_pics(r), _sweep_file(SWEEP)(r)), max_seconds=10),
    Case("re-export-over-edits", ["export", "--out", "tc"], 2, "'README.md', which was changed", _edited_export,
         max_seconds=10),
    Case("re-export-over-build", ["export", "--out", "tc"], 2, "make -C tc clean", _export_with_user_file,
         max_seconds=10),
    Case("run-over-a-sweep", ["run", *SHORT, "--out", "sw"], 2, "holds a `sweep` output", _sweep_output),
    Case("marker-is-a-link", ["run", *SHORT, "--out", "m"], 2, "no valid .tethered-sim.json", _marker_link),
    Case("marker-malformed", ["run", *SHORT, "--out", "m"], 2, "no valid .tethered-sim.json", _foreign_marker),
    Case("out-is-a-file", ["run", *SHORT, "--out", "afile"], 2, "not a directory", _file),
    Case("out-under-a-file", ["run", *SHORT, "--out", "afile/sub/out"], 2, "'afile' is not a directory", _file),
    Case("out-is-a-link", ["run", *SHORT, "--out", "alink"], 2, "symbolic link", _link),
    Case("out-300-chars", ["run", *SHORT, "--out", "x" * 300], 2, "300 bytes long"),
    Case("out-long-component", ["run", *SHORT, "--out", "y" * 300 + "/out"], 2, "300 bytes long; the limit is 255"),
    Case("out-dot", ["run", *SHORT, "--out", "."], 2, "needs a directory name"),
    # huge and tiny values
    Case("epsilon-1e300", ["run", *SHORT, "--set", "observer.epsilon=1e300"], 2, "observer.epsilon: out of range"),
    Case("epsilon-1e-300", ["run", *SHORT, "--set", "observer.epsilon=1e-300"], 2, "observer.epsilon"),
    Case("r_W-1e300", ["run", *SHORT, "--set", "winch.r_W=1e300"], 2, "winch.r_W: out of range"),
    Case("r_W-1e-300", ["run", *SHORT, "--set", "winch.r_W=1e-300"], 2, "winch.r_W: out of range"),
    Case("r_W_scale-1e300", ["run", *SHORT, "--set", "truth.r_W_scale=1e300"], 2, "truth.r_W_scale"),
    Case("log-every-1e21-set", ["run", *SHORT, "--set", f"sim.log_every={10**21}"], 2, "sim.log_every"),
    Case("log-every-1e21-flag", ["run", *SHORT, "--log-every", "1e21"], 2, "--log-every", usage=True),
    Case("log-too-large", ["run", "--duration", "36000", "--log-every", "1", "--no-plots"], 2,
         "log fewer rows with --log-every", max_seconds=10),
    Case("m_R-1e-300", ["run", *SHORT, "--set", "vehicle.m_R=1e-300"], 2, "non-finite state at t = 0.000 s"),
    Case("gyro-noise-1e300", ["run", *SHORT, "--set", "sensors.gyroscope.noise_std=1e300"], 2,
         "non-finite state at t = 0.000 s"),
    Case("platform-noise-1e300", ["run", *SHORT, "--set", "sensors.platform.attitude_noise_std=1e300"], 2,
         "non-finite state"),
    Case("road-speed-1e300", ["run", *SHORT, "--set", "platform.road.speed=1e300"], 2, "platform.road"),
    Case("seed-5000-digits", ["run", *SHORT, "--set", "sim.seed=" + "1" * 5000], 2, "sim.seed"),
    # nesting
    Case("expr-1000-deep", ["run", *SHORT, "--set", 'platform.kind="expr"', "--set",
                            f'platform.expr.x="{EXPR_DEEP}"'], 2, "platform.expr.x"),
    Case("toml-5000-deep-file", ["run", *SHORT, "--config", "deep.toml"], 2, "nested too deeply",
         _config_file("deep.toml", f"a = {deep_list(5000)}\n".encode())),
    Case("toml-50-deep-file", ["run", *SHORT, "--config", "deep.toml"], 2, "nested more than 16 levels",
         _config_file("deep.toml", f"[vehicle]\nm_R = {deep_list(50)}\n".encode())),
    Case("toml-5000-deep-set", ["run", *SHORT, "--set", f"vehicle.m_R={deep_list(5000)}"], 2, "vehicle.m_R"),
    # files
    Case("config-dev-zero", ["run", *SHORT, "--config", "/dev/zero"], 2, f"larger than {MAX_CONFIG_BYTES} bytes",
         max_seconds=10),
    Case("config-too-large", ["run", *SHORT, "--config", "big.toml"], 2, "larger than",
         _config_file("big.toml", b"# " + b"x" * MAX_CONFIG_BYTES + b"\n")),
    Case("config-binary", ["run", *SHORT, "--config", "bin.toml"], 2, "not UTF-8",
         _config_file("bin.toml", bytes(range(128, 256)))),
    Case("config-directory", ["run", *SHORT, "--config", "."], 2, "cannot read it"),
    Case("config-missing", ["run", *SHORT, "--config", "nope.toml"], 2, "cannot read it"),
    # sweeps
    Case("sweep-runs-1e8", ["sweep", "--config", "sweep.toml", "--runs", str(10**8)], 2,
         f"above the limit of {sweep_spec.MAX_RUNS}", _sweep_file(SWEEP), max_seconds=10),
    Case("sweep-runs-1e8-float", ["sweep", "--config", "sweep.toml", "--runs", "1e8"], 2, "--runs",
         _sweep_file(SWEEP), usage=True),
    Case("sweep-runs-in-file", ["sweep", "--config", "sweep.toml"], 2, "runs: 100000000 is above",
         _sweep_file("runs = 100000000\n" + SWEEP), max_seconds=10),
    Case("sweep-workers-huge", ["sweep", "--config", "sweep.toml", "--workers", "100000"], 2, "--workers",
         _sweep_file(SWEEP)),
    Case("sweep-config-dev-zero", ["sweep", "--config", "/dev/zero"], 2, "sweep file '/dev/zero': larger than"),
    Case("sweep-deep", ["sweep", "--config", "sweep.toml"], 2, "nested", _sweep_file(f"x = {deep_list(5000)}\n")),
    Case("scheduler-port-text", ["sweep", "--config", "sweep.toml", "--scheduler", "tcp://127.0.0.1:abc"], 2,
         "the port 'abc' is not a number", _sweep_file(SWEEP)),
    Case("scheduler-port-zero", ["sweep", "--config", "sweep.toml", "--scheduler", "tcp://127.0.0.1:0"], 2,
         "the port '0'", _sweep_file(SWEEP)),
    Case("scheduler-no-port", ["sweep", "--config", "sweep.toml", "--scheduler", "tcp://host"], 2,
         "expected tcp://HOST:PORT", _sweep_file(SWEEP)),
    Case("weights-all-zero", ["sweep", "--config", "sweep.toml", "--runs", "2"], 2, "weights",
         _sweep_file(SWEEP + '[[vary]]\nkey = "sim.mode"\ndist = "choice"\nvalues = ["sampled", "continuous"]\n'
                              'weights = [0.0, 0.0]\n')),
    Case("cases-workers-0", ["cases", "--workers", "0"], 2, "--workers: must be >= 1"),
    Case("cases-workers-huge", ["cases", "--workers", "100000"], 2, "--workers"),
    Case("export-points-0", ["export", "--points", "0"], 2, "--points"),
]


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_is_refused_and_nothing_is_written(case, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    case.setup(tmp_path)
    before = snapshot(tmp_path)
    t0 = time.perf_counter()
    o = run_cli(case.argv)
    elapsed = time.perf_counter() - t0
    assert o.status == case.status, o.err
    assert not o.warnings, o.warnings
    if case.status == 2:
        assert_clean_refusal(o, case.fragment, case.usage)
        assert snapshot(tmp_path) == before
    if case.max_seconds is not None:
        assert elapsed < case.max_seconds, f"refused only after {elapsed:.1f} s"


def test_the_log_width_of_the_size_check_is_the_log_format():
    assert LOG_WIDTH == len(LOG_COLUMNS)
    steps = int(MAX_LOG_BYTES // (LOG_WIDTH * 8))           # just fits: one row per step
    ok = load_config(None, [f"sim.duration={(steps - 1) * 0.001}", "sim.log_every=1"])
    assert ok["sim"]["log_every"] == 1


def test_huge_choice_weights_are_normalized(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(SWEEP + '[[vary]]\nkey = "sim.mode"\ndist = "choice"\nvalues = ["sampled", "continuous"]\n'
                            "weights = [1e308, 1e308]\n")
    spec = sweep_spec.load_sweep(path)
    assert spec.varies[-1].params["weights"] == [0.5, 0.5]
    draws = {sweep_spec.make_task(spec, i).values[-1][1] for i in range(20)}
    assert draws == {"sampled", "continuous"}


def test_a_huge_run_value_stops_the_run_with_a_status(tmp_path, monkeypatch):
    """Not every huge value is bad input: a noise of 1e300 on an encoder is a run that stops at once,
    with its results written (exit 1)."""
    monkeypatch.chdir(tmp_path)
    o = run_cli(["run", *SHORT, "--set", "sensors.encoder_l.noise_std=1e300", "--out", "r"])
    assert o.status == 1 and not o.warnings
    assert "run stopped early: non-finite state" in o.err and "Traceback" not in o.err
    assert (tmp_path / "r" / "log.csv").exists()


@pytest.mark.slow
def test_no_traceback_as_a_real_process(tmp_path):
    """The literal stderr of a few refusals (no Python warning or traceback text anywhere)."""
    for argv, fragment in ((["run", "--config", "/dev/zero"], "larger than"),
                           (["run", "--set", "platform.road.speed=1e300"], "platform.road")):
        r = run_process(argv, cwd=tmp_path)
        assert r.returncode == 2 and "Warning" not in r.stderr
        assert_clean_refusal(r, fragment)
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------------------------ output directories

def test_cases_refuses_a_foreign_directory_before_the_runs(tmp_path):
    _proj(tmp_path)
    before = snapshot(tmp_path)
    t0 = time.perf_counter()
    r = run_process(["cases", "--out", str(tmp_path / "proj")], timeout=60)
    assert r.returncode == 2 and time.perf_counter() - t0 < 20       # the runs take minutes
    assert_clean_refusal(r, "refusing to replace it")
    assert snapshot(tmp_path) == before


def test_a_finished_output_is_replaced_and_user_edits_never_are(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert run_cli(["run", *SHORT, "--out", "r"]).status == 0
    assert run_cli(["run", *SHORT, "--out", "r"]).status == 0            # its own output: replaced
    (tmp_path / "r" / "summary.json").write_text("{}")                  # an edit: refused, kept
    o = run_cli(["run", *SHORT, "--out", "r"])
    assert o.status == 2 and "changed after tethered-sim wrote it" in o.err
    assert (tmp_path / "r" / "summary.json").read_text() == "{}"
    (tmp_path / "r" / "summary.json").unlink()                          # a file removed: replaced
    assert run_cli(["run", *SHORT, "--out", "r"]).status == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r"]          # no temporary siblings


def _fault_script(tmp_path: Path, body: str) -> Path:
    """A script that writes OUT through OutputDir with `body` patched in, run as its own process."""
    script = tmp_path / "fault.py"
    script.write_text(textwrap.dedent(f"""\
        import os, shutil, signal, sys, time
        from pathlib import Path
        from tethered_sim.results import outdir
        out = Path(sys.argv[1])
        {textwrap.indent(textwrap.dedent(body), '        ').strip()}
        with outdir.OutputDir(out, "run").writing() as tmp:
            (tmp / "log.csv").write_text(sys.argv[2])
        """))
    return script


def _write_run(out: Path, text: str) -> None:
    with OutputDir(out, "run").writing() as tmp:
        (tmp / "log.csv").write_text(text)


def _siblings(out: Path) -> list[str]:
    return sorted(p.name for p in out.parent.iterdir() if p.name.startswith(f".{out.name}."))


def test_a_kill_between_the_two_renames_leaves_the_old_output_back(tmp_path):
    """Where RENAME_EXCHANGE is missing the swap is two renames; a SIGKILL between them leaves the old
    directory as a sibling, which the next check in the same parent puts back."""
    out = tmp_path / "res"
    _write_run(out, "old")
    script = _fault_script(tmp_path, """
        outdir._exchange = lambda a, b: False
        real = os.rename
        calls = []
        def rename(a, b):
            calls.append(a)
            if len(calls) == 2:                       # out -> .old done, tmp -> out not yet
                os.kill(os.getpid(), signal.SIGKILL)
            real(a, b)
        os.rename = rename
        """)
    r = subprocess.run([sys.executable, str(script), str(out), "new"], capture_output=True, text=True, timeout=60)
    assert r.returncode == -signal.SIGKILL
    assert not out.exists() and any(".old-" in s for s in _siblings(out))
    OutputDir(out, "run").check()                                        # the next run into this parent
    assert (out / "log.csv").read_text() == "old" and _siblings(out) == []


def test_the_exchange_leaves_no_moment_without_the_output(tmp_path):
    out = tmp_path / "res"
    _write_run(out, "old")
    if not outdir._exchange(tmp_path / "res", tmp_path / "res"):          # exchanging a path with itself
        pytest.skip("renameat2(RENAME_EXCHANGE) is not available here")
    script = _fault_script(tmp_path, """
        def rmtree(path, *a, **k):                    # killed right after the swap: the old one is left
            os.kill(os.getpid(), signal.SIGKILL)
        shutil.rmtree = rmtree
        """)
    r = subprocess.run([sys.executable, str(script), str(out), "new"], capture_output=True, text=True, timeout=60)
    assert r.returncode == -signal.SIGKILL
    assert (out / "log.csv").read_text() == "new" and any(".tmp-" in s for s in _siblings(out))
    OutputDir(out, "run").check()
    assert _siblings(out) == []


def test_a_killed_writer_leaves_nothing_the_next_run_keeps(tmp_path):
    """A run killed while writing leaves a marked temporary sibling: kept while its writer lives (it
    holds a lock), removed by the next check once it is gone."""
    out = tmp_path / "res"
    script = _fault_script(tmp_path, """
        real = outdir.written_files
        def written_files(root):                      # the files are in; wait to be killed
            print("writing", flush=True)
            time.sleep(60)
        outdir.written_files = written_files
        """)
    p = subprocess.Popen([sys.executable, str(script), str(out), "x" * 100000], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "writing"
        OutputDir(out, "run").check()                                     # its writer is alive
        assert len(_siblings(out)) == 1
        p.kill()
        p.wait(timeout=30)
    finally:
        p.kill()
    OutputDir(out, "run").check()
    assert _siblings(out) == [] and not out.exists()


def test_stale_temporaries_are_removed_only_when_marked_or_empty(tmp_path):
    out = tmp_path / "res"
    dead = 2**22 + 12345                                  # above the default pid_max: never alive
    stale = tmp_path / f".res.tmp-{dead}-0123abcd"
    stale.mkdir()
    (stale / MARKER).write_text(json.dumps({"tool": "tethered-sim", "state": "partial", "files": {}}))
    (stale / "log.csv").write_text("partial")
    empty = tmp_path / f".res.tmp-{dead}-4567abcd"
    empty.mkdir()
    foreign = tmp_path / f".res.tmp-{dead}-89abcdef"      # right name, no marker, not empty: not ours
    foreign.mkdir()
    (foreign / "mine.txt").write_text("keep")
    OutputDir(out, "run").check()
    assert not stale.exists() and not empty.exists() and (foreign / "mine.txt").read_text() == "keep"


def test_path_checks_name_the_problem(tmp_path):
    with pytest.raises(OutDirError, match="NUL byte"):
        OutputDir(str(tmp_path / "a\0b"), "run")
    with pytest.raises(OutDirError, match="longer than"):
        OutputDir(tmp_path.joinpath(*["d" * 200] * 25), "run")
    fifo = tmp_path / "res"
    os.mkfifo(fifo)
    with pytest.raises(OutDirError, match="not a directory"):
        OutputDir(fifo, "run").check()


# ------------------------------------------------------------------------------------ fuzz

def _leaves(table, prefix=""):
    for k, v in table.items():
        if isinstance(v, dict):
            yield from _leaves(v, f"{prefix}{k}.")
        else:
            yield f"{prefix}{k}"


_DEFAULTS = tomllib.loads(default_config_text())
# the run's length is kept short (its own keys are covered by the table above)
FUZZ_KEYS = sorted(k for k in _leaves(_DEFAULTS)
                   if k not in ("sim.duration", "sim.dt", "sim.log_every", "sim.control_rate"))
_STRINGS = sorted({c for choices in __import__("tethered_sim.config.schema", fromlist=["ENUMS"]).ENUMS.values()
                   for c in choices} | {"road", "line", "ship", "hover", "expr", "t", "sin(t)", "1/t", "log(t)",
                                         "sqrt(-1)", "t**100", "exp(1000*t)", "atan2(t, 0)", "", "nan"})
_FACTORS = [0.0, -1.0, 1e-300, 5e-324, 1e-12, 0.5, 2.0, 1e12, 1e300, -1e300, math.inf, math.nan]


def _default_of(key: str):
    node = _DEFAULTS
    for part in key.split("."):
        node = node[part]
    return node


def _fuzz_value(key: str):
    """Mostly a value of the key's own type (so runs go past the type checks): its default scaled by
    an extreme factor, or any float; sometimes a value of another type."""
    from hypothesis import strategies as st

    default = _default_of(key)
    floats = st.floats(allow_nan=True, allow_infinity=True)
    wrong = st.one_of(st.booleans(), st.text(max_size=6), st.lists(floats, max_size=4),
                      st.integers(min_value=-10**30, max_value=10**30))

    def near(x):
        return st.one_of(st.sampled_from(_FACTORS).map(lambda f: float(x) * f), floats)

    if isinstance(default, bool):
        own = st.booleans()
    elif isinstance(default, int):
        own = st.one_of(st.sampled_from([0, 1, 2, 3, 4, -1, 10**6, 2**63, 10**30]),
                        st.integers(min_value=-10**20, max_value=10**20))
    elif isinstance(default, float):
        own = near(default)
    elif isinstance(default, str):
        own = st.one_of(st.sampled_from(_STRINGS), st.text(max_size=8))
    elif isinstance(default, list) and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in default):
        own = st.tuples(*[near(x) for x in default]).map(list) if default else st.just([])
    else:
        own = st.just(default)
    return st.one_of(own, own, own, wrong)


def _fuzz_settings():
    from hypothesis import strategies as st

    return st.lists(st.sampled_from(FUZZ_KEYS).flatmap(lambda k: st.tuples(st.just(k), _fuzz_value(k))),
                    min_size=1, max_size=3)


FUZZ_EXAMPLES = 120


def test_fuzz_config_values():
    """Random values on random keys: exit 0, 1 or 2 only, no exception, no warning, exit 2 a single
    line that writes nothing."""
    hypothesis = pytest.importorskip("hypothesis")
    from hypothesis import HealthCheck, given, settings, strategies as st

    @settings(max_examples=FUZZ_EXAMPLES, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(_fuzz_settings())
    def check(settings_):
        sets = []
        for key, value in settings_:
            sets += ["--set", f"{key}={toml_value(value)}"]
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            o = run_cli(["run", "--duration", "0.2", "--set", "metrics.settle_time=0.1", "--no-plots", *sets,
                         "--out", str(root / "o")])
            assert o.status in (0, 1, 2), o.err
            assert not o.warnings, (sets, o.warnings)
            assert "Traceback" not in o.err
            if o.status == 2:
                assert len(o.err.splitlines()) == 1, o.err
                assert list(root.iterdir()) == []
            else:
                assert (root / "o" / "log.csv").exists()

    check()


# ------------------------------------------------------------------------------------ signals and kills

def _descendants(pid: int) -> set[int]:
    """Every live process below pid (by walking /proc's parent links)."""
    parents = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as fh:
                    fields = fh.read().rsplit(")", 1)[1].split()
                parents[int(entry)] = int(fields[1])
            except (OSError, IndexError, ValueError):
                pass
    found, frontier = set(), {pid}
    while frontier:
        frontier = {p for p, pp in parents.items() if pp in frontier} - found
        found |= frontier
    return found


def _alive(pid: int) -> bool:
    """Running (a zombie waiting for init to reap it is dead)."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _comm(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/comm").read_text().strip()
    except OSError:
        return ""


def _wait_gone(pids, seconds: float) -> set[int]:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        left = {p for p in pids if _alive(p)}
        if not left:
            return set()
        time.sleep(0.1)
    return {p for p in pids if _alive(p)}


linux_only = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")


def _start_sweep(tmp_path: Path, *extra: str) -> subprocess.Popen:
    (tmp_path / "sweep.toml").write_text(SWEEP)
    return subprocess.Popen(PROG + ["sweep", "--config", "sweep.toml", "--runs", "3000", "--workers", "2",
                                    "--out", "out", "--no-plots", *extra],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def _workers_of(p: subprocess.Popen, count: int, seconds: float = 60, name: str | None = None) -> set[int]:
    """The live children of p once there are `count` of them (with `name`: once that many carry that process
    name: a forked worker renames itself a moment after the fork)."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        kids = {c for c in _descendants(p.pid) if _alive(c) and (name is None or _comm(c) == name)}
        if len(kids) >= count:
            return kids
        assert p.poll() is None, p.communicate()
        time.sleep(0.1)
    raise AssertionError(f"the workers did not start{f' (named {name!r})' if name else ''}: "
                         f"{[(c, _comm(c)) for c in _descendants(p.pid)]}")


@linux_only
@pytest.mark.slow
def test_sweep_terminated_writes_the_finished_runs(tmp_path):
    """SIGTERM acts as Ctrl-C (tests/test_sweep.py interrupts a campaign in-process)."""
    sig = signal.SIGTERM
    p = _start_sweep(tmp_path)
    try:
        workers = _workers_of(p, 2, name=engines.WORKER_NAME)
        time.sleep(5)                                    # a few groups of runs finish
        p.send_signal(sig)
        out, err = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 1, err
    assert "Traceback" not in err and err.strip().splitlines() == [
        line for line in err.strip().splitlines() if line.startswith("tethered-sim: interrupted: ")]
    rows = (tmp_path / "out" / "runs.csv").read_text().splitlines()
    assert len(rows) > 1
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["interrupted"] and summary["runs_finished"] == len(rows) - 1
    assert _wait_gone(workers, 10) == set()


@linux_only
@pytest.mark.slow
def test_sweep_killed_leaves_no_workers(tmp_path):
    """SIGKILL to the parent: its workers die at once (parent-death signal); nothing is written."""
    p = _start_sweep(tmp_path)
    try:
        workers = _workers_of(p, 2, name=engines.WORKER_NAME)
        time.sleep(1)
        p.kill()
        p.wait(timeout=30)
    finally:
        p.kill()
    assert _wait_gone(workers, 5) == set(), [(w, _comm(w)) for w in workers if _alive(w)]
    orphans = [w for w in workers if _alive(w) and _comm(w) == engines.WORKER_NAME]
    assert orphans == []
    assert not (tmp_path / "out").exists()


def test_forked_workers_hold_no_pipe_end_of_the_parent():
    """Without the parent-death signal a worker still sees end-of-file when the parent is gone:
    it holds neither its own pipe's parent end nor those of the workers started before it."""
    with engines.LocalEngine(3) as eng:
        list(eng.run(abs, [-1, -2, -3]))
        if eng.ctx.get_start_method() != "fork":
            pytest.skip("spawned workers inherit no pipe ends")
        parent_ends = {os.fstat(w.conn.fileno()).st_ino for w in eng._pool}
        for w in eng._pool:
            fds = os.listdir(f"/proc/{w.proc.pid}/fd")
            inodes = set()
            for fd in fds:
                with contextlib.suppress(OSError):
                    inodes.add(os.stat(f"/proc/{w.proc.pid}/fd/{fd}").st_ino)
            own_child_end = inodes & parent_ends
            assert own_child_end == set(), f"worker {w.proc.pid} holds a parent end"


@linux_only
@pytest.mark.slow
def test_run_interrupted_writes_nothing(tmp_path):
    """Ctrl-C during `run` (SIGTERM takes the same path: see the sweep's test)."""
    sig = signal.SIGINT
    p = subprocess.Popen(PROG + ["run", "--duration", "600", "--no-plots", "--out", "r"], cwd=tmp_path,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        time.sleep(4)
        p.send_signal(sig)
        out, err = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 1
    assert_clean_refusal(subprocess.CompletedProcess([], 1, out, err), "interrupted; nothing written")
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------------------------ Dask

def _listening_ports(pid: int) -> set[int]:
    """TCP ports a process listens on (/proc/PID/fd sockets matched in /proc/net/tcp{,6})."""
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        with contextlib.suppress(OSError):
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
            if target.startswith("socket:["):
                inodes.add(target[8:-1])
    ports = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with contextlib.suppress(OSError):
            for line in Path(table).read_text().splitlines()[1:]:
                f = line.split()
                if f[3] == "0A" and f[9] in inodes:
                    ports.add(int(f[1].rsplit(":", 1)[1], 16))
    return ports


def _speaks_http(port: int) -> bool:
    with socket.create_connection(("127.0.0.1", port), timeout=3) as s:
        s.settimeout(3)
        s.sendall(b"GET /health HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n")
        try:
            return s.recv(16).startswith(b"HTTP/")
        except (OSError, socket.timeout):
            return False


class _Silent(http.server.BaseHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def _http_server():
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Silent)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield server.server_address[1]
    finally:
        server.shutdown()
        server.server_close()


def test_scheduler_that_is_an_http_server_fails_fast(tmp_path, monkeypatch):
    pytest.importorskip("distributed")
    monkeypatch.setattr(engines, "CONNECT_TIMEOUT", 2.0)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sweep.toml").write_text(SWEEP)
    with _http_server() as port:
        t0 = time.perf_counter()
        o = run_cli(["sweep", "--config", "sweep.toml", "--runs", "2", "--scheduler", f"tcp://127.0.0.1:{port}"])
        elapsed = time.perf_counter() - t0
    assert o.status == 2 and elapsed < 8, (o.err, elapsed)
    assert_clean_refusal(o, "no Dask handshake within 2 s")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sweep.toml"]
    with socket.socket() as s:                                           # nothing listens: refused at once
        s.bind(("127.0.0.1", 0))
        closed = s.getsockname()[1]
    o = run_cli(["sweep", "--config", "sweep.toml", "--scheduler", f"tcp://127.0.0.1:{closed}"])
    assert o.status == 2 and "cannot connect" in o.err


@linux_only
@pytest.mark.slow
def test_dask_cluster_is_private_and_records_worker_deaths(tmp_path):
    """The engine's own cluster: TLS on loopback, no HTTP on any port of the scheduler or the workers,
    no connection without its credentials; every worker death recorded as with the local engine
    (attributed to the task its worker was running; a task that kills its worker twice is a
    WorkerDied)."""
    distributed = pytest.importorskip("distributed")
    marker = str(tmp_path / "died-once")

    def fn(x):                                  # sent by value to the workers
        import os as _os
        if x == 2 and not _os.path.exists(marker):
            open(marker, "w").close()
            _os._exit(3)
        if x == 3:
            _os._exit(4)
        return 10 * x

    tasks = list(range(1, 9))                   # more than twice the workers: queued by the scheduler
    with engines.DaskEngine(2) as eng:
        info = eng.client.scheduler_info()
        assert info["address"].startswith("tls://127.0.0.1:")
        assert "dashboard" not in info.get("services", {})
        assert eng.cluster.scheduler.http_server._sockets == {}          # built, never listening
        pids = {os.getpid(), *eng.client.run(os.getpid).values()}
        ports = {port for pid in pids for port in _listening_ports(pid)}
        comm_ports = {int(a.rsplit(":", 1)[1]) for a in [info["address"], *info["workers"]]}
        assert comm_ports <= ports
        assert not [port for port in ports if _speaks_http(port)]        # no HTTP on any port
        address = info["address"]
        for security in (None, distributed.Security.temporary()):        # no credentials, other ones
            with pytest.raises((OSError, TypeError, TimeoutError)):
                distributed.Client(address.replace("tls://", "tcp://") if security is None else address,
                                   security=security, timeout="3s")
        out = dict(eng.run(fn, tasks))
        deaths = list(eng.deaths)
    assert {t: v for t, v in out.items() if t != 3} == {t: 10 * t for t in tasks if t != 3}
    assert isinstance(out[3], engines.WorkerDied) and out[3].attempts == engines.MAX_ATTEMPTS
    assert sorted(task for task, _ in deaths) == [2, 3, 3]
    assert all("lost" in detail for _, detail in deaths)


@linux_only
@pytest.mark.slow
def test_dask_sweep_terminated_leaves_no_workers(tmp_path):
    """SIGTERM to a Dask sweep: the finished runs are written, exit 1, no traceback, no worker left.
    (After SIGKILL, distributed's workers leave by themselves within seconds of their nanny.)"""
    pytest.importorskip("distributed")
    p = _start_sweep(tmp_path, "--engine", "dask")
    try:
        workers = _workers_of(p, 2, seconds=90)
        time.sleep(1)
        workers |= {c for c in _descendants(p.pid) if _alive(c)}
        p.send_signal(signal.SIGTERM)
        out, err = p.communicate(timeout=90)
    finally:
        p.kill()
    assert p.returncode == 1, err
    assert "Traceback" not in err and err.strip().splitlines()[-1].startswith("tethered-sim: interrupted: ")
    assert (tmp_path / "out" / "runs.csv").exists()
    assert _wait_gone(workers, 20) == set()


# ------------------------------------------------------------------------------------ the exported C example

def _asan_works(cc: str, tmp: Path) -> bool:
    src = tmp / "t.c"
    src.write_text("int main(void) { return 0; }\n")
    r = subprocess.run([cc, "-fsanitize=address", str(src), "-o", str(tmp / "t")], capture_output=True)
    return r.returncode == 0 and subprocess.run([str(tmp / "t")], capture_output=True).returncode == 0


def _blocks_bytes(blocks: list) -> bytes:
    from tethered_sim.export.data import DATA_MAGIC

    raw = DATA_MAGIC + struct.pack("<qd", len(blocks), 1.0)
    for name, rows, cols, data in blocks:
        raw += name.encode().ljust(32, b"\0") + struct.pack("<qq", rows, cols) + data
    return raw


def _crafted(path: Path) -> dict:
    """Name -> bytes of data files made from a real one: truncated, oversized, overflowing sizes."""
    from tethered_sim.export.data import read_data

    real = path.read_bytes()
    blocks = [(k, *v.shape, np.ascontiguousarray(v, "<f8").tobytes()) for k, v in read_data(path).items()]

    def replace(name, rows, cols, data=b""):
        return _blocks_bytes([(n, rows, cols, data) if n == name else (n, r, c, d) for n, r, c, d in blocks])

    first = blocks[0][0]
    out = {f"cut-{n}": real[:n] for n in (0, 7, 23, 24, 50, 80, 1904, len(real) // 2, len(real) - 8)}
    out.update({
        "trailing-bytes": real + b"\0" * 64,
        "count-huge": real[:8] + struct.pack("<q", 2**40) + real[16:],
        "count-negative": real[:8] + struct.pack("<q", -1) + real[16:],
        "cols-wrap-to-zero": replace(first, 1, 2**61),          # 2^61 * 8 bytes wraps size_t to 0
        "rows-huge": replace(first, 2**62, 63),
        "rows-negative": replace(first, -5, 3),
        "rows-times-cols-overflow": replace(first, 2**33, 2**33),
    })
    return out


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("make") is None or shutil.which("cc") is None, reason="needs make and cc")
def test_exported_c_reader_survives_crafted_files_under_asan(tmp_path):
    if not _asan_works("cc", tmp_path):
        pytest.skip("AddressSanitizer is not available with this compiler")
    out = tmp_path / "tc"
    r = run_process(["export", "--out", str(out), "--set", "sim.duration=2", "--set", "metrics.settle_time=1",
                     "--points", "10"], timeout=300)
    assert r.returncode == 0, r.stderr
    # the generated functions and the controller without instrumentation (they read no file), then
    # the file readers and the programs under ASan and UBSan
    plain = ["build/tethered_controller.o"] + [f"build/tcg_{m}.o" for m in ("truth", "decoupling", "observer",
                                                                          "flatness", "model")]
    flags = "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
    for targets, extra in ((plain, ["OPT=-O0"]), (["build/tc_example", "build/test_controller"],
                                                   [f"CFLAGS={flags}", "OPT=-O1"])):
        r = subprocess.run(["make", "-s", "-C", str(out), "-j2", *targets, "CC=cc", *extra],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stdout + r.stderr
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:exitcode=99", UBSAN_OPTIONS="exitcode=98")
    for program, data in (("tc_example", "task.bin"), ("test_controller", "reference.bin")):
        good = subprocess.run([str(out / "build" / program), *(["--bench-steps", "10"] * (program != "tc_example")),
                               str(out / "data" / data)], capture_output=True, text=True, env=env, timeout=120)
        assert good.returncode == 0, good.stdout + good.stderr
        for name, raw in _crafted(out / "data" / data).items():
            bad = tmp_path / f"{name}.bin"
            bad.write_bytes(raw)
            r = subprocess.run([str(out / "build" / program), str(bad)], capture_output=True, text=True,
                               env=env, timeout=60)
            assert r.returncode == 2, f"{program} {name}: exit {r.returncode}\n{r.stderr[-2000:]}"
            assert "Sanitizer" not in r.stderr and "runtime error" not in r.stderr, r.stderr[-2000:]
            assert r.stderr.strip(), f"{program} {name}: no message"
    # a run block whose counts are out of range (NaN, huge, fractional, negative) is refused, not cast
    from tethered_sim.export.data import read_data, write_data

    task = read_data(out / "data" / "task.bin")
    for value in (math.nan, 1e300, 2.5, -1.0, 2.0**63):
        bad = dict(task)
        bad["run"] = task["run"].copy()
        bad["run"][0, 1] = value
        write_data(tmp_path / "run.bin", bad)
        r = subprocess.run([str(out / "build" / "tc_example"), str(tmp_path / "run.bin")], capture_output=True,
                           text=True, env=env, timeout=60)
        assert r.returncode == 2 and "out of range" in r.stderr, (value, r.stderr[-2000:])
