"""The fused simulation step: sensors, observer (21), controller, compensator, truth, RK4.

Built from the generated functions (CasADi graph composition, no SymPy), then
expanded into one flat SX function per step, so the simulator's Python loop makes
one call per chunk of CHUNK steps; derivation/batch.py writes the same steps for
several runs at once (SIMD across runs, for sweeps).

Every vector is one of the named layouts of derivation/layout.py (x, c, exo, noise, par,
flags, log, diag); the step reads and writes them by block name, never by index. A step is
built from two parts:

* the controller (`Decoupling`: the law (16)-(18) with its compensator; `Baseline`: Sec. V f),
  which reads the controller's copy of the platform (w_1, exo block `platform`);
* the truth (`RigidTruth`: the Cartesian Newton-Euler model with the rigid link of
  derivation/truth.py; the truths of derivation/truths.py: rigid with actuators and air, elastic,
  lumped-mass tether), which reads the exact platform motion (exo blocks p_C .. w_C, wind).

Step functions are named step_<mode><controller><truth> (e.g. step_sampled_baseline) and
chunk_<...> for CHUNK steps at once. The observer (W_R, sigma) and the law read w_1; the truth
always moves with the exact platform. Stop codes (diag, layout.CODES): 1 slack link, 2 thrust
<= 0, 4 singular configuration, 8 non-finite (bit sum).
"""
from __future__ import annotations

import casadi as ca

from .layout import (C, CODES, COMP, DIAG, EXO, FLAGS, LOG, LOG_EXT, LOG_EXT_TRUTHS, MEAS, NOISE, PAR, PARAMS, PLATFORM,
                     TRUTH_PARAMS, U, U_BAR, X, YD, Z_HAT)
from .tether import quat_rate
from .truths import NEW_TRUTHS

CHUNK = 50
L_MIN, COS_DELTA_MIN, W8_MIN, PARALLEL_MIN = 1e-3, 1e-3, 1e-9, 1e-6
# step function name -> {input/output: layout}, filled by build() and recorded in the manifest
STEP_LAYOUTS: dict[str, dict] = {}
# step functions that get a lane-batched kernel (generated/batch.c): their truth's batch_modes
BATCHED: set[str] = set()
# the parts a step is composed of (stage, sample_update, ...) -> the layouts of their ports (the
# controller's, and the truth's x and log)
PART_LAYOUTS: dict[str, dict] = {}


def log_layout(K, T):
    """The log layout of controller K on truth T: the controller's (log, or log_ext for the extended law) when
    the truth has no log blocks of its own, the truth's when the controller's log is log, else (the extended
    law on a truth model) the truth's followed by the extensions' blocks (layout.LOG_EXT_TRUTHS)."""
    if T.log is LOG:
        return K.log
    if K.log is LOG:
        return T.log
    if K.log is not LOG_EXT:
        raise ValueError(f"no log layout of controller log {K.log.name} on truth log {T.log.name}")
    return LOG_EXT_TRUTHS[T.log.name]


def _port_layouts(K, T) -> dict:
    """The layouts of a step's inputs and outputs; the truth model decides the layout of x (and, with the
    controller, of the log: log_layout), the controller those of c, noise, par, flags."""
    return {"x": T.x, "c": K.c, "exo_a": EXO, "exo_b": EXO, "exo_c": EXO, "noise": K.noise, "par": K.par,
            "flags": K.flags, "x_next": T.x, "c_next": K.c, "log": log_layout(K, T), "diag": DIAG}


