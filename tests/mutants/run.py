"""`make mutation`: apply each curated mutant of mutants.toml in a scratch copy and run the suite.

For every mutant: a fresh copy of the tree (the files git tracks plus untracked, not ignored ones)
in a temporary directory, the text replacement applied, `python -m derivation.generate` when the
derivation changed (and the library rebuilt when generated/ changed: the build is keyed on the C
sources), then pytest with -x: first the mutant's `first` tests (speed), then, if they pass, the whole
suite. Killed = pytest failed (or the generation / build failed, or a timeout). The unmutated copy
must pass the suite first (the baseline), so a kill is the mutant's doing.

Usage: python tests/mutants/run.py [--only NAME,NAME] [--list] [--fast] [--jobs N] [--keep]
       [--no-baseline] [--timeout S] [--json PATH]
The working tree is never modified; generated/ of a mutant lives only in its scratch copy.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LIST = Path(__file__).resolve().parent / "mutants.toml"
LAYERS = ("derivation", "generated", "runtime", "sensors", "platform", "trajectory", "sweep", "export", "report",
          "truth", "extensions", "controller", "mission", "inputs", "safety")


@dataclass
class Mutant:
    name: str
    layer: str
    file: str
    old: str
    new: str
    bug: str
    first: list = field(default_factory=list)
    regenerate: bool | None = None
    equivalent: str | None = None
    pending: str | None = None

    def needs_generate(self) -> bool:
        return self.file.startswith("derivation/") if self.regenerate is None else self.regenerate


@dataclass
class Outcome:
    mutant: Mutant
    status: str                 # killed | survived | stale | error
    by: str = ""
    seconds: float = 0.0
    log: str = ""


def load(path: Path = LIST) -> list[Mutant]:
    data = tomllib.loads(path.read_text())
    out = [Mutant(**m) for m in data["mutant"]]
    names = [m.name for m in out]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SystemExit(f"{path}: duplicate mutant names {sorted(dup)}")
    for m in out:
        if m.layer not in LAYERS:
            raise SystemExit(f"{path}: {m.name}: unknown layer {m.layer!r} (one of {', '.join(LAYERS)})")
    return out


def tree_files(root: Path) -> list[str]:
    res = subprocess.run(["git", "ls-files", "-z", "-co", "--exclude-standard"], cwd=root, check=True,
                         capture_output=True)
    return [f for f in res.stdout.decode().split("\0") if f and (root / f).is_file()]


def snapshot(root: Path, dest: Path) -> None:
    """Copy the tree's files and the current compiled library (its name is keyed on the C sources)."""
    for f in tree_files(root):
        target = dest / f
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(root / f, target)
    build = root / "build"
    if build.is_dir():
        (dest / "build").mkdir(exist_ok=True)
        for lib in build.glob("libtethered-*.so"):
            shutil.copy2(lib, dest / "build" / lib.name)


def env_for(work: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("TETHERED_SIM_BUILD", "PYTEST_ADDOPTS")}
    env["PYTHONPATH"] = str(work)         # the copy's packages, ahead of any installed (editable) one
    env["PYTHONHASHSEED"] = "0"
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


def run(cmd, work: Path, timeout: float) -> tuple[int, str]:
    try:
        p = subprocess.run(cmd, cwd=work, env=env_for(work), capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as exc:
        return -1, f"timeout after {timeout:.0f} s\n{exc.stdout or ''}"


def check_isolated(work: Path) -> None:
    code, out = run([sys.executable, "-c", "import tethered_sim, derivation, tests; "
                     "print(tethered_sim.__file__); print(derivation.__file__); print(tests.__file__)"], work, 120)
    paths = out.split()
    if code or len(paths) != 3 or not all(Path(p).resolve().is_relative_to(work.resolve()) for p in paths):
        raise SystemExit(f"the scratch copy does not import its own packages:\n{out}")


def pytest_cmd(args, fast: bool, select=()) -> list[str]:
    cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *select]
    if fast:
        cmd += ["-m", "not slow"]
    return cmd + list(args)


FAILED = re.compile(r"^(?:FAILED|ERROR) (\S+)", re.M)


REASON = re.compile(r"^E +(\S.*)$", re.M)


def first_failure(log: str) -> str:
    """The first failing test and the first line of its error (why it failed)."""
    m = FAILED.search(log)
    if m:
        e = REASON.search(log)
        return m.group(1) + (f"  [{e.group(1)[:110]}]" if e else "")
    if "timeout after" in log:
        return "timeout"
    return "pytest failed (see log)"


def apply(m: Mutant, work: Path) -> str | None:
    path = work / m.file
    if not path.is_file():
        return f"{m.file} does not exist"
    text = path.read_text()
    n = text.count(m.old)
    if n != 1:
        return f"`old` occurs {n} times in {m.file} (must be exactly once)"
    path.write_text(text.replace(m.old, m.new))
    return None


