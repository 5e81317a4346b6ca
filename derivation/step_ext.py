"""The fused steps of the opt-in controller variants: the extended law (issue 13 section 3) and the
faithful baseline (section 2), built by derivation/step.py's builder from controller objects.

* `Extended` (step functions step_<mode>_ext): the paper's law (16)-(18) with the estimators of
  derivation/extensions.py, each behind a switch of the run parameters (layout ext_par, 0/1): the
  winch observer and the mass estimate (W_R uses the mass m* that closes |f_R e_z - m w_5| = f_L_hat,
  the observer (21) and the law the filtered m_hat), the Cartesian integral (in place of the joint
  integral of the l, phi, delta chains), the gyroscope torque-disturbance observer (subtracted from
  the law's tau_R), the platform-IMU observer (its v_C_dot .. v_C_dddot, w_C_dot, w_C_ddot, and with the one-beyond
  chains w_C_dddot, in the w_1 the observer and the law use). Its vectors are the paper's with blocks appended (c_ext, meas_ext,
  noise_ext, par_ext, flags_ext, log_ext). A switch that is off selects the paper's quantity with
  if_else, so with every switch off the extended step computes the paper's step exactly (tested:
  the logs are equal bit for bit).
* `Faithful` (step_<mode>_faithful): the baseline of derivation/baseline.py without feed-forward
  beyond gravity and the desired tension; its integral of the platform-frame position error lives in
  the first three entries of s_int, so it keeps the paper's layouts.

These steps are written to generated/step_ext.c (steps and chunks only); the paper's steps (generated/step.c)
are unchanged.
"""
from __future__ import annotations

import casadi as ca

from . import extensions as X
from .layout import (C, C_EXT, COMP, EXT_PAR, EXT_STATE, FLAGS_EXT, LOG, LOG_EXT, MEAS, MEAS_EXT, MEAS_EXTRA,
                     NOISE_EXT, PAR_EXT, PARAMS, PLATFORM, TRUTH_PARAMS, U, U_BAR, YD)
from .step import Baseline, Decoupling, build as build_controllers
from .truths import NEW_TRUTHS


def _with_mass(params, m):
    b = PARAMS.split(params)
    return PARAMS.cat(**{**b, "m_R": m})


