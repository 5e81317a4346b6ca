"""Extensions beyond the paper (issue 13, section 3): estimators that the paper's law (16)-(18) does not have.

Each is opt-in (a [controller] switch, off by default) and runs only in the extended law's step
(derivation/step_ext.py, step_<mode>_ext); off, the paper's steps are the ones that run. Conventions
as everywhere: world z up, gravity -g e_z, thrust f_R R_R e_z, tension on the vehicle -f_L R_C d,
winch J_W_bar l_ddot = tau_W_bar + f_L, R_dot = R [w]x with w in the body frame, J_R w_dot =
-w x J_R w + tau_R; parameters are the controller's nominal ones.

1. Tension and mass from the winch (case b).
   * Winch observer: an extended-state observer on the link encoder w_2 with the winch dynamics
     (5) and the tension as an unknown constant state, z = (l, l_dot, f_L):
         l_hat'   = l_dot_hat + 3 w e
         l_dot_hat' = (tau_W_bar + f_L_hat) / J_W_bar + 3 w^2 e          e = w_2 - l_hat
         f_L_hat' = J_W_bar w^3 e
     The error dynamics are (s + w)^3 (triple pole at -w). tau_W_bar is the commanded value, in
     nominal-radius units: the truth's winch receives tau_W / r_W,true = tau_W_bar r_W,nom / r_W,true.
     So in steady state (l_ddot = 0) f_L_hat = -tau_W_bar = f_L r_W,true / r_W,nom: a drum-radius
     error is a tension *scale* error (5 % radius -> 5 % tension, 0.15 N at 3 N), and a J_W error
     adds (J_W_bar,nom - J_W_bar,true) l_ddot while the link length accelerates. A load cell on the
     winch (sensors.load_cell, observer.tension_source = "load_cell") measures f_L directly instead.
   * Mass: Newton (4) with the accelerometer gives f_L s_1^R = f_R e_z - m w_5 (observer.py), so
     |f_R e_z - m w_5| = f_L. With the tension estimate f_L_hat this is a quadratic in m,
         m^2 |w_5|^2 - 2 m f_R w_5z + f_R^2 - f_L_hat^2 = 0,
     whose smaller root m* is the physical one whenever the thrust's component along the link exceeds
     the tension, f_R s_1z > f_L (so always near hover: m* = (f_R - f_L)/g). W_R uses m* at every instant (the force balance that
     reconstructs the attitude, closed with the measured tension); the law and the observer (21)
     use the filtered estimate  m_hat' = k_m (m* - m_hat),  m_hat(0) = m_R,nom.
   * Cartesian integral: s_cart' = r_d - r_hat, the position error in the platform frame
     (r = l d(phi, delta)); in the (l, phi, delta) chains of (18) it replaces the joint integral,
     mapped to the joints at the current configuration: s_q = J_q^-1 s_cart =
     [d . s, d_phi . s / (l c_delta^2), d_delta . s / l] (J_q's columns are orthogonal). For a
     constant configuration this is the joint integral; on the circle a constant Cartesian bias
     (gravity-aligned, e.g. from the mass) is a sinusoid in the joints, which a joint integral
     removes only in its mean.

2. Offset torque (case e). A disturbance observer on the gyroscope with the nominal J_R,
       w_hat'   = J_R^-1 (-w_6 x J_R w_6 + tau_R + tau_d_hat) + 2 w e,    e = w_6 - w_hat
       tau_d_hat' = J_R w^2 e
   (per axis (s + w)^2), and the law's model gets the disturbance: tau_R enters (16) only through
   J_R^-1 tau_R in w_dot, exactly where tau_d does, so b_bar(tau_d) = b_bar + E_bar[:, tau] tau_d
   and the law applies tau_R = (E_bar^-1 (v - b_bar))_tau - tau_d_hat.

3. Platform accelerations (case c). A platform IMU (sensors.platform_imu): specific force
   f_C = R_C^T (p_C_ddot + g e_z) and rate omega_C in the platform frame. Since v_C = R_C^T p_C_dot
   and R_C_dot = R_C [w_C]x,
       v_C_dot = R_C^T p_C_ddot - w_C x v_C = f_C - g R_C^T e_z - w_C x v_C
   (derive_platform_kinematics() below, by SymPy; R_C, v_C, w_C from w_1). A third-order chain
   observer on each signal (model: constant second derivative; error (s + w)^3),
       y1' = y2 + 3 w e,  y2' = y3 + 3 w^2 e,  y3' = w^3 e,   e = y - y1,
   gives v_C_dot, v_C_ddot, v_C_dddot from v_C_dot and omega_C, omega_C_dot, omega_C_ddot from
   the rate; the law's w_1 gets them in place of its higher derivatives (omega_C_dddot stays 0).
   The one-beyond chains (observer.platform_observer_chains = "one_beyond"; default "third_order",
   the chains above): a chain of order n (states y .. y^(n-1), model y^(n) = 0, gains the binomial
   coefficients of (s + w)^n),
       x_i' = x_{i+1} + C(n, i) w^i e  (i = 1 .. n, x_{n+1} = 0),   e = y - x_1,
   with n one more than the highest derivative of y the law reads: n = 4 on v_C_dot (the law reads
   v_C_dot .. v_C_dddot, y .. y^(2); model: v_C's fourth derivative constant) and n = 5 on omega_C
   (the law reads omega_C .. omega_C_dddot, y .. y^(3); model: omega_C's fourth derivative constant),
   so w_1 gets omega_C_dddot as well. Why one beyond: the estimate x_(k+1) of y^(k) is y^(k) through
       H_nk(s) = sum_{j > k} C(n, j) w^j s^(n-j) / (s + w)^n,   1 - H_nk(s) = O((s/w)^(n-k)),
   so the top state of any chain (k = n - 1) lags with an error of first order in Omega/w (n Omega/w:
   the third-order chains' v_C_dddot and omega_C_ddot, 3 Omega/w = 21 % at the road's 2.1 rad/s
   bumps), every state below it with an error of second order or higher (the one-beyond chains'
   v_C_dddot and omega_C_dddot: 6 (Omega/w)^2 and 10 (Omega/w)^2, 3 % and 5 % there). The pole is the
   same rule's -w (below). The price is noise: white noise on y gives x_(k+1) a std growing as
   w^(k + 1/2), so omega_C_dddot from the gyroscope is noisier than omega_C_ddot by about w.

Parameters, each by a rule stated before any claim figure was run (numbers for the defaults:
closed-loop poles (-1, -2, -3, -4) and (-1, -2), integral pole -0.5, the paper's HGO eps = 0.1
with roots (-3, -4), i.e. poles -30 and -40 rad/s; case d's sensor noise):
  * State observers (winch observer, torque observer, platform IMU chains): every pole at
    -30 rad/s, the slower pole of the paper's own observer (21): the paper's time-scale separation
    from the closed loop (7.5x its fastest pole, -4), so each estimate looks instantaneous to the
    loop. Noise check with case d's sensors at 1 kHz (T = 1 ms), std of the estimate:
      winch observer, encoder 7e-5 m: f_L_hat std = sigma J_W_bar sqrt(3 T / 16) w^(5/2) = 0.018 N
        (1/14 of the 0.25 N tension threshold);
      torque observer, gyroscope 7e-4 rad/s: tau_d_hat std = sigma J_R sqrt(T / 4) w^(3/2) = 4.5e-4 N m
        (the offset torque of case e is ~0.05 m x 3 N x sin(tilt) ~ 0.03 N m);
    both formulas are tested against a numpy simulation of the discrete observer (tests/test_extensions.py).
  * Mass-estimate rate k_m = 0.2 1/s: a factor 5 below the slowest pole of the law's chains (-1 rad/s),
    so the law sees a quasi-constant parameter (the usual separation of a parameter estimate from the
    loop); after the 10 s settling time the initial error has decayed to e^-2 = 13.5 %.
  * Cartesian integral: no new parameter; it uses the integral pole of case b (controller.integral_pole).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import sympy as sp

from .codegen import CSE
from .layout import EXT_STATE, PLATFORM, Z_PLATFORM, Z_WINCH
from .model import E_Z, mat3, skew, vec
from .program import Program

# W_R's mass from the tension: the quadratic is solved only above this tension [N] (below it the
# link is about to go slack and W_R is undefined anyway); otherwise m* = m_hat.
TENSION_MIN = 1e-3


# ---- 1. tension and mass ------------------------------------------------------------------------

def winch_observer_rate(z, w_2, tau_W_bar, J_W_bar, omega):
    """z_winch_dot of the extended-state winch observer (triple pole at -omega)."""
    b = Z_WINCH.split(z)
    e = w_2 - b["l"]
    return Z_WINCH.cat(l=b["l_dot"] + 3 * omega * e,
                       l_dot=(tau_W_bar + b["f_L"]) / J_W_bar + 3 * omega**2 * e,
                       f_L=J_W_bar * omega**3 * e)


def mass_from_tension(f_R, w_5, f_L, m_fallback):
    """The smaller root m* of |f_R e_z - m w_5| = f_L (m_fallback when f_L <= TENSION_MIN)."""
    a2 = ca.dot(w_5, w_5)
    b = f_R * w_5[2]
    disc = ca.fmax(b * b - a2 * (f_R * f_R - f_L * f_L), 0)
    root = (b - ca.sqrt(disc)) / a2
    return ca.if_else(f_L > TENSION_MIN, root, m_fallback)


def platform_error(q, yd_q0):
    """r_d - r in the platform frame, r = l d(phi, delta); q and the desired (l, phi, delta)."""
    return _position(yd_q0) - _position(q)


def _direction(phi, delta):
    cp, sp_, cd, sd = ca.cos(phi), ca.sin(phi), ca.cos(delta), ca.sin(delta)
    return (ca.vertcat(cd * cp, -sd, cd * sp_), ca.vertcat(-cd * sp_, 0, cd * cp),
            ca.vertcat(-sd * cp, -cd, -sd * sp_), cd)


def _position(q):
    d, _, _, _ = _direction(q[1], q[2])
    return q[0] * d


def cartesian_to_joint(q, s):
    """J_q(q)^-1 s with J_q = [d, l dd/dphi, l dd/ddelta] (orthogonal columns of norms 1, l c_delta, l)."""
    l = q[0]
    d, d_phi, d_delta, c_delta = _direction(q[1], q[2])
    return ca.vertcat(ca.dot(d, s), ca.dot(d_phi, s) / (l * c_delta**2), ca.dot(d_delta, s) / l)


# ---- 2. offset torque ---------------------------------------------------------------------------

def torque_observer_rate(w_hat, tau_d, gyro, tau_R, J_R, omega):
    """(w_hat_dot, tau_d_hat_dot) of the gyroscope disturbance observer (per axis (s + omega)^2)."""
    e = gyro - w_hat
    w_dot = (-ca.cross(gyro, J_R * gyro) + tau_R + tau_d) / J_R + 2 * omega * e
    return w_dot, J_R * omega**2 * e


# ---- 3. platform accelerations ------------------------------------------------------------------

@dataclass
class PlatformKinematics:
    v_C_dot: sp.Matrix       # d/dt (R_C^T p_C_dot) along the platform's motion (product rule)
    imu_form: sp.Matrix      # the same from the IMU's specific force: f_C - g R_C^T e_z - w_C x v_C
    symbols: dict


def derive_platform_kinematics() -> PlatformKinematics:
    """v_C_dot = d/dt (R_C^T p_C_dot) along R_C_dot = R_C [w_C]x, p_C_dot_dot = p_C_ddot (SymPy).

    With v_C = R_C^T p_C_dot and the specific force f_C = R_C^T (p_C_ddot + g e_z), i.e.
    R_C^T p_C_ddot = f_C - g R_C^T e_z, it equals f_C - g R_C^T e_z - w_C x v_C identically (no use
    of R_C^T R_C = I); raises if the symbolic difference does not expand to zero."""
    R, w = mat3("R_C"), vec("w_C")
    p_dot, p_ddot = vec("p_C_dot"), vec("p_C_ddot")
    g = sp.Symbol("g", positive=True)
    P = Program()
    v = P.let_matrix("v_C", R.T * p_dot)
    n = len(P)
    rules = dict(zip(R, R * skew(w)))
    rules.update(zip(p_dot, p_ddot))
    P.differentiate(rules, 0, n)
    v_dot = sp.Matrix([P.inline(rules[s]) for s in v])
    f = R.T * (p_ddot + g * E_Z)                                   # the IMU's specific force
    imu = f - g * R.T * E_Z - w.cross(R.T * p_dot)
    if any(sp.expand(e) != 0 for e in v_dot - imu):
        raise RuntimeError("platform kinematics: v_C_dot differs from the IMU form")
    return PlatformKinematics(v_dot, imu, {"R_C": R, "w_C": w, "p_C_dot": p_dot, "p_C_ddot": p_ddot, "g": g})


def platform_accel_signal(f_C, R_C, v_C, w_C, g):
    """v_C_dot from the platform IMU's specific force (SX; the formula of derive_platform_kinematics)."""
    return f_C - g * R_C.T @ ca.DM([0, 0, 1]) - ca.cross(w_C, v_C)


