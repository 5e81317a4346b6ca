"""The fused simulation step: sensors, observer (21), controller, compensator, truth, RK4.

Built from the generated functions (CasADi graph composition, no SymPy), then
expanded into one flat SX function per step, so the simulator's Python loop makes
one call per chunk of CHUNK steps; derivation/batch.py writes the same steps for
several runs at once (SIMD across runs, for sweeps).

Layouts (tethered_sim/sim.py mirrors them):
  x   (13) truth state: p_R, v_R (world), quaternion (scalar first), w_R (body)
  c   (36) controller state: f_R, f_R_dot, tau_W_bar, tau_W_bar_dot (compensator) | z_hat (6) |
           s_int (5) | u_hold (5) | meas (12) | q_att (4)
           u_hold: continuous: the input applied at the last step; sampled: what the controller
           holds (decoupling law: u_bar; baseline: u). meas: the held measurements (sampled).
           q_att: attitude filter state (quaternion), used when par[44] > 0.
  The observer (W_R, sigma) and the law read the controller's copy of the platform (w_1, exo 0:33);
  the truth reads the exact platform (exo 33:54).
  exo (75) per time: platform as the controller knows it (33) | p_C, p_C_dot, p_C_ddot (9, world) |
           true R_C (9) | true w_C (3) | y_d (21)
  noise (12): additive sensor errors (bias + noise) of l, phi, delta, acc (3), gyro (3), mag (3)
  par (45): params_nom (6) | params_truth (9: m_R, J_R, J_W_bar, g, link offset) | gains (21) |
           hgo (2) | h_W (3) | feedback_observer | stop_on_slack | winch torque scale r_W,nom/r_W,true |
           attitude filter gain k_att [1/s] (0: W_R used directly, as in the paper)
  flags (13, sampled mode): update the controller at this step | take a fresh sample of each channel
  log (34): x (13) | q, q_dot (6) | f_L | psi | u applied (5) | z_hat (6) | w_8 | psi_hat
  diag (6): min f_L, min f_R, min l, min cos(delta), min w_8, min |s_1 x h|
  code: 1 slack link, 2 thrust <= 0, 4 singular configuration, 8 non-finite (bit sum)
"""
from __future__ import annotations

import casadi as ca

N_X, N_C, N_EXO, N_NOISE, N_PAR, N_LOG, N_DIAG, N_FLAGS = 13, 36, 75, 12, 45, 34, 6, 13
CHUNK = 50
L_MIN, COS_DELTA_MIN, W8_MIN, PARALLEL_MIN = 1e-3, 1e-3, 1e-9, 1e-6


def _split_par(par):
    return dict(nom=par[0:6], truth=par[6:15], gains=par[15:36], hgo=par[36:38], h_W=par[38:41],
                fb=par[41], stop_on_slack=par[42], tau_scale=par[43], k_att=par[44])


def _split_exo(exo):
    return dict(plat=exo[0:33], plat_w=exo[33:42], R_C=exo[42:51], w_C=exo[51:54], yd=exo[54:75])


