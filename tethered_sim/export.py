"""`tethered-sim export --out DIR`: the observer-based controller as a self-contained C99 library.

DIR gets (see the README section "Standalone C controller"):

* ``generated/*.c``: verbatim copies of the committed CasADi-generated files the controller, the
  flat map and the example need (checked by SHA-256 against the project's ``generated/``);
* ``tcg_<module>.c``: one translation unit per copy that renames its global symbols into the
  ``tcg_`` namespace (``control`` -> ``tcg_control``; CasADi's internal prefix -> ``tcg_<module>__``)
  and includes it, so plain names like ``model`` cannot clash with the vehicle's code;
* ``tethered_controller.h`` / ``.c`` (the API: tc_params, tc_state, tc_init, tc_step,
  tc_flat_map), ``tc_generated.h`` (prototypes, work sizes and operation counts of the generated
  functions), ``Makefile`` and ``CMakeLists.txt`` (``-std=c99 -Wall -Wextra -Werror -pedantic``);
* ``main.c`` (the paper's task in closed loop against the generated truth dynamics, in C only,
  reading ``data/task.bin``) and ``test_controller.c`` (replays ``data/reference.bin``: inputs
  and outputs of every exported function and of tc_step along a real sampled-mode run);
* ``EXPORT.json``: what was exported from what (hashes, configuration, Python metrics).

The Python side runs the configured task once in sampled mode (the chunked generated step, as
``tethered_sim.sim`` does) and records every step's controller state; the reference vectors and
the example's input rows come from that run (if it stops early, e.g. on a slack link, up to
there, with a warning). Only the paper's law with W_R used directly is exported: configurations
with ``controller.kind = "baseline"``, an attitude filter or state feedback are refused. Nothing
here imports SymPy: the committed generated C is reused, never regenerated.
"""
from __future__ import annotations

import datetime
import hashlib
import json
import re
import shutil
import struct
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import sim
from ._lib import GENERATED, FastCall, function, manifest
from .config import load_config
from .observer import hgo_gains
from .results import OUTPUTS, metrics as compute_metrics

TEMPLATE = Path(__file__).resolve().parent / "export_template"
MARKER = "EXPORT.json"
FORMAT_VERSION = 1

# generated file -> the functions of it the export uses; the library gets the first four files,
# truth.c (the plant) only goes into the example and the test program.
MODULES = {
    "decoupling": ("decoupling", "control"),
    "observer": ("attitude", "observer_rhs"),
    "flatness": ("flatness",),
    "model": ("model",),
    "truth": ("truth", "relative"),
}
LIBRARY_MODULES = ("decoupling", "observer", "flatness", "model")
LIBRARY_CALLS = ("control", "attitude", "observer_rhs", "flatness")   # what tethered_controller.c calls
STEP_CALLS = {"control": 1, "attitude": 1, "observer_rhs": 4}        # evaluations per tc_step
HANDWRITTEN_OPS = 146        # arithmetic ops of tethered_controller.c per step (counted in its comments)
REFERENCE_FUNCTIONS = ("attitude", "observer_rhs", "control", "decoupling", "model", "flatness",
                       "truth", "relative")
DEFAULT_POINTS = 200

# tc_params as a flat vector (data files): m_R, J_R (3), r_W, J_W, g, h_W (3), poles_q (4),
# poles_fpsi (2), integral, integral_pole, epsilon, observer_roots (2)
N_PARAMS_VECTOR = 21
# tc_output as a flat vector (reference file, tc_data.h: tc_output_vector)
OUTPUT_FIELDS = (("f_R", 1), ("tau_R", 3), ("tau_W", 1), ("tau_W_bar", 1), ("f_R_dot", 1),
                 ("f_R_ddot", 1), ("tau_W_bar_dot", 1), ("tau_W_bar_ddot", 1), ("u_bar", 5),
                 ("xi", 5), ("z_hat", 6), ("R_hat", 9), ("f_L_hat", 1), ("psi_hat", 1),
                 ("s1_x_h", 1))
N_OUTPUT_VECTOR = sum(n for _, n in OUTPUT_FIELDS)            # 38
# tc_state after a step as a flat vector: comp (4), z_hat (6), s_int (5), u_bar (5), tau_R (3)
N_STATE_VECTOR = 23

DATA_MAGIC = b"TCDATA1\0"


class ExportError(RuntimeError):
    """The export cannot be produced (e.g. the reference run stopped early)."""


