"""Sec. III: dynamic feedback linearization, b_bar, E_bar and the outer loop (10)-(18).

Outputs y = (l, phi, delta, f_L, psi), psi the Z-Y-X yaw of R_R. With the
dynamic compensator (f_R, tau_W_bar double integrators) the new input is
u_bar = (f_R_ddot, tau_Rx, tau_Ry, tau_Rz, tau_W_bar_ddot) and
    (l, phi, delta)^(4), f_L_ddot, psi_ddot = b_bar(x_bar, X_C^4) + E_bar(x_bar, X_C^0) u_bar.
b_bar is the second time derivative of [q_ddot; f_L] (and the first of
psi_dot) along the dynamics with u_bar = 0; the columns of E_bar are the
u_bar-directions of those derivatives: u_bar enters only through f_R_ddot,
tau_W_bar_ddot and R_R_ddot = R_R([w]x^2 + [J_R^-1 tau_R]x) (eq. (14)), and
in psi_ddot through w_dot.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .model import Symbols, add_model, add_yaw_rate, skew, state_rules, yaw
from .program import Program


@dataclass
class ControlDerivation:
    P: Program
    S: Symbols
    Y: sp.Matrix          # [q_ddot; f_L] (eq. (9))
    Y_dot: sp.Matrix      # [q^(3); f_L_dot]
    psi: sp.Expr
    psi_dot: sp.Expr
    b_bar: sp.Matrix      # 5x1, eq. (16)
    E_bar: sp.Matrix      # 5x5, eq. (16)
    y_derivs: list        # y, y_dot, y_ddot, y^(3) rows as far as they are state functions
    leaves: dict          # leaf groups for code generation
    outer: dict           # outer-loop symbols and v (eq. (18))


def derive() -> ControlDerivation:
    S = Symbols.make()
    P = Program()
    Y, _ = add_model(P, S)
    psi = P.let("psi", yaw(S.R_R))
    psi_dot = add_yaw_rate(P, S.R_R, S.w_R)
    inv_J = [P.let(f"inv_J{k}", 1 / S.J_R[k]) for k in range(3)]
    Jw = sp.Matrix([S.J_R[k] * S.w_R[k] for k in range(3)])
    w_dot0 = P.let_matrix("w_R_dot0", sp.Matrix([inv_J[k] * (-S.w_R.cross(Jw))[k] for k in range(3)]))
    n0 = len(P)
    derivs = state_rules(S, Y, with_torque=False, w_dot=w_dot0)    # u_bar = 0: b_bar
    derivs.update(S.platform_rules())
    derivs[psi] = psi_dot
    P.differentiate(derivs, 0, n0)                    # Y_dot, psi_ddot (at u_bar = 0)
    n1 = len(P)
    P.differentiate(derivs, n0, n1)                   # Y_ddot at u_bar = 0
    Y_dot = sp.Matrix([derivs[y] for y in Y])
    b_bar = sp.Matrix([derivs[y] for y in Y_dot] + [derivs[psi_dot]])

    # E_bar columns (eq. (14)-(15)): tangents of Y for the u_bar directions.
    J_inv = sp.diag(*inv_J)
    cols = []
    for k in range(5):
        if k == 0:
            seeds = {S.f_R: 1}
        elif k == 4:
            seeds = {S.tau_W: 1}
        else:
            dR = S.R_R * skew(J_inv[:, k - 1])              # d(R_R_ddot)/d(tau_Rk)
            seeds = dict(zip(S.R_R, dR))
        t = P.tangent(seeds, 0, n0, suffix=f"_t{k}")
        col = [t.get(y, 0) for y in Y]
        # psi row: psi_dot is linear in w_R, which is driven by J_R^-1 tau_R.
        if 1 <= k <= 3:
            psi_dot_expr = P.expr_of(psi_dot)
            col.append(P.let(f"e_psi_{k}", sp.diff(psi_dot_expr, S.w_R[k - 1]) * J_inv[k - 1, k - 1]))
        else:
            col.append(0)
        cols.append(col)
    E_bar = sp.Matrix(5, 5, lambda i, j: cols[j][i])

    y = [S.q[0], S.q[1], S.q[2], Y[3], psi]
    y1 = [S.q_dot[0], S.q_dot[1], S.q_dot[2], Y_dot[3], psi_dot]
    y2 = [Y[0], Y[1], Y[2]]
    y3 = [Y_dot[0], Y_dot[1], Y_dot[2]]

    outer = add_outer_loop(P, y, y1, y2, y3)
    leaves = {
        "x_bar": list(S.q) + list(S.q_dot) + list(S.R_R) + list(S.w_R)
        + [S.f_R, S.f_R_dot, S.tau_W, S.tau_W_dot],
        "platform": list(S.R_C) + [c for v in S.v_C for c in v] + [c for w in S.w_C for c in w],
        "params": [S.m_R, *S.J_R, S.J_W_bar, S.g],
    }
    return ControlDerivation(P, S, Y, Y_dot, psi, psi_dot, b_bar, E_bar,
                             [y, y1, y2, y3], leaves, outer)


def add_outer_loop(P: Program, y, y1, y2, y3) -> dict:
    """v of eq. (18) with the optional integral term of Sec. V b.

    v_i = y_i^d(4) + k_i . [xi^(3), xi_ddot, xi_dot, xi] + k_Ii s_i  (i = l, phi, delta)
    v_j = y_j^d(2) + k_j . [xi_dot, xi] + k_Ij s_j                   (j = f_L, psi)
    with xi = y^d - y and s the integral of xi (a controller state).
    """
    yd_q = sp.Matrix(3, 5, lambda i, k: sp.Symbol(f"yd_q{i}_{k}", real=True))
    yd_fp = sp.Matrix(2, 3, lambda i, k: sp.Symbol(f"yd_fp{i}_{k}", real=True))
    K_q = sp.Matrix(3, 4, lambda i, k: sp.Symbol(f"k_q{i}_{k}", real=True))
    K_fp = sp.Matrix(2, 2, lambda i, k: sp.Symbol(f"k_fp{i}_{k}", real=True))
    K_I = sp.Matrix([sp.Symbol(f"k_I{i}", real=True) for i in range(5)])
    s_int = sp.Matrix([sp.Symbol(f"s_int{i}", real=True) for i in range(5)])
    v, xi = [], []
    for i in range(3):
        e = [yd_q[i, 0] - y[i], yd_q[i, 1] - y1[i], yd_q[i, 2] - y2[i], yd_q[i, 3] - y3[i]]
        xi.append(e[0])
        v.append(P.let(f"v_{i}", yd_q[i, 4] + K_q[i, 0] * e[3] + K_q[i, 1] * e[2]
                       + K_q[i, 2] * e[1] + K_q[i, 3] * e[0] + K_I[i] * s_int[i]))
    for j in range(2):
        e = [yd_fp[j, 0] - y[3 + j], yd_fp[j, 1] - y1[3 + j]]
        if j == 1:   # yaw error wrapped to (-pi, pi]
            e[0] = sp.atan2(sp.sin(e[0]), sp.cos(e[0]))
        xi.append(e[0])
        v.append(P.let(f"v_{3 + j}", yd_fp[j, 2] + K_fp[j, 0] * e[1] + K_fp[j, 1] * e[0]
                       + K_I[3 + j] * s_int[3 + j]))
    return {"yd_q": yd_q, "yd_fp": yd_fp, "K_q": K_q, "K_fp": K_fp, "K_I": K_I,
            "s_int": s_int, "v": sp.Matrix(v), "xi": sp.Matrix(xi)}
