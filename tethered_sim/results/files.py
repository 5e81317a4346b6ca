"""A run directory: ``log.csv`` (columns ``LOG_COLUMNS``), ``summary.json`` and the PNG plots.

Written through :class:`~tethered_sim.results.outdir.OutputDir`: into a temporary sibling, swapped in
when complete, replacing only a directory this tool wrote.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..provenance import provenance
from ..sim.log import LOG_COLUMNS, check_log
from .outdir import OutputDir

__all__ = ["read_log", "run_dir", "summary_json", "write_csv", "write_results"]


def write_csv(path, log, extra: dict | None = None) -> None:
    """Write the log with a header row; floats in shortest repr-exact form (byte-reproducible).

    `extra`: further columns {name: values, one per row} after LOG_COLUMNS (the truth models' applied
    inputs, wind, tether state: tethered_sim.sim.truth.extra_log); none by default."""
    arr = check_log(log)
    names = list(LOG_COLUMNS)
    if extra:
        cols = [np.asarray(v, dtype=float).reshape(-1) for v in extra.values()]
        if any(len(c) != len(arr) for c in cols):
            raise ValueError(f"log: extra columns need {len(arr)} rows each")
        names += list(extra)
        arr = np.column_stack([arr, *cols])
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(",".join(names) + "\n")
        for row in arr.tolist():
            fh.write(",".join(map(repr, row)) + "\n")


def _jsonable(value, path: str):
    """Convert numpy values to plain JSON types; non-finite numbers are a bug and raise."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    elif isinstance(value, np.generic):
        value = value.item()
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"summary: {path} is {value!r}; only finite numbers may be written")
        return value
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            if not isinstance(key, str):
                raise TypeError(f"summary: {path} has a non-string key {key!r}")
            out[key] = _jsonable(item, f"{path}.{key}")
        return out
    if isinstance(value, (list, tuple)):
        return [_jsonable(item, f"{path}[{i}]") for i, item in enumerate(value)]
    raise TypeError(f"summary: {path} is a {type(value).__name__}, which JSON cannot hold")


def summary_json(summary: dict) -> str:
    """The summary as JSON text: indent 2, sorted keys, finite numbers only."""
    if not isinstance(summary, dict):
        raise TypeError(f"summary: expected a dict, got {type(summary).__name__}")
    return json.dumps(_jsonable(summary, "summary"), indent=2, sort_keys=True, allow_nan=False) + "\n"


def read_log(path) -> np.ndarray:
    """A log.csv written by :func:`write_csv`, as an array in LOG_COLUMNS order."""
    path = Path(path)
    with open(path, encoding="utf-8") as fh:
        header = fh.readline().strip().split(",")
    missing = [c for c in LOG_COLUMNS if c not in header]
    if missing:
        raise ValueError(f"{path}: not a tethered-sim log (no column {missing[0]!r})")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return data[:, [header.index(c) for c in LOG_COLUMNS]]


def run_dir(out_dir, version: str = "") -> OutputDir:
    """The output directory of a run (check it before computing: ``run_dir(out).check()``)."""
    return OutputDir(out_dir, "run", version)


def write_results(out_dir, log, summary: dict, plots: bool = True, version: str = "", extra: dict | None = None) -> Path:
    """Write log.csv (with the `extra` columns after LOG_COLUMNS, see write_csv), summary.json and (if
    `plots`) the PNGs into out_dir, atomically.

    Everything is written into a temporary sibling directory which replaces out_dir only once
    complete; on any failure out_dir is left as it was. Raises OutDirError for a directory this tool
    did not write.
    """
    log = check_log(log)
    text = summary_json({"provenance": provenance(), **summary})  # NaN, bad types fail before touching the disk
    with run_dir(out_dir, version).writing() as tmp:
        if extra:
            write_csv(tmp / "log.csv", log, extra)
        else:
            write_csv(tmp / "log.csv", log)
        (tmp / "summary.json").write_text(text, encoding="utf-8")
        if plots:
            from .plots import make_plots   # matplotlib only when needed

            make_plots(log, tmp)
    return Path(out_dir)