# --------------------------------------------------------------------------------------------
# Data files: a header (magic, block count, 1.0 as a byte-order check) and named blocks
# (name: 32 bytes NUL-padded ASCII, rows and cols: int64, then rows*cols float64 row-major),
# all little-endian. Read by tc_data.c.
# --------------------------------------------------------------------------------------------

def write_data(path, blocks: dict) -> None:
    with open(path, "wb") as fh:
        fh.write(DATA_MAGIC)
        fh.write(struct.pack("<qd", len(blocks), 1.0))
        for name, value in blocks.items():
            arr = np.asarray(value, dtype=float)
            arr = arr.reshape(1, -1) if arr.ndim < 2 else arr
            if arr.ndim != 2:
                raise ValueError(f"data block {name!r}: needs at most 2 dimensions")
            raw = name.encode("ascii")
            if len(raw) >= 32:
                raise ValueError(f"data block name {name!r} is too long")
            fh.write(raw.ljust(32, b"\0"))
            fh.write(struct.pack("<qq", *arr.shape))
            fh.write(np.ascontiguousarray(arr, dtype="<f8").tobytes())


def read_data(path) -> dict:
    """The blocks of a data file as (rows, cols) arrays (inverse of write_data)."""
    raw = Path(path).read_bytes()
    if raw[:8] != DATA_MAGIC:
        raise ValueError(f"{path}: not a tethered controller data file")
    n, one = struct.unpack_from("<qd", raw, 8)
    if one != 1.0:
        raise ValueError(f"{path}: byte-order check failed")
    pos, out = 24, {}
    for _ in range(n):
        name = raw[pos:pos + 32].rstrip(b"\0").decode("ascii")
        rows, cols = struct.unpack_from("<qq", raw, pos + 32)
        pos += 48
        out[name] = np.frombuffer(raw, dtype="<f8", count=rows * cols, offset=pos).reshape(rows, cols).copy()
        pos += 8 * rows * cols
    return out


# --------------------------------------------------------------------------------------------
# The reference run: the simulator's sampled-mode chunk loop, recording every step's state.
# --------------------------------------------------------------------------------------------

@dataclass
class Recorded:
    p: sim.Prepared
    x: np.ndarray        # (n_steps + 1, 13) truth state at t_k
    c: np.ndarray        # (n_steps + 1, 32) controller state at t_k (before step k)
    logs: np.ndarray     # (n_steps, 34) step logs
    status: str          # "ok" or why and when the run stopped (tethered_sim.sim wording)
    stop_step: int       # n_steps, or the step at which it stopped
    metrics: dict


def record_run(cfg: dict) -> Recorded:
    """Run cfg (sampled mode) exactly as tethered_sim.sim.loop does and keep x_k, c_k of every step."""
    p = sim.prepare(cfg)
    if p.flags is None:
        raise ExportError("the reference run must be in sampled mode")
    chunk, n_steps = p.chunk, p.n_steps
    n_pad = p.n_chunks * chunk
    f = FastCall(p.function)
    X = np.zeros((n_pad + 1, sim.N_X))
    C = np.zeros((n_pad + 1, sim.N_C))
    logs = np.zeros((n_pad, sim.N_LOG))
    codes = np.zeros(n_pad)
    diags = np.zeros((n_pad, 6))
    X[0], C[0] = p.x0, p.c0
    f.bind_input(6, np.ascontiguousarray(np.tile(p.par, (chunk, 1))))
    f.bind_input(7, np.full(chunk, p.dt))
    f.bind_input(9, np.full(chunk, p.T_c))
    set_arg, set_res = f._buf.set_arg, f._buf.set_res
    stop_code, stop_step = 0, n_steps
    for j in range(p.n_chunks):
        k = j * chunk
        set_arg(0, memoryview(X[k]))
        set_arg(1, memoryview(C[k]))
        set_arg(2, memoryview(p.E_int[k:k + chunk]))
        set_arg(3, memoryview(p.E_half[k:k + chunk]))
        set_arg(4, memoryview(p.E_int[k + 1:k + chunk + 1]))
        set_arg(5, memoryview(p.errors[k:k + chunk]))
        set_arg(8, memoryview(p.flags[k:k + chunk]))
        set_res(0, memoryview(X[k + 1:k + chunk + 1]))
        set_res(1, memoryview(C[k + 1:k + chunk + 1]))
        set_res(2, memoryview(logs[k:k + chunk]))
        set_res(3, memoryview(codes[k:k + chunk]))
        set_res(4, memoryview(diags[k:k + chunk]))
        f.eval()
        if codes[k:min(k + chunk, n_steps)].any():
            i = int(np.flatnonzero(codes[k:k + chunk])[0])
            stop_code, stop_step = int(codes[k + i]), k + i
            break
    status = "ok" if not stop_code else sim._status(stop_code, diags[stop_step], p.t[stop_step])
    log_every = int(cfg["sim"]["log_every"]) or max(1, int(round(0.01 / p.dt)))
    last = stop_step + 1 if stop_code and np.isfinite(logs[stop_step]).all() else stop_step   # as run_simulation
    rows = np.arange(0, last, log_every)
    log = sim.assemble_log(p.t[rows], logs[rows], p.E_int[rows])
    m = compute_metrics(log, settle_time=cfg["metrics"]["settle_time"],
                        observer_tolerance=cfg["metrics"]["observer_tolerance"])
    return Recorded(p, X[:n_steps + 1], C[:n_steps + 1], logs[:n_steps], status, stop_step, m)


