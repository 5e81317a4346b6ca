"""Prop. 2: the flat map from y = (l, phi, delta, f_L, psi) and derivatives to x_bar and inputs.

Eq. (7) read backwards gives the thrust vector in the platform frame,
    f_R R_C^T R_R e_z = m J_q q_ddot + f_L d + a_x + a_g,
its norm is f_R and its direction z_R; R_R follows from z_R and the Z-Y-X
yaw psi; eq. (5) gives tau_W_bar = J_W_bar l_ddot - f_L. Two exact time
derivatives of this program give w_R, f_R_dot, tau_W_bar_dot and
w_R_dot, f_R_ddot, tau_W_bar_ddot, hence tau_R = J_R w_dot + w x J_R w.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .model import E_Z, Symbols, add_kinematics, skew
from .program import Program


def vee(M) -> sp.Matrix:
    """Inverse of skew() for a skew-symmetric matrix (averaged for symmetry)."""
    return sp.Matrix([(M[2, 1] - M[1, 2]) / 2, (M[0, 2] - M[2, 0]) / 2, (M[1, 0] - M[0, 1]) / 2])


@dataclass
class FlatnessDerivation:
    P: Program
    S: Symbols
    yd_q: sp.Matrix      # 3x5: (l, phi, delta) derivatives 0..4
    yd_fp: sp.Matrix     # 2x3: (f_L, psi) derivatives 0..2
    x_bar: list          # q, q_dot, R_R (row-major), w_R, f_R, f_R_dot, tau_W_bar, tau_W_bar_dot
    u: list              # f_R, tau_R (3), tau_W_bar
    u_bar: list          # f_R_ddot, tau_R (3), tau_W_bar_ddot


def derive() -> FlatnessDerivation:
    S = Symbols.make()
    P = Program()
    yd_q = sp.Matrix(3, 5, lambda i, k: sp.Symbol(f"yd_q{i}_{k}", real=True))
    yd_fp = sp.Matrix(2, 3, lambda i, k: sp.Symbol(f"yd_fp{i}_{k}", real=True))
    q, q_dot, q_ddot = yd_q[:, 0], yd_q[:, 1], yd_q[:, 2]
    f_L, psi = yd_fp[0, 0], yd_fp[1, 0]
    m = S.m_R

    k = add_kinematics(P, q, q_dot, S.v_C, S.w_C)
    a_g = m * S.g * S.R_C.T * E_Z
    Jq_q_ddot = q_ddot[0] * k["d"] + q[0] * (q_ddot[1] * k["d_phi"] + q_ddot[2] * k["d_delta"])
    T_C = P.let_matrix("T_C", m * Jq_q_ddot + f_L * k["d"] + m * k["a_bar_x"] + a_g)
    T_W = P.let_matrix("T_W", S.R_C * T_C)                       # thrust vector, world
    f_R = P.let("f_R", sp.sqrt((T_W.T * T_W)[0]))
    z = P.let_matrix("zb", T_W / f_R)
    y_c = sp.Matrix([-sp.sin(psi), sp.cos(psi), 0])               # Z-Y-X: x_R lies in span(x_c, e_z)
    xr = P.let_matrix("xr_raw", y_c.cross(z))
    x = P.let_matrix("xb", xr / sp.sqrt((xr.T * xr)[0]))
    yb = P.let_matrix("yb", z.cross(x))
    R = sp.Matrix.hstack(x, yb, z)
    tau_W = P.let("tau_W", S.J_W_bar * q_ddot[0] - f_L)          # eq. (5)
    n0 = len(P)

    derivs = S.platform_rules()
    for i in range(3):
        derivs.update({yd_q[i, k]: yd_q[i, k + 1] for k in range(4)})
    for j in range(2):
        derivs.update({yd_fp[j, k]: yd_fp[j, k + 1] for k in range(2)})
    P.differentiate(derivs, 0, n0)
    n1 = len(P)
    P.differentiate(derivs, n0, n1)
    R_dot = R.applyfunc(lambda e: derivs.get(e, 0))
    R_ddot = R_dot.applyfunc(lambda e: derivs.get(e, 0))
    w = P.let_matrix("w_R", vee(R.T * R_dot))                     # R_dot = R [w]x
    Om = skew(w)
    w_dot = P.let_matrix("w_R_dot", vee(R.T * R_ddot - Om * Om))  # R_ddot = R([w]x^2 + [w_dot]x)
    J = sp.diag(*S.J_R)
    tau_R = P.let_matrix("tau_R", J * w_dot + w.cross(J * w))    # eq. (2)
    f_R_dot, f_R_ddot = derivs[f_R], derivs.get(derivs[f_R], 0)
    tau_W_dot, tau_W_ddot = derivs[tau_W], derivs.get(derivs[tau_W], 0)
    x_bar = list(q) + list(q_dot) + list(R) + list(w) + [f_R, f_R_dot, tau_W, tau_W_dot]
    u = [f_R, *tau_R, tau_W]
    u_bar = [f_R_ddot, *tau_R, tau_W_ddot]
    return FlatnessDerivation(P, S, yd_q, yd_fp, x_bar, u, u_bar)
