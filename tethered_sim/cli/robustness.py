"""`tethered-sim robustness`: scan tether stiffness, rotor lag and wind for our law and the baselines."""
from __future__ import annotations

from ..errors import TetheredSimError
from ..paper import robustness
from .common import fail, fraction_bar


def add_parser(sub) -> None:
    p = sub.add_parser("robustness", help="scan tether stiffness, rotor lag and wind; where each controller loses tracking",
                       description="Run the paper's task on a truth that differs from the controllers' model, one "
                                   "factor at a time (tether stiffness, rotor time constant, wind, accelerometer bias), "
                                   "for our law (with and without the extensions beyond the paper) and the baselines "
                                   "(settings without a generated step are recorded as not run); write robustness.md, "
                                   "robustness.json and one figure per factor to --out.")
    p.add_argument("--out", default="robustness", metavar="DIR", help="output directory (default: robustness)")
    p.add_argument("--duration", type=float, metavar="S", default=None,
                   help="simulated time per run [s] (default: sim.duration, the whole task)")
    p.add_argument("--no-plots", action="store_true", help="do not draw the figures")
    p.set_defaults(func=cmd_robustness)


def cmd_robustness(args) -> int:
    try:
        robustness.report_dir(args.out).check()
        items = robustness.settings(args.duration)
    except TetheredSimError as exc:
        return fail(exc)

    bar, close = fraction_bar("robustness")
    try:
        rows, wall = robustness.run_settings(items, bar and (lambda done, total: bar(done / total)))
        robustness.write_report(args.out, rows, wall, plots=not args.no_plots)
    except TetheredSimError as exc:
        return fail(exc)
    except OSError as exc:
        return fail(f"cannot write the report to {args.out!r}: {exc.strerror or exc}", 1)
    finally:
        close()
    for b in robustness.boundaries(rows):
        lost, slack = robustness.boundary_text(b)
        print(f"{b['factor']:<10} {b['controller']:<17} tracking lost: {lost:<15} slack: {slack}")
    ran = sum(bool(r.get("run", True)) for r in rows)
    print(f"{ran} runs ({len(rows) - ran} settings not run) in {wall:.0f} s; report in {args.out}/robustness.md")
    return 0