# --------------------------------------------------------------------------------------------
# Python re-implementation of tc_step (the C test program's reference).
# --------------------------------------------------------------------------------------------

def params_vector(cfg: dict) -> np.ndarray:
    """tc_params (the user-set fields) as the flat vector of the data files."""
    v, w, e, c, o = cfg["vehicle"], cfg["winch"], cfg["environment"], cfg["controller"], cfg["observer"]
    vec = np.array([v["m_R"], *v["J_R"], w["r_W"], w["J_W"], e["g"], *e["h_W"], *c["poles_q"],
                    *c["poles_fpsi"], 1.0 if c["integral"] else 0.0, c["integral_pole"],
                    o["epsilon"], *o["roots"]], dtype=float)
    assert vec.size == N_PARAMS_VECTOR
    return vec


def _call(name: str, *args) -> list[np.ndarray]:
    res = function(name).call([np.asarray(a, dtype=float).ravel() for a in args])
    return [np.asarray(r, dtype=float).ravel() for r in res]


def reference_step(state: np.ndarray, meas: np.ndarray, plat: np.ndarray, yd: np.ndarray, dt: float,
                   model: np.ndarray, gains: np.ndarray, hgo: np.ndarray, h_W: np.ndarray, r_W: float):
    """tc_step in numpy on the generated functions, with the same order of operations as the C.

    state = (comp (4), z_hat (6), s_int (5)); meas = (l, phi, delta, acc, gyro, mag).
    Returns (state after (23): comp, z_hat, s_int, u_bar, tau_R; output vector (38), OUTPUT_FIELDS).
    """
    comp, z, s_int = state[0:4], state[4:10], state[10:15]
    R_hat, w8, s1h = _call("attitude", plat[0:9], meas[1:3], meas[3:6], meas[9:12], comp[0:1],
                           model[0:1], h_W)
    x_hat = np.concatenate([z[[0, 2, 4, 1, 3, 5]], R_hat, meas[6:9], comp])
    u_bar, xi = _call("control", x_hat, plat, yd, s_int, gains, model)
    f_tau = np.array([comp[0], comp[2]])

    def obs(zz):
        return _call("observer_rhs", zz, R_hat, f_tau, plat, meas[0:3], model, hgo)[0]

    half = dt / 2
    k1 = obs(z)
    k2 = obs(z + half * k1)
    k3 = obs(z + half * k2)
    k4 = obs(z + dt * k3)
    z_next = z + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    s_next = s_int + dt * xi
    comp_next = np.array([comp[0] + dt * comp[1] + dt * dt / 2 * u_bar[0], comp[1] + dt * u_bar[0],
                          comp[2] + dt * comp[3] + dt * dt / 2 * u_bar[4], comp[3] + dt * u_bar[4]])
    after = np.concatenate([comp_next, z_next, s_next, u_bar, u_bar[1:4]])
    out = np.concatenate([[comp[0]], u_bar[1:4], [comp[2] * r_W, comp[2], comp[1], u_bar[0], comp[3], u_bar[4]],
                          u_bar, xi, z, R_hat, w8, [np.arctan2(R_hat[3], R_hat[0])], s1h])
    assert after.size == N_STATE_VECTOR and out.size == N_OUTPUT_VECTOR
    return after, out


# --------------------------------------------------------------------------------------------
# Data: the reference vectors and the example's inputs.
# --------------------------------------------------------------------------------------------

