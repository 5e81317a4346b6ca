"""The command line `tethered-sim`: argument parsing, printing and exit statuses (the library never
does any of these).

Exit status: 0 done; 1 a run stopped early, or results could not be written, or the command was
interrupted (Ctrl-C or SIGTERM: a sweep writes its finished runs, the other commands write nothing
and leave an existing output directory as it was); 2 bad input (configuration, arguments, output
directory): one line on stderr, nothing written. Any other exception is a bug and shows as a
traceback.
"""
from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
import threading

from ..version import __version__
from . import animate, cases, config, export, robustness, run, sweep
from .common import PROG, fail

SUBCOMMANDS = (run.add_parser, config.add_parser, cases.add_parser, sweep.add_parser, export.add_parser,
               animate.add_parser, robustness.add_parser)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Observer-based control of an aerial robot tethered to an actuated winch "
                    "on a moving platform (Tognon, Dash, Franchi, RA-L 2016).",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for add in SUBCOMMANDS:
        add(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status (argparse errors give 2)."""
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # --help, --version (0) or a usage error (2)
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    try:
        with _sigterm_interrupts():
            return args.func(args)
    except BrokenPipeError:          # e.g. `tethered-sim run | head`: the reader left, stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except KeyboardInterrupt:        # Ctrl-C or SIGTERM outside a sweep's runs: nothing was written
        return fail("interrupted; nothing written (an existing output directory is left as it was)", 1)


def _terminate(signum, frame):
    raise KeyboardInterrupt


@contextlib.contextmanager
def _sigterm_interrupts():
    """SIGTERM acts as Ctrl-C while a command runs (a sweep keeps its finished runs, the output
    directory helper removes its temporary directory); only in the main thread, where Python
    delivers signals."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
