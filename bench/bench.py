"""`make bench`: the project's performance figures, all measured in one run.

Prints one table (median and min-max spread over repeats, ratios of medians
from this run, checks and targets as PASS/FAIL) and writes the same figures to
bench.json in the current directory, with stable keys so versions can be
compared. Performance claims of the project live here, not in the tests.

Sections:
  1. the control law per evaluation: SymPy lambdify, CasADi SX virtual machine,
     compiled library through an ordinary CasADi call, the buffer fast path,
     raw C (bench/harness.c); with a numerical agreement check;
  2. arithmetic operation counts of the generated functions (manifest);
  3. the paper's task (default config, 60 s at 1 kHz): end to end, the Python
     loop alone, and the same sequence of fused chunk calls in raw C
     (bench/loop.c), with a final-state agreement check;
  4. `make generate` and `make build` wall times;
  5. targets;
  6. sweeps: lane-batched kernel vs scalar loops, campaign throughput (fixed and varied platform);
  7. set-up and memory: the sampled task end to end vs its loop alone, the exogenous inputs per instant
     (numpy jets vs generated kernels), peak RSS of sampled runs of 60 s to 1 h in fresh processes;
  8. the truth models of issue 14: the task's loop on each, against the rigid truth;
  9. plots: writing the figures of the 60 s run against its simulation, in one process (issue 15).
Needs only the dev install (numpy, sympy, casadi) and gcc.
"""
from __future__ import annotations

import datetime
import gc
import json
import os
import platform as host
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "bench"
sys.path.insert(0, str(ROOT))            # derivation/ is not an installed package

import casadi as ca                      # noqa: E402
import numpy as np                       # noqa: E402
import sympy as sp                       # noqa: E402

from tethered_sim import native as _lib, sim       # noqa: E402
from tethered_sim.sim.loop import Record       # noqa: E402
from tethered_sim.layout import C, EXO, NOISE, X       # noqa: E402
from tethered_sim.config import load_config   # noqa: E402

SCHEMA = 3
ROUNDS = 7                 # repeats: every method is timed once per round, round-robin
MIN_BATCH_S = 0.15         # each repeat of a per-call timing runs at least this long
HARNESS_CALLS = 1_000_000  # raw-C control law: calls per repeat
MAKE_REPEATS = 3           # make generate / make build
CONTROL_STEP = 20000       # the input point of the control law: step k of the default task
AGREE_TOL = 1e-9           # (a)-(e) agreement on (u_bar, xi), relative to its largest entry
LOOP_TOL = 1e-12           # Python loop vs raw-C loop final state, relative


def log(msg: str) -> None:
    """Progress on stderr (stdout carries only the table)."""
    print(f"[bench] {msg}", file=sys.stderr, flush=True)


# ---------------------------------------------------------------- statistics and timing

def summary(samples: list[float], scale: float = 1.0) -> dict:
    """Median and min-max of repeated measurements (scaled, e.g. s -> µs)."""
    xs = [s * scale for s in samples]
    return {"median": statistics.median(xs), "min": min(xs), "max": max(xs), "n": len(xs)}


def batch_timer(fn, min_batch: float = MIN_BATCH_S):
    """A timer for a cheap call: returns a function that runs fn() a calibrated number of times
    (so that one batch lasts at least `min_batch`: timer resolution and loop overhead become
    negligible) with the garbage collector off, and returns the seconds per call."""
    fn()                                                    # warm-up (first-call costs)
    number = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        if time.perf_counter() - t0 >= min_batch:
            break
        number *= 2

    def timed() -> float:
        gc_was = gc.isenabled()
        gc.disable()
        try:
            t0 = time.perf_counter()
            for _ in range(number):
                fn()
            return (time.perf_counter() - t0) / number
        finally:
            if gc_was:
                gc.enable()

    return timed


def wall_timer(fn):
    """A timer for a long call (a whole task): the seconds of one fn()."""
    def timed() -> float:
        t0 = time.perf_counter()
        fn()
        return time.perf_counter() - t0
    return timed


def interleaved(timers: dict, rounds: int = ROUNDS) -> dict:
    """Run every timer once per round, round-robin, for `rounds` rounds: {name: [seconds]}.

    On a small shared machine other processes come and go; interleaving spreads their effect
    over all methods alike, so ratios of medians measured in the same run stay meaningful."""
    out = {name: [] for name in timers}
    for _ in range(rounds):
        for name, timed in timers.items():
            out[name].append(timed())
    return out


def rel_diff(a, b) -> float:
    """max|a - b| / max|b|: relative to the output's scale (entries near zero don't blow it up)."""
    a, b = np.ravel(np.asarray(a, dtype=float)), np.ravel(np.asarray(b, dtype=float))
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


def compile_c(src: Path, out: Path) -> Path:
    """gcc -O2 a bench driver (harness.c, loop.c) into `out`."""
    subprocess.run(["gcc", "-O2", "-o", str(out), str(src), "-ldl"], check=True)
    return out


# ---------------------------------------------------------------- machine

def load_average() -> float:
    """1-minute load average: other work on this (small) machine shows up in every timing."""
    return os.getloadavg()[0]


def machine() -> dict:
    """nproc, CPU model, date, versions and load: what the figures were measured on."""
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"nproc": os.cpu_count(), "cpu": cpu,
            "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "load_average_start": load_average(),
            "python": host.python_version(), "numpy": np.__version__, "sympy": sp.__version__,
            "casadi": ca.__version__, "gcc": subprocess.run(["gcc", "-dumpfullversion"], capture_output=True,
                                                             text=True).stdout.strip()}


# ---------------------------------------------------------------- 1. the control law

def control_point(p: sim.Prepared) -> list[np.ndarray]:
    """A regular input point of `control`: the default task's plan at step CONTROL_STEP."""
    k = CONTROL_STEP
    platform, yd = p.E_int[k, 0:33].copy(), p.E_int[k, 54:75].copy()
    params = p.nominal.vector()
    x_bar = np.asarray(_lib.function("flatness")(yd, platform, params)[0]).ravel()
    return [x_bar, platform, yd, np.zeros(5), p.par[15:36].copy(), params]


def _sorted_free(expr) -> list:
    return sorted(expr.free_symbols, key=lambda s: s.name)


def _needed_assignments(spec, outs) -> list:
    """The program's assignments that the outputs depend on, in program order (the program also
    holds intermediates of other outputs of the derivation, which the control law never needs)."""
    defs = dict(spec.program.assignments)
    needed, stack = set(), [s for e in outs for s in e.free_symbols]
    while stack:
        s = stack.pop()
        if s in defs and s not in needed:
            needed.add(s)
            stack.extend(defs[s].free_symbols)
    return [(sym, e) for sym, e in spec.program.assignments if sym in needed]