def _function_inputs(rec: Recorded, k: int) -> dict:
    """Inputs of every reference function at step k of the recorded run (a controller update)."""
    p = rec.p
    par = p.par
    model, gains, hgo, h_W = par[0:6], par[15:36], par[36:38], par[38:41]
    truth_par, o = par[6:15], par[12:15]
    exo = p.E_int[k]
    plat, plat_w, yd = exo[0:33], exo[33:42], exo[54:75]
    c_now, c_next, x = rec.c[k], rec.c[k + 1], rec.x[k]
    meas = c_next[20:32]                       # the held measurements the update used
    comp, z, s_int = c_now[0:4], c_now[4:10], c_now[10:15]
    R_hat, _, _ = _call("attitude", plat[0:9], meas[1:3], meas[3:6], meas[9:12], comp[0:1], model[0:1], h_W)
    x_hat = np.concatenate([z[[0, 2, 4, 1, 3, 5]], R_hat, meas[6:9], comp])
    return {
        "attitude": [plat[0:9], meas[1:3], meas[3:6], meas[9:12], comp[0:1], model[0:1], h_W],
        "observer_rhs": [z, R_hat, [comp[0], comp[2]], plat, meas[0:3], model, hgo],
        "control": [x_hat, plat, yd, s_int, gains, model],
        "decoupling": [x_hat, plat, model],
        "model": [x_hat, plat, model],
        "flatness": [yd, plat, model],
        "truth": [x, [comp[0], *c_now[16:19], comp[2] * par[43]], plat_w, truth_par],
        "relative": [x, plat_w[0:3], plat_w[3:6], exo[42:51], exo[51:54], o],
    }


def reference_points(rec: Recorded, n: int) -> np.ndarray:
    """~n controller updates spread evenly over the run (before the step it stopped at, if any)."""
    n_c = int(round(rec.p.T_c / rec.p.dt))
    upd = np.flatnonzero(rec.p.flags[:max(0, rec.stop_step - n_c + 1), 0] > 0.5)   # the whole period ran
    if upd.size == 0:
        raise ExportError(f"the reference run stopped before its first controller update ({rec.status})")
    pick = np.unique(np.round(np.linspace(0, upd.size - 1, min(n, upd.size))).astype(int))
    return upd[pick]


def reference_blocks(rec: Recorded, cfg: dict, points: int) -> dict:
    p = rec.p
    ks = reference_points(rec, points)
    model, gains, hgo, h_W = p.par[0:6], p.par[15:36], p.par[36:38], p.par[38:41]
    r_W = float(cfg["winch"]["r_W"])
    blocks = {"params": params_vector(cfg), "expect:gains": gains, "expect:hgo": hgo, "expect:model": model}
    # gains from other poles (with and without integral action), against tethered_sim.control.Gains
    from .control import Gains
    # rows: poles_q (4), poles_fpsi (2), integral, integral_pole, epsilon, roots (2) | gains (21), hgo (2)
    cases = [((-1.0, -2.0, -3.0, -4.0), (-1.0, -2.0), False, -0.5, 0.1, (-3.0, -4.0)),
             ((-1.0, -2.0, -3.0, -4.0), (-1.0, -2.0), True, -0.5, 0.1, (-3.0, -4.0)),
             ((-0.7, -1.3, -2.9, -5.1), (-0.9, -3.3), True, -0.35, 0.037, (-1.7, -6.1)),
             ((-2.5, -2.5, -6.0, -11.0), (-4.0, -7.5), False, -1.0, 0.3, (-2.0, -2.0))]
    blocks["gains_cases"] = np.array([[*q, *f, float(i), ip, eps, *r, *Gains(q, f, i, ip).vector(),
                                       *hgo_gains(r, eps)] for q, f, i, ip, eps, r in cases])
    ins = {name: [] for name in REFERENCE_FUNCTIONS}
    step_in, step_after, step_out = [], [], []
    for k in ks:
        for name, args in _function_inputs(rec, int(k)).items():
            ins[name].append([np.asarray(a, dtype=float).ravel() for a in args])
        c_now, c_next, exo = rec.c[k], rec.c[k + 1], p.E_int[k]
        meas = c_next[20:32]
        state = c_now[0:15]
        after, out = reference_step(state, meas, exo[0:33], exo[54:75], p.T_c, model, gains, hgo, h_W, r_W)
        step_in.append(np.concatenate([state, meas, exo[0:33], exo[54:75], [p.T_c]]))
        step_after.append(after)
        step_out.append(out)
    for name in REFERENCE_FUNCTIONS:
        f = function(name)
        n = len(ins[name])
        args = [np.column_stack([row[i] for row in ins[name]]) for i in range(f.n_in())]
        res = f.map(n).call(args)
        blocks[f"in:{name}"] = np.vstack([np.concatenate(row) for row in ins[name]])
        blocks[f"out:{name}"] = np.hstack([np.asarray(r, dtype=float).T for r in res])
    blocks["step:in"] = np.array(step_in)          # state (15) | sensors (12) | platform | yd | dt
    blocks["step:after"] = np.array(step_after)    # state after the step (N_STATE_VECTOR)
    blocks["step:out"] = np.array(step_out)        # tc_output (N_OUTPUT_VECTOR)
    blocks["step:k"] = ks.astype(float)
    # the simulator's own controller state one control period later (comp, z_hat, s_int, u_bar):
    # the simulator's attitude reconstruction, observer and law all read the controller's copy
    # of the platform (exo 0:33), as tc_step does
    n_c = int(round(p.T_c / p.dt))
    blocks["sim:after"] = rec.c[ks + n_c][:, 0:20]
    return blocks


