"""`tethered-sim cases`: the paper's Sec. V cases, their claims against the recorded verdicts, figures, report."""
from __future__ import annotations

import sys
import time

from ..errors import TetheredSimError
from ..paper import report
from ..campaign.engines import MAX_WORKERS, check_workers
from .common import fail


def add_parser(sub) -> None:
    p = sub.add_parser("cases", help="run every case of Sec. V, check the paper's claims, write the report",
                       description="Run the paper's cases a-f (and the variants the claims need) in parallel; "
                                   "write report.md, report.json and the Fig. 3 figures to --out. Each claim's "
                                   "verdict is compared with the one recorded in the verdicts file.")
    p.add_argument("--out", default="figures", help="output directory (default: figures)")
    p.add_argument("--workers", type=int, default=None,
                   help=f"parallel processes, at most {MAX_WORKERS} (default: one per core)")
    p.add_argument("--no-scans", action="store_true",
                   help="skip the sensitivity scans and diagnostics, except those the recorded verdicts cite "
                        "and those the claims and claim f's noise levels read")
    p.add_argument("--verdicts", metavar="FILE", default=None,
                   help="recorded verdicts (TOML; default: the packaged tethered_sim/paper/verdicts.toml)")
    p.add_argument("--check", action="store_true",
                   help="exit with status 1 when a verdict differs from the recorded one (either way) or a "
                        "cited diagnostic no longer shows its cause (make check-paper)")
    p.set_defaults(func=cmd_cases)


def cmd_cases(args) -> int:
    try:
        if args.workers is not None:
            check_workers(args.workers)
        verdicts = report.load_verdicts(args.verdicts)
        report.report_dir(args.out).check()
    except TetheredSimError as exc:
        return fail(exc)
    t0 = time.perf_counter()
    done = []

    def progress(name):
        done.append(name)
        if sys.stderr.isatty():
            print(f"  {len(done)}/{len(report.RUNS)} runs done ({name})", file=sys.stderr)

    try:
        runs = report.run_all(workers=args.workers, progress=progress)
        settle = runs["a"]["config"]["metrics"]["settle_time"]
        scans = report.run_scans(settle, only=report.needed_scans(verdicts) if args.no_scans else None,
                                 workers=args.workers)
        out, ev = report.write_report(args.out, runs, settle, time.perf_counter() - t0, scans,
                                      verdicts=verdicts, verdicts_path=args.verdicts)
    except TetheredSimError as exc:
        return fail(exc)
    except OSError as exc:
        return fail(f"cannot write the report to {args.out!r}: {exc.strerror or exc}", 1)
    for c in ev.claims:
        print(f"[{'ok' if c.holds else 'NO'}] {'/'.join(c.key)}: {c.paper} -- {c.measured} ({c.threshold})")
        if not c.holds:
            print(f"     cause: {c.cause}")
    n_ok = sum(c.holds for c in ev.claims)
    print(f"{n_ok} of {len(ev.claims)} claims hold; report in {out}/report.md ({time.perf_counter() - t0:.0f} s)")
    if ev.problems:
        print(f"{len(ev.problems)} difference(s) from the recorded verdicts ({ev.verdicts_path}):")
        for p in ev.problems:
            print(f"  - {p}")
    else:
        print(f"every verdict as recorded in {ev.verdicts_path}")
    return 1 if args.check and ev.problems else 0
