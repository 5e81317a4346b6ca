"""The reference run of the export (the simulator's sampled-mode loop, every step's state recorded),
a numpy re-implementation of tc_step, and the reference vectors and task rows the C programs replay."""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..errors import ExportError
from ..layout import C, COMP, EXO, FLAGS, MEAS, PAR, PLATFORM, TRUTH_PARAMS, U_BAR, Z_HAT
from ..native import function
from ..physics.observer import hgo_gains
from ..sim import Prepared, finish, loop, prepare
from ..sim.log import OUTPUTS
from ..sim.loop import Record

REFERENCE_FUNCTIONS = ("attitude", "observer_rhs", "control", "decoupling", "model", "flatness",
                       "truth", "relative")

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


# --------------------------------------------------------------------------------------------
# The reference run: the simulator's sampled-mode chunk loop, recording every step's state.
# --------------------------------------------------------------------------------------------

@dataclass
class Recorded:
    p: Prepared          # its inputs as whole-run tables (p.E_int, ...: the task file replays them)
    x: np.ndarray        # (n_steps + 1, X.size) truth state at t_k
    c: np.ndarray        # (n_steps + 1, C.size) controller state at t_k (before step k)
    status: str          # "ok" or why and when the run stopped (tethered_sim.sim wording)
    stop_step: int       # n_steps, or the step at which it stopped
    metrics: dict


def record_run(cfg: dict) -> Recorded:
    """Run cfg (sampled mode) through the simulator's loop and keep x_k, c_k of every step.

    The export replays every step, so this run's memory grows with its duration: the inputs as
    whole-run tables and every step's state (about 1.6 kB per step)."""
    p = prepare(cfg)
    if not p.sampled:
        raise ExportError("the reference run must be in sampled mode")
    p.tables()                                   # the task file needs them: the loop reads these
    rec = Record(p)
    t0 = time.perf_counter()
    trace = loop(p, record=rec)
    r = finish(p, trace, t0, 0.0)
    n = p.n_steps
    return Recorded(p, rec.x[:n + 1], rec.c[:n + 1], r.status, trace.stop_step, r.metrics)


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


def _x_hat(z, R_hat, gyro, comp) -> np.ndarray:
    """x_bar fed back: the observer's (l, phi, delta), their rates, W_R, the gyroscope, the compensator."""
    zb = Z_HAT.split(z)
    return np.concatenate([zb["l"], zb["phi"], zb["delta"], zb["l_dot"], zb["phi_dot"], zb["delta_dot"], R_hat,
                           gyro, comp])


def _attitude_inputs(plat, meas, comp, model, h_W) -> list:
    """The inputs of the generated `attitude` (W_R, w_8): R_C, (w_3, w_4), w_5, w_7, f_R, m_R, h^W."""
    m = MEAS.split(meas)
    return [plat[PLATFORM["R_C"]], np.concatenate([m["encoder_phi"], m["encoder_delta"]]), m["accelerometer"],
            m["magnetometer"], COMP.split(comp)["f_R"], model[0:1], h_W]


def _w_z(meas) -> np.ndarray:
    m = MEAS.split(meas)
    return np.concatenate([m["encoder_l"], m["encoder_phi"], m["encoder_delta"]])


def _call(name: str, *args) -> list[np.ndarray]:
    res = function(name).call([np.asarray(a, dtype=float).ravel() for a in args])
    return [np.asarray(r, dtype=float).ravel() for r in res]