def task_blocks(rec: Recorded, cfg: dict) -> dict:
    """The example's inputs: run settings, parameters, initial state and the exogenous rows."""
    p = rec.p
    n = p.n_steps
    E, H = p.E_int[:n + 1], p.E_half[:n]
    n_c = int(round(p.T_c / p.dt))
    log_every = int(cfg["sim"]["log_every"]) or max(1, int(round(0.01 / p.dt)))
    err = []
    for name in OUTPUTS:
        e = rec.metrics["errors"][name]
        err.append([e["rms"] if e["rms"] is not None else np.nan, e["max_abs"] if e["max_abs"] is not None else np.nan])
    blocks = {
        # dt, steps, steps per update, T_c, log_every, settle_time, stop_on_slack, winch torque
        # scale r_W,nominal / r_W,true (the truth gets tau_W_bar * scale)
        "run": [p.dt, n, n_c, p.T_c, log_every, float(cfg["metrics"]["settle_time"]),
                1.0 if cfg["sim"]["on_slack"] == "stop" else 0.0, p.par[43]],
        "params": params_vector(cfg),
        "truth_params": p.par[6:15],
        "x0": p.x0,
        "c0": p.c0,
        "exo": np.hstack([E[:, 0:42], E[:, 54:75]]),        # platform (33) | p_C, p_C_dot, p_C_ddot | yd
        "exo_half": H[:, 33:42],                              # p_C, p_C_dot, p_C_ddot at t_k + dt/2
        "python_errors": np.array(err),
        # the truth state where the Python run ended (at the failing step if it stopped early)
        "python_x_final": rec.x[rec.stop_step],
        "python_stop": [0.0 if rec.status == "ok" else 1.0, rec.stop_step],
    }
    if not (np.array_equal(E[:, 42:51], E[:, 0:9]) and np.array_equal(E[:, 51:54], E[:, 21:24])):
        blocks["exo_frame"] = E[:, 42:54]     # true R_C, w_C (the controller's copy has errors)
    fresh = p.flags[:n, 1:13]
    errors = p.errors[:n]
    if np.any(errors != 0.0) or np.any(fresh < 0.5):
        blocks["sensor_errors"] = errors
        blocks["sensor_fresh"] = fresh
    return blocks


# --------------------------------------------------------------------------------------------
# Sources.
# --------------------------------------------------------------------------------------------

_EXPORTED = re.compile(r"^CASADI_SYMBOL_EXPORT\s+[\w\s\*]*?\b(\w+)\s*\(", re.M)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _exported_symbols(text: str) -> list[str]:
    return sorted(set(_EXPORTED.findall(text)))


def _work_sizes(text: str, name: str) -> tuple[int, int, int, int]:
    m = re.search(rf"\bint {name}_work\(casadi_int \*sz_arg.*?\{{(.*?)return 0;", text, re.S)
    if not m:
        raise ExportError(f"generated code: no {name}_work() found")
    sizes = dict(re.findall(r"\*(sz_\w+) = (\d+);", m.group(1)))
    return tuple(int(sizes[k]) for k in ("sz_arg", "sz_res", "sz_iw", "sz_w"))