def one(m: Mutant, base: Path, scratch: Path, opts) -> Outcome:
    t0 = time.monotonic()
    work = scratch / m.name
    shutil.copytree(base, work, symlinks=True)
    try:
        problem = apply(m, work)
        if problem:
            return Outcome(m, "stale", problem, time.monotonic() - t0)
        if m.needs_generate():
            code, out = run([sys.executable, "-m", "derivation.generate"], work, opts.timeout)
            if code:
                return Outcome(m, "killed", "make generate failed", time.monotonic() - t0, out)
        code, out = run([sys.executable, "-m", "tethered_sim.native"], work, opts.timeout)
        if code:
            return Outcome(m, "killed", "build failed", time.monotonic() - t0, out)
        log = ""
        if m.first:
            code, log = run(pytest_cmd(m.first, opts.fast), work, opts.timeout)
            if code not in (0, 5):
                return Outcome(m, "killed", first_failure(log), time.monotonic() - t0, log)
        code, log = run(pytest_cmd(["tests"], opts.fast), work, opts.timeout)
        if code == 0:
            return Outcome(m, "survived", "", time.monotonic() - t0, log)
        if code in (1, 2, -1):
            return Outcome(m, "killed", first_failure(log), time.monotonic() - t0, log)
        return Outcome(m, "error", f"pytest exit {code}", time.monotonic() - t0, log)
    finally:
        if not opts.keep:
            shutil.rmtree(work, ignore_errors=True)


def report(outcomes: list[Outcome], wall: float) -> int:
    w = max(len(o.mutant.name) for o in outcomes)
    print()
    for o in outcomes:
        m = o.mutant
        tag = o.status
        if o.status == "survived" and m.equivalent:
            tag = "equivalent"
        elif o.status == "survived" and m.pending:
            tag = "survived (pending)"
        print(f"  {m.name:<{w}}  {m.layer:<10}  {tag:<18}  {o.seconds:6.0f} s  {o.by}")
    counted = [o for o in outcomes if not (o.mutant.equivalent and o.status == "survived")]
    killed = [o for o in counted if o.status == "killed"]
    bad = [o for o in counted if o.status != "killed"]
    rate = 100.0 * len(killed) / len(counted) if counted else 100.0
    print(f"\nkill rate: {len(killed)}/{len(counted)} = {rate:.1f} %  (wall time {wall / 60:.1f} min)")
    for o in outcomes:
        if o.mutant.equivalent and o.status == "survived":
            print(f"  equivalent: {o.mutant.name}: {o.mutant.equivalent}")
    for o in bad:
        extra = f" [killed once {o.mutant.pending} land]" if o.mutant.pending else ""
        print(f"  {o.status.upper()}: {o.mutant.name} ({o.mutant.layer}): {o.mutant.bug}{extra}"
              + (f" -- {o.by}" if o.by else ""))
    return 0 if not bad else 1


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", help="comma-separated mutant names")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    ap.add_argument("--fast", action="store_true", help="skip the slow tests (-m 'not slow')")
    ap.add_argument("--jobs", type=int, default=1, help="mutants run at once (default 1)")
    ap.add_argument("--keep", action="store_true", help="keep the scratch copies")
    ap.add_argument("--no-baseline", action="store_true", help="skip the unmutated run")
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds per command (default 1800)")
    ap.add_argument("--json", help="write the outcomes to this file")
    opts = ap.parse_args(argv)
    mutants = load()
    if opts.only:
        want = opts.only.split(",")
        unknown = set(want) - {m.name for m in mutants}
        if unknown:
            raise SystemExit(f"unknown mutants: {', '.join(sorted(unknown))}")
        mutants = [m for m in mutants if m.name in want]
    if opts.list:
        for m in mutants:
            print(f"{m.name:<40} {m.layer:<10} {m.bug}")
        return 0
    t0 = time.monotonic()
    scratch = Path(tempfile.mkdtemp(prefix="tethered-mutation-"))
    try:
        base = scratch / "_base"
        snapshot(ROOT, base)
        check_isolated(base)
        code, out = run([sys.executable, "-m", "tethered_sim.native"], base, opts.timeout)
        if code:
            raise SystemExit(f"the unmutated tree does not build:\n{out}")
        if not opts.no_baseline:
            print("baseline: the unmutated copy ...", flush=True)
            code, out = run(pytest_cmd(["tests"], opts.fast), base, opts.timeout)
            if code:
                print(out[-3000:])
                raise SystemExit("the unmutated tree fails its suite: fix that first")
            print(f"baseline passes ({time.monotonic() - t0:.0f} s)", flush=True)
        outcomes = []
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, opts.jobs)) as pool:
            futures = {pool.submit(one, m, base, scratch, opts): m for m in mutants}
            for fut in concurrent.futures.as_completed(futures):
                o = fut.result()
                outcomes.append(o)
                print(f"[{len(outcomes)}/{len(mutants)}] {o.mutant.name}: {o.status} {o.by} ({o.seconds:.0f} s)",
                      flush=True)
        order = {m.name: i for i, m in enumerate(mutants)}
        outcomes.sort(key=lambda o: order[o.mutant.name])
        status = report(outcomes, time.monotonic() - t0)
        if opts.json:
            Path(opts.json).write_text(json.dumps(
                [{"name": o.mutant.name, "layer": o.mutant.layer, "status": o.status, "by": o.by,
                  "seconds": round(o.seconds, 1), "equivalent": o.mutant.equivalent, "pending": o.mutant.pending}
                 for o in outcomes], indent=1) + "\n")
        return status
    finally:
        if opts.keep:
            print(f"scratch copies kept in {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    raise SystemExit(main())
