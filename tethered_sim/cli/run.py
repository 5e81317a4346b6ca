"""`tethered-sim run`: simulate one configuration and write log, summary and plots."""
from __future__ import annotations

import sys

from ..config import CASE_DESCRIPTIONS, ENUMS, load_config
from ..errors import TetheredSimError
from ..results.files import run_dir, write_results
from .common import PROG, add_config_inputs, as_set, fail, fmt, fraction_bar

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


def add_parser(sub) -> None:
    p = sub.add_parser("run", help="simulate one case and write log, summary and plots",
                       description="Simulate one case and write log.csv, summary.json and PNG plots to --out.")
    add_config_inputs(p, "a")
    p.add_argument("--feedback", choices=ENUMS["sim.feedback"], help="close the loop on the observer or the true state")
    p.add_argument("--mode", choices=ENUMS["sim.mode"], help="continuous or sampled (zero-order hold) control")
    p.add_argument("--duration", type=float, metavar="S", help="simulated time [s]")
    p.add_argument("--dt", type=float, metavar="S", help="integration step [s]")
    p.add_argument("--seed", type=int, metavar="N", help="seed of the measurement noise")
    p.add_argument("--log-every", type=int, metavar="N", help="log one row every N steps (0 = auto, ~100 Hz)")
    p.add_argument("--on-slack", choices=ENUMS["sim.on_slack"], help="stop or continue when the tension goes negative")
    p.add_argument("--out", default="results", metavar="DIR", help="output directory (default: results)")
    p.add_argument("--no-plots", action="store_true", help="do not draw the PNG plots")
    p.set_defaults(func=cmd_run)


def _print_summary(case: str, cfg: dict, result, out: str) -> None:
    m = result.metrics or {}
    sim = cfg["sim"]
    print(f"status: {result.status}")
    print(f"case {case} ({CASE_DESCRIPTIONS[case]}), feedback {sim['feedback']}, {sim['mode']}, "
          f"{sim['duration']:g} s simulated in {result.wall_time:.1f} s wall time")
    errors = m.get("errors") or {}
    if errors:
        units = {"l": "m", "phi": "rad", "delta": "rad", "f_L": "N", "psi": "rad"}
        print(f"tracking error after t = {fmt(m.get('settle_time'), 'g')} s:      RMS        max")
        for name, e in errors.items():
            print(f"  {name:<6}[{units.get(name, '')}]".ljust(27)
                  + f"{fmt(e.get('rms'), '10.3e')} {fmt(e.get('max_abs'), '10.3e')}")
    if "observer_convergence_time" in m:
        tc = m["observer_convergence_time"]
        tol = m.get("observer_tolerance")
        tol_text = f" (errors below {tol:.0%} of initial)" if tol is not None else ""
        print(f"observer converged at t = {tc:.3f} s{tol_text}" if tc is not None
              else f"observer did not converge{tol_text}")
    if "min_f_L" in m or "max_f_R" in m:
        print(f"min tension f_L = {fmt(m.get('min_f_L'))} N, max thrust f_R = {fmt(m.get('max_f_R'))} N")
    if "tether" in m:
        t = m["tether"]
        print(f"tether: slack {t['slack_count']} time(s), {fmt(t['slack_time'])} s in all; "
              f"max snap load {fmt(t['max_snap_load'])} N, max tension {fmt(t['max_f_L'])} N")
    if "actuators" in m:
        a = m["actuators"]
        print("saturation events: " + ", ".join(f"{k} {a[k]['events']}" for k in ("f_R", "tau_x", "tau_y", "tau_z",
                                                                                  "tau_W_bar")))
    if "wind" in m:
        mean = m["wind"]["mean"] or []
        print(f"wind: mean [{', '.join(fmt(v) for v in mean)}] m/s, max airspeed {fmt(m['wind']['max_airspeed'])} m/s")
    print(f"results written to {out}")


def cmd_run(args) -> int:
    sets = list(args.set or [])
    sets += [as_set(key, getattr(args, dest)) for dest, key in RUN_FLAGS.items() if getattr(args, dest) is not None]
    try:
        cfg = load_config(args.config, sets, args.case)
        run_dir(args.out).check()
    except TetheredSimError as exc:
        return fail(exc)

    from .. import sim   # run_simulation looked up at call time (tests substitute it)

    progress, close = fraction_bar("simulating")
    try:
        result = sim.run_simulation(cfg, case=args.case, progress=progress)
    except TetheredSimError as exc:  # rejected before the loop starts (infeasible plan, ...)
        return fail(exc)
    finally:
        close()

    summary = {"case": args.case, "status": result.status, "params": result.params,
               "config": cfg, "metrics": result.metrics}
    try:
        write_results(args.out, result.log, summary, plots=not args.no_plots, extra=getattr(result, "extra", None))
    except TetheredSimError as exc:
        return fail(exc)
    except OSError as exc:
        return fail(f"cannot write results to {args.out!r}: {exc.strerror or exc}", 1)
    _print_summary(args.case, cfg, result, args.out)
    if result.status != "ok":
        print(f"{PROG}: run stopped early: {result.status}", file=sys.stderr)
        return 1
    return 0