def _render(template: str, values: dict) -> str:
    out = template
    for key, value in values.items():
        out = out.replace(f"@@{key}@@", str(value))
    left = re.findall(r"@@\w+@@", out)
    if left:
        raise ExportError(f"template placeholders left unfilled: {sorted(set(left))}")
    return out


def _wrapper(module: str, symbols: list[str], sha: str) -> str:
    renames = "\n".join(f"#define {s} tcg_{s}" for s in symbols)
    return (f"/* tcg_{module}.c -- compiles generated/{module}.c, a verbatim copy of the project's\n"
            f" * CasADi-generated file (sha256 {sha}), with its global symbols renamed\n"
            f" * into the tcg_ namespace: exported functions F -> tcg_F, internal helpers ->\n"
            f" * tcg_{module}__* (CasADi's CODEGEN_PREFIX). Written by `tethered-sim export`.\n"
            f" * Compiled with -Wno-unused-parameter (see the Makefile). */\n"
            f"#define CASADI_CODEGEN_PREFIX\n#define CODEGEN_PREFIX tcg_{module}__\n{renames}\n\n"
            f"#include \"generated/{module}.c\"\n")


def _generated_header(texts: dict, man: dict) -> tuple[str, dict]:
    lines = ["/* tc_generated.h -- the CasADi-generated functions as compiled by tcg_<module>.c (internal:",
             " * used by tethered_controller.c, main.c and test_controller.c; the API is tethered_controller.h).",
             " * Written by `tethered-sim export` from generated/manifest.json and the generated sources.",
             " *",
             " * Calling convention of every function F (CasADi): F(arg, res, iw, w, mem); arg[i] points to",
             " * input i and res[j] to output j, each a dense column vector of doubles (matrices row-major",
             " * as documented in tethered_controller.h); arg[i] = NULL reads zeros, res[j] = NULL skips the",
             " * output; iw, w: work arrays of the sizes F_work() reports (all 0 here); mem = 0. Returns 0.",
             " * F holds no state: concurrent calls with separate arg/res arrays are safe. */",
             "#ifndef TC_GENERATED_H", "#define TC_GENERATED_H", ""]
    sizes = {}
    for module, names in MODULES.items():
        lines.append(f"/* from generated/{module}.c */")
        for name in names:
            info = man["functions"][name]
            sig_in = ", ".join(f"{n}[{k}]" for n, k in info["inputs"])
            sig_out = ", ".join(f"{n}[{k}]" for n, k in info["outputs"])
            sizes[name] = _work_sizes(texts[module], name)
            up = name.upper()
            lines += [f"/* {name}({sig_in}) -> ({sig_out}); {info['arithmetic_ops']} arithmetic ops */",
                      f"int tcg_{name}(const double **arg, double **res, long long *iw, double *w, int mem);",
                      f"int tcg_{name}_work(long long *sz_arg, long long *sz_res, long long *sz_iw, long long *sz_w);",
                      f"long long tcg_{name}_n_in(void);",
                      f"long long tcg_{name}_n_out(void);",
                      f"const long long *tcg_{name}_sparsity_in(long long i);",
                      f"const long long *tcg_{name}_sparsity_out(long long i);",
                      f"const char *tcg_{name}_name_in(long long i);",
                      f"const char *tcg_{name}_name_out(long long i);",
                      f"#define TCG_{up}_OPS {info['arithmetic_ops']}",
                      f"#define TCG_{up}_N_IN {len(info['inputs'])}",
                      f"#define TCG_{up}_N_OUT {len(info['outputs'])}", ""]
    # the function table of the test program (sizes from the manifest)
    lines += ["#ifdef TCG_FUNCTION_TABLE",
              "typedef struct tcg_entry {",
              "    const char *name;",
              "    int (*fn)(const double **, double **, long long *, double *, int);",
              "    int (*work)(long long *, long long *, long long *, long long *);",
              "    long long (*n_in)(void), (*n_out)(void);",
              "    const long long *(*sparsity_in)(long long), *(*sparsity_out)(long long);",
              "    int n_inputs, n_outputs;",
              "    int in_sizes[8], out_sizes[8];",
              "    long ops;",
              "} tcg_entry;",
              "static const tcg_entry TCG_FUNCTIONS[] = {"]
    for name in REFERENCE_FUNCTIONS:
        info = man["functions"][name]
        ins = ", ".join(str(k) for _, k in info["inputs"])
        outs = ", ".join(str(k) for _, k in info["outputs"])
        lines.append(f"    {{\"{name}\", tcg_{name}, tcg_{name}_work, tcg_{name}_n_in, tcg_{name}_n_out, "
                     f"tcg_{name}_sparsity_in, tcg_{name}_sparsity_out, {len(info['inputs'])}, "
                     f"{len(info['outputs'])}, {{{ins}}}, {{{outs}}}, {info['arithmetic_ops']}L}},")
    lines += ["};", f"#define TCG_N_FUNCTIONS {len(REFERENCE_FUNCTIONS)}", "#endif", "", "#endif /* TC_GENERATED_H */", ""]
    return "\n".join(lines), sizes


