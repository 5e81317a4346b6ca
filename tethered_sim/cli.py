"""Command line interface `tethered-sim` (subcommands: run, config).

Exit status: 0 run ok; 1 run stopped early (results still written) or results
could not be written; 2 bad input (configuration, arguments): one line on
stderr and nothing written.
"""

from __future__ import annotations

import argparse
import json
import sys

from tethered_sim.config import CASE_DESCRIPTIONS, CASES, ENUMS, default_config_text, load_config, to_toml
from tethered_sim.export import add_parser as _add_export
from tethered_sim import report
from tethered_sim.results import check_out_dir, write_results
from tethered_sim.sweep import add_parser as _add_sweep

PROG = "tethered-sim"

# `run` flag (argparse dest) -> config key; applied as --set after --config and --set.
RUN_FLAGS = {
    "feedback": "sim.feedback",
    "mode": "sim.mode",
    "duration": "sim.duration",
    "dt": "sim.dt",
    "seed": "sim.seed",
    "log_every": "sim.log_every",
    "on_slack": "sim.on_slack",
}


def _fail(exc_or_msg) -> int:
    """Report bad input as one line on stderr; exit status 2."""
    print(f"{PROG}: error: {' '.join(str(exc_or_msg).split())}", file=sys.stderr)
    return 2


def _as_set(key: str, value) -> str:
    """A flag value as a --set item (strings quoted as TOML basic strings)."""
    text = json.dumps(value) if isinstance(value, str) else repr(value)
    return f"{key}={text}"


def _add_config_inputs(p: argparse.ArgumentParser, case_default) -> None:
    p.add_argument("--case", choices=sorted(CASES), default=case_default,
                   help="paper Sec. V case preset: " + "; ".join(f"{k}: {v}" for k, v in CASE_DESCRIPTIONS.items()).replace("%", "%%"))
    p.add_argument("--config", metavar="FILE", help="TOML file overriding the defaults and the case preset")
    p.add_argument("--set", metavar="KEY=VALUE", action="append", default=None,
                   help="override one dotted key, VALUE as TOML (e.g. --set sim.dt=0.002); repeatable")


# --------------------------------------------------------------------------
# run
# --------------------------------------------------------------------------

def _add_run(sub) -> None:
    p = sub.add_parser("run", help="simulate one case and write log, summary and plots",
                       description="Simulate one case and write log.csv, summary.json and PNG plots to --out.")
    _add_config_inputs(p, "a")
    p.add_argument("--feedback", choices=ENUMS["sim.feedback"], help="close the loop on the observer or the true state")
    p.add_argument("--mode", choices=ENUMS["sim.mode"], help="continuous or sampled (zero-order hold) control")
    p.add_argument("--duration", type=float, metavar="S", help="simulated time [s]")
    p.add_argument("--dt", type=float, metavar="S", help="integration step [s]")
    p.add_argument("--seed", type=int, metavar="N", help="seed of the measurement noise")
    p.add_argument("--log-every", type=int, metavar="N", help="log one row every N steps (0 = auto, ~100 Hz)")
    p.add_argument("--on-slack", choices=ENUMS["sim.on_slack"], help="stop or continue when the tension goes negative")
    p.add_argument("--out", default="results", metavar="DIR", help="output directory (default: results)")
    p.add_argument("--no-plots", action="store_true", help="do not draw the PNG plots")
    p.set_defaults(func=_cmd_run)


def _progress_bar():
    """A (callback, close) pair: a tqdm bar when stderr is a terminal, else (None, no-op)."""
    if not sys.stderr.isatty():
        return None, lambda: None
    from tqdm import tqdm

    bar = tqdm(total=1.0, desc="simulating", file=sys.stderr,
               bar_format="{desc}: {percentage:3.0f}%|{bar}| [{elapsed}<{remaining}]")

    def progress(fraction_done: float) -> None:
        target = min(max(float(fraction_done), 0.0), 1.0)
        if target > bar.n:
            bar.update(target - bar.n)

    return progress, bar.close


def _fmt(value, spec: str = ".3g") -> str:
    return "n/a" if value is None else format(value, spec)


