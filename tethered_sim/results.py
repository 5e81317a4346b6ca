"""Result format: the log columns, atomic writing of a run directory, and metrics.

A run directory holds ``log.csv`` (one row per logged step, columns
``LOG_COLUMNS``), ``summary.json`` and the PNG plots.  It is written into a
temporary sibling and renamed into place, so a reader never sees half a run.
"""

from __future__ import annotations

import json
import math
import os
import secrets
import shutil
from pathlib import Path

import numpy as np

__all__ = [
    "ANGLES",
    "ESTIMATED_STATES",
    "LOG_COLUMNS",
    "OUTPUTS",
    "OutDirError",
    "check_out_dir",
    "col",
    "metrics",
    "summary_json",
    "write_csv",
    "write_results",
]

LOG_COLUMNS = (
    "t",
    # true state and outputs
    "l", "phi", "delta", "l_dot", "phi_dot", "delta_dot", "f_L", "psi",
    # vehicle attitude (unit quaternion, scalar first, body to world) and body angular velocity
    "qw", "qx", "qy", "qz",
    "wx", "wy", "wz",
    # vehicle and platform positions in the world frame, platform attitude quaternion
    "px", "py", "pz",
    "pcx", "pcy", "pcz",
    "qcw", "qcx", "qcy", "qcz",
    # inputs
    "f_R", "tau_x", "tau_y", "tau_z", "tau_W_bar",
    # desired outputs
    "l_d", "phi_d", "delta_d", "f_L_d", "psi_d",
    # observer estimates
    "l_hat", "phi_hat", "delta_hat", "l_dot_hat", "phi_dot_hat", "delta_dot_hat", "f_L_hat", "psi_hat",
)
_INDEX = {name: i for i, name in enumerate(LOG_COLUMNS)}

OUTPUTS = ("l", "phi", "delta", "f_L", "psi")
ESTIMATED_STATES = ("l", "phi", "delta", "l_dot", "phi_dot", "delta_dot")
ANGLES = frozenset({"phi", "delta", "psi"})  # errors on these are wrapped to [-pi, pi)

_DATA_FILES = ("log.csv", "summary.json")


class OutDirError(ValueError):
    """The output directory cannot be (re)placed, e.g. it holds foreign files."""


def col(name: str) -> int:
    """Index of column `name` in LOG_COLUMNS."""
    return _INDEX[name]


def _check_log(log) -> np.ndarray:
    arr = np.asarray(log, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != len(LOG_COLUMNS) or arr.shape[0] < 1:
        raise ValueError(
            f"log: expected a 2D array with at least one row and {len(LOG_COLUMNS)} columns "
            f"(LOG_COLUMNS), got shape {arr.shape}"
        )
    return arr


# --------------------------------------------------------------------------
# Serialization.
# --------------------------------------------------------------------------

def write_csv(path, log) -> None:
    """Write the log with a header row; floats in shortest repr-exact form (byte-reproducible)."""
    arr = _check_log(log)
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(",".join(LOG_COLUMNS) + "\n")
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


# --------------------------------------------------------------------------
# Atomic run directory.
# --------------------------------------------------------------------------

def check_out_dir(out_dir) -> None:
    """Refuse an out_dir that is a file or a non-empty directory of something else than a run.

    A directory holding only log.csv, summary.json and *.png (a previous run) may be replaced.
    """
    out = Path(out_dir)
    if not out.exists():
        return
    if not out.is_dir():
        raise OutDirError(f"output directory {str(out)!r} exists and is not a directory")
    foreign = sorted(p.name for p in out.iterdir() if not (p.is_file() and (p.name in _DATA_FILES or p.suffix == ".png")))
    if foreign:
        raise OutDirError(
            f"output directory {str(out)!r} holds {foreign[0]!r}, so it is not a previous "
            f"tethered-sim run; refusing to replace it (choose another --out)"
        )


def _sibling(out: Path, tag: str) -> Path:
    return out.parent / f".{out.name}.{tag}-{os.getpid()}-{secrets.token_hex(4)}"


def _replace_dir(new: Path, out: Path) -> None:
    """Rename `new` to `out`; an existing `out` is moved aside first and removed last."""
    if not out.exists() and not out.is_symlink():
        os.rename(new, out)
        return
    old = _sibling(out, "old")
    os.rename(out, old)
    try:
        os.rename(new, out)
    except BaseException:
        os.rename(old, out)
        raise
    if old.is_symlink():
        old.unlink()
    else:
        shutil.rmtree(old, ignore_errors=True)


def write_results(out_dir, log, summary: dict, plots: bool = True) -> Path:
    """Write log.csv, summary.json and (if `plots`) the PNGs into out_dir, atomically.

    Everything is written into a temporary sibling directory which replaces out_dir
    only once complete; on any failure out_dir is left as it was.
    """
    out = Path(out_dir)
    log = _check_log(log)
    text = summary_json(summary)  # NaN and bad types fail before touching the disk
    check_out_dir(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = _sibling(out, "tmp")
    tmp.mkdir()
    try:
        write_csv(tmp / "log.csv", log)
        (tmp / "summary.json").write_text(text, encoding="utf-8")
        if plots:
            from tethered_sim import plots as plotting  # matplotlib only when needed

            plotting.make_plots(log, tmp)
        _replace_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


# --------------------------------------------------------------------------
# Metrics.
# --------------------------------------------------------------------------

def error(log: np.ndarray, name: str, reference: str) -> np.ndarray:
    """log[name] - log[reference], wrapped to [-pi, pi) for angles."""
    err = log[:, col(name)] - log[:, col(reference)]
    if reference in ANGLES:
        err = (err + math.pi) % (2.0 * math.pi) - math.pi
    return err


def metrics(log, settle_time: float = 10.0, observer_tolerance: float = 0.01) -> dict:
    """Tracking errors after `settle_time`, observer convergence time, min f_L, max f_R.

    errors[y] = {rms, max_abs} of y_d - y over samples with t >= settle_time (None when the run
    logged no sample that late, e.g. a short or early-stopped run).
    observer_convergence_time: first logged t after which |x_hat - x| <= tolerance * |x_hat - x|(t_0)
    for every x in ESTIMATED_STATES (None if never). min_f_L / max_f_R cover the whole log.
    """
    arr = _check_log(log)
    t = arr[:, col("t")]
    after = t >= settle_time
    errors = {}
    for name in OUTPUTS:
        if not after.any():
            errors[name] = {"rms": None, "max_abs": None}
            continue
        err = error(arr[after], f"{name}_d", name)
        errors[name] = {"rms": float(np.sqrt(np.mean(err**2))), "max_abs": float(np.max(np.abs(err)))}
    if len(t) == 0:
        return {"settle_time": float(settle_time), "observer_tolerance": float(observer_tolerance),
                "errors": errors, "observer_convergence_time": None, "min_f_L": None, "max_f_R": None}

    est = np.abs(np.column_stack([error(arr, f"{x}_hat", x) for x in ESTIMATED_STATES]))
    ok = np.all(est <= observer_tolerance * est[0], axis=1)
    bad = np.flatnonzero(~ok)
    if bad.size == 0:
        convergence = float(t[0])
    elif bad[-1] == len(t) - 1:
        convergence = None
    else:
        convergence = float(t[bad[-1] + 1])

    return {
        "settle_time": float(settle_time),
        "observer_tolerance": float(observer_tolerance),
        "errors": errors,
        "observer_convergence_time": convergence,
        "min_f_L": float(np.min(arr[:, col("f_L")])),
        "max_f_R": float(np.max(arr[:, col("f_R")])),
    }
