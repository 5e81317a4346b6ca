"""Monte Carlo sweeps: `tethered-sim sweep --config SWEEP.toml --runs N --workers K --out DIR`.

A sweep file (TOML) fixes a case and overrides, and draws any config keys from
distributions, run by run::

    case = "a"                  # paper case preset (default "a")
    seed = 1                    # campaign seed (default 0; --seed overrides)
    runs = 100                  # default number of runs (--runs overrides)

    [base]                      # fixed overrides: dotted keys (or nested tables) -> TOML values
    "sim.duration" = 30.0
    "sim.mode" = "sampled"

    [[vary]]                    # one entry per varied key
    key = "vehicle.m_R"
    dist = "uniform"            # uniform (low, high) | normal (mean, std) |
    low = 0.9                   # loguniform (low, high > 0) | choice (values, optional weights)
    high = 1.1

    [[vary]]
    key = "initial.q_error"     # list-valued key: one element per entry, chosen by index
    index = 0
    dist = "normal"
    mean = 0.1
    std = 0.02

    [report]                    # optional
    worst_by = "l_rms"          # metric that ranks the worst runs (a runs.csv column)
    worst_count = 5

Run i gets the seed ``run_seed(campaign_seed, i)`` (numpy SeedSequence with spawn key
i); it seeds both the draws of that run and ``sim.seed`` (the sensor noise).  Each run
is executed exactly as ``tethered-sim run --case C --set ...`` would (base overrides,
then the sampled values, then ``sim.seed``, through ``load_config``), and that command is
recorded for the worst and failed runs, so any run can be reproduced on its own.

Outputs (written atomically into DIR): runs.csv, summary.json, summary.md,
histograms.png, scatter.png.  See README, section "Monte Carlo sweeps".
"""
from __future__ import annotations

import copy
import csv
import io
import math
import os
import shlex
import shutil
import sys
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from .config import ConfigError, _toml_value, load_config
from .results import OUTPUTS, _replace_dir, _sibling, summary_json

__all__ = [
    "DISTRIBUTIONS", "METRIC_COLUMNS", "Campaign", "RunTask", "SweepError", "SweepSpec", "Vary",
    "add_parser", "check_sweep_dir", "execute", "load_sweep", "make_tasks", "parse_sweep",
    "rerun_command", "run_campaign", "run_seed", "summarize", "sweep_throughput", "write_outputs",
]

PROG = "tethered-sim"
DISTRIBUTIONS = {            # dist -> (required parameters, optional parameters)
    "uniform": (("low", "high"), ()),
    "normal": (("mean", "std"), ()),
    "loguniform": (("low", "high"), ()),
    "choice": (("values",), ("weights",)),
}
_TOP_KEYS = ("case", "seed", "runs", "base", "vary", "report")
_VARY_KEYS = ("key", "dist", "index")
METRIC_COLUMNS = tuple(f"{y}_{s}" for y in OUTPUTS for s in ("rms", "max")) + (
    "observer_convergence_time", "min_f_L", "max_f_R", "stopped_at", "wall_time", "loop_time")
TIME_COLUMNS = ("wall_time", "loop_time")                     # machine dependent
SUMMARY_METRICS = tuple(c for c in METRIC_COLUMNS if c != "stopped_at")
_SEED_KEY = "sim.seed"
_DATA_FILES = ("runs.csv", "summary.json", "summary.md")
MAX_LISTED_FAILURES = 20
# Runs go to the workers in groups that run on the lane-batched kernels (tethered_sim.batch):
# a group of at least BATCH_MIN runs (None: half the lanes, below which one-by-one is faster),
# at most GROUP_MAX runs (None: two waves of lanes).
BATCH_MIN: int | None = None
GROUP_MAX: int | None = None


