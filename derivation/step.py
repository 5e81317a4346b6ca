"""The fused simulation step: sensors, observer (21), law (16)-(18), compensator, truth, RK4.

Built from the generated functions (CasADi graph composition, no SymPy), so the
simulator's Python loop makes one call per chunk of CHUNK steps.

Layouts (tethered_sim/sim.py mirrors them):
  x   (13) truth state: p_R, v_R (world), quaternion (scalar first), w_R (body)
  c   (32) controller state: f_R, f_R_dot, tau_W_bar, tau_W_bar_dot | z_hat (6) | s_int (5) |
           u_hold (5; continuous: f_R, tau_R, tau_W_bar applied at the last step; sampled: the held
           u_bar) | meas (12, sampled: held l, phi, delta, acc, gyro, mag)
  exo (75) per time: platform as the controller knows it (33) | p_C, p_C_dot, p_C_ddot (9, world) |
           true R_C (9) | true w_C (3) | y_d (21)
  noise (12): additive sensor errors (bias + noise) of l, phi, delta, acc, gyro, mag
  par (43): params_nom (6) | params_truth (9) | gains (21) | hgo (2) | h_W (3) | feedback_observer | stop_on_slack
  log (34): x (13) | q, q_dot (6) | f_L | psi | u applied (5) | z_hat (6) | w_8 | psi_hat
  diag (6): min f_L, min f_R, min l, min cos(delta), min w_8, min |s_1 x h|
  flags (13, sampled mode): update the controller at this step | take a fresh sample of each channel
  code: 1 slack link, 2 thrust <= 0, 4 singular configuration, 8 non-finite (bit sum)
"""
from __future__ import annotations

import casadi as ca

N_X, N_C, N_EXO, N_NOISE, N_PAR, N_LOG, N_DIAG, N_FLAGS = 13, 32, 75, 12, 43, 34, 6, 13
CHUNK = 50
L_MIN, COS_DELTA_MIN, W8_MIN, PARALLEL_MIN = 1e-3, 1e-3, 1e-9, 1e-6


def _split_par(par):
    return dict(nom=par[0:6], truth=par[6:15], gains=par[15:36], hgo=par[36:38], h_W=par[38:41],
                fb=par[41], stop_on_slack=par[42])


def _split_exo(exo):
    return dict(plat=exo[0:33], plat_w=exo[33:42], R_C=exo[42:51], w_C=exo[51:54], yd=exo[54:75])