def write_sources(out: Path, export_info: str) -> dict:
    """Copy the generated C, write the wrappers, headers and build files into out; returns facts."""
    man = manifest()
    (out / "generated").mkdir(parents=True)
    texts, hashes = {}, {}
    for module in MODULES:
        src = GENERATED / f"{module}.c"
        shutil.copyfile(src, out / "generated" / src.name)
        texts[module] = src.read_text()
        hashes[f"generated/{module}.c"] = _sha256(src)
        missing = [n for n in MODULES[module] if man["functions"].get(n, {}).get("file") != src.name]
        if missing:
            raise ExportError(f"generated/manifest.json does not place {missing} in {src.name}")
        (out / f"tcg_{module}.c").write_text(_wrapper(module, _exported_symbols(texts[module]),
                                                        hashes[f"generated/{module}.c"]))
    header, sizes = _generated_header(texts, man)
    (out / "tc_generated.h").write_text(header)
    work = [max(sizes[name][i] for name in LIBRARY_CALLS) for i in range(4)]
    ops = {name: int(man["functions"][name]["arithmetic_ops"]) for name in STEP_CALLS}
    values = {"EXPORT_INFO": export_info, "OPS_CONTROL": ops["control"], "OPS_ATTITUDE": ops["attitude"],
              "OPS_OBSERVER_RHS": ops["observer_rhs"], "OPS_HANDWRITTEN": HANDWRITTEN_OPS,
              "WORK_ARG": work[0], "WORK_RES": work[1], "WORK_IW": work[2], "WORK_W": work[3]}
    generated_ops = sum(ops[name] * n for name, n in STEP_CALLS.items())
    values.update(OPS_GENERATED=generated_ops, OPS_TOTAL=generated_ops + HANDWRITTEN_OPS)
    for src in sorted(TEMPLATE.iterdir()):
        if src.name.startswith(".") or src.name == "__pycache__" or not src.is_file():
            continue
        if src.name.endswith(".in"):
            (out / src.name[:-3]).write_text(_render(src.read_text(), values))
        else:
            shutil.copyfile(src, out / src.name)
    return {"source_sha256": hashes, "work_sizes": dict(zip(("arg", "res", "iw", "w"), work)),
            "ops_per_step": {"generated": generated_ops, "handwritten": HANDWRITTEN_OPS,
                             "total": generated_ops + HANDWRITTEN_OPS,
                             "by_function": {n: {"ops": ops[n], "calls": c} for n, c in STEP_CALLS.items()}}}


# --------------------------------------------------------------------------------------------
# The command.
# --------------------------------------------------------------------------------------------

def export_config(config: str | None = None, sets=(), case: str = "a") -> dict:
    """The resolved configuration of an export: the sampled mode is forced, feedback must be observer."""
    from .config import ConfigError

    cfg = load_config(config, list(sets) + ['sim.mode="sampled"'], case)
    if cfg["sim"]["feedback"] != "observer":
        raise ConfigError("sim.feedback: the exported controller closes the loop on the observer; "
                          "set sim.feedback = \"observer\"")
    if cfg["controller"].get("kind", "decoupling") != "decoupling":
        raise ConfigError(f"controller.kind = {cfg['controller']['kind']!r}: only the paper's law "
                          "(\"decoupling\") is exported")
    if float(cfg["observer"].get("attitude_filter_gain", 0.0)) != 0.0:
        raise ConfigError("observer.attitude_filter_gain: the exported controller uses W_R directly "
                          "(the paper's Sec. IV); set it to 0")
    return cfg