def reference_step(state: np.ndarray, meas: np.ndarray, plat: np.ndarray, yd: np.ndarray, dt: float,
                   model: np.ndarray, gains: np.ndarray, hgo: np.ndarray, h_W: np.ndarray, r_W: float):
    """tc_step in numpy on the generated functions, with the same order of operations as the C.

    state = (comp (4), z_hat (6), s_int (5)); meas = (l, phi, delta, acc, gyro, mag).
    Returns (state after (23): comp, z_hat, s_int, u_bar, tau_R; output vector (38), OUTPUT_FIELDS).
    """
    comp, z, s_int = state[C["comp"]], state[C["z_hat"]], state[C["s_int"]]
    R_hat, w8, s1h = _call("attitude", *_attitude_inputs(plat, meas, comp, model, h_W))
    x_hat = _x_hat(z, R_hat, MEAS.split(meas)["gyroscope"], comp)
    u_bar, xi = _call("control", x_hat, plat, yd, s_int, gains, model)
    k = COMP.split(comp)
    f_tau = np.concatenate([k["f_R"], k["tau_W_bar"]])

    def obs(zz):
        return _call("observer_rhs", zz, R_hat, f_tau, plat, _w_z(meas), model, hgo)[0]

    half = dt / 2
    k1 = obs(z)
    k2 = obs(z + half * k1)
    k3 = obs(z + half * k2)
    k4 = obs(z + dt * k3)
    z_next = z + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    s_next = s_int + dt * xi
    (f_R,), (f_R_dot,), (tau_W_bar,), (tau_W_bar_dot,) = k["f_R"], k["f_R_dot"], k["tau_W_bar"], k["tau_W_bar_dot"]
    ub = U_BAR.split(u_bar)
    (f_R_ddot,), tau_R, (tau_W_bar_ddot,) = ub["f_R_ddot"], ub["tau_R"], ub["tau_W_bar_ddot"]
    comp_next = COMP.pack(f_R=f_R + dt * f_R_dot + dt * dt / 2 * f_R_ddot, f_R_dot=f_R_dot + dt * f_R_ddot,
                          tau_W_bar=tau_W_bar + dt * tau_W_bar_dot + dt * dt / 2 * tau_W_bar_ddot,
                          tau_W_bar_dot=tau_W_bar_dot + dt * tau_W_bar_ddot)
    after = np.concatenate([comp_next, z_next, s_next, u_bar, tau_R])
    out = np.concatenate([[f_R], tau_R, [tau_W_bar * r_W, tau_W_bar, f_R_dot, f_R_ddot, tau_W_bar_dot, tau_W_bar_ddot],
                          u_bar, xi, z, R_hat, w8, [np.arctan2(R_hat[3], R_hat[0])], s1h])
    assert after.size == N_STATE_VECTOR and out.size == N_OUTPUT_VECTOR
    return after, out


# --------------------------------------------------------------------------------------------
# Data: the reference vectors and the example's inputs.
# --------------------------------------------------------------------------------------------

def _function_inputs(rec: Recorded, k: int) -> dict:
    """Inputs of every reference function at step k of the recorded run (a controller update)."""
    p = rec.p
    P = PAR.split(p.par)
    model, gains, hgo, h_W = P["params_nom"], P["gains"], P["hgo"], P["h_W"]
    truth_par = P["params_truth"]
    e = EXO.split(p.E_int[k])
    plat, yd = e["platform"], e["yd"]
    plat_w = np.concatenate([e["p_C"], e["p_C_dot"], e["p_C_ddot"]])
    now, x = C.split(rec.c[k]), rec.x[k]
    meas = C.split(rec.c[k + 1])["meas"]        # the held measurements the update used
    comp, z, s_int = now["comp"], now["z_hat"], now["s_int"]
    att = _attitude_inputs(plat, meas, comp, model, h_W)
    R_hat, _, _ = _call("attitude", *att)
    x_hat = _x_hat(z, R_hat, MEAS.split(meas)["gyroscope"], comp)
    k_ = COMP.split(comp)
    u_held = U_BAR.split(now["u_hold"])          # tau_R of the law's held u_bar
    return {
        "attitude": att,
        "observer_rhs": [z, R_hat, np.concatenate([k_["f_R"], k_["tau_W_bar"]]), plat, _w_z(meas), model, hgo],
        "control": [x_hat, plat, yd, s_int, gains, model],
        "decoupling": [x_hat, plat, model],
        "model": [x_hat, plat, model],
        "flatness": [yd, plat, model],
        "truth": [x, np.concatenate([k_["f_R"], u_held["tau_R"], k_["tau_W_bar"] * P["tau_scale"]]), plat_w,
                  truth_par],
        "relative": [x, e["p_C"], e["p_C_dot"], e["R_C"], e["w_C"], TRUTH_PARAMS.split(truth_par)["o"]],
    }