def quat_R(q):
    """Row-major R (9) of a unit quaternion (scalar first)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    return ca.vertcat(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y))


def quat_rate(q, w):
    """q_dot = 1/2 q (x) [0, w] for body rates w."""
    return 0.5 * ca.vertcat(-q[1] * w[0] - q[2] * w[1] - q[3] * w[2],
                            q[0] * w[0] + q[2] * w[2] - q[3] * w[1],
                            q[0] * w[1] + q[3] * w[0] - q[1] * w[2],
                            q[0] * w[2] + q[1] * w[1] - q[2] * w[0])


def attitude_filter_rate(q_att, R_meas, gyro, k):
    """Complementary filter on SO(3) (Mahony et al. [11]): R_hat_dot = R_hat [gyro + k vee(Pa(R_hat^T W_R))]x."""
    Rh = ca.reshape(quat_R(q_att), 3, 3).T
    Rm = ca.reshape(R_meas, 3, 3).T
    M = Rh.T @ Rm
    corr = 0.5 * ca.vertcat(M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1])
    return quat_rate(q_att, gyro + k * corr)


def _compensator(comp, u_bar, tau):
    """Double integrators f_R, tau_W_bar driven by the held u_bar[0], u_bar[4], advanced by tau."""
    return ca.vertcat(comp[0] + tau * comp[1] + tau**2 / 2 * u_bar[0], comp[1] + tau * u_bar[0],
                      comp[2] + tau * comp[3] + tau**2 / 2 * u_bar[4], comp[3] + tau * u_bar[4])


class Decoupling:
    """The law (16)-(18) with its dynamic compensator: the plant sees (f_R, tau_R, tau_W_bar)."""

    name = ""

    def __init__(self, fn):
        self.fn = fn

    def thrust_for_attitude(self, comp, u_hold):
        return comp[0]                       # the compensator state: no algebraic loop

    def law(self, x_used, E, P, s_int, w8):
        u_bar, xi = self.fn["control"](x_used, E["plat"], E["yd"], s_int, P["gains"], P["nom"])
        return u_bar, xi

    def applied(self, comp, held, tau):
        """Input applied tau after an update that chose `held` (continuous: tau = 0)."""
        c = _compensator(comp, held, tau)
        return ca.vertcat(c[0], held[1:4], c[2])

    def comp_rate(self, comp, held):
        return ca.vertcat(comp[1], held[0], comp[3], held[4])

    def applied_comp(self, comp, held, tau):
        return _compensator(comp, held, tau)


class Baseline(Decoupling):
    """Sec. V f: the hierarchical baseline; no compensator, its output u is applied directly."""

    name = "_baseline"

    def thrust_for_attitude(self, comp, u_hold):
        return u_hold[0]                     # the thrust applied at the previous step

    def law(self, x_used, E, P, s_int, w8):
        u = self.fn["baseline"](x_used, E["plat"], E["yd"], P["gains"], P["nom"], w8)
        xi = ca.vertcat(E["yd"][0] - x_used[0], E["yd"][5] - x_used[1], E["yd"][10] - x_used[2],
                        0, 0)
        return u, xi

    def applied(self, comp, held, tau):
        return held

    def comp_rate(self, comp, held):
        return ca.SX.zeros(4)

    def applied_comp(self, comp, held, tau):
        return comp


def build(fn: dict[str, ca.Function]) -> list[ca.Function]:
    """Step functions for the decoupling law (and the baseline, when generated)."""
    out = []
    kinds = [Decoupling(fn)] + ([Baseline(fn)] if "baseline" in fn else [])
    for kind in kinds:
        out += _build_kind(fn, kind)
    return out


def _build_kind(fn, K) -> list[ca.Function]:
    x = ca.SX.sym("x", N_X)
    c = ca.SX.sym("c", N_C)
    exo = ca.SX.sym("exo", N_EXO)
    noise = ca.SX.sym("noise", N_NOISE)
    par = ca.SX.sym("par", N_PAR)
    P, E = _split_par(par), _split_exo(exo)
    comp, z_hat, s_int, u_hold, q_att = c[0:4], c[4:10], c[10:15], c[15:20], c[32:36]
    params_t = P["truth"]

    def truth(u):
        """Truth dynamics with the commanded winch torque converted for the true drum radius."""
        return fn["truth"](x, ca.vertcat(u[0:4], u[4] * P["tau_scale"]), E["plat_w"], params_t)

    q, q_dot, R_R = fn["relative"](x, E["plat_w"][0:3], E["plat_w"][3:6], E["R_C"], E["w_C"], params_t[6:9])

    def sensors(u_prev):
        """Ideal measurements plus errors; the accelerometer uses the previous input (offset case)."""
        _, _, acc, _, _ = truth(u_prev)
        R = ca.reshape(R_R, 3, 3).T
        return ca.vertcat(q, acc, x[10:13], R.T @ P["h_W"]) + noise

    def estimate(meas, q_filter):
        """W_R, w_8 from the sensors; the attitude used (filtered when k_att > 0); the x_bar fed back."""
        R_meas, w8, s1h = fn["attitude"](E["plat"][0:9], meas[1:3], meas[3:6], meas[9:12],
                                         K.thrust_for_attitude(comp, u_hold), P["nom"][0], P["h_W"])
        use_filter = P["k_att"] > 0
        R_hat = ca.if_else(use_filter, quat_R(q_filter), R_meas)
        x_hat = ca.vertcat(z_hat[0], z_hat[2], z_hat[4], z_hat[1], z_hat[3], z_hat[5], R_hat,
                           meas[6:9], comp)
        x_true = ca.vertcat(q, q_dot, R_R, x[10:13], comp)
        x_used = P["fb"] * x_hat + (1 - P["fb"]) * x_true
        return R_meas, R_hat, w8, s1h, x_used

    def psi_of(Rflat):
        return ca.atan2(Rflat[3], Rflat[0])

    def observer_rate(zz, R_hat, u, meas):
        return fn["observer_rhs"](zz, R_hat, ca.vertcat(u[0], u[4]), E["plat"], meas[0:3], P["nom"], P["hgo"])

    # ---- continuous stage: everything evaluated at this instant ------------------------
    u_prev = K.applied(comp, u_hold, 0)      # thrust and winch now, tau_R of the last step
    meas = sensors(u_prev)
    R_meas, R_hat, w8, s1h, x_used = estimate(meas, q_att)
    held, xi = K.law(x_used, E, P, s_int, w8)
    u = K.applied(comp, held, 0)
    x_dot, f_L, _, _, _ = truth(u)
    z_dot = observer_rate(z_hat, R_hat, u, meas)
    q_att_dot = attitude_filter_rate(q_att, R_meas, meas[6:9], P["k_att"])
    c_dot = ca.vertcat(K.comp_rate(comp, held), z_dot, xi, ca.SX.zeros(5 + 12), q_att_dot)
    log = ca.vertcat(x, q, q_dot, f_L, psi_of(R_R), u, z_hat, w8, psi_of(R_hat))
    diag = ca.vertcat(f_L, u[0], q[0], ca.cos(q[2]), w8, s1h)
    stage = ca.Function("stage" + K.name, [x, c, exo, noise, par], [x_dot, c_dot, log, diag, u],
                        ["x", "c", "exo", "noise", "par"], ["x_dot", "c_dot", "log", "diag", "u"],
                        {"cse": True})

    # ---- sampled update: sensors held, law evaluated and its output held -----------------
    # The observer and the attitude filter are advanced over T_c by RK4 with the measurements
    # of the update held; the decoupling law's compensator integrates the held u_bar exactly.
    flags = ca.SX.sym("flags", N_FLAGS)  # update controller | sample each of the 12 channels
    T_c = ca.SX.sym("T_c")
    sel = flags[1:13]
    meas_s = sel * sensors(u_prev) + (1 - sel) * c[20:32]
    R_meas_s, R_hat_s, w8_s, s1h_s, x_used_s = estimate(meas_s, q_att)
    held_s, xi_s = K.law(x_used_s, E, P, s_int, w8_s)
    u_s = K.applied(comp, held_s, 0)

    def rk4(f, y, h):
        k1 = f(y)
        k2 = f(y + h / 2 * k1)
        k3 = f(y + h / 2 * k2)
        k4 = f(y + h * k3)
        return y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    z_next = rk4(lambda zz: observer_rate(zz, R_hat_s, u_s, meas_s), z_hat, T_c)
    qa = rk4(lambda qq: attitude_filter_rate(qq, R_meas_s, meas_s[6:9], P["k_att"]), q_att, T_c)
    qa = qa / ca.norm_2(qa)
    up = flags[0]
    c_upd = ca.vertcat(comp, up * z_next + (1 - up) * z_hat, s_int + up * T_c * xi_s,
                       up * held_s + (1 - up) * u_hold, meas_s, up * qa + (1 - up) * q_att)
    # (the truth's q, q_dot, psi and cos(delta) at t come along for the log)
    update = ca.Function("sample_update" + K.name, [x, c, exo, noise, par, flags, T_c],
                         [c_upd, w8_s, s1h_s, R_hat_s, ca.vertcat(q, q_dot, psi_of(R_R)), ca.cos(q[2])],
                         ["x", "c", "exo", "noise", "par", "flags", "T_c"],
                         ["c_next", "w_8", "s1_x_h", "R_hat", "truth_q", "cos_delta"], {"cse": True})

    # Truth stage tau into the step with the controller output held.
    tau = ca.SX.sym("tau")
    x_dot_h, f_L_h, _, _, _ = truth(K.applied(comp, u_hold, tau))
    held_stage = ca.Function("held_stage" + K.name, [x, c, exo, par, tau], [x_dot_h, f_L_h], {"cse": True})
    # Between updates: the compensator integrates the held u_bar; the input applied at tau = 0.
    advance = ca.Function("advance" + K.name, [c, tau],
                          [ca.vertcat(K.applied_comp(comp, u_hold, tau), c[4:36])])
    applied = ca.Function("applied" + K.name, [c], [K.applied(comp, u_hold, 0)])
    fns = [stage, update, held_stage, advance, applied]
    return fns + _steps(K.name, stage, update, held_stage, advance, applied)


def _normalize(xn):
    qn = xn[6:10] / ca.norm_2(xn[6:10])
    return ca.vertcat(xn[0:6], qn, xn[10:13])


def _normalize_c(cn):
    qa = cn[32:36] / ca.norm_2(cn[32:36])
    return ca.vertcat(cn[0:32], qa)


def _code(diag_min, stop_on_slack, xn, cn, log):
    # NaN or inf anywhere makes the sum NaN or inf; |s| < inf is false for both. (Not s - s == 0:
    # CasADi simplifies s - s to 0.)
    s = ca.sum1(xn) + ca.sum1(cn) + ca.sum1(log) + ca.sum1(diag_min)
    nonfinite = ca.logic_not(ca.fabs(s) < ca.inf)
    singular = ca.logic_or(ca.logic_or(diag_min[2] < L_MIN, diag_min[3] < COS_DELTA_MIN),
                           ca.logic_or(diag_min[4] < W8_MIN, diag_min[5] < PARALLEL_MIN))
    return (stop_on_slack * (diag_min[0] <= 0) + 2 * (diag_min[1] <= 0) + 4 * singular + 8 * nonfinite)


def _steps(suffix, stage, update, held, advance, applied):
    x = ca.MX.sym("x", N_X)
    c = ca.MX.sym("c", N_C)
    ea, eb, ec = (ca.MX.sym(n, N_EXO) for n in ("exo_a", "exo_b", "exo_c"))
    noise = ca.MX.sym("noise", N_NOISE)
    par = ca.MX.sym("par", N_PAR)
    dt = ca.MX.sym("dt")
    # continuous: RK4 over controller, compensator, observer, attitude filter and truth together
    k1x, k1c, log, d1, u1 = stage(x, c, ea, noise, par)
    k2x, k2c, _, d2, _ = stage(x + dt / 2 * k1x, c + dt / 2 * k1c, eb, noise, par)
    k3x, k3c, _, d3, _ = stage(x + dt / 2 * k2x, c + dt / 2 * k2c, eb, noise, par)
    k4x, k4c, _, d4, _ = stage(x + dt * k3x, c + dt * k3c, ec, noise, par)
    xn = _normalize(x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x))
    cn = c + dt / 6 * (k1c + 2 * k2c + 2 * k3c + k4c)
    cn = _normalize_c(ca.vertcat(cn[0:15], u1, cn[20:36]))          # u_hold: applied at t
    dmin = ca.fmin(ca.fmin(d1, d2), ca.fmin(d3, d4))
    code = _code(dmin, par[42], xn, cn, log)
    names_in = ["x", "c", "exo_a", "exo_b", "exo_c", "noise", "par", "dt"]
    names_out = ["x_next", "c_next", "log", "code", "diag"]
    cont = _expanded(ca.Function("step_continuous" + suffix, [x, c, ea, eb, ec, noise, par, dt],
                                 [xn, cn, log, code, dmin], names_in, names_out))

    # sampled: optional controller update at t, then RK4 of the truth with the output held
    flags = ca.MX.sym("flags", N_FLAGS)
    T_c = ca.MX.sym("T_c")
    cu, w8, s1h, R_hat, qqp, cos_delta = update(x, c, ea, noise, par, flags, T_c)
    h1, f1 = held(x, cu, ea, par, 0)
    h2, f2 = held(x + dt / 2 * h1, cu, eb, par, dt / 2)
    h3, f3 = held(x + dt / 2 * h2, cu, eb, par, dt / 2)
    h4, f4 = held(x + dt * h3, cu, ec, par, dt)
    xs = _normalize(x + dt / 6 * (h1 + 2 * h2 + 2 * h3 + h4))
    cu_next = advance(cu, dt)
    # log at t: the state, the inputs applied from t on, the estimates available at t
    u_applied = applied(cu)
    log_s = ca.vertcat(x, qqp[0:6], f1, qqp[6], u_applied, c[4:10], w8, ca.atan2(R_hat[3], R_hat[0]))
    fl_min = ca.fmin(ca.fmin(f1, f2), ca.fmin(f3, f4))
    dmin_s = ca.vertcat(fl_min, u_applied[0], qqp[0], cos_delta, w8, s1h)
    code_s = _code(dmin_s, par[42], xs, cu_next, log_s)
    samp = _expanded(ca.Function("step_sampled" + suffix, [x, c, ea, eb, ec, noise, par, dt, flags, T_c],
                                 [xs, cu_next, log_s, code_s, dmin_s], names_in + ["flags", "T_c"], names_out))
    return [cont, samp, _chunk("chunk_continuous" + suffix, cont), _chunk("chunk_sampled" + suffix, samp)]


def _expanded(f: ca.Function) -> ca.Function:
    """The composed step as one flat SX function (CSE across the parts): the same operations in the
    same order, about 20 % faster than the composition, and what derivation/batch.py translates."""
    fx = f.expand()
    return ca.Function(f.name(), fx.sx_in(), fx.call(fx.sx_in()), f.name_in(), f.name_out(), {"cse": True})


def _chunk(name: str, step: ca.Function) -> ca.Function:
    """CHUNK steps in one call: x, c accumulated; per-step inputs and outputs stacked as columns."""
    acc = step.mapaccum(name + "_acc", CHUNK, [0, 1], [0, 1], {})
    ins = [ca.MX.sym(acc.name_in(i), acc.size_in(i)) for i in range(acc.n_in())]
    return ca.Function(name, ins, acc(*ins), [step.name_in(i) for i in range(step.n_in())],
                       [step.name_out(i) for i in range(step.n_out())])