def build(fn: dict[str, ca.Function]) -> list[ca.Function]:
    """Step functions from the generated building blocks `fn` (by name)."""
    x = ca.SX.sym("x", N_X)
    c = ca.SX.sym("c", N_C)
    exo = ca.SX.sym("exo", N_EXO)
    noise = ca.SX.sym("noise", N_NOISE)
    par = ca.SX.sym("par", N_PAR)
    P, E = _split_par(par), _split_exo(exo)
    comp, z_hat, s_int, u_hold = c[0:4], c[4:10], c[10:15], c[15:20]

    # Truth at this instant: link coordinates, attitude, the thrust and winch inputs held.
    o = P["truth"][6:9]
    q, q_dot, R_R = fn["relative"](x, E["plat_w"][0:3], E["plat_w"][3:6], E["R_C"], E["w_C"], o)

    def sensors(tau_for_acc):
        u_acc = ca.vertcat(comp[0], tau_for_acc, comp[2])
        _, _, acc, _, _ = fn["truth"](x, u_acc, E["plat_w"], P["truth"])
        R = ca.reshape(R_R, 3, 3).T
        return ca.vertcat(q, acc, x[10:13], R.T @ P["h_W"]) + noise

    def control(meas):
        """Observer attitude, estimates, law; returns the pieces a stage needs."""
        R_hat, w8, s1h = fn["attitude"](E["R_C"], meas[1:3], meas[3:6], meas[9:12], comp[0],
                                        P["nom"][0], P["h_W"])
        x_hat = ca.vertcat(z_hat[0], z_hat[2], z_hat[4], z_hat[1], z_hat[3], z_hat[5], R_hat,
                           meas[6:9], comp)
        x_true = ca.vertcat(q, q_dot, R_R, x[10:13], comp)
        x_used = P["fb"] * x_hat + (1 - P["fb"]) * x_true
        u_bar, xi = fn["control"](x_used, E["plat"], E["yd"], s_int, P["gains"], P["nom"])
        return R_hat, w8, s1h, u_bar, xi

    def psi_of(Rflat):
        return ca.atan2(Rflat[3], Rflat[0])

    # ---- continuous stage: everything evaluated at this instant ------------------------
    meas = sensors(u_hold[1:4])        # accelerometer: tau_R of the previous step (offset case)
    R_hat, w8, s1h, u_bar, xi = control(meas)
    u = ca.vertcat(comp[0], u_bar[1:4], comp[2])
    x_dot, f_L, _, l_t, _ = fn["truth"](x, u, E["plat_w"], P["truth"])
    z_dot = fn["observer_rhs"](z_hat, R_hat, ca.vertcat(comp[0], comp[2]), E["plat"], meas[0:3],
                               P["nom"], P["hgo"])
    comp_dot = ca.vertcat(comp[1], u_bar[0], comp[3], u_bar[4])
    c_dot = ca.vertcat(comp_dot, z_dot, xi, ca.SX.zeros(5 + 12))
    log = ca.vertcat(x, q, q_dot, f_L, psi_of(R_R), u, z_hat, w8, psi_of(R_hat))
    cos_delta = ca.cos(q[2])
    diag = ca.vertcat(f_L, comp[0], q[0], cos_delta, w8, s1h)
    stage = ca.Function("stage", [x, c, exo, noise, par], [x_dot, c_dot, log, diag, u],
                        ["x", "c", "exo", "noise", "par"], ["x_dot", "c_dot", "log", "diag", "u"],
                        {"cse": True})

    # ---- sampled update: sensors held, law evaluated, u_bar held (zero-order hold) ----------
    # At an update the law's output u_bar is held until the next one; the compensator
    # integrates it exactly between sim steps, the observer is advanced over T_c by RK4
    # with the measurements of the update held.
    flags = ca.SX.sym("flags", N_FLAGS)  # update controller | sample each of the 12 channels
    T_c = ca.SX.sym("T_c")
    fresh = sensors(u_hold[1:4])
    sel = flags[1:13]
    meas_s = sel * fresh + (1 - sel) * c[20:32]
    R_hat_s, w8_s, s1h_s, u_bar_s, xi_s = control(meas_s)
    fu = ca.vertcat(comp[0], comp[2])

    def obs(zz):
        return fn["observer_rhs"](zz, R_hat_s, fu, E["plat"], meas_s[0:3], P["nom"], P["hgo"])

    k1 = obs(z_hat)
    k2 = obs(z_hat + T_c / 2 * k1)
    k3 = obs(z_hat + T_c / 2 * k2)
    k4 = obs(z_hat + T_c * k3)
    z_next = z_hat + T_c / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    up = flags[0]
    c_upd = ca.vertcat(comp, up * z_next + (1 - up) * z_hat, s_int + up * T_c * xi_s,
                       up * u_bar_s + (1 - up) * u_hold, meas_s)
    update = ca.Function("sample_update", [x, c, exo, noise, par, flags, T_c], [c_upd, w8_s, s1h_s, R_hat_s],
                         ["x", "c", "exo", "noise", "par", "flags", "T_c"],
                         ["c_next", "w_8", "s1_x_h", "R_hat"], {"cse": True})

    # Truth stage at time tau into the step with u_bar held (sampled mode): the compensator
    # polynomial gives f_R(tau), tau_W_bar(tau); and the truth outputs for the log.
    tau = ca.SX.sym("tau")
    comp_tau = _compensator(comp, u_hold, tau)
    u_tau = ca.vertcat(comp_tau[0], u_hold[1:4], comp_tau[2])
    x_dot_h, f_L_h, _, _, _ = fn["truth"](x, u_tau, E["plat_w"], P["truth"])
    held = ca.Function("held_stage", [x, c, exo, par, tau], [x_dot_h, f_L_h], {"cse": True})
    truth_out = ca.Function("truth_out", [x, exo, par], [ca.vertcat(q, q_dot, psi_of(R_R)), ca.cos(q[2])],
                            {"cse": True})

    return [stage, update, held, truth_out] + _steps(stage, update, held, truth_out)


def _compensator(comp, u_bar, tau):
    """Double integrators f_R, tau_W_bar driven by the held u_bar[0], u_bar[4], advanced by tau."""
    return ca.vertcat(comp[0] + tau * comp[1] + tau**2 / 2 * u_bar[0], comp[1] + tau * u_bar[0],
                      comp[2] + tau * comp[3] + tau**2 / 2 * u_bar[4], comp[3] + tau * u_bar[4])


def _normalize(xn):
    qn = xn[6:10] / ca.norm_2(xn[6:10])
    return ca.vertcat(xn[0:6], qn, xn[10:13])