def lambdify_per_assignment(spec):
    """SymPy's own numerical evaluation of b_bar, E_bar, v, xi: one `lambdify(numpy, cse=True)` per
    program assignment, run in order, then u_bar = numpy.linalg.solve(E_bar, v - b_bar).

    Inlining the program into single expressions is far too slow to be part of a bench (and the
    inlined expressions are orders of magnitude larger), so this is the program form.
    Returns (evaluate(flat inputs) -> (u_bar, xi), number of assignments)."""
    leaves = [s for _, syms in spec.inputs for s in syms]
    outs = [e for _, exprs in spec.outputs for e in exprs]
    slot = {s: i for i, s in enumerate(leaves)}             # environment as a list, not a dict
    steps = []
    for sym, expr in _needed_assignments(spec, outs):
        args = _sorted_free(expr)
        steps.append((sp.lambdify(args, expr, "numpy", cse=True), [slot[a] for a in args]))
        slot[sym] = len(slot)
    finals = []
    for expr in outs:
        args = _sorted_free(expr)
        finals.append((sp.lambdify(args, expr, "numpy", cse=True), [slot[a] for a in args]))

    def evaluate(flat):
        env = list(flat)
        for fn, idx in steps:
            env.append(fn(*[env[i] for i in idx]))
        return _solve_parts([fn(*[env[i] for i in idx]) for fn, idx in finals])

    return evaluate, len(steps)


def lambdify_program(spec):
    """One `lambdify(numpy)` function whose body is the whole program: the program's assignments
    are handed to lambdify as its CSE, so there is one Python call per evaluation (no per-assignment
    call overhead: the stronger SymPy baseline). Returns evaluate(flat inputs) -> (u_bar, xi)."""
    leaves = [s for _, syms in spec.inputs for s in syms]
    outs = [e for _, exprs in spec.outputs for e in exprs]
    assignments = _needed_assignments(spec, outs)
    fn = sp.lambdify(leaves, outs, "numpy", cse=lambda exprs: (assignments, list(exprs)))
    return lambda flat: _solve_parts(fn(*flat))


def _solve_parts(vals):
    """(b_bar[5], E_bar[25] row-major, v[5], xi[5]) -> (u_bar = solve(E_bar, v - b_bar), xi)."""
    vals = np.asarray(vals, dtype=float)
    b, E, v, xi = vals[0:5], vals[5:30].reshape(5, 5), vals[30:35], vals[35:40]
    return np.linalg.solve(E, v - b), xi


def harness_timer(harness: Path, lib: Path, args: list[np.ndarray], last: dict):
    """Raw C: a timer running bench/harness.c once (HARNESS_CALLS calls); it returns the seconds
    per call and leaves the u_bar of the last call in last["u_bar"] (for the check)."""
    text = " ".join(format(v, ".17g") for a in args for v in np.ravel(a))

    def timed() -> float:
        out = subprocess.run([str(harness), str(lib), "control", str(HARNESS_CALLS), "1"],
                             input=text, capture_output=True, text=True, check=True).stdout.split("\n")
        last["u_bar"] = np.array([float(v) for v in out[2].split()])
        return float(out[1]) * 1e-9

    return timed


def bench_control(p: sim.Prepared, harness: Path, lib: Path) -> dict:
    """Section 1: µs per evaluation of the control law on one input point, five ways, and the check."""
    from derivation.generate import build_functions, specs
    args = control_point(p)
    flat = np.concatenate(args)
    spec = specs()["control_parts"]
    log("control law: set-up (lambdify, SX function)")
    per_asg, n_asg = lambdify_per_assignment(spec)
    prog = lambdify_program(spec)
    sx = next(f for f in build_functions()["decoupling"] if f.name() == "control")
    ext = _lib.function("control")
    dms = [ca.DM(a) for a in args]
    fast = _lib.FastCall("control")
    for i, a in enumerate(args):
        fast.inp[i][:] = a

    raw_c = {}
    timers = {
        "sympy_lambdify_per_assignment": batch_timer(lambda: per_asg(flat)),
        "sympy_lambdify_program": batch_timer(lambda: prog(flat)),
        "casadi_sx_vm": batch_timer(lambda: sx(*args)),
        "casadi_sx_vm_dm_args": batch_timer(lambda: sx(*dms)),
        "compiled_casadi_call": batch_timer(lambda: ext(*args)),
        "compiled_casadi_call_dm_args": batch_timer(lambda: ext(*dms)),
        "compiled_fast_path": batch_timer(fast.eval),
        "compiled_raw_c": harness_timer(harness, lib, args, raw_c),
    }
    log(f"control law: {len(timers)} methods x {ROUNDS} rounds")
    t = interleaved(timers)
    u_raw = raw_c["u_bar"]

    results = {
        "sympy_lambdify_per_assignment": per_asg(flat),
        "sympy_lambdify_program": prog(flat),
        "casadi_sx_vm": [np.asarray(r).ravel() for r in sx(*args)],
        "compiled_casadi_call": [np.asarray(r).ravel() for r in ext(*args)],
    }
    fast.eval()
    ref = np.r_[fast.out[0], fast.out[1]]
    # (u_bar, xi) together: at this point xi (the tracking errors) is at rounding level, ~1e-16,
    # because x_bar is the plan's own flat state, so xi alone has no scale to be relative to.
    worst = {k: rel_diff(np.r_[u, xi], ref) for k, (u, xi) in results.items()}
    worst["compiled_raw_c"] = rel_diff(u_raw, fast.out[0])
    us = {k: summary(v, 1e6) for k, v in t.items()}
    raw = us["compiled_raw_c"]["median"]
    return {
        "n_assignments": n_asg,
        "us": us,
        "ratio_to_raw_c": {k: v["median"] / raw for k, v in us.items()},
        "agreement": {"max_rel_diff": worst, "tol": AGREE_TOL,
                      "pass": all(v <= AGREE_TOL for v in worst.values())},
    }


# ---------------------------------------------------------------- 2. operation counts

def op_counts() -> dict:
    """Arithmetic instructions of every generated function (None: composed of calls)."""
    return {name: info["arithmetic_ops"] for name, info in sorted(_lib.manifest()["functions"].items())}


# ---------------------------------------------------------------- 3. the paper's task