class Extended(Decoupling):
    """The law (16)-(18) with the extensions of derivation/extensions.py (each behind its switch)."""

    name = "_ext"
    c, meas, noise, par, flags, log = C_EXT, MEAS_EXT, NOISE_EXT, PAR_EXT, FLAGS_EXT, LOG_EXT

    def _tension(self, S, meas, P):
        """f_L_hat: the load cell's sample or the winch observer's estimate."""
        return ca.if_else(P["load_cell"] > 0, MEAS_EXT.split(meas)["load_cell"], S["z_winch"][2])

    def context(self, S, E, P, meas, f_R):
        nom = P["params_nom"]
        m_nom = PARAMS.split(nom)["m_R"]
        mass_on = P["mass_estimate"] > 0
        m_star = X.mass_from_tension(f_R, MEAS_EXT.split(meas)["accelerometer"], self._tension(S, meas, P), S["m_hat"])
        estimated = X.platform_with_estimates(E["platform"], S["z_platform"], P["platform_chains"])
        platform = ca.if_else(P["platform_imu"] > 0, estimated, E["platform"])
        return {"platform": platform,
                "params": ca.if_else(mass_on, _with_mass(nom, S["m_hat"]), nom),
                "m_attitude": ca.if_else(mass_on, m_star, m_nom)}

    def law(self, x_used, E, P, S, w8, ctx):
        sw = P                                   # the switches are blocks of par_ext (layout ext_par)
        q = x_used[0:3]
        s_q = X.cartesian_to_joint(q, S["s_cart"])
        s_int = S["s_int"]
        s_used = ca.if_else(sw["cartesian_integral"] > 0, ca.vertcat(s_q, s_int[3:5]), s_int)
        u_bar, xi = self.fn["control"](x_used, ctx["platform"], E["yd"], s_used, P["gains"], ctx["params"])
        b = U_BAR.split(u_bar)
        tau = ca.if_else(sw["torque_observer"] > 0, b["tau_R"] - S["tau_d"], b["tau_R"])
        return U_BAR.cat(**{**b, "tau_R": tau}), xi

    def extra_meas(self, q, f_L, E, P) -> dict:
        g = PARAMS.split(TRUTH_PARAMS.split(P["params_truth"])["params"])["g"]
        R_C = ca.reshape(E["R_C"], 3, 3).T
        return {"load_cell": f_L, "platform_imu_accel": R_C.T @ (E["p_C_ddot"] + g * ca.DM([0, 0, 1])),
                "platform_imu_gyro": E["w_C"]}

    def held_meas(self, S):
        return ca.vertcat(S["meas"], S["meas_extra"])

    def _rates(self, S, meas, u, x_used, ctx, E, P) -> dict:
        """Rates of the estimator states (every one runs; the switches select what the law uses)."""
        sw, m, b = P, MEAS_EXT.split(meas), U.split(u)
        nom = PARAMS.split(P["params_nom"])
        z_w = X.winch_observer_rate(S["z_winch"], m["encoder_l"], b["tau_W_bar"], nom["J_W_bar"], sw["omega_winch"])
        m_star = X.mass_from_tension(b["f_R"], m["accelerometer"], self._tension(S, meas, P), S["m_hat"])
        w_dob, tau_d = X.torque_observer_rate(S["w_dob"], S["tau_d"], m["gyroscope"], b["tau_R"], nom["J_R"],
                                              sw["omega_torque"])
        p = PLATFORM.split(E["platform"])
        R_C = ca.reshape(p["R_C"], 3, 3).T
        z_p = X.platform_observer_rate(S["z_platform"], m["platform_imu_accel"], m["platform_imu_gyro"], R_C,
                                       p["v_C"], p["w_C"], nom["g"], sw["omega_platform"], sw["platform_chains"])
        return {"z_winch": z_w, "m_hat": sw["k_mass"] * (m_star - S["m_hat"]), "w_dob": w_dob, "tau_d": tau_d,
                "z_platform": z_p}

    def _cartesian_error(self, x_used, E):
        yd = YD.split(E["yd"])
        return X.platform_error(x_used[0:3], ca.vertcat(yd["l"][0], yd["phi"][0], yd["delta"][0]))

    def extra_rates(self, S, meas, u, x_used, ctx, E, P) -> dict:
        return {**self._rates(S, meas, u, x_used, ctx, E, P), "s_cart": self._cartesian_error(x_used, E),
                "meas_extra": ca.SX.zeros(MEAS_EXTRA.size)}

    def extra_update(self, S, meas, u, x_used, ctx, E, P, T_c, up) -> dict:
        """RK4 over T_c of the estimator states with the update's measurements and input held (as the
        observer (21)); the Cartesian integral by the same Euler step as s_int."""
        names = [b for b in EXT_STATE.names() if b != "s_cart"]
        y0 = ca.vertcat(*[S[b] for b in names])

        def f(y):
            parts, k = {}, 0
            for b in names:
                n = S[b].numel()
                parts[b] = y[k:k + n]
                k += n
            r = self._rates({**S, **parts}, meas, u, x_used, ctx, E, P)
            return ca.vertcat(*[r[b] for b in names])

        k1 = f(y0)
        k2 = f(y0 + T_c / 2 * k1)
        k3 = f(y0 + T_c / 2 * k2)
        k4 = f(y0 + T_c * k3)
        y1 = y0 + T_c / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out, k = {}, 0
        for b in names:
            n = S[b].numel()
            out[b] = up * y1[k:k + n] + (1 - up) * S[b]
            k += n
        out["s_cart"] = S["s_cart"] + up * T_c * self._cartesian_error(x_used, E)
        out["meas_extra"] = meas[MEAS.size:]
        return out

    def extra_log(self, S) -> dict:
        return {b: S[b] for b in EXT_STATE.names()}


class Faithful(Baseline):
    """The faithful hierarchical baseline: PID + geometric attitude, feed-forward of gravity and f_L_d only."""

    name = "_faithful"

    def law(self, x_used, E, P, S, w8, ctx):
        s_int = S["s_int"]
        u, e = self.fn["faithful_baseline"](x_used, ctx["platform"], E["yd"], P["gains"], ctx["params"], w8,
                                            s_int[0:3])
        return u, ca.vertcat(e, 0, 0)          # s_int[0:3] integrates the platform-frame position error


CONTROLLERS = (Extended, Faithful)


def build(fn: dict[str, ca.Function]) -> list[ca.Function]:
    """Step and chunk functions of the controller variants for every truth model (the parts they are composed
    of, stage_*, sample_update_*, ..., are not written: only the steps run, and the parts would double the
    file's compile time)."""
    return [f for f in build_controllers(fn, CONTROLLERS) if f.name().startswith(("step_", "chunk_"))]


def build_truths(fn: dict[str, ca.Function]) -> list[ca.Function]:
    """Step and chunk functions of the controller variants on the truth models of derivation/truths.py
    (generated/truths_ext.c; scalar only: no lane-batched kernels). The extended law's log there is the
    truth's log row followed by the extensions' state (layout.LOG_EXT_TRUTHS), the faithful baseline's the
    truth's log row."""
    return [f for f in build_controllers(fn, CONTROLLERS, truths=NEW_TRUTHS, truth_controllers=CONTROLLERS)
            if f.name().startswith(("step_", "chunk_"))]


assert C_EXT.blocks[:len(C.blocks)] == C.blocks and LOG_EXT.blocks[:len(LOG.blocks)] == LOG.blocks
assert COMP.size == 4