def _print_summary(case: str, cfg: dict, result, out: str) -> None:
    m = result.metrics or {}
    sim = cfg["sim"]
    print(f"status: {result.status}")
    print(f"case {case} ({CASE_DESCRIPTIONS[case]}), feedback {sim['feedback']}, {sim['mode']}, "
          f"{sim['duration']:g} s simulated in {result.wall_time:.1f} s wall time")
    errors = m.get("errors") or {}
    if errors:
        units = {"l": "m", "phi": "rad", "delta": "rad", "f_L": "N", "psi": "rad"}
        print(f"tracking error after t = {_fmt(m.get('settle_time'), 'g')} s:      RMS        max")
        for name, e in errors.items():
            print(f"  {name:<6}[{units.get(name, '')}]".ljust(27)
                  + f"{_fmt(e.get('rms'), '10.3e')} {_fmt(e.get('max_abs'), '10.3e')}")
    if "observer_convergence_time" in m:
        tc = m["observer_convergence_time"]
        tol = m.get("observer_tolerance")
        tol_text = f" (errors below {tol:.0%} of initial)" if tol is not None else ""
        print(f"observer converged at t = {tc:.3f} s{tol_text}" if tc is not None
              else f"observer did not converge{tol_text}")
    if "min_f_L" in m or "max_f_R" in m:
        print(f"min tension f_L = {_fmt(m.get('min_f_L'))} N, max thrust f_R = {_fmt(m.get('max_f_R'))} N")
    print(f"results written to {out}")


def _cmd_run(args) -> int:
    sets = list(args.set or [])
    sets += [_as_set(key, getattr(args, dest)) for dest, key in RUN_FLAGS.items() if getattr(args, dest) is not None]
    try:
        cfg = load_config(args.config, sets, args.case)
        check_out_dir(args.out)
    except ValueError as exc:
        return _fail(exc)

    from tethered_sim.sim import run_simulation  # looked up at call time (tests substitute it)

    progress, close = _progress_bar()
    try:
        result = run_simulation(cfg, case=args.case, progress=progress)
    except ValueError as exc:  # ConfigError / InputError: rejected before the loop starts
        return _fail(exc)
    finally:
        close()

    summary = {"case": args.case, "status": result.status, "params": result.params,
               "config": cfg, "metrics": result.metrics}
    try:
        write_results(args.out, result.log, summary, plots=not args.no_plots)
    except OSError as exc:
        print(f"{PROG}: error: cannot write results to {args.out!r}: {exc}", file=sys.stderr)
        return 1
    _print_summary(args.case, cfg, result, args.out)
    if result.status != "ok":
        print(f"{PROG}: run stopped early: {result.status}", file=sys.stderr)
        return 1
    return 0


# --------------------------------------------------------------------------
# config
# --------------------------------------------------------------------------

def _add_config(sub) -> None:
    p = sub.add_parser("config", help="print the default configuration (TOML), or a resolved one",
                       description="Print the full commented default configuration; with --case, --config "
                                   "or --set print the resolved configuration instead.")
    _add_config_inputs(p, None)
    p.set_defaults(func=_cmd_config)


def _cmd_config(args) -> int:
    if args.case is None and args.config is None and not args.set:
        sys.stdout.write(default_config_text())
        return 0
    case = args.case or "a"
    try:
        cfg = load_config(args.config, args.set or [], case)
    except ValueError as exc:
        return _fail(exc)
    sys.stdout.write(f"# tethered-sim resolved configuration, case {case}: {CASE_DESCRIPTIONS[case]}\n\n")
    sys.stdout.write(to_toml(cfg))
    return 0


# --------------------------------------------------------------------------
# Entry point.  Later subcommands (cases, sweep, export) add an `_add_<name>(sub)`
# that builds their parser with `set_defaults(func=_cmd_<name>)` to this tuple.
# --------------------------------------------------------------------------

SUBCOMMANDS = (_add_run, _add_config, report.add_parser, _add_sweep, _add_export)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Observer-based control of an aerial robot tethered to an actuated winch "
                    "on a moving platform (Tognon, Dash, Franchi, RA-L 2016).",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for add in SUBCOMMANDS:
        add(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status (argparse errors give 2)."""
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2)
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    try:
        return args.func(args)
    except BrokenPipeError:          # e.g. `tethered-sim run | head`: the reader left, stop quietly
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