def chain_rate(y, x1, x2, x3, omega):
    """Third-order chain observer of a signal y with states (y, y_dot, y_ddot): error (s + omega)^3."""
    e = y - x1
    return x2 + 3 * omega * e, x3 + 3 * omega**2 * e, omega**3 * e


def chain_rate_n(y, xs, omega):
    """Chain observer of order n = len(xs) of a signal y with states (y, y', .., y^(n-1)), the model y^(n) = 0:
        x_i' = x_{i+1} + C(n, i) omega^i e  (i = 1 .. n, x_{n+1} = 0),   e = y - x_1,
    error dynamics (s + omega)^n (the binomial coefficients of (s + omega)^n)."""
    n, e = len(xs), y - xs[0]
    return [(xs[i + 1] if i + 1 < n else 0) + math.comb(n, i + 1) * omega**(i + 1) * e for i in range(n)]


def platform_observer_rate(z, accel, gyro_C, R_C, v_C, w_C, g, omega, chains=0):
    """z_platform_dot from the platform IMU (accel: specific force, gyro_C: rate, platform frame).

    chains (a 0/1 switch, observer.platform_observer_chains): 0 the third-order chains (the states the one-beyond
    chains add stay where they are), 1 the one-beyond chains (4 states on v_C_dot, 5 on omega_C)."""
    b = Z_PLATFORM.split(z)
    a = platform_accel_signal(accel, R_C, v_C, w_C, g)
    a1, a2, a3 = chain_rate(a, b["v_C_dot"], b["v_C_ddot"], b["v_C_dddot"], omega)
    r1, r2, r3 = chain_rate(gyro_C, b["w_C"], b["w_C_dot"], b["w_C_ddot"], omega)
    zero = ca.SX.zeros(3)
    third = Z_PLATFORM.cat(v_C_dot=a1, v_C_ddot=a2, v_C_dddot=a3, w_C=r1, w_C_dot=r2, w_C_ddot=r3,
                           v_C_d4=zero, w_C_dddot=zero, w_C_d4=zero)
    if isinstance(chains, (int, float)) and chains == 0:
        return third
    va = chain_rate_n(a, [b[k] for k in ("v_C_dot", "v_C_ddot", "v_C_dddot", "v_C_d4")], omega)
    wa = chain_rate_n(gyro_C, [b[k] for k in ("w_C", "w_C_dot", "w_C_ddot", "w_C_dddot", "w_C_d4")], omega)
    beyond = Z_PLATFORM.cat(v_C_dot=va[0], v_C_ddot=va[1], v_C_dddot=va[2], v_C_d4=va[3], w_C=wa[0],
                            w_C_dot=wa[1], w_C_ddot=wa[2], w_C_dddot=wa[3], w_C_d4=wa[4])
    return ca.if_else(chains > 0, beyond, third)