def check_out(out: Path) -> None:
    """Refuse an out directory that is a file or a non-empty directory other than an export."""
    from .results import OutDirError
    if not out.exists():
        return
    if not out.is_dir():
        raise OutDirError(f"output directory {str(out)!r} exists and is not a directory")
    if not any(out.iterdir()):
        return
    marker = out / MARKER
    try:
        ok = marker.is_file() and "tethered_sim_export" in json.loads(marker.read_text())
    except (OSError, ValueError):
        ok = False
    if not ok:
        raise OutDirError(f"output directory {str(out)!r} is not empty and not a previous export "
                          f"(no {MARKER}); refusing to replace it (choose another --out)")


def export(out_dir, cfg: dict, case: str = "a", points: int = DEFAULT_POINTS, progress=None) -> dict:
    """Write the C library into out_dir (atomically: a temporary sibling renamed at the end)."""
    from .results import _replace_dir, _sibling
    say = progress or (lambda msg: None)
    out = Path(out_dir)
    check_out(out)
    say(f"reference run: {cfg['sim']['duration']:g} s, sampled at {cfg['sim']['control_rate']:g} Hz")
    rec = record_run(cfg)
    if rec.status != "ok":
        say(f"warning: the reference run stopped early: {rec.status}; the reference vectors cover "
            f"the run up to there and the example should stop at the same step")
    say(f"reference vectors: {min(points, rec.stop_step)} points")
    ref = reference_blocks(rec, cfg, points)
    task = task_blocks(rec, cfg)
    stamp = manifest().get("stamp")
    info = f"case {case}, generated/ stamp {stamp}, tethered-sim format {FORMAT_VERSION}"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = _sibling(out, "tmp")
    tmp.mkdir()
    try:
        facts = write_sources(tmp, info)
        (tmp / "data").mkdir()
        write_data(tmp / "data" / "reference.bin", ref)
        write_data(tmp / "data" / "task.bin", task)
        summary = {"tethered_sim_export": FORMAT_VERSION, "case": case,
                   "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                   "generated_stamp": stamp, **facts, "reference_points": int(ref["step:k"].size),
                   "python_status": rec.status, "python_metrics": rec.metrics, "config": cfg}
        (tmp / MARKER).write_text(json.dumps(summary, indent=2, sort_keys=True, default=float) + "\n")
        _replace_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return summary


def add_parser(sub) -> None:
    """The `export` subcommand (registered in tethered_sim.cli.SUBCOMMANDS)."""
    from .cli import _add_config_inputs

    p = sub.add_parser("export", help="write the controller as a self-contained C99 library",
                       description="Write the observer-based controller (attitude reconstruction, "
                                   "observer, control law, flat map) as a self-contained C99 library with "
                                   "a Makefile, a CMakeLists.txt, a closed-loop example of the task and a "
                                   "test program replaying reference vectors of a sampled-mode run. The "
                                   "configuration (parameters, gains, task) is that of `run`; the mode is "
                                   "always sampled (at sim.control_rate).")
    _add_config_inputs(p, "a")
    p.add_argument("--out", default="export", metavar="DIR", help="output directory (default: export)")
    p.add_argument("--points", type=int, default=DEFAULT_POINTS, metavar="N",
                   help=f"reference points along the run for the C test (default {DEFAULT_POINTS})")
    p.set_defaults(func=cmd_export)


def cmd_export(args) -> int:
    from .cli import PROG, _fail

    if args.points < 1:
        return _fail("--points: needs at least 1 reference point")
    try:
        cfg = export_config(args.config, args.set or [], args.case)
        check_out(Path(args.out))
    except ValueError as exc:
        return _fail(exc)
    try:
        summary = export(args.out, cfg, args.case, args.points,
                         progress=lambda msg: print(f"{PROG} export: {msg}", file=sys.stderr))
    except ValueError as exc:            # InputError (infeasible plan), OutDirError
        return _fail(exc)
    except ExportError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"{PROG}: error: cannot write the export to {args.out!r}: {exc}", file=sys.stderr)
        return 1
    ops = summary["ops_per_step"]
    size = sum(f.stat().st_size for f in Path(args.out).rglob("*") if f.is_file())
    print(f"exported the C controller to {args.out} ({size / 1e6:.1f} MB, {summary['reference_points']} "
          f"reference points)")
    print(f"one controller step: {ops['total']} arithmetic ops ({ops['generated']} generated: "
          + ", ".join(f"{n} {v['calls']} x {v['ops']}" for n, v in ops["by_function"].items())
          + f"; {ops['handwritten']} hand-written)")
    print(f"next: make -C {args.out} test   (build, replay the reference vectors, time one step)")
    print(f"      make -C {args.out} example (the task in closed loop in C, errors vs the Python run)")
    return 0