def _batch_min() -> int:
    from .batch import lanes

    return BATCH_MIN if BATCH_MIN is not None else max(2, lanes() // 2)


def _group_max() -> int:
    from .batch import lanes

    return GROUP_MAX if GROUP_MAX is not None else 2 * lanes()


class SweepError(ValueError):
    """Invalid sweep file or arguments; one line naming the file and the key."""

    def __init__(self, message: str):
        super().__init__(" ".join(str(message).split()))


def _oneline(exc) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


# --------------------------------------------------------------------------
# The sweep file.
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class Vary:
    key: str                       # dotted config key
    dist: str
    params: dict                   # distribution parameters
    index: int | None = None       # element of a list-valued key

    @property
    def label(self) -> str:
        """Column name in runs.csv."""
        return self.key if self.index is None else f"{self.key}[{self.index}]"

    def draw(self, rng: np.random.Generator):
        p = self.params
        if self.dist == "uniform":
            return float(rng.uniform(p["low"], p["high"]))
        if self.dist == "normal":
            return float(rng.normal(p["mean"], p["std"]))
        if self.dist == "loguniform":
            return float(math.exp(rng.uniform(math.log(p["low"]), math.log(p["high"]))))
        values = p["values"]
        k = int(rng.choice(len(values), p=p.get("weights"))) if "weights" in p else int(rng.integers(len(values)))
        return copy.deepcopy(values[k])

    def representatives(self) -> list:
        """Values checked against the configuration schema before any run."""
        p = self.params
        if self.dist == "uniform":
            return [0.5 * (p["low"] + p["high"])]
        if self.dist == "normal":
            return [float(p["mean"])]
        if self.dist == "loguniform":
            return [math.sqrt(p["low"] * p["high"])]
        return list(p["values"])


@dataclass(frozen=True)
class SweepSpec:
    case: str = "a"
    base: tuple = ()               # "key=TOMLVALUE" overrides, in order
    varies: tuple = ()             # Vary entries, drawn in this order
    seed: int = 0                  # campaign seed
    runs: int | None = None        # default run count
    worst_by: str = "l_rms"
    worst_count: int = 5
    source: str = "sweep"          # for messages
    lists: dict = field(default_factory=dict)   # key -> resolved base list, for indexed varies


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _flatten(table: dict, prefix: str = "") -> list[tuple[str, object]]:
    out = []
    for k, v in table.items():
        dotted = f"{prefix}{k}"
        if isinstance(v, dict):
            out.extend(_flatten(v, dotted + "."))
        else:
            out.append((dotted, v))
    return out


def _set_item(key: str, value) -> str:
    return f"{key}={_toml_value(value)}"


def _lookup(cfg: dict, key: str):
    node = cfg
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def load_sweep(path) -> SweepSpec:
    """Read and validate a sweep file; problems raise SweepError (one line naming the key)."""
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except OSError as exc:
        raise SweepError(f"sweep file {str(path)!r}: cannot read it: {exc.strerror or exc}") from exc
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SweepError(f"sweep file {str(path)!r}: invalid TOML: {exc}") from exc
    return parse_sweep(data, source=f"sweep file {str(path)!r}")


def _suggest(name: str, allowed) -> str:
    import difflib

    match = difflib.get_close_matches(name, list(allowed), n=1, cutoff=0.6)
    return f" (did you mean {match[0]!r}?)" if match else f" (allowed: {', '.join(allowed)})"


def parse_sweep(data: dict, source: str = "sweep") -> SweepSpec:
    """Validate a parsed sweep table; config keys and values are checked by load_config."""
    def fail(where: str, msg: str):
        raise SweepError(f"{source}: {where}: {msg}")

    if not isinstance(data, dict):
        fail("top level", "expected a table")
    for k in data:
        if k not in _TOP_KEYS:
            fail(k, "unknown key" + _suggest(k, _TOP_KEYS))
    case = data.get("case", "a")
    if not isinstance(case, str):
        fail("case", f"expected a string such as \"a\", got {case!r}")
    seed = data.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        fail("seed", f"expected an integer >= 0, got {seed!r}")
    runs = data.get("runs")
    if runs is not None and (not isinstance(runs, int) or isinstance(runs, bool) or runs < 1):
        fail("runs", f"expected an integer >= 1, got {runs!r}")

    base_table = data.get("base", {})
    if not isinstance(base_table, dict):
        fail("base", "expected a table of dotted keys, e.g. [base] \"sim.duration\" = 20.0")
    base_items = _flatten(base_table)
    for key, _ in base_items:
        if key == _SEED_KEY:
            fail(f"base.{key}", "sim.seed is set per run from the campaign seed; use `seed` or --seed")
    base = tuple(_set_item(k, v) for k, v in base_items)
    try:
        base_cfg = load_config(None, base, case)
    except ConfigError as exc:
        fail("[base]" if not str(exc).startswith("case ") else "case", _oneline(exc))

    raw = data.get("vary", [])
    if isinstance(raw, dict):
        raw = [raw]
    if not isinstance(raw, list) or not all(isinstance(v, dict) for v in raw):
        fail("vary", "expected [[vary]] tables, e.g. [[vary]] key = \"vehicle.m_R\"")
    varies, seen, lists = [], {}, {}
    for n, entry in enumerate(raw, 1):
        key = entry.get("key")
        where = f"[[vary]] #{n}" + (f" ({key})" if isinstance(key, str) else "")
        if not isinstance(key, str) or not key:
            fail(where, "missing `key`, the dotted config key to vary, e.g. key = \"vehicle.m_R\"")
        if key == _SEED_KEY:
            fail(where, "sim.seed is set per run from the campaign seed; it cannot be varied")
        dist = entry.get("dist")
        if dist not in DISTRIBUTIONS:
            fail(where, f"dist = {dist!r}: expected one of {', '.join(DISTRIBUTIONS)}")
        required, optional = DISTRIBUTIONS[dist]
        for k in entry:
            if k not in _VARY_KEYS + required + optional:
                fail(where, f"unknown key {k!r} for dist = {dist!r}"
                     + _suggest(k, _VARY_KEYS + required + optional))
        for k in required:
            if k not in entry:
                fail(where, f"dist = {dist!r} needs {' and '.join(required)}; {k!r} is missing")
        params = {k: entry[k] for k in required + optional if k in entry}
        _check_params(dist, params, lambda msg: fail(where, msg))
        index = entry.get("index")
        if index is not None and (not isinstance(index, int) or isinstance(index, bool) or index < 0):
            fail(where, f"index: expected an integer >= 0, got {index!r}")

        # the key and the values against the configuration schema (load_config's own checks)
        current = _lookup(base_cfg, key)
        if current is None:                    # unknown key: load_config's message, with its hint
            _config_check(base, key, Vary(key, dist, params).representatives()[0], case,
                          lambda msg: fail(where, msg))
            fail(where, f"{key}: unknown key")
        if isinstance(current, dict):
            fail(where, f"{key} is a table; vary one of its keys")
        if index is not None:
            if not isinstance(current, list):
                fail(where, f"index = {index} given, but {key} is not a list (it is {current!r})")
            if index >= len(current):
                fail(where, f"index = {index} out of range: {key} has {len(current)} entries")
            if dist == "choice" and not all(_is_number(v) for v in params["values"]):
                fail(where, "values: every entry must be a number for an element of a list")
            lists[key] = list(current)
        elif isinstance(current, list) and dist != "choice":
            fail(where, f"{key} is a list of {len(current)}: vary one element with index = 0..{len(current) - 1}")
        for other_index, other_n in seen.get(key, []):
            if index is None or other_index is None or other_index == index:
                fail(where, f"{key} is already varied by [[vary]] #{other_n}")
        seen.setdefault(key, []).append((index, n))
        vary = Vary(key, dist, params, index)
        for value in vary.representatives()[:20]:
            if index is not None:
                lst = list(current)
                lst[index] = value
                value = lst
            _config_check(base, key, value, case, lambda msg: fail(where, msg))
        varies.append(vary)

    report = data.get("report", {})
    if not isinstance(report, dict):
        fail("report", "expected a table")
    for k in report:
        if k not in ("worst_by", "worst_count"):
            fail(f"report.{k}", "unknown key" + _suggest(k, ("worst_by", "worst_count")))
    worst_by = report.get("worst_by", "l_rms")
    if worst_by not in SUMMARY_METRICS:
        fail("report.worst_by", f"{worst_by!r} is not a metric; choose one of {', '.join(SUMMARY_METRICS)}")
    worst_count = report.get("worst_count", 5)
    if not isinstance(worst_count, int) or isinstance(worst_count, bool) or worst_count < 0:
        fail("report.worst_count", f"expected an integer >= 0, got {worst_count!r}")
    return SweepSpec(case=case, base=base, varies=tuple(varies), seed=seed, runs=runs,
                     worst_by=worst_by, worst_count=worst_count, source=source, lists=lists)


def _check_params(dist: str, p: dict, fail: Callable[[str], None]) -> None:
    if dist in ("uniform", "loguniform", "normal"):
        for k, v in p.items():
            if not _is_number(v) or not math.isfinite(v):
                fail(f"{k}: expected a finite number, got {v!r}")
    if dist in ("uniform", "loguniform") and not p["low"] < p["high"]:
        fail(f"need low < high, got low = {p['low']!r}, high = {p['high']!r}")
    if dist == "loguniform" and not p["low"] > 0:
        fail(f"loguniform needs low > 0, got {p['low']!r}")
    if dist == "normal" and not p["std"] >= 0:
        fail(f"std: must be >= 0, got {p['std']!r}")
    if dist == "choice":
        values = p["values"]
        if not isinstance(values, list) or not values:
            fail(f"values: expected a non-empty list, got {values!r}")
        if any(isinstance(v, dict) for v in values):
            fail("values: entries must be numbers, strings, booleans or lists, not tables")
        if "weights" in p:
            w = p["weights"]
            if (not isinstance(w, list) or len(w) != len(values) or not all(_is_number(x) for x in w)
                    or not all(math.isfinite(x) and x >= 0 for x in w) or not sum(w) > 0):
                fail(f"weights: expected {len(values)} numbers >= 0 with a positive sum, got {w!r}")
            total = float(sum(w))
            p["weights"] = [float(x) / total for x in w]


def _config_check(base: tuple, key: str, value, case: str, fail: Callable[[str], None]) -> None:
    try:
        load_config(None, base + (_set_item(key, value),), case)
    except ConfigError as exc:
        fail(_oneline(exc))


# --------------------------------------------------------------------------
# Runs.
# --------------------------------------------------------------------------

def run_seed(campaign_seed: int, index: int) -> int:
    """Seed of run `index`: SeedSequence(campaign_seed, spawn_key=(index,)), 63 bits."""
    words = np.random.SeedSequence(int(campaign_seed), spawn_key=(int(index),)).generate_state(2, np.uint32)
    return int((int(words[0]) << 32 | int(words[1])) >> 1)


@dataclass(frozen=True)
class RunTask:
    index: int
    seed: int
    case: str
    sets: tuple                    # the --set items of the run, in order
    values: tuple                  # (label, sampled value) pairs


def make_task(spec: SweepSpec, index: int, campaign_seed: int | None = None) -> RunTask:
    """Draw run `index` of the campaign (independent of the number of runs)."""
    seed = run_seed(spec.seed if campaign_seed is None else campaign_seed, index)
    rng = np.random.default_rng(seed)
    values, sets, lists = [], [], {k: list(v) for k, v in spec.lists.items()}
    for vary in spec.varies:
        value = vary.draw(rng)
        values.append((vary.label, value))
        if vary.index is None:
            sets.append(_set_item(vary.key, value))
        else:
            lists[vary.key][vary.index] = value
    touched = [v.key for v in spec.varies if v.index is not None]
    sets += [_set_item(k, lists[k]) for k in dict.fromkeys(touched)]
    return RunTask(index, seed, spec.case, tuple(spec.base) + tuple(sets) + (_set_item(_SEED_KEY, seed),),
                   tuple(values))


def make_tasks(spec: SweepSpec, runs: int, campaign_seed: int | None = None) -> list[RunTask]:
    return [make_task(spec, i, campaign_seed) for i in range(runs)]


def rerun_command(task: RunTask, out: str | None = None) -> str:
    """The `tethered-sim run` command that reproduces one run exactly."""
    out = out or f"sweep-run-{task.index:05d}"
    return " ".join([PROG, "run", "--case", shlex.quote(task.case)]
                    + [f"--set {shlex.quote(s)}" for s in task.sets] + ["--out", shlex.quote(out)])


def _simulate(cfg: dict):
    """One simulation (looked up at call time, so tests can substitute it)."""
    from .sim import run_simulation

    return run_simulation(cfg)


def _empty_row(task: RunTask) -> dict:
    row = {"index": task.index, "seed": task.seed}
    row.update(dict(task.values))
    row["status"] = None
    row.update({c: None for c in METRIC_COLUMNS})
    return row


def execute(task: RunTask) -> dict:
    """Run one task; never raises for a failed run: the status says what happened."""
    row = _empty_row(task)
    try:
        cfg = load_config(None, task.sets, task.case)
    except ValueError as exc:
        row["status"] = f"invalid: {_oneline(exc)}"
        return row
    return _fill_row(row, _outcome(cfg))


def _outcome(cfg: dict):
    """The SimResult of one run, or the exception that stopped it (a failed run never raises)."""
    try:
        return _simulate(cfg)
    except Exception as exc:
        return exc


@dataclass(frozen=True)
class RunGroup:
    """Runs sent to one worker at once, so they can share the lane-batched kernels."""

    tasks: tuple

    @property
    def index(self) -> int:
        return self.tasks[0].index


def execute_group(group: RunGroup) -> list[dict]:
    """Run a group of tasks: lane-batched (tethered_sim.batch) when there are at least BATCH_MIN
    runs, else one by one; rows in task order, identical either way."""
    rows, cfgs, pending = [], [], []
    for task in group.tasks:
        row = _empty_row(task)
        rows.append(row)
        try:
            cfgs.append(load_config(None, task.sets, task.case))
            pending.append(row)
        except ValueError as exc:
            row["status"] = f"invalid: {_oneline(exc)}"
    if len(cfgs) >= _batch_min():
        for pos, result in _simulate_batch(cfgs):
            _fill_row(pending[pos], result)
    else:
        for cfg, row in zip(cfgs, pending):
            _fill_row(row, _outcome(cfg))
    return rows


def _simulate_batch(cfgs: list):
    """(position, SimResult or exception) per config (looked up at call time, so tests can substitute it)."""
    from .batch import run_batch

    return run_batch(cfgs)


def _fill_row(row: dict, result) -> dict:
    """The row of a run from its SimResult, or from the exception that rejected it."""
    if isinstance(result, ConfigError):
        row["status"] = f"invalid: {_oneline(result)}"
        return row
    if isinstance(result, ValueError):        # InputError, SingularityError: rejected before the loop
        row["status"] = f"infeasible: {_oneline(result)}"
        return row
    if isinstance(result, Exception):         # a bug, but one run must not lose the campaign
        row["status"] = f"error: {type(result).__name__}: {_oneline(result)}"
        return row
    m = result.metrics or {}
    errors = m.get("errors") or {}
    for y in OUTPUTS:
        e = errors.get(y) or {}
        row[f"{y}_rms"], row[f"{y}_max"] = e.get("rms"), e.get("max_abs")
    row["observer_convergence_time"] = m.get("observer_convergence_time")
    row["min_f_L"], row["max_f_R"] = m.get("min_f_L"), m.get("max_f_R")
    row["stopped_at"] = result.stopped_at
    row["wall_time"], row["loop_time"] = result.wall_time, m.get("loop_time")
    row["status"] = "ok" if result.status == "ok" else f"stopped: {result.status}"
    return row


def make_groups(tasks: list[RunTask], workers: int) -> list:
    """Tasks in groups of up to GROUP_MAX, at least two per worker; single tasks when groups would be
    smaller than BATCH_MIN."""
    per = max(1, min(_group_max(), -(-len(tasks) // max(1, 2 * workers))))
    if per < _batch_min():
        return list(tasks)
    return [RunGroup(tuple(tasks[i:i + per])) for i in range(0, len(tasks), per)]


def _execute_any(item) -> object:
    return execute_group(item) if isinstance(item, RunGroup) else execute(item)


def _died_row(task: RunTask, died) -> dict:
    row = _empty_row(task)
    row["status"] = f"crashed: {died}"
    return row


def status_category(status: str | None) -> str:
    return "missing" if not status else status.split(":", 1)[0]


@dataclass
class Campaign:
    spec: SweepSpec
    seed: int
    runs: int                          # requested
    engine: str
    workers: int
    tasks: dict                        # index -> RunTask
    rows: list                         # finished rows, sorted by index
    interrupted: bool
    wall_time: float
    deaths: list                       # (run indices, detail) of every worker death (a group: all its runs)
    columns: list

    @property
    def finished(self) -> int:
        return len(self.rows)


def run_campaign(spec: SweepSpec, runs: int, workers: int = 1, seed: int | None = None,
                 engine: str = "local", scheduler: str | None = None,
                 on_row: Callable[[dict], None] | None = None, start_method: str | None = None) -> Campaign:
    """Run `runs` runs on `engine`; Ctrl-C (KeyboardInterrupt) keeps the finished ones."""
    from .engines import WorkerDied, make_engine

    if int(runs) < 1:
        raise SweepError(f"--runs: must be >= 1, got {runs!r}")
    campaign_seed = spec.seed if seed is None else int(seed)
    if campaign_seed < 0:
        raise SweepError(f"--seed: must be >= 0, got {seed!r}")
    tasks = make_tasks(spec, int(runs), campaign_seed)
    rows: dict[int, dict] = {}
    interrupted = False
    eng = make_engine(engine, workers, scheduler, start_method)
    t0 = time.perf_counter()

    def done(row):
        rows[row["index"]] = row
        if on_row is not None:
            on_row(row)

    try:
        with eng:
            lost = []                           # groups whose worker died twice: rerun one by one
            for item, outcome in eng.run(_execute_any, make_groups(tasks, workers)):
                if isinstance(outcome, WorkerDied):
                    if isinstance(item, RunGroup):
                        lost += item.tasks
                    else:
                        done(_died_row(item, outcome))
                    continue
                for row in (outcome if isinstance(item, RunGroup) else [outcome]):
                    done(row)
            for task, outcome in (eng.run(execute, lost) if lost else ()):
                done(_died_row(task, outcome) if isinstance(outcome, WorkerDied) else outcome)
    except KeyboardInterrupt:
        interrupted = True
    wall = time.perf_counter() - t0
    columns = ["index", "seed", *[v.label for v in spec.varies], "status", *METRIC_COLUMNS]
    deaths = [(tuple(t.index for t in item.tasks) if isinstance(item, RunGroup) else (item.index,), d)
              for item, d in eng.deaths]
    return Campaign(spec, campaign_seed, int(runs), engine, int(workers), {t.index: t for t in tasks},
                    [rows[i] for i in sorted(rows)], interrupted, wall, deaths, columns)


# --------------------------------------------------------------------------
# Summary.
# --------------------------------------------------------------------------

def _finite(v) -> bool:
    return _is_number(v) and math.isfinite(v)


def _json_safe(v):
    """Non-finite numbers (JSON cannot hold them) as None."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, list):
        return [_json_safe(x) for x in v]
    return v


def _entry(c: Campaign, row: dict, metric: str | None = None) -> dict:
    e = {"index": row["index"], "seed": row["seed"], "status": row["status"],
         "values": {k: _json_safe(row[k]) for k in (v.label for v in c.spec.varies)},
         "command": rerun_command(c.tasks[row["index"]])}
    if metric is not None:
        e[metric] = _json_safe(row.get(metric))
    return e


def summarize(c: Campaign) -> dict:
    """Success rate, percentiles (5/50/95) of each metric over the ok runs, worst and failed runs."""
    ok = [r for r in c.rows if r["status"] == "ok"]
    failed = [r for r in c.rows if r["status"] != "ok"]
    counts: dict[str, int] = {}
    for r in c.rows:
        cat = status_category(r["status"])
        counts[cat] = counts.get(cat, 0) + 1
    pct = {}
    for m in SUMMARY_METRICS:
        vals = np.array([r[m] for r in ok if _finite(r.get(m))], dtype=float)
        if vals.size:
            p5, p50, p95 = (float(x) for x in np.percentile(vals, [5, 50, 95]))
            pct[m] = {"p5": p5, "p50": p50, "p95": p95, "n": int(vals.size)}
        else:
            pct[m] = {"p5": None, "p50": None, "p95": None, "n": 0}
    by = c.spec.worst_by
    ranked = sorted((r for r in ok if _finite(r.get(by))), key=lambda r: (-r[by], r["index"]))
    return {
        "case": c.spec.case,
        "campaign_seed": c.seed,
        "engine": c.engine,
        "workers": c.workers,
        "runs_requested": c.runs,
        "runs_finished": c.finished,
        "interrupted": c.interrupted,
        "complete": c.finished == c.runs,
        "ok": len(ok),
        "failed": len(failed),
        "success_rate": (len(ok) / c.finished) if c.finished else None,
        "status_counts": counts,
        "percentiles": pct,
        "worst_by": by,
        "worst": [_entry(c, r, by) for r in ranked[: c.spec.worst_count]],
        "failures": [_entry(c, r) for r in failed[:MAX_LISTED_FAILURES]],
        "worker_deaths": [{"runs": list(ix), "seeds": [c.tasks[i].seed for i in ix], "detail": d}
                          for ix, d in c.deaths],
        "wall_time": c.wall_time,
        "runs_per_second": (c.finished / c.wall_time) if c.wall_time > 0 else None,
        "base": list(c.spec.base),
        "vary": [{"key": v.key, "index": v.index, "dist": v.dist, **v.params} for v in c.spec.varies],
    }


def _fmt(v, spec: str = ".4g") -> str:
    return "n/a" if v is None else format(v, spec)


def summary_markdown(s: dict) -> str:
    lines = [f"# Monte Carlo sweep, case {s['case']}", ""]
    state = (f"**interrupted**: {s['runs_finished']} of {s['runs_requested']} runs finished"
             if not s["complete"] else f"{s['runs_finished']} of {s['runs_requested']} runs finished")
    lines += [f"{state}; campaign seed {s['campaign_seed']}, engine {s['engine']}, {s['workers']} worker(s), "
              f"{s['wall_time']:.1f} s wall time ({_fmt(s['runs_per_second'], '.3g')} runs/s).", ""]
    rate = "n/a" if s["success_rate"] is None else f"{100 * s['success_rate']:.1f} %"
    lines += [f"Success rate: **{rate}** ({s['ok']} ok, {s['failed']} failed).", ""]
    if s["status_counts"]:
        lines += ["| status | runs |", "|---|---:|"]
        lines += [f"| {k} | {v} |" for k, v in sorted(s["status_counts"].items())]
        lines.append("")
    if s["vary"]:
        lines += ["Varied:", ""]
        for v in s["vary"]:
            label = v["key"] + (f"[{v['index']}]" if v["index"] is not None else "")
            params = ", ".join(f"{k} = {v[k]}" for k in v if k not in ("key", "index", "dist"))
            lines.append(f"* `{label}`: {v['dist']} ({params})")
        lines.append("")
    if s["base"]:
        lines += ["Fixed: " + ", ".join(f"`{b}`" for b in s["base"]), ""]
    lines += ["## Metrics over the ok runs", "", "| metric | p5 | p50 | p95 | n |", "|---|---:|---:|---:|---:|"]
    for m, p in s["percentiles"].items():
        lines.append(f"| {m} | {_fmt(p['p5'])} | {_fmt(p['p50'])} | {_fmt(p['p95'])} | {p['n']} |")
    lines.append("")
    if s["worst"]:
        lines += [f"## Worst runs by {s['worst_by']}", ""]
        for w in s["worst"]:
            lines += [f"* run {w['index']} (seed {w['seed']}): {s['worst_by']} = {_fmt(w[s['worst_by']])}", "",
                      "  ```sh", f"  {w['command']}", "  ```", ""]
    if s["failures"]:
        lines += [f"## Failed runs (first {MAX_LISTED_FAILURES})" if s["failed"] > MAX_LISTED_FAILURES
                  else "## Failed runs", ""]
        for w in s["failures"]:
            lines += [f"* run {w['index']} (seed {w['seed']}): {w['status']}", "",
                      "  ```sh", f"  {w['command']}", "  ```", ""]
    if s["worker_deaths"]:
        lines += ["## Worker deaths", ""]
        lines += [f"* run{'s' if len(d['runs']) > 1 else ''} {', '.join(map(str, d['runs']))} "
                  f"(seed{'s' if len(d['runs']) > 1 else ''} {', '.join(map(str, d['seeds']))}"
                  f"{', one batch' if len(d['runs']) > 1 else ''}): {d['detail']}" for d in s["worker_deaths"]]
        lines.append("")
    return "\n".join(lines)


# --------------------------------------------------------------------------
# Output directory.
# --------------------------------------------------------------------------

def check_sweep_dir(out_dir) -> None:
    """Refuse a file, or a non-empty directory holding anything but a previous sweep's outputs."""
    from .results import OutDirError

    out = Path(out_dir)
    if not out.exists():
        return
    if not out.is_dir():
        raise OutDirError(f"output directory {str(out)!r} exists and is not a directory")
    foreign = sorted(p.name for p in out.iterdir()
                     if not (p.is_file() and (p.name in _DATA_FILES or p.suffix == ".png")))
    if foreign:
        raise OutDirError(f"output directory {str(out)!r} holds {foreign[0]!r}, so it is not a previous "
                          f"tethered-sim sweep; refusing to replace it (choose another --out)")


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, str):
        return v
    return _toml_value(v)            # floats as repr (exact round trip), lists as TOML arrays


def runs_csv(c: Campaign) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(c.columns)
    for r in c.rows:
        w.writerow([_cell(r.get(k)) for k in c.columns])
    return buf.getvalue()


def write_outputs(out_dir, c: Campaign, plots: bool = True) -> Path:
    """runs.csv, summary.json, summary.md and the plots into out_dir, atomically (as results.py does)."""
    out = Path(out_dir)
    s = summarize(c)
    text = summary_json(s)
    check_sweep_dir(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = _sibling(out, "tmp")
    tmp.mkdir()
    try:
        (tmp / "runs.csv").write_text(runs_csv(c), encoding="utf-8")
        (tmp / "summary.json").write_text(text, encoding="utf-8")
        (tmp / "summary.md").write_text(summary_markdown(s), encoding="utf-8")
        if plots:
            make_plots(c, tmp)
        _replace_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def make_plots(c: Campaign, out: Path) -> None:
    """histograms.png (each metric over the ok runs), scatter.png (RMS errors vs each varied value)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    ok = [r for r in c.rows if r["status"] == "ok"]
    metrics = [m for m in SUMMARY_METRICS if m != "loop_time" and not m.endswith("_max")]
    ncol = 3
    nrow = -(-len(metrics) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4 * ncol, 2.8 * nrow), squeeze=False)
    for ax, m in zip(axes.flat, metrics):
        vals = np.array([r[m] for r in ok if _finite(r.get(m))], dtype=float)
        if vals.size:
            ax.hist(vals, bins=min(50, max(5, int(np.sqrt(vals.size)) * 2)), color="tab:blue", alpha=0.8)
        else:
            ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
        ax.set_title(m, fontsize=9)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(metrics):]:
        ax.set_visible(False)
    fig.suptitle(f"{len(ok)} ok runs of {c.finished} finished ({c.runs} requested)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "histograms.png", dpi=90)
    plt.close(fig)

    labels = [v.label for v in c.spec.varies][:12]
    if not labels:
        return
    outputs = [f"{y}_rms" for y in OUTPUTS]
    fig, axes = plt.subplots(len(labels), len(outputs), figsize=(3.2 * len(outputs), 2.4 * len(labels)),
                             squeeze=False)
    for i, label in enumerate(labels):
        raw = [r[label] for r in c.rows]
        numeric = all(_is_number(v) for v in raw)
        cats = None if numeric else list(dict.fromkeys(_cell(v) for v in raw))
        pos = (lambda v: float(v)) if numeric else (lambda v: float(cats.index(_cell(v))))
        bad = [pos(r[label]) for r in c.rows if r["status"] != "ok"]
        for j, m in enumerate(outputs):
            ax = axes[i, j]
            pts = [(pos(r[label]), r[m]) for r in ok if _finite(r.get(m))]
            if pts:
                x, y = zip(*pts)
                ax.scatter(x, y, s=6, alpha=0.6)
            if bad:                                  # failed runs: red ticks at the bottom
                ax.plot(bad, [0.0] * len(bad), "|", color="red", ms=10, transform=ax.get_xaxis_transform())
            if cats is not None:
                ax.set_xticks(range(len(cats)))
                ax.set_xticklabels(cats, fontsize=6, rotation=20)
            else:
                ax.xaxis.set_major_locator(MaxNLocator(4))
                ax.ticklabel_format(axis="x", useOffset=False)
            ax.tick_params(labelsize=6)
            ax.set_xlabel(label, fontsize=7)
            ax.set_ylabel(m, fontsize=7)
    fig.suptitle("RMS tracking error after the settling time vs each varied value (red ticks: failed runs)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "scatter.png", dpi=80)
    plt.close(fig)


# --------------------------------------------------------------------------
# Throughput (bench/bench.py imports this).
# --------------------------------------------------------------------------

def sweep_throughput(runs: int, workers: int, sets=(), engine: str = "local") -> float:
    """Measured runs per second of a campaign of `runs` identical runs (config: defaults + `sets`).

    Wall time from starting the workers to the last result, local engine by default;
    raises RuntimeError if any run is not ok (a throughput of failing runs means nothing).
    """
    spec = SweepSpec(base=tuple(sets))
    load_config(None, spec.base, spec.case)          # bad sets fail here, with the key
    c = run_campaign(spec, runs, workers, seed=0, engine=engine)
    bad = [r for r in c.rows if r["status"] != "ok"]
    if bad or c.finished != runs:
        raise RuntimeError(f"sweep_throughput: {len(bad)} of {c.finished} runs not ok"
                           + (f", e.g. {bad[0]['status']}" if bad else ""))
    return c.finished / c.wall_time


# --------------------------------------------------------------------------
# Command line.
# --------------------------------------------------------------------------

def add_parser(sub) -> None:
    """The `sweep` subcommand (registered in cli.SUBCOMMANDS)."""
    from .engines import ENGINES

    p = sub.add_parser(
        "sweep", help="Monte Carlo over distributions of config keys: runs.csv, summary, plots",
        description="Run a Monte Carlo campaign described by a sweep file (see README, 'Monte Carlo sweeps'): "
                    "runs.csv, summary.json, summary.md and PNG plots in --out. Exit status: 0 campaign "
                    "finished (failed runs are rows), 1 interrupted (partial results written) or results "
                    "not written, 2 bad input.")
    p.add_argument("--config", metavar="SWEEP.toml", required=True, help="sweep file (TOML)")
    p.add_argument("--runs", type=int, metavar="N", help="number of runs (default: `runs` of the file, else 100)")
    p.add_argument("--workers", type=int, metavar="K",
                   help=f"worker processes (default: the CPU count, {os.cpu_count()})")
    p.add_argument("--out", default="sweep", metavar="DIR", help="output directory (default: sweep)")
    p.add_argument("--engine", choices=ENGINES, default=None,
                   help="local processes (default) or dask (a loopback LocalCluster, or --scheduler)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="existing Dask scheduler (implies --engine dask)")
    p.add_argument("--seed", type=int, metavar="S", help="campaign seed (default: `seed` of the file, else 0)")
    p.add_argument("--no-plots", action="store_true", help="do not draw the PNG plots")
    p.set_defaults(func=_cmd_sweep)


def _fail(msg) -> int:
    print(f"{PROG}: error: {_oneline(msg)}", file=sys.stderr)
    return 2


def _progress(total: int):
    """(on_row, close): a tqdm bar with runs done, failures and ETA on a terminal; quiet otherwise."""
    if not sys.stderr.isatty():
        return None, lambda: None
    from tqdm import tqdm

    tqdm.monitor_interval = 0                 # no monitor thread (worker processes are forked)
    bar = tqdm(total=total, desc="sweep", unit="run", file=sys.stderr, dynamic_ncols=True)
    failures = [0]
    bar.set_postfix(failed=0, refresh=False)

    def on_row(row: dict) -> None:
        if row["status"] != "ok":
            failures[0] += 1
            bar.set_postfix(failed=failures[0], refresh=False)
        bar.update(1)

    return on_row, bar.close


def _cmd_sweep(args) -> int:
    from .results import OutDirError

    try:
        spec = load_sweep(args.config)
        runs = args.runs if args.runs is not None else (spec.runs or 100)
        if runs < 1:
            raise SweepError(f"--runs: must be >= 1, got {runs}")
        workers = args.workers if args.workers is not None else (os.cpu_count() or 1)
        if workers < 1:
            raise SweepError(f"--workers: must be >= 1, got {workers}")
        if args.seed is not None and args.seed < 0:
            raise SweepError(f"--seed: must be >= 0, got {args.seed}")
        engine = args.engine or ("dask" if args.scheduler else "local")
        if args.scheduler is not None:
            if engine != "dask":
                raise SweepError("--scheduler needs --engine dask")
            if not args.scheduler.startswith("tcp://") or ":" not in args.scheduler[6:]:
                raise SweepError(f"--scheduler {args.scheduler!r}: expected tcp://HOST:PORT")
        check_sweep_dir(args.out)
    except (SweepError, OutDirError) as exc:
        return _fail(exc)

    on_row, close = _progress(runs)
    try:
        c = run_campaign(spec, runs, workers, args.seed, engine, args.scheduler, on_row=on_row)
    except ValueError as exc:                 # engine set-up (e.g. cannot reach the scheduler)
        return _fail(exc)
    finally:
        close()
    try:
        write_outputs(args.out, c, plots=not args.no_plots)
    except OSError as exc:
        print(f"{PROG}: error: cannot write results to {args.out!r}: {exc}", file=sys.stderr)
        return 1
    s = summarize(c)
    rate = "n/a" if s["success_rate"] is None else f"{100 * s['success_rate']:.1f} %"
    print(f"{c.finished} of {c.runs} runs finished in {c.wall_time:.1f} s "
          f"({_fmt(s['runs_per_second'], '.3g')} runs/s, engine {c.engine}, {c.workers} worker(s))")
    print(f"success rate {rate}: {s['ok']} ok, {s['failed']} failed"
          + (f" ({', '.join(f'{k} {v}' for k, v in sorted(s['status_counts'].items()) if k != 'ok')})"
             if s["failed"] else ""))
    if s["worst"]:
        w = s["worst"][0]
        print(f"worst by {s['worst_by']}: run {w['index']} (seed {w['seed']}), re-run with:\n  {w['command']}")
    print(f"results written to {args.out}")
    if c.interrupted:
        print(f"{PROG}: interrupted: {c.finished} of {c.runs} runs finished; partial results written",
              file=sys.stderr)
        return 1
    return 0