def platform_with_estimates(platform, z, chains=0):
    """w_1 with v_C_dot .. v_C_dddot and w_C_dot, w_C_ddot from the platform-IMU observer; w_C_dddot from the
    one-beyond chains (chains = 1), else 0."""
    p, b = PLATFORM.split(platform), Z_PLATFORM.split(z)
    w3 = ca.SX.zeros(3) if isinstance(chains, (int, float)) and chains == 0 else \
        ca.if_else(chains > 0, b["w_C_dddot"], ca.SX.zeros(3))
    return PLATFORM.cat(R_C=p["R_C"], v_C=p["v_C"], v_C_dot=b["v_C_dot"], v_C_ddot=b["v_C_ddot"],
                        v_C_dddot=b["v_C_dddot"], w_C=p["w_C"], w_C_dot=b["w_C_dot"], w_C_ddot=b["w_C_ddot"],
                        w_C_dddot=w3)


# ---- generated functions (for the tests: the compiled C against numpy references) ---------------

def functions() -> list[ca.Function]:
    """The estimators as generated functions (generated/extensions.c)."""
    derive_platform_kinematics()          # the identity platform_accel_signal implements (raises if wrong)
    sx = ca.SX.sym
    z, w2, tw, Jw, om = Z_WINCH.sym("z_winch"), sx("w_2"), sx("tau_W_bar"), sx("J_W_bar"), sx("omega")
    winch = ca.Function("winch_observer", [z, w2, tw, Jw, om], [winch_observer_rate(z, w2, tw, Jw, om)],
                        ["z_winch", "w_2", "tau_W_bar", "J_W_bar", "omega"], ["z_winch_dot"], CSE)
    f_R, w5, fL, m0 = sx("f_R"), sx("w_5", 3), sx("f_L_hat"), sx("m_fallback")
    mass = ca.Function("mass_from_tension", [f_R, w5, fL, m0], [mass_from_tension(f_R, w5, fL, m0)],
                       ["f_R", "w_5", "f_L_hat", "m_fallback"], ["m_star"], CSE)
    wh, td, gy, tr, J = sx("w_hat", 3), sx("tau_d", 3), sx("gyro", 3), sx("tau_R", 3), sx("J_R", 3)
    torque = ca.Function("torque_observer", [wh, td, gy, tr, J, om], list(torque_observer_rate(wh, td, gy, tr, J, om)),
                         ["w_hat", "tau_d", "gyro", "tau_R", "J_R", "omega"], ["w_hat_dot", "tau_d_dot"], CSE)
    zp, acc, gC, Rc, vC, wC, g = (Z_PLATFORM.sym("z_platform"), sx("accel", 3), sx("gyro_C", 3), sx("R_C", 9),
                                  sx("v_C", 3), sx("w_C", 3), sx("g"))
    R = ca.reshape(Rc, 3, 3).T
    chains = sx("chains")
    plat = ca.Function("platform_observer", [zp, acc, gC, Rc, vC, wC, g, om, chains],
                       [platform_observer_rate(zp, acc, gC, R, vC, wC, g, om, chains),
                        platform_accel_signal(acc, R, vC, wC, g)],
                       ["z_platform", "accel", "gyro_C", "R_C", "v_C", "w_C", "g", "omega", "chains"],
                       ["z_platform_dot", "v_C_dot"], CSE)
    q, q0, s = sx("q", 3), sx("q_d", 3), sx("s_cart", 3)
    cart = ca.Function("cartesian_integral", [q, q0, s], [platform_error(q, q0), cartesian_to_joint(q, s)],
                       ["q", "q_d", "s_cart"], ["e_cart", "s_q"], CSE)
    assert EXT_STATE.size == Z_WINCH.size + 1 + 3 + 3 + 3 + Z_PLATFORM.size
    return [winch, mass, torque, plat, cart]
