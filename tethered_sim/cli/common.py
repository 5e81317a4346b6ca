"""What every subcommand shares: the program name, one-line errors, the config inputs, progress bars."""
from __future__ import annotations

import argparse
import json
import sys

from ..config import CASE_DESCRIPTIONS, CASES
from ..errors import one_line

PROG = "tethered-sim"


def fail(exc_or_msg, status: int = 2) -> int:
    """Report an error as one line on stderr; return the exit status (2: bad input)."""
    print(f"{PROG}: error: {one_line(exc_or_msg) or type(exc_or_msg).__name__}", file=sys.stderr)
    return status


def as_set(key: str, value) -> str:
    """A flag value as a --set item (strings quoted as TOML basic strings)."""
    text = json.dumps(value) if isinstance(value, str) else repr(value)
    return f"{key}={text}"


def add_config_inputs(p: argparse.ArgumentParser, case_default) -> None:
    """--case, --config, --set: the inputs of load_config."""
    p.add_argument("--case", choices=sorted(CASES), default=case_default,
                   help="paper Sec. V case preset: "
                        + "; ".join(f"{k}: {v}" for k, v in CASE_DESCRIPTIONS.items()).replace("%", "%%"))
    p.add_argument("--config", metavar="FILE", help="TOML file overriding the defaults and the case preset")
    p.add_argument("--set", metavar="KEY=VALUE", action="append", default=None,
                   help="override one dotted key, VALUE as TOML (e.g. --set sim.dt=0.002); repeatable")


def fraction_bar(desc: str):
    """A (callback(fraction), close) pair: a tqdm bar when stderr is a terminal, else (None, no-op)."""
    if not sys.stderr.isatty():
        return None, lambda: None
    from tqdm import tqdm

    tqdm.monitor_interval = 0                 # no monitor thread (the plots may fork a worker afterwards)
    bar = tqdm(total=1.0, desc=desc, file=sys.stderr,
               bar_format="{desc}: {percentage:3.0f}%|{bar}| [{elapsed}<{remaining}]")

    def progress(fraction_done: float) -> None:
        target = min(max(float(fraction_done), 0.0), 1.0)
        if target > bar.n:
            bar.update(target - bar.n)

    return progress, bar.close


def fmt(value, spec: str = ".3g") -> str:
    return "n/a" if value is None else format(value, spec)