def reference_points(rec: Recorded, n: int) -> np.ndarray:
    """~n controller updates spread evenly over the run (before the step it stopped at, if any)."""
    n_c = int(round(rec.p.T_c / rec.p.dt))
    upd = np.flatnonzero(rec.p.flags[:max(0, rec.stop_step - n_c + 1), FLAGS.index("update")] > 0.5)  # whole period ran
    if upd.size == 0:
        raise ExportError(f"the reference run stopped before its first controller update ({rec.status})")
    pick = np.unique(np.round(np.linspace(0, upd.size - 1, min(n, upd.size))).astype(int))
    return upd[pick]


def reference_blocks(rec: Recorded, cfg: dict, points: int) -> dict:
    p = rec.p
    ks = reference_points(rec, points)
    P = PAR.split(p.par)
    model, gains, hgo, h_W = P["params_nom"], P["gains"], P["hgo"], P["h_W"]
    r_W = float(cfg["winch"]["r_W"])
    blocks = {"params": params_vector(cfg), "expect:gains": gains, "expect:hgo": hgo, "expect:model": model}
    # gains from other poles (with and without integral action), against tethered_sim.physics.control.Gains
    from ..physics.control import Gains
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
        c_now, e = rec.c[k], EXO.split(p.E_int[k])
        meas = C.split(rec.c[k + 1])["meas"]
        state = c_now[:C["s_int"].stop]            # comp, z_hat, s_int: the tc_state the C test starts from
        after, out = reference_step(state, meas, e["platform"], e["yd"], p.T_c, model, gains, hgo, h_W, r_W)
        step_in.append(np.concatenate([state, meas, e["platform"], e["yd"], [p.T_c]]))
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
    # of the platform (exo block platform), as tc_step does
    n_c = int(round(p.T_c / p.dt))
    blocks["sim:after"] = rec.c[ks + n_c][:, :C["u_hold"].stop]
    return blocks


def task_blocks(rec: Recorded, cfg: dict) -> dict:
    """The example's inputs: run settings, parameters, initial state and the exogenous rows."""
    p = rec.p
    n = p.n_steps
    E, H = p.E_int[:n + 1], p.E_half[:n]
    P = PAR.split(p.par)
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
                1.0 if cfg["sim"]["on_slack"] == "stop" else 0.0, P["tau_scale"][0]],
        "params": params_vector(cfg),
        "truth_params": P["params_truth"],
        "x0": p.x0,
        "c0": p.c0,
        # platform (33) | p_C, p_C_dot, p_C_ddot | yd
        "exo": np.hstack([E[:, EXO["platform"]], E[:, EXO["p_C"]], E[:, EXO["p_C_dot"]], E[:, EXO["p_C_ddot"]],
                          E[:, EXO["yd"]]]),
        # p_C, p_C_dot, p_C_ddot at t_k + dt/2
        "exo_half": np.hstack([H[:, EXO["p_C"]], H[:, EXO["p_C_dot"]], H[:, EXO["p_C_ddot"]]]),
        "python_errors": np.array(err),
        # the truth state where the Python run ended (at the failing step if it stopped early)
        "python_x_final": rec.x[rec.stop_step],
        "python_stop": [0.0 if rec.status == "ok" else 1.0, rec.stop_step],
    }
    plat = E[:, EXO["platform"]]
    if not (np.array_equal(E[:, EXO["R_C"]], plat[:, PLATFORM["R_C"]])
            and np.array_equal(E[:, EXO["w_C"]], plat[:, PLATFORM["w_C"]])):
        blocks["exo_frame"] = np.hstack([E[:, EXO["R_C"]], E[:, EXO["w_C"]]])   # true R_C, w_C (w_1 has errors)
    fresh = p.flags[:n, FLAGS["fresh"]]
    errors = p.errors[:n]
    if np.any(errors != 0.0) or np.any(fresh < 0.5):
        blocks["sensor_errors"] = errors
        blocks["sensor_fresh"] = fresh
    return blocks