def _code(diag_min, stop_on_slack, xn, cn, log):
    # NaN or inf anywhere makes the sum NaN or inf; |s| < inf is false for both. (Not s - s == 0:
    # CasADi simplifies s - s to 0.)
    s = ca.sum1(xn) + ca.sum1(cn) + ca.sum1(log) + ca.sum1(diag_min)
    nonfinite = ca.logic_not(ca.fabs(s) < ca.inf)
    singular = ca.logic_or(ca.logic_or(diag_min[2] < L_MIN, diag_min[3] < COS_DELTA_MIN),
                           ca.logic_or(diag_min[4] < W8_MIN, diag_min[5] < PARALLEL_MIN))
    return (stop_on_slack * (diag_min[0] <= 0) + 2 * (diag_min[1] <= 0) + 4 * singular + 8 * nonfinite)


def _steps(stage, update, held, truth_out):
    x = ca.MX.sym("x", N_X)
    c = ca.MX.sym("c", N_C)
    ea, eb, ec = (ca.MX.sym(n, N_EXO) for n in ("exo_a", "exo_b", "exo_c"))
    noise = ca.MX.sym("noise", N_NOISE)
    par = ca.MX.sym("par", N_PAR)
    dt = ca.MX.sym("dt")
    # continuous: RK4 over controller, compensator, observer and truth together
    k1x, k1c, log, d1, u1 = stage(x, c, ea, noise, par)
    k2x, k2c, _, d2, _ = stage(x + dt / 2 * k1x, c + dt / 2 * k1c, eb, noise, par)
    k3x, k3c, _, d3, _ = stage(x + dt / 2 * k2x, c + dt / 2 * k2c, eb, noise, par)
    k4x, k4c, _, d4, _ = stage(x + dt * k3x, c + dt * k3c, ec, noise, par)
    xn = _normalize(x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x))
    cn = c + dt / 6 * (k1c + 2 * k2c + 2 * k3c + k4c)
    cn = ca.vertcat(cn[0:15], u1, cn[20:32])                       # u_hold: applied at t
    dmin = ca.fmin(ca.fmin(d1, d2), ca.fmin(d3, d4))
    code = _code(dmin, par[42], xn, cn, log)
    names_in = ["x", "c", "exo_a", "exo_b", "exo_c", "noise", "par", "dt"]
    names_out = ["x_next", "c_next", "log", "code", "diag"]
    cont = ca.Function("step_continuous", [x, c, ea, eb, ec, noise, par, dt], [xn, cn, log, code, dmin],
                       names_in, names_out)

    # sampled: optional controller update at t, then RK4 of the truth with inputs held
    flags = ca.MX.sym("flags", N_FLAGS)
    T_c = ca.MX.sym("T_c")
    cu, w8, s1h, R_hat = update(x, c, ea, noise, par, flags, T_c)
    h1, f1 = held(x, cu, ea, par, 0)
    h2, f2 = held(x + dt / 2 * h1, cu, eb, par, dt / 2)
    h3, f3 = held(x + dt / 2 * h2, cu, eb, par, dt / 2)
    h4, f4 = held(x + dt * h3, cu, ec, par, dt)
    xs = _normalize(x + dt / 6 * (h1 + 2 * h2 + 2 * h3 + h4))
    u_bar_h = cu[15:20]
    cu_next = ca.vertcat(_compensator(cu[0:4], u_bar_h, dt), cu[4:32])
    # log at t: the state, the inputs applied from t on, the estimates available at t
    qqp, cos_delta = truth_out(x, ea, par)
    u_applied = ca.vertcat(cu[0], u_bar_h[1:4], cu[2])
    log_s = ca.vertcat(x, qqp[0:6], f1, qqp[6], u_applied, c[4:10], w8, ca.atan2(R_hat[3], R_hat[0]))
    fl_min = ca.fmin(ca.fmin(f1, f2), ca.fmin(f3, f4))
    dmin_s = ca.vertcat(fl_min, u_applied[0], qqp[0], cos_delta, w8, s1h)
    code_s = _code(dmin_s, par[42], xs, cu_next, log_s)
    samp = ca.Function("step_sampled", [x, c, ea, eb, ec, noise, par, dt, flags, T_c],
                       [xs, cu_next, log_s, code_s, dmin_s], names_in + ["flags", "T_c"], names_out)
    return [cont, samp, _chunk("chunk_continuous", cont), _chunk("chunk_sampled", samp)]


def _chunk(name: str, step: ca.Function) -> ca.Function:
    """CHUNK steps in one call: x, c accumulated; per-step inputs and outputs stacked as columns."""
    acc = step.mapaccum(name + "_acc", CHUNK, [0, 1], [0, 1], {})
    ins = [ca.MX.sym(acc.name_in(i), acc.size_in(i)) for i in range(acc.n_in())]
    return ca.Function(name, ins, acc(*ins), [step.name_in(i) for i in range(step.n_in())],
                       [step.name_out(i) for i in range(step.n_out())])