def python_final_state(p: sim.Prepared):
    """Run sim.loop(p) once, recording every step's state; return x, c after the last chunk call (as
    bench/loop.c reports them), the stop code and step."""
    rec = Record(p)
    trace = sim.loop(p, record=rec)
    code, step = trace.stop_code, trace.stop_step
    last = (step // p.chunk + 1) * p.chunk if code else p.n_chunks * p.chunk
    return rec.x[last].copy(), rec.c[last].copy(), code, step


def write_loop_data(p: sim.Prepared, path: Path) -> None:
    """The raw-C loop's input file (float64): x0, c0, par, dt, n_steps, chunk, E_int, E_half, errors."""
    n_pad = p.n_chunks * p.chunk
    assert p.E_int.shape == (n_pad + 1, EXO.size) and p.E_half.shape == (n_pad, EXO.size)
    assert p.errors.shape == (n_pad, NOISE.size)
    parts = [p.x0, p.c0, p.par, [p.dt, p.n_steps, p.chunk], p.E_int, p.E_half, p.errors]
    np.concatenate([np.ravel(np.asarray(a, dtype=np.float64)) for a in parts]).astype("=f8").tofile(path)


def c_loop_timer(loop_bin: Path, lib: Path, p: sim.Prepared, tmp: Path, last: dict):
    """Raw C: a timer running bench/loop.c once over the whole task; it returns the seconds of the
    loop (timed inside the C program) and leaves the final x, c, stop code and step in `last`."""
    data, out = tmp / "loop_in.f8", tmp / "loop_out.f8"
    write_loop_data(p, data)

    def timed() -> float:
        text = subprocess.run([str(loop_bin), str(lib), p.function, str(data), str(out), "1"],
                              capture_output=True, text=True, check=True).stdout
        final = np.fromfile(out, dtype="=f8")
        last.update(x=final[:X.size], c=final[X.size:X.size + C.size],
                    code=int(final[-2]), step=int(final[-1]))
        return float(text)

    return timed


def run_timers(cfg: dict, runs: list) -> dict:
    """Timers of run_simulation(cfg) cold (sim.clear_caches() first, as the first run of a process) and warm
    (the plan check cached by the previous run); the results go to `runs`."""
    def cold():
        sim.clear_caches()
        runs.append(sim.run_simulation(cfg))

    return {"end_to_end_cold": wall_timer(cold), "end_to_end": wall_timer(lambda: runs.append(sim.run_simulation(cfg)))}


def bench_task(cfg: dict, p: sim.Prepared, loop_bin: Path, lib: Path, tmp: Path) -> dict:
    """Section 3: the paper's task end to end, the Python loop alone, the raw-C loop (interleaved),
    and the check that both loops end in the same state."""
    if p.function != "chunk_continuous":
        raise RuntimeError(f"the default config runs {p.function}; bench/loop.c drives chunk_continuous only")
    runs, c_last = [], {}
    p.tables()                                  # the loop alone: its inputs ready (whole-run tables)
    streaming = sim.prepare(cfg)                # the loop computing its inputs block by block, as runs do
    timers = {
        **run_timers(cfg, runs),
        "python_loop": wall_timer(lambda: sim.loop(p)),
        "python_loop_streaming": wall_timer(lambda: sim.loop(streaming)),
        "raw_c_loop": c_loop_timer(loop_bin, lib, p, tmp, c_last),
    }
    log(f"paper task: end to end, Python loop, raw-C loop x {ROUNDS} rounds")
    t = interleaved(timers)
    t["end_to_end_outside_loop"] = [r.wall_time - r.metrics["loop_time"] for r in runs]
    statuses = sorted({r.status for r in runs})
    del runs
    x_py, c_py, code_py, step_py = python_final_state(p)
    s = {k: summary(v) for k, v in t.items()}
    raw = s["raw_c_loop"]["median"]
    ours, theirs = np.r_[c_last["x"], c_last["c"]], np.r_[x_py, c_py]
    diff = rel_diff(ours, theirs)
    same_stop = (code_py, step_py) == (c_last["code"], c_last["step"])
    return {
        "n_steps": p.n_steps, "dt": p.dt, "chunk": p.chunk, "function": p.function,
        "status": statuses,
        "s": s,
        "python_loop_over_raw_c": s["python_loop"]["median"] / raw,
        "end_to_end_cold_over_python_loop": s["end_to_end_cold"]["median"] / s["python_loop"]["median"],
        "end_to_end_over_python_loop": s["end_to_end"]["median"] / s["python_loop"]["median"],
        "end_to_end_over_raw_c": s["end_to_end"]["median"] / raw,
        "end_to_end_cold_over_raw_c": s["end_to_end_cold"]["median"] / raw,
        "us_per_step_raw_c": raw / p.n_steps * 1e6,
        "agreement": {"max_rel_diff": diff, "bitwise": bool(np.array_equal(ours, theirs)),
                      "stop": [code_py, step_py, c_last["code"], c_last["step"]], "tol": LOOP_TOL,
                      "pass": diff <= LOOP_TOL and same_stop},
    }


# ---------------------------------------------------------------- 7. set-up and memory

MEMORY_DURATIONS = (60.0, 600.0, 3600.0)   # s, sampled runs with --log-every 100 (peak RSS, subprocesses)
EXO_SAMPLES = 8001                         # instants per timing of the exogenous inputs
RSS_SCRIPT = """
import json, sys, time
from tethered_sim.config import load_config
from tethered_sim.sim import run_simulation
cfg = load_config(sets=json.loads(sys.argv[1]))
t0 = time.perf_counter()
r = run_simulation(cfg)
wall = time.perf_counter() - t0
hwm = next(int(l.split()[1]) for l in open("/proc/self/status") if l.startswith("VmHWM"))
print(json.dumps({"status": r.status, "rows": len(r.log), "wall_s": wall, "loop_s": r.metrics["loop_time"],
                  "vmhwm_mb": hwm / 1024}))
"""


def peak_rss(sets: list[str]) -> dict:
    """Peak resident memory (VmHWM) of a fresh process running one simulation of defaults + `sets`."""
    out = subprocess.run([sys.executable, "-c", RSS_SCRIPT, json.dumps(sets)], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    return json.loads(out.stdout.splitlines()[-1])


def exo_timers(cfg: dict) -> dict:
    """µs per instant of the exogenous inputs (platform motion and plan, every derivative): the numpy jets
    (what set-up sampled before, now the path of expr platforms) and the generated kernels (what runs use)."""
    from tethered_sim.sim.inputs import exo_rows
    from tethered_sim.world.platform import make_platform
    from tethered_sim.world.trajectory import make_trajectory
    inputs = sim.prepare(cfg).inputs
    t = np.arange(EXO_SAMPLES) * 1e-3
    rows = np.empty((EXO_SAMPLES, EXO.size))
    platform, trajectory = make_platform(cfg["platform"]), make_trajectory(cfg["trajectory"])

    def jets():
        sim.clear_caches()                      # the numpy path's sample memos: every timing computes
        exo_rows(t, platform, trajectory)

    return {"jets": wall_timer(jets), "generated": wall_timer(lambda: inputs.exact(t, rows))}


def bench_setup() -> dict:
    """Section 7: the default task in sampled mode end to end against its loop alone, the exogenous inputs
    per instant (jets vs generated), and the peak memory of sampled runs of 60 s to 1 h (fresh processes)."""
    cfg = load_config(sets=["sim.mode=sampled"])
    runs = []
    p = sim.prepare(cfg)
    p.tables()
    streaming = sim.prepare(cfg)
    timers = {**run_timers(cfg, runs), "python_loop": wall_timer(lambda: sim.loop(p)),
              "python_loop_streaming": wall_timer(lambda: sim.loop(streaming))}
    timers.update({f"exo_{k}": v for k, v in exo_timers(load_config()).items()})
    log(f"set-up: sampled task end to end, loop alone, exogenous inputs x {ROUNDS} rounds")
    t = interleaved(timers)
    s = {k: summary(v) for k, v in t.items() if not k.startswith("exo_")}
    exo_us = {k[4:]: summary(v, 1e6 / EXO_SAMPLES) for k, v in t.items() if k.startswith("exo_")}
    loop = s["python_loop"]["median"]
    memory = {}
    for duration in MEMORY_DURATIONS:
        log(f"memory: sampled run of {duration:g} s, --log-every 100, fresh process")
        memory[f"{duration:g}"] = peak_rss(["sim.mode=sampled", f"sim.duration={duration}", "sim.log_every=100"])
    return {"sampled": {"s": s, "end_to_end_cold_over_python_loop": s["end_to_end_cold"]["median"] / loop,
                        "end_to_end_over_python_loop": s["end_to_end"]["median"] / loop,
                        "status": sorted({r.status for r in runs})},
            "exo_us_per_instant": exo_us,
            "exo_speedup": exo_us["jets"]["median"] / exo_us["generated"]["median"],
            "memory": memory}


# ---------------------------------------------------------------- 4. make generate / make build

def subprocess_timer(cmd: list[str], env: dict, tmp_env: str | None = None, tmp_arg: bool = False):
    """A timer for one run of `cmd` in ROOT with a fresh temporary folder, passed as the last
    argument (tmp_arg) and/or as environment variable `tmp_env`; returns its wall time."""
    def timed() -> float:
        with tempfile.TemporaryDirectory(prefix="bench-make-") as folder:
            run_env = {**env, tmp_env: folder} if tmp_env else env
            t0 = time.perf_counter()
            subprocess.run(cmd + ([folder] if tmp_arg else []), cwd=ROOT, env=run_env, check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            return time.perf_counter() - t0
    return timed


def bench_make() -> dict:
    """Section 4: `make generate` (into a temporary folder) and `make build` (from scratch into an
    empty build folder), interleaved, MAKE_REPEATS each, as the Makefile runs them (PYTHONHASHSEED=0)."""
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    log(f"make generate, make build x {MAKE_REPEATS} rounds")
    t = interleaved({
        "generate": subprocess_timer([sys.executable, "-m", "derivation.generate"], env, tmp_arg=True),
        "build": subprocess_timer([sys.executable, "-m", "tethered_sim.native"], env, tmp_env="TETHERED_SIM_BUILD"),
    }, MAKE_REPEATS)
    return {k: summary(v) for k, v in t.items()}


# ---------------------------------------------------------------- 6. sweep throughput

SWEEP_RUNS = 64          # per throughput campaign: enough for the lane-batched groups of 2 workers
CAMPAIGN_RUNS = 1000     # the target's campaign, measured, in sampled mode


def bench_lanes() -> dict:
    """The lane-batched kernel against the scalar loop on the same LANES runs (60 s task, each mode)."""
    from tethered_sim.sim import batch
    out = {"lanes": batch.lanes()}
    for mode in ("sampled", "continuous"):
        cfgs = [load_config(sets=[f"sim.mode={mode}", f"sim.seed={i}"]) for i in range(batch.lanes())]
        ps = [sim.prepare(c) for c in cfgs]
        t_s, t_b = [], []
        for _ in range(3):
            t0 = time.perf_counter()
            for p in ps:
                sim.loop(p)
            t_s.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            results = list(batch.run_batch(cfgs))
            t_b.append(time.perf_counter() - t0)
        assert all(r.status == "ok" for _, r in results)
        out[mode] = {"scalar_loops_s": summary(t_s), "batched_runs_s": summary(t_b),
                     "speedup": float(np.median(t_s) / np.median(t_b))}
    return out


def bench_sweep() -> dict:
    """Section 6: runs per second of campaigns of SWEEP_RUNS default 60 s runs, local engine, 1 and 2
    workers, both modes (lane-batched groups), one by one for comparison, and the 1,000-run campaign."""
    from sweep_rate import sweep_throughput
    from tethered_sim.campaign import run as sweep
    from tethered_sim.campaign.spec import Vary
    out = {}
    for mode in ("continuous", "sampled"):
        for workers in (1, 2):
            log(f"sweep: {SWEEP_RUNS} runs, {mode}, {workers} worker(s)")
            out[f"{mode}_{workers}"] = sweep_throughput(SWEEP_RUNS, workers, [f"sim.mode={mode}"])
    old = sweep.BATCH_MIN
    try:
        sweep.BATCH_MIN = 10 ** 9                          # every run alone, on the scalar kernel
        for mode in ("continuous", "sampled"):
            log(f"sweep: {SWEEP_RUNS} runs, {mode}, 2 workers, one by one")
            out[f"{mode}_2_one_by_one"] = sweep_throughput(SWEEP_RUNS, 2, [f"sim.mode={mode}"])
    finally:
        sweep.BATCH_MIN = old
    speed = [Vary("platform.road.speed", "uniform", {"low": 0.5, "high": 1.5})]     # as examples/sweep.toml
    rates = {"fixed": [], "varied": []}
    for _ in range(2):                              # alternated: load changes affect both alike
        for k in rates:
            log(f"sweep: {SWEEP_RUNS} runs, continuous, 2 workers, platform {k}")
            rates[k].append(sweep_throughput(SWEEP_RUNS, 2, ["sim.mode=continuous"],
                                             varies=speed if k == "varied" else ()))
    out["platform_variation"] = {k: summary(v) for k, v in rates.items()}
    out["platform_variation"]["varied_over_fixed"] = (out["platform_variation"]["varied"]["median"]
                                                      / out["platform_variation"]["fixed"]["median"])
    log(f"sweep: the {CAMPAIGN_RUNS}-run campaign, sampled, 2 workers")
    t0 = time.perf_counter()
    rate = sweep_throughput(CAMPAIGN_RUNS, 2, ["sim.mode=sampled"])
    out["campaign"] = {"runs": CAMPAIGN_RUNS, "mode": "sampled", "workers": 2,
                       "s": CAMPAIGN_RUNS / rate, "wall_s": time.perf_counter() - t0}
    return out


# ---------------------------------------------------------------- 7. truth models

#: (key, label, --set items): the truth models of issue 14 on the 60 s task, continuous mode
TRUTH_MODELS = (
    ("rigid", "rigid link (today's truth)", []),
    ("rigidx", "rigid + actuators + wind (Dryden) + drag, state feedback", [
        "truth.actuators.enabled=true", "truth.wind.enabled=true", "truth.wind.mean=[2.0, 0.0, 0.0]",
        "truth.wind.turbulence='dryden'", "truth.wind.sigma=[0.2, 0.2, 0.1]", "sim.feedback='state'"]),
    ("elastic", "elastic tether (RK4 at sim.dt, no sub-steps)", ["truth.tether.kind='elastic'"]),
    ("segments", "segments (implicit Euler, 2 Newton iterations per step)", ["truth.tether.kind='segments'"]),
)
TRUTH_ROUNDS = 3


def bench_truths() -> dict:
    """Section 7: the Python loop of the 60 s task on each truth model (interleaved), its ratio to the
    rigid truth measured in the same rounds, the step's arithmetic operations; and the set-up cost
    (prepare: the wind's gust stream)."""
    ops = {n: i["arithmetic_ops"] for n, i in _lib.manifest()["functions"].items()}
    preps, timers, setups = {}, {}, {}
    for key, _, sets in TRUTH_MODELS:
        cfg = load_config(sets=sets + ["sim.on_slack=continue"])
        preps[key] = sim.prepare(cfg)
        timers[key] = wall_timer(lambda p=preps[key]: sim.loop(p))
        setups[key] = wall_timer(lambda c=cfg: sim.prepare(c))
    log(f"truth models: Python loop x {TRUTH_ROUNDS} rounds")
    t = interleaved(timers, TRUTH_ROUNDS)
    ts = interleaved(setups, TRUTH_ROUNDS)
    out = {}
    for key, label, _ in TRUTH_MODELS:
        p = preps[key]
        step = p.function.replace("chunk_", "step_")
        stop = sim.loop(p).stop_code
        if stop:
            raise RuntimeError(f"truth model {key}: the task stopped (code {stop}); its loop time would mean nothing")
        out[key] = {"label": label, "function": p.function, "step_ops": ops.get(step), "loop_s": summary(t[key]),
                    "prepare_s": summary(ts[key]),
                    "over_rigid": statistics.median(t[key]) / statistics.median(t["rigid"]),
                    "us_per_step": statistics.median(t[key]) / p.n_steps * 1e6}
    return out


# ---------------------------------------------------------------- 10. your own controller

CONTROLLER_ROUNDS = 3
CONTROLLER_SETS = ["sim.duration=20", "sim.mode='sampled'", "controller.baseline_gains='high'"]


def bench_controller() -> dict:
    """Section 10: the 20 s task in sampled mode (1 kHz steps, controller updates at sim.control_rate) with
    the baseline law fused into the generated step, against the same law as a Python controller
    (controller.kind = "python", calling the generated `baseline` function through a FastCall, as
    tests/test_own_controller.py does: the same log) and the example PD law of examples/controllers as a
    Python controller; interleaved rounds; the loop's overhead per step = (Python - fused) / steps minus
    the controller's own time (timed inside the run)."""
    from tethered_sim.physics.baseline import HIGH_GAINS
    from tethered_sim.sim.external import load_controller, loop_external

    law, gains = _lib.FastCall("baseline"), HIGH_GAINS.vector()
    spent = {"s": 0.0, "calls": 0}

    def generated_baseline(inp):
        t0 = time.perf_counter()
        for buf, value in zip(law.inp, (inp.x_bar, inp.platform, inp.yd, gains, inp.params, inp.f_L_hat)):
            buf[:] = value
        law.eval()
        u = law.out[0].copy()
        spent["s"] += time.perf_counter() - t0
        spent["calls"] += 1
        return u

    fused = sim.prepare(load_config(case="f", sets=CONTROLLER_SETS))
    python_cfg = load_config(case="d", sets=CONTROLLER_SETS + ["controller.kind='python'"])
    python = sim.prepare(python_cfg)
    pd_law = load_controller(str(ROOT / "examples" / "controllers" / "pd_law.py") + ":make", python_cfg)
    if not np.array_equal(sim.loop(fused).logs, loop_external(python, generated_baseline).logs):
        raise RuntimeError("the Python controller calling the generated baseline differs from the fused run")
    timers = {"fused": wall_timer(lambda: sim.loop(fused)),
              "python": wall_timer(lambda: loop_external(python, generated_baseline)),
              "pd_law": wall_timer(lambda: loop_external(python, pd_law))}
    log(f"own controller: fused vs Python x {CONTROLLER_ROUNDS} rounds")
    spent["s"], spent["calls"] = 0.0, 0
    t = interleaved(timers, CONTROLLER_ROUNDS)
    med = {k: statistics.median(v) for k, v in t.items()}
    n = fused.n_steps
    law_us = spent["s"] / max(spent["calls"], 1) * 1e6
    calls_per_run = spent["calls"] / CONTROLLER_ROUNDS
    return {"steps": n, "updates": calls_per_run, "loop_s": {k: summary(v) for k, v in t.items()},
            "python_over_fused": med["python"] / med["fused"], "pd_law_over_fused": med["pd_law"] / med["fused"],
            "law_us_per_call": law_us,
            "overhead_us_per_step": ((med["python"] - med["fused"]) - law_us * 1e-6 * calls_per_run) / n * 1e6}


def controller_rows(c: dict) -> list:
    rows = [f"10. your own controller (issue 15): the 20 s task, sampled mode, {c['steps']:,} steps, "
            f"{c['updates']:,.0f} controller updates; seconds"]
    rows.append(_timing_row("baseline law fused into the generated step", c["loop_s"]["fused"]))
    rows.append(_timing_row("the same law as a Python controller (FastCall of `baseline`; same log)",
                            c["loop_s"]["python"],
                            f"{c['python_over_fused']:.2f}x fused; loop overhead {c['overhead_us_per_step']:.1f} "
                            f"µs per step, the law {c['law_us_per_call']:.1f} µs per call"))
    rows.append(_timing_row("examples/controllers/pd_law.py as a Python controller", c["loop_s"]["pd_law"],
                            f"{c['pd_law_over_fused']:.2f}x fused"))
    return rows


# ---------------------------------------------------------------- 9. plots

PLOT_ROUNDS = 5
PLOT_COLD_SCRIPT = """
import json, sys, tempfile, time
from tethered_sim.config import load_config
from tethered_sim.sim import run_simulation
r = run_simulation(load_config())
t0 = time.perf_counter()
from tethered_sim.results.plots import make_plots
t1 = time.perf_counter()
with tempfile.TemporaryDirectory() as d:
    make_plots(r.log, d)
t2 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "plot_s": t2 - t1, "sim_s": r.wall_time}))
"""


def cpu_seconds() -> float:
    """CPU seconds (user + system) of this process and of its waited-for children (the plot workers)."""
    import resource
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def bench_plots() -> dict:
    """Section 9: `make_plots` of the default 60 s run (the four PNGs of `tethered-sim run`) against
    run_simulation of the same config, in one process, round-robin: wall and CPU seconds (CPU with the
    plot workers), with the default number of processes (plots.plot_workers(): 2 only when a second CPU
    looks idle), with one and with two; then a fresh process (the matplotlib import is paid once per
    process, by the first plot)."""
    from tethered_sim.results import plots
    cfg = load_config()
    keys = ("sim", "plot", "plot_serial", "plot_parallel")
    samples = {k + c: [] for k in keys for c in ("", "_cpu")}
    used = []
    log(f"plots: simulation, make_plots (default, 1 and 2 processes) x {PLOT_ROUNDS} rounds")
    with tempfile.TemporaryDirectory(prefix="bench-plots-") as folder:
        for _ in range(PLOT_ROUNDS):
            for key, fn in (("sim", lambda: sim.run_simulation(cfg)),
                            ("plot", lambda: plots.make_plots(result.log, folder)),
                            ("plot_serial", lambda: plots.make_plots(result.log, folder, workers=1)),
                            ("plot_parallel", lambda: plots.make_plots(result.log, folder, workers=2))):
                if key == "plot":
                    used.append(plots.plot_workers())
                c0, t0 = cpu_seconds(), time.perf_counter()
                out = fn()
                samples[key].append(time.perf_counter() - t0)
                samples[key + "_cpu"].append(cpu_seconds() - c0)
                if key == "sim":
                    result = out
    s = {k: summary(v) for k, v in samples.items()}
    ratios = [p / q for p, q in zip(samples["plot"], samples["sim"])]
    cold = json.loads(subprocess.run([sys.executable, "-c", PLOT_COLD_SCRIPT], capture_output=True, text=True,
                                     check=True, cwd=ROOT).stdout.splitlines()[-1])
    return {"rows": len(result.log), "default_workers": used, "s": s,
            "plot_over_sim": s["plot"]["median"] / s["sim"]["median"], "plot_over_sim_rounds": summary(ratios),
            "serial_over_sim": s["plot_serial"]["median"] / s["sim"]["median"],
            "parallel_over_sim": s["plot_parallel"]["median"] / s["sim"]["median"], "cold": cold}


# ---------------------------------------------------------------- 5. targets

def targets(fig: dict) -> dict:
    """Each target: the measured figure, the limit and whether it is met."""
    us, ratio = fig["control_law"]["us"], fig["control_law"]["ratio_to_raw_c"]
    lam = "sympy_lambdify_per_assignment"
    rows = {
        "make_generate_s": (fig["make"]["generate"]["median"], "<=", 60.0),
        "control_law_ops": (fig["arithmetic_ops"]["control"], "<=", 3000),
        "control_law_raw_c_us": (us["compiled_raw_c"]["median"], "<=", 1.0),
        "control_law_fast_path_us": (us["compiled_fast_path"]["median"], "<=", 2.0),
        "lambdify_over_raw_c": (ratio[lam], ">=", 300.0),
        "lambdify_over_fast_path": (us[lam]["median"] / us["compiled_fast_path"]["median"], ">=", 300.0),
        "python_loop_over_raw_c_loop": (fig["paper_task"]["python_loop_over_raw_c"], "<=", 1.5),
        "end_to_end_cold_over_loop": (fig["paper_task"]["end_to_end_cold_over_python_loop"], "<=", 1.3),
        "sampled_3600s_peak_rss_mb": (fig["setup"]["memory"]["3600"]["vmhwm_mb"], "<=", 300.0),
        "campaign_varied_platform_over_fixed": (fig["sweep"]["platform_variation"]["varied_over_fixed"], ">=", 0.9),
        "campaign_1000_runs_s": (fig["sweep"]["campaign"]["s"], "<=", 60.0),
        "plot_over_simulation": (fig["plots"]["plot_over_sim"], "<=", 1.0),
    }
    return {k: {"measured": m, "op": op, "limit": lim, "pass": bool(m <= lim if op == "<=" else m >= lim)}
            for k, (m, op, lim) in rows.items()}


# ---------------------------------------------------------------- the table

@dataclass
class Row:
    label: str
    median: str = ""
    spread: str = ""
    n: str = ""
    note: str = ""


def _num(x: float) -> str:
    return f"{x:.4g}" if abs(x) < 1e4 else f"{x:,.0f}"


def _timing_row(label: str, s: dict, note: str = "") -> Row:
    return Row(label, _num(s["median"]), f"{_num(s['min'])} – {_num(s['max'])}", str(s["n"]), note)


def plot_rows(pl: dict) -> list:
    """Section 9's rows."""
    rows: list = []
    ps = pl["s"]
    rows.append(f"9. plots (issue 15): the four PNGs of the default 60 s run ({pl['rows']:,} log rows) against "
                f"its simulation, one process, round-robin; seconds (CPU: with the plot workers)")
    rows.append(_timing_row("run_simulation(default config), wall", ps["sim"], f"CPU {_num(ps['sim_cpu']['median'])}"))
    two = sum(w > 1 for w in pl["default_workers"])
    rows.append(_timing_row(f"make_plots, default (2 processes in {two} of {len(pl['default_workers'])} rounds), wall",
                            ps["plot"],
                            f"{pl['plot_over_sim']:.2f}x simulation; CPU {_num(ps['plot_cpu']['median'])}"))
    rows.append(_timing_row("    per round: plot wall / simulation wall [x]", pl["plot_over_sim_rounds"]))
    rows.append(_timing_row("make_plots, 1 process, wall", ps["plot_serial"],
                            f"{pl['serial_over_sim']:.2f}x simulation; CPU {_num(ps['plot_serial_cpu']['median'])}"))
    par_cpu = _num(ps["plot_parallel_cpu"]["median"])
    rows.append(_timing_row("make_plots, 2 processes (forced), wall", ps["plot_parallel"],
                            f"{pl['parallel_over_sim']:.2f}x simulation; CPU {par_cpu}"))
    cold = pl["cold"]
    rows.append(Row("fresh process: import matplotlib + first make_plots [s]",
                    f"{cold['import_s']:.3g} + {cold['plot_s']:.3g}", "", "1",
                    f"simulation {cold['sim_s']:.3g} s in that process"))
    return rows


def table(fig: dict) -> list:
    """Rows of the one table (strings are section headings)."""
    m, cl, task, mk, tg = fig["machine"], fig["control_law"], fig["paper_task"], fig["make"], fig["targets"]
    us, r = cl["us"], cl["ratio_to_raw_c"]
    n_asg = cl["n_assignments"]
    rows: list = [f"1. control law, µs per evaluation (default task's plan at step {CONTROL_STEP}); "
                  f"ratio = median / raw-C median"]
    labels = [
        ("sympy_lambdify_per_assignment",
         f"(a) lambdify(numpy, cse=True) per program assignment ({n_asg}; inlining too slow) + solve"),
        ("sympy_lambdify_program", "(a') lambdify(numpy), one function, the program as its CSE + solve"),
        ("casadi_sx_vm", "(b) CasADi SX virtual machine, numpy arguments"),
        ("casadi_sx_vm_dm_args", "(b') same, DM arguments (no numpy conversion)"),
        ("compiled_casadi_call", "(c) compiled, ordinary call function('control')(*numpy)"),
        ("compiled_casadi_call_dm_args", "(c') same, DM arguments (no numpy conversion)"),
        ("compiled_fast_path", "(d) compiled, fast path FastCall('control').eval()"),
        ("compiled_raw_c", f"(e) compiled, raw C (bench/harness.c, {HARNESS_CALLS:,} calls a repeat)"),
    ]
    rows += [_timing_row(label, us[k], f"{r[k]:,.1f}x raw C") for k, label in labels]
    ag = cl["agreement"]
    worst = max(ag["max_rel_diff"].values())
    rows.append(Row("check: (a)-(c) (u_bar, xi) and (e) u_bar vs (d): max|diff|/max|value|",
                    f"{worst:.2g}", "", "", f"{'PASS' if ag['pass'] else 'FAIL'} (tol {AGREE_TOL:g})"))

    rows.append("2. arithmetic operations per generated function (manifest)")
    for name, ops in fig["arithmetic_ops"].items():
        rows.append(Row(f"{name}", "composed" if ops is None else str(ops)))

    rows.append(f"3. the paper's task: {task['n_steps']} steps of {task['dt'] * 1e3:g} ms "
                f"(default config), {task['function']} of {task['chunk']} steps per call; seconds")
    rows.append(_timing_row("(i) end to end, cold: sim.clear_caches(); run_simulation(cfg)",
                            task["s"]["end_to_end_cold"], f"{task['end_to_end_cold_over_raw_c']:.2f}x raw-C loop"))
    rows.append(_timing_row("    end to end, warm (platform, plan, checks cached by a previous run)",
                            task["s"]["end_to_end"], f"{task['end_to_end_over_raw_c']:.2f}x raw-C loop"))
    rows.append(_timing_row("    of which outside sim.loop (prepare, log assembly, metrics), cold and warm",
                            task["s"]["end_to_end_outside_loop"]))
    rows.append(_timing_row("(ii) Python loop alone: sim.loop(p), p = prepare(cfg) with its inputs ready",
                            task["s"]["python_loop"], f"{task['python_loop_over_raw_c']:.3f}x raw-C loop"))
    rows.append(_timing_row("     the same computing its inputs block by block (as a run does)",
                            task["s"]["python_loop_streaming"],
                            f"{task['s']['python_loop_streaming']['median'] / task['s']['python_loop']['median']:.2f}x (ii)"))
    rows.append(Row("     end to end / (ii), cold and warm",
                    f"{task['end_to_end_cold_over_python_loop']:.2f} / {task['end_to_end_over_python_loop']:.2f}"))
    rows.append(_timing_row("(iii) raw-C loop, same chunk calls (bench/loop.c)", task["s"]["raw_c_loop"],
                            f"{task['us_per_step_raw_c']:.2f} µs per step"))
    ag = task["agreement"]
    rows.append(Row("check: raw-C loop final (x, c) vs Python loop: max|diff|/max|value|",
                    f"{ag['max_rel_diff']:.2g}", "", "",
                    f"{'PASS' if ag['pass'] else 'FAIL'} (tol {LOOP_TOL:g}; bitwise {'yes' if ag['bitwise'] else 'no'}"
                    f"; same stop)"))
    rows.append(Row("run_simulation status", ", ".join(task["status"])))

    rows.append("4. build pipeline, seconds")
    rows.append(_timing_row("make generate (python -m derivation.generate TMP)", mk["generate"]))
    rows.append(_timing_row("make build, from scratch (python -m tethered_sim.native, empty folder)", mk["build"]))

    ln = fig["lanes"]
    rows.append(f"6. sweeps. Lane-batched kernel (generated/batch.c, {ln['lanes']} runs per call) vs the "
                f"scalar loop, the same {ln['lanes']} runs of the 60 s task; seconds")
    for mode in ("sampled", "continuous"):
        rows.append(_timing_row(f"{mode}: {ln['lanes']} scalar loops (sim.loop)", ln[mode]["scalar_loops_s"]))
        rows.append(_timing_row(f"{mode}: one batch.run_batch (prepare, loop, results)", ln[mode]["batched_runs_s"],
                                f"{ln[mode]['speedup']:.2f}x faster per run"))
    rows.append(f"   sweep throughput, runs per second ({SWEEP_RUNS} runs of the 60 s task, local engine)")
    for k, v in fig["sweep"].items():
        if k in ("campaign", "platform_variation"):
            continue
        mode, workers = k.split("_", 2)[:2]
        how = "one by one (scalar kernel)" if k.endswith("one_by_one") else "lane-batched groups"
        rows.append(Row(f"{mode} mode, {workers} worker(s), {how}", _num(v), "", "1"))
    cp = fig["sweep"]["campaign"]
    rows.append(Row(f"{cp['runs']:,}-run campaign, {cp['mode']} mode, {cp['workers']} workers [s]", _num(cp["s"]), "", "1",
                    f"continuous mode at its {SWEEP_RUNS}-run rate: {1000 / fig['sweep']['continuous_2']:.0f} s"))

    st = fig["setup"]
    rows.append("7. set-up and memory: the 60 s task in sampled mode (seconds), exogenous inputs (µs per instant), "
                "peak RSS of sampled runs with --log-every 100 in fresh processes (MB)")
    ss = st["sampled"]["s"]
    rows.append(_timing_row("sampled: end to end, cold", ss["end_to_end_cold"],
                            f"{st['sampled']['end_to_end_cold_over_python_loop']:.2f}x loop alone"))
    rows.append(_timing_row("sampled: end to end, warm", ss["end_to_end"],
                            f"{st['sampled']['end_to_end_over_python_loop']:.2f}x loop alone"))
    rows.append(_timing_row("sampled: Python loop alone (inputs ready)", ss["python_loop"]))
    rows.append(_timing_row("sampled: Python loop computing its inputs", ss["python_loop_streaming"]))
    ex = st["exo_us_per_instant"]
    rows.append(_timing_row("exogenous inputs, numpy jets (before; expr platforms)", ex["jets"]))
    rows.append(_timing_row("exogenous inputs, generated kernels (road platform + task)", ex["generated"],
                            f"{st['exo_speedup']:.1f}x faster"))
    for d, mem in st["memory"].items():
        rows.append(Row(f"peak RSS, sampled {float(d):,.0f} s run, {mem['rows']:,} log rows", f"{mem['vmhwm_mb']:.0f}",
                        "", "1", f"wall {mem['wall_s']:.1f} s, loop {mem['loop_s']:.1f} s"))
    pv = fig["sweep"]["platform_variation"]
    rows.append(_timing_row(f"campaign of {SWEEP_RUNS} runs, continuous, 2 workers, fixed platform [runs/s]", pv["fixed"]))
    rows.append(_timing_row("the same varying platform.road.speed (examples/sweep.toml) [runs/s]", pv["varied"],
                            f"{pv['varied_over_fixed']:.2f}x fixed"))
    tm = fig["truths"]
    rows.append("8. truth models (issue 14): the 60 s task, continuous mode, Python loop (sim.loop); seconds; "
                "ratio to the rigid truth in the same rounds")
    for key, v in tm.items():
        rows.append(_timing_row(f"{v['label']}: {v['function']}, {v['step_ops']} ops per step", v["loop_s"],
                                f"{v['over_rigid']:.2f}x rigid, {v['us_per_step']:.1f} µs per step"))
        rows.append(_timing_row("    prepare (set-up: plan, initial state, gusts)", v["prepare_s"]))

    rows += plot_rows(fig["plots"])
    rows += controller_rows(fig["controller"])

    rows.append("5. targets")
    names = {
        "make_generate_s": "make generate [s]",
        "control_law_ops": "control law arithmetic operations",
        "control_law_raw_c_us": "control law in raw C [µs]",
        "control_law_fast_path_us": "control law through the fast path [µs]",
        "lambdify_over_raw_c": "speed-up raw C over sympy.lambdify (a) [x]",
        "lambdify_over_fast_path": "speed-up fast path over sympy.lambdify (a) [x]",
        "python_loop_over_raw_c_loop": "paper task: Python loop / raw-C loop [x]",
        "end_to_end_cold_over_loop": "paper task: run_simulation cold / Python loop alone [x]",
        "sampled_3600s_peak_rss_mb": "3,600 s sampled run, --log-every 100: peak RSS [MB]",
        "campaign_varied_platform_over_fixed": "campaign varying platform.road.speed / fixed platform, runs/s [x]",
        "campaign_1000_runs_s": "1,000-run campaign, 2 workers, sampled mode, measured [s]",
        "plot_over_simulation": "plotting the 60 s run / simulating it, wall, one process [x]",
    }
    for k, label in names.items():
        t = tg[k]
        rows.append(Row(label, _num(t["measured"]), "", "",
                        f"{'PASS' if t['pass'] else 'FAIL'} (target {t['op']} {t['limit']:g})"))
    lam_p = us["sympy_lambdify_program"]["median"]
    rows.append(Row("  (for reference, over (a') instead: raw C / fast path [x])",
                    f"{r['sympy_lambdify_program']:,.0f} / {lam_p / us['compiled_fast_path']['median']:,.0f}"))
    head = (f"tethered-sim bench, {m['date']}: median and min – max over n repeats, the methods of each "
            f"section interleaved round-robin; ratios of medians from this run\n"
            f"machine: nproc {m['nproc']}, {m['cpu']}; python {m['python']}, numpy {m['numpy']}, "
            f"sympy {m['sympy']}, casadi {m['casadi']}, gcc {m['gcc']}\n"
            f"load average (1 min): {m['load_average_start']:.2f} at start, {m['load_average_end']:.2f} at end"
            f" (the bench itself adds up to 1; more: other processes shared the {m['nproc']} cores)\n"
            f"library: {fig['library']} (generated stamp {fig['stamp']})")
    return [head] + rows


def render(rows: list) -> str:
    """One fixed-width table; headings span the row."""
    cols = ("figure", "median", "min – max", "n", "ratio / note")
    body = [r for r in rows[1:] if isinstance(r, Row)]
    w = [max(len(cols[0]), *(len(r.label) for r in body)), max(len(cols[1]), *(len(r.median) for r in body)),
         max(len(cols[2]), *(len(r.spread) for r in body)), max(len(cols[3]), *(len(r.n) for r in body))]
    line = lambda a, b, c, d, e: f"{a:<{w[0]}}  {b:>{w[1]}}  {c:>{w[2]}}  {d:>{w[3]}}  {e}".rstrip()
    rule = "-" * (sum(w) + 8 + max(len(cols[4]), *(len(r.note) for r in body)))
    out = [rows[0], rule, line(*cols), rule]
    for r in rows[1:]:
        if isinstance(r, Row):
            out.append(line(r.label, r.median, r.spread, r.n, r.note))
        else:
            out += ["", r]
    out.append(rule)
    return "\n".join(out)


# ---------------------------------------------------------------- main

def main() -> int:
    t0 = time.perf_counter()
    fig = {"schema": SCHEMA, "machine": machine()}
    with tempfile.TemporaryDirectory(prefix="bench-") as tmp_name:
        tmp = Path(tmp_name)
        # A private copy of the library: a concurrent rebuild in build/ deletes older libraries.
        built = _lib.build()
        lib = Path(shutil.copy2(built, tmp / built.name))
        fig["library"] = lib.name
        fig["stamp"] = _lib.manifest()["stamp"]
        harness = compile_c(BENCH / "harness.c", tmp / "harness")
        loop_bin = compile_c(BENCH / "loop.c", tmp / "loop")
        log("prepare(default config)")
        cfg = load_config()
        p = sim.prepare(cfg)
        fig["control_law"] = bench_control(p, harness, lib)
        fig["arithmetic_ops"] = op_counts()
        fig["paper_task"] = bench_task(cfg, p, loop_bin, lib, tmp)
    fig["make"] = bench_make()
    fig["lanes"] = bench_lanes()
    fig["sweep"] = bench_sweep()
    fig["setup"] = bench_setup()
    fig["truths"] = bench_truths()
    fig["plots"] = bench_plots()
    fig["controller"] = bench_controller()
    fig["targets"] = targets(fig)
    fig["machine"]["load_average_end"] = load_average()
    fig["bench_wall_s"] = time.perf_counter() - t0
    Path("bench.json").write_text(json.dumps(fig, indent=2, sort_keys=True) + "\n")
    print(render(table(fig)))
    print(f"bench wall time {fig['bench_wall_s']:.0f} s; figures written to {Path.cwd() / 'bench.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