def quat_R(q):
    """Row-major R (9) of a unit quaternion (scalar first)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    return ca.vertcat(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y))


def attitude_filter_rate(q_att, R_meas, gyro, k):
    """Complementary filter on SO(3) (Mahony et al. [11]): R_hat_dot = R_hat [gyro + k vee(Pa(R_hat^T W_R))]x."""
    Rh = ca.reshape(quat_R(q_att), 3, 3).T
    Rm = ca.reshape(R_meas, 3, 3).T
    M = Rh.T @ Rm
    corr = 0.5 * ca.vertcat(M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1])
    return quat_rate(q_att, gyro + k * corr)


def _compensator(comp, u_bar, tau):
    """Double integrators f_R, tau_W_bar driven by the held u_bar (f_R_ddot, tau_W_bar_ddot), advanced by tau."""
    k, u = COMP.split(comp), U_BAR.split(u_bar)
    return COMP.cat(f_R=k["f_R"] + tau * k["f_R_dot"] + tau**2 / 2 * u["f_R_ddot"],
                    f_R_dot=k["f_R_dot"] + tau * u["f_R_ddot"],
                    tau_W_bar=k["tau_W_bar"] + tau * k["tau_W_bar_dot"] + tau**2 / 2 * u["tau_W_bar_ddot"],
                    tau_W_bar_dot=k["tau_W_bar_dot"] + tau * u["tau_W_bar_ddot"])


class Decoupling:
    """The law (16)-(18) with its dynamic compensator: the plant sees (f_R, tau_R, tau_W_bar).

    A controller names its step functions (`name`, a suffix), the modes it runs in (`modes`), extra step
    inputs it reads (`inputs`: (name, size) pairs, bound to symbols by `bind`), its law, how the law's output
    becomes the input applied to the plant (`applied`, `comp_rate`, `applied_comp`), and the layouts of its
    state, measurements, sensor errors, parameters, sample flags and log (an extended controller appends
    blocks to them, derivation/step_ext.py). The hooks below the law are what an extended controller changes:
    the platform and parameters its observer and law use, the extra sensors, and its extra state."""

    name = ""
    modes = ("continuous", "sampled")
    inputs: tuple = ()
    c, meas, noise, par, flags, log = C, MEAS, NOISE, PAR, FLAGS, LOG

    def __init__(self, fn):
        self.fn = fn

    def bind(self, symbols: dict) -> None:
        """The symbols of the extra step inputs (by name), before the law is built."""
        self.extra = symbols

    def thrust_for_attitude(self, comp, u_hold):
        return COMP.split(comp)["f_R"]       # the compensator state: no algebraic loop

    def law(self, x_used, E, P, S, w8, ctx):
        u_bar, xi = self.fn["control"](x_used, ctx["platform"], E["yd"], S["s_int"], P["gains"], ctx["params"])
        return u_bar, xi

    def context(self, S, E, P, meas, f_R):
        """The platform w_1, the parameters and the mass for W_R that the observer and the law use."""
        return {"platform": E["platform"], "params": P["params_nom"], "m_attitude": PARAMS.split(P["params_nom"])["m_R"]}

    def extra_meas(self, q, f_L, E, P) -> dict:
        """Ideal measurements of sensors beyond Table I (blocks of self.meas after MEAS's)."""
        return {}

    def held_meas(self, S):
        """The measurements held in c (sampled mode), in the layout self.meas."""
        return S["meas"]

    def extra_rates(self, S, meas, u, x_used, ctx, E, P) -> dict:
        """Rates of the blocks of self.c after C's (continuous mode)."""
        return {}

    def extra_update(self, S, meas, u, x_used, ctx, E, P, T_c, up) -> dict:
        """The blocks of self.c after C's after a sampled update (up = 1) or between updates (up = 0)."""
        return {}

    def extra_log(self, S) -> dict:
        """Blocks of self.log after LOG's, from the controller state at t."""
        return {}

    def applied(self, comp, held, tau):
        """Input u applied tau after an update that chose `held` (u_bar) (continuous: tau = 0)."""
        k = COMP.split(_compensator(comp, held, tau))
        return U.cat(f_R=k["f_R"], tau_R=U_BAR.split(held)["tau_R"], tau_W_bar=k["tau_W_bar"])

    def comp_rate(self, comp, held):
        k, u = COMP.split(comp), U_BAR.split(held)
        return COMP.cat(f_R=k["f_R_dot"], f_R_dot=u["f_R_ddot"], tau_W_bar=k["tau_W_bar_dot"],
                        tau_W_bar_dot=u["tau_W_bar_ddot"])

    def applied_comp(self, comp, held, tau):
        return _compensator(comp, held, tau)


class Baseline(Decoupling):
    """Sec. V f: the hierarchical baseline; no compensator, its output u is applied directly."""

    name = "_baseline"

    def thrust_for_attitude(self, comp, u_hold):
        return U.split(u_hold)["f_R"]        # the thrust applied at the previous step

    def law(self, x_used, E, P, S, w8, ctx):
        u = self.fn["baseline"](x_used, ctx["platform"], E["yd"], P["gains"], ctx["params"], w8)
        return u, self.link_error(x_used, E)

    @staticmethod
    def link_error(x_used, E):
        """xi of the link coordinates (y_d - y; zero for f_L and psi): what s_int integrates."""
        yd = YD.split(E["yd"])
        return ca.vertcat(yd["l"][0] - x_used[0], yd["phi"][0] - x_used[1], yd["delta"][0] - x_used[2], 0, 0)

    def applied(self, comp, held, tau):
        return held

    def comp_rate(self, comp, held):
        return ca.SX.zeros(COMP.size)

    def applied_comp(self, comp, held, tau):
        return comp


class RigidTruth:
    """The truth of derivation/truth.py: Cartesian Newton-Euler of the vehicle, the winch, and the link as a
    rigid length constraint (the paper's model); its state is x.

    A truth model names its step functions (`name`, a suffix), the layout of its state (`x`: it may add
    blocks after x's) and of its log row (`log`), its rates under the inputs the truth receives, the link
    coordinates the log reads, what the encoders read, and what an RK4 step does to its state afterwards
    (`normalize`); derivation/truths.py documents the whole interface (pre_step, batch_modes)."""

    name = ""
    x = X
    log = LOG
    batch_modes = ("continuous", "sampled")
    pre_step = None

    def __init__(self, fn):
        self.fn = fn

    def rates(self, x, u, E, P):
        """(x_dot, f_L, accelerometer) under the inputs u the truth receives."""
        plat_w = ca.vertcat(E["p_C"], E["p_C_dot"], E["p_C_ddot"])
        x_dot, f_L, acc, _, _ = self.fn["truth"](x, u, plat_w, P["params_truth"])
        return x_dot, f_L, acc

    def link(self, x, E, P):
        """q, q_dot and R_R (row-major) of the truth in the platform frame (the encoders' and the log's)."""
        o = TRUTH_PARAMS.split(P["params_truth"])["o"]
        return self.fn["relative"](x, E["p_C"], E["p_C_dot"], E["R_C"], E["w_C"], o)

    def normalize(self, x_next):
        """The state after an RK4 step, its quaternion renormalized."""
        b = self.x.split(x_next)
        return self.x.cat(**{**b, "q_R": b["q_R"] / ca.norm_2(b["q_R"])})

    def base_x(self, x):
        return x

    def encoders(self, x, E, P, q):
        """(l, phi, delta) the winch and gimbal encoders read: the link coordinates."""
        return q[0], q[1], q[2]

    def log_row(self, log, x, u, E, P, base=LOG, out=None):
        """The log row (no blocks of its own: the controller's, layout `base`)."""
        return log


class External(Baseline):
    """A controller outside the step (a Python object in the loop, tethered_sim/sim/external.py): the step
    reads its output u (f_R, tau_R, tau_W_bar, applied directly as the baseline's) from the input u_ext
    at every controller update, and `sense_external` gives it what it reads first. Sampled mode only."""

    name = "_external"
    modes = ("sampled",)
    inputs = (("u_ext", U.size),)

    def law(self, x_used, E, P, S, w8, ctx):
        return self.extra["u_ext"], self.link_error(x_used, E)


class UserLaw(Baseline):
    """A user's law compiled into the step (derivation/user_controller.py): fn["user_law"](x_bar, f_L_hat,
    platform, yd, params) -> u, applied directly as the baseline's output."""

    name = "_user"

    def law(self, x_used, E, P, S, w8, ctx):
        u = self.fn["user_law"](x_used, w8, ctx["platform"], E["yd"], ctx["params"])
        return u, self.link_error(x_used, E)


CONTROLLERS = (Decoupling, Baseline, External)
TRUTHS = (RigidTruth, *NEW_TRUTHS)
# the controllers the truth models of derivation/truths.py are generated for (today's truth: every one)
TRUTH_CONTROLLERS = (Decoupling, Baseline)


def build(fn: dict[str, ca.Function], controllers=CONTROLLERS, truths=(RigidTruth,),
          truth_controllers=TRUTH_CONTROLLERS) -> list[ca.Function]:
    """Step functions for every controller and truth (the baseline's when it is generated). The parts of
    a step (stage, sample_update, ...) are returned for today's rigid truth only (tests and tools read
    them); the other truths' steps are flat SX functions that need nothing else, generated for the
    controllers of `truth_controllers` (derivation/step_ext.py passes its own)."""
    out = []
    for K in controllers:
        if K is Baseline and "baseline" not in fn:
            continue
        for T in truths:
            if T is not RigidTruth and K not in truth_controllers:
                continue
            parts, steps = _build_kind(fn, K(fn), T(fn))
            out += (parts if T is RigidTruth else []) + steps
    return out


def _build_kind(fn, K, T) -> list[ca.Function]:
    x, c, exo, noise, par = T.x.sym(), K.c.sym(), EXO.sym(), K.noise.sym(), K.par.sym()
    P, E, S = K.par.split(par), EXO.split(exo), K.c.split(c)
    extra = [ca.SX.sym(name, n) for name, n in K.inputs]     # the controller's own step inputs
    K.bind({name: sym for (name, _), sym in zip(K.inputs, extra)})
    extra_names = [name for name, _ in K.inputs]
    comp, z_hat, s_int, u_hold, q_att = S["comp"], S["z_hat"], S["s_int"], S["u_hold"], S["q_att"]
    suffix = K.name + T.name

    def truth(u):
        """Truth rates with the commanded winch torque converted for the true drum radius."""
        return T.rates(x, _truth_input(u, P), E, P)

    q, q_dot, R_R = T.link(x, E, P)
    w_R = T.x.split(x)["w_R"]

    def sensors(u_prev):
        """Ideal measurements plus errors; the accelerometer uses the previous input (offset case)."""
        _, f_L_prev, acc = truth(u_prev)
        R = ca.reshape(R_R, 3, 3).T
        enc_l, enc_phi, enc_delta = T.encoders(x, E, P, q)
        ideal = K.meas.cat(encoder_l=enc_l, encoder_phi=enc_phi, encoder_delta=enc_delta, accelerometer=acc,
                           gyroscope=w_R, magnetometer=R.T @ P["h_W"], **K.extra_meas(q, f_L_prev, E, P))
        return ideal + noise

    def estimate(meas, q_filter):
        """W_R, w_8 from the sensors; the attitude used (filtered when k_att > 0); the x_bar fed back; the
        platform and parameters the observer and the law use."""
        m = K.meas.split(meas)
        f_R_att = K.thrust_for_attitude(comp, u_hold)
        ctx = K.context(S, E, P, meas, f_R_att)
        R_meas, w8, s1h = fn["attitude"](ctx["platform"][PLATFORM["R_C"]], ca.vertcat(m["encoder_phi"], m["encoder_delta"]),
                                         m["accelerometer"], m["magnetometer"], f_R_att, ctx["m_attitude"], P["h_W"])
        use_filter = P["k_att"] > 0
        R_hat = ca.if_else(use_filter, quat_R(q_filter), R_meas)
        z = Z_HAT.split(z_hat)
        x_hat = ca.vertcat(z["l"], z["phi"], z["delta"], z["l_dot"], z["phi_dot"], z["delta_dot"], R_hat,
                           m["gyroscope"], comp)
        x_true = ca.vertcat(q, q_dot, R_R, w_R, comp)
        x_used = P["feedback_observer"] * x_hat + (1 - P["feedback_observer"]) * x_true
        return R_meas, R_hat, w8, s1h, x_used, ctx

    def psi_of(Rflat):
        return ca.atan2(Rflat[3], Rflat[0])

    def observer_rate(zz, R_hat, u, meas, ctx):
        b, m = U.split(u), K.meas.split(meas)
        w_z = ca.vertcat(m["encoder_l"], m["encoder_phi"], m["encoder_delta"])
        return fn["observer_rhs"](zz, R_hat, ca.vertcat(b["f_R"], b["tau_W_bar"]), ctx["platform"], w_z,
                                  ctx["params"], P["hgo"])

    def gyro(meas):
        return K.meas.split(meas)["gyroscope"]

    # ---- continuous stage: everything evaluated at this instant ------------------------
    u_prev = K.applied(comp, u_hold, 0)      # thrust and winch now, tau_R of the last step
    meas = sensors(u_prev)
    R_meas, R_hat, w8, s1h, x_used, ctx = estimate(meas, q_att)
    held, xi = K.law(x_used, E, P, S, w8, ctx)
    u = K.applied(comp, held, 0)
    x_dot, f_L, _ = truth(u)
    z_dot = observer_rate(z_hat, R_hat, u, meas, ctx)
    q_att_dot = attitude_filter_rate(q_att, R_meas, gyro(meas), P["k_att"])
    c_dot = K.c.cat(comp=K.comp_rate(comp, held), z_hat=z_dot, s_int=xi, u_hold=ca.SX.zeros(5),
                    meas=ca.SX.zeros(12), q_att=q_att_dot, **K.extra_rates(S, meas, u, x_used, ctx, E, P))
    log_lay = log_layout(K, T)
    log = T.log_row(K.log.cat(x=T.base_x(x), q=q, q_dot=q_dot, f_L=f_L, psi=psi_of(R_R), u=u, z_hat=z_hat, w_8=w8,
                              psi_hat=psi_of(R_hat), **K.extra_log(S)), x, _truth_input(u, P), E, P,
                    base=K.log, out=log_lay)
    diag = DIAG.cat(f_L=f_L, f_R=U.split(u)["f_R"], l=q[0], cos_delta=ca.cos(q[2]), w_8=w8, s1_x_h=s1h)
    stage = ca.Function("stage" + suffix, [x, c, exo, noise, par, *extra], [x_dot, c_dot, log, diag, u],
                        ["x", "c", "exo", "noise", "par", *extra_names], ["x_dot", "c_dot", "log", "diag", "u"],
                        {"cse": True})

    # ---- sampled update: sensors held, law evaluated and its output held -----------------
    # The observer and the attitude filter are advanced over T_c by RK4 with the measurements
    # of the update held; the decoupling law's compensator integrates the held u_bar exactly.
    flags = K.flags.sym()                # update controller | sample each measurement channel
    T_c = ca.SX.sym("T_c")
    F = K.flags.split(flags)
    sel = F["fresh"]
    meas_s = sel * sensors(u_prev) + (1 - sel) * K.held_meas(S)
    R_meas_s, R_hat_s, w8_s, s1h_s, x_used_s, ctx_s = estimate(meas_s, q_att)
    held_s, xi_s = K.law(x_used_s, E, P, S, w8_s, ctx_s)
    u_s = K.applied(comp, held_s, 0)

    def rk4(f, y, h):
        k1 = f(y)
        k2 = f(y + h / 2 * k1)
        k3 = f(y + h / 2 * k2)
        k4 = f(y + h * k3)
        return y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    z_next = rk4(lambda zz: observer_rate(zz, R_hat_s, u_s, meas_s, ctx_s), z_hat, T_c)
    qa = rk4(lambda qq: attitude_filter_rate(qq, R_meas_s, gyro(meas_s), P["k_att"]), q_att, T_c)
    qa = qa / ca.norm_2(qa)
    up = F["update"]
    c_upd = K.c.cat(comp=comp, z_hat=up * z_next + (1 - up) * z_hat, s_int=s_int + up * T_c * xi_s,
                    u_hold=up * held_s + (1 - up) * u_hold, meas=meas_s[:MEAS.size], q_att=up * qa + (1 - up) * q_att,
                    **K.extra_update(S, meas_s, u_s, x_used_s, ctx_s, E, P, T_c, up))
    # (the truth's q, q_dot, psi and cos(delta) at t come along for the log)
    update = ca.Function("sample_update" + suffix, [x, c, exo, noise, par, flags, T_c, *extra],
                         [c_upd, w8_s, s1h_s, R_hat_s, ca.vertcat(q, q_dot, psi_of(R_R)), ca.cos(q[2])],
                         ["x", "c", "exo", "noise", "par", "flags", "T_c", *extra_names],
                         ["c_next", "w_8", "s1_x_h", "R_hat", "truth_q", "cos_delta"], {"cse": True})
    # what an external controller reads at an update: the state fed back (x_bar) and w_8
    sense = ca.Function("sense" + suffix, [x, c, exo, noise, par, flags], [x_used_s, w8_s],
                        ["x", "c", "exo", "noise", "par", "flags"], ["x_bar", "w_8"], {"cse": True})

    # Truth stage tau into the step with the controller output held.
    tau = ca.SX.sym("tau")
    x_dot_h, f_L_h, _ = truth(K.applied(comp, u_hold, tau))
    held_stage = ca.Function("held_stage" + suffix, [x, c, exo, par, tau], [x_dot_h, f_L_h], {"cse": True})
    # Between updates: the compensator integrates the held u_bar; the input applied at tau = 0.
    advance = ca.Function("advance" + suffix, [c, tau],
                          [K.c.cat(**{**S, "comp": K.applied_comp(comp, u_hold, tau)})])
    applied = ca.Function("applied" + suffix, [c], [K.applied(comp, u_hold, 0)])
    fns = [stage, update, held_stage, advance, applied]
    log_row = None
    if T.log is not LOG:                 # the truth's own log blocks after the controller's (sampled step)
        lg = K.log.sym("log")
        log_row = ca.Function("log_row" + suffix, [lg, x, exo, par, c],
                              [T.log_row(lg, x, _truth_input(K.applied(comp, u_hold, 0), P), E, P, base=K.log,
                                         out=log_lay)], {"cse": True})
        fns.append(log_row)
    if T.pre_step is not None:
        fns.append(T.pre_step)
    for f in fns + ([T.rates_function()] if hasattr(T, "rates_function") else []):
        PART_LAYOUTS[f.name()] = {"c": K.c, "noise": K.noise, "par": K.par, "flags": K.flags,
                                  "log": log_lay, "x": T.x, "x_pre": T.x}
    steps = _steps(suffix, K, T, stage, update, held_stage, advance, applied, log_row)
    if K.inputs:                     # an external controller: what it reads, as one flat function
        steps.append(_expanded(sense))
    return fns, steps


def _truth_par(K, par):
    """The run parameters in the layout par the truth's functions take (an extended controller's par: its
    first blocks, by name)."""
    if K.par is PAR:
        return par
    P = K.par.split(par)
    return PAR.cat(**{b: P[b] for b in PAR.names()})


def _truth_input(u, P):
    """The input u as the truth receives it: the winch torque converted for the true drum radius."""
    b = U.split(u)
    return U.cat(f_R=b["f_R"], tau_R=b["tau_R"], tau_W_bar=b["tau_W_bar"] * P["tau_scale"])


def _normalize_c(K, cn):
    b = K.c.split(cn)
    return K.c.cat(**{**b, "q_att": b["q_att"] / ca.norm_2(b["q_att"])})


def _code(diag_min, stop_on_slack, xn, cn, log):
    # NaN or inf anywhere makes the sum NaN or inf; |s| < inf is false for both. (Not s - s == 0:
    # CasADi simplifies s - s to 0.)
    s = ca.sum1(xn) + ca.sum1(cn) + ca.sum1(log) + ca.sum1(diag_min)
    nonfinite = ca.logic_not(ca.fabs(s) < ca.inf)
    d = DIAG.split(diag_min)
    singular = ca.logic_or(ca.logic_or(d["l"] < L_MIN, d["cos_delta"] < COS_DELTA_MIN),
                           ca.logic_or(d["w_8"] < W8_MIN, d["s1_x_h"] < PARALLEL_MIN))
    return (CODES["slack"] * stop_on_slack * (d["f_L"] <= 0) + CODES["thrust"] * (d["f_R"] <= 0)
            + CODES["singular"] * singular + CODES["nonfinite"] * nonfinite)


def _steps(suffix, K, T, stage, update, held, advance, applied, log_row=None):
    x_in, c = T.x.sym(kind=ca.MX), K.c.sym(kind=ca.MX)
    ea, eb, ec = (EXO.sym(n, ca.MX) for n in ("exo_a", "exo_b", "exo_c"))
    noise, par = K.noise.sym(kind=ca.MX), K.par.sym(kind=ca.MX)
    extra = [ca.MX.sym(name, n) for name, n in K.inputs]
    extra_names = [name for name, _ in K.inputs]
    dt = ca.MX.sym("dt")
    out = []
    stop_on_slack = K.par.split(par)["stop_on_slack"]

    def pre(c_now):
        """The state the RK4 starts from: the truth's update at the step start (segments), else x."""
        if T.pre_step is None:
            return x_in
        return T.pre_step(x_in, _truth_input(applied(c_now), K.par.split(par)), ea, ec, _truth_par(K, par), dt)

    names_in = ["x", "c", "exo_a", "exo_b", "exo_c", "noise", "par", "dt"]
    names_out = ["x_next", "c_next", "log", "code", "diag"]
    if "continuous" in K.modes:
        # continuous: RK4 over controller, compensator, observer, attitude filter and truth together
        x = pre(c)
        k1x, k1c, log, d1, u1 = stage(x, c, ea, noise, par, *extra)
        k2x, k2c, _, d2, _ = stage(x + dt / 2 * k1x, c + dt / 2 * k1c, eb, noise, par, *extra)
        k3x, k3c, _, d3, _ = stage(x + dt / 2 * k2x, c + dt / 2 * k2c, eb, noise, par, *extra)
        k4x, k4c, _, d4, _ = stage(x + dt * k3x, c + dt * k3c, ec, noise, par, *extra)
        xn = T.normalize(x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x))
        cn = c + dt / 6 * (k1c + 2 * k2c + 2 * k3c + k4c)
        cn = _normalize_c(K, K.c.cat(**{**K.c.split(cn), "u_hold": u1}))   # u_hold: applied at t
        dmin = ca.fmin(ca.fmin(d1, d2), ca.fmin(d3, d4))
        code = _code(dmin, stop_on_slack, xn, cn, log)
        cont = _expanded(ca.Function("step_continuous" + suffix, [x_in, c, ea, eb, ec, noise, par, dt, *extra],
                                     [xn, cn, log, code, dmin], names_in + extra_names, names_out))
        out += [cont, _chunk("chunk_continuous" + suffix, cont)]

    # sampled: optional controller update at t, then RK4 of the truth with the output held
    flags = K.flags.sym(kind=ca.MX)
    T_c = ca.MX.sym("T_c")
    cu, w8, s1h, R_hat, qqp, cos_delta = update(x_in, c, ea, noise, par, flags, T_c, *extra)
    x = pre(cu)
    h1, f1 = held(x, cu, ea, par, 0)
    h2, f2 = held(x + dt / 2 * h1, cu, eb, par, dt / 2)
    h3, f3 = held(x + dt / 2 * h2, cu, eb, par, dt / 2)
    h4, f4 = held(x + dt * h3, cu, ec, par, dt)
    xs = T.normalize(x + dt / 6 * (h1 + 2 * h2 + 2 * h3 + h4))
    cu_next = advance(cu, dt)
    # log at t: the state, the inputs applied from t on, the estimates available at t
    u_applied = applied(cu)
    log_s = K.log.cat(x=T.base_x(x), q=qqp[0:3], q_dot=qqp[3:6], f_L=f1, psi=qqp[6], u=u_applied,
                      z_hat=K.c.split(c)["z_hat"], w_8=w8, psi_hat=ca.atan2(R_hat[3], R_hat[0]),
                      **K.extra_log(K.c.split(c)))
    if log_row is not None:
        log_s = log_row(log_s, x, ea, par, cu)
    fl_min = ca.fmin(ca.fmin(f1, f2), ca.fmin(f3, f4))
    dmin_s = DIAG.cat(f_L=fl_min, f_R=U.split(u_applied)["f_R"], l=qqp[0], cos_delta=cos_delta, w_8=w8,
                      s1_x_h=s1h)
    code_s = _code(dmin_s, stop_on_slack, xs, cu_next, log_s)
    samp = _expanded(ca.Function("step_sampled" + suffix, [x_in, c, ea, eb, ec, noise, par, dt, flags, T_c, *extra],
                                 [xs, cu_next, log_s, code_s, dmin_s], names_in + ["flags", "T_c", *extra_names],
                                 names_out))
    out += [samp, _chunk("chunk_sampled" + suffix, samp)]
    out = sorted(out, key=lambda f: (f.name().startswith("chunk_"), "sampled" in f.name()))  # the order of before
    for f in out:
        STEP_LAYOUTS[f.name()] = {**_port_layouts(K, T), **{name: U for name, _ in K.inputs}}
    BATCHED.update(f"step_{mode}{suffix}" for mode in T.batch_modes if mode in K.modes)
    return out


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
