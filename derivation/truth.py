"""Truth dynamics for the simulator, derived independently of the model of Sec. II.

Cartesian Newton-Euler of the vehicle (state p_R, v_R, quaternion, w_R in the
world / body frames), the winch equation and the link as a length constraint
l = |A - p_C| with A = p_R + R_R o the attachment point (o = 0: the CoM):
    m p_ddot = -f_L u + f_R R_R e_z - m g e_z,            u = (A - p_C)/l
    J w_dot  = -w x J w + tau_R + o x (-f_L R_R^T u)       (Sec. V e)
    J_W_bar l_ddot = tau_W_bar + f_L,  l_ddot = u.r_ddot + (|r_dot|^2 - l_dot^2)/l
with r_ddot = p_ddot + R_R (w_dot x o + w x (w x o)) - p_ddot_C. Linear in
(p_ddot, w_dot, f_L); eliminating p_ddot and w_dot leaves one scalar equation for f_L.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .model import E_Z, vec
from .program import Program


def quat_to_R(qw, qx, qy, qz) -> sp.Matrix:
    """Body->world rotation of a scalar-first quaternion, exact for any non-zero norm."""
    n2 = qw**2 + qx**2 + qy**2 + qz**2
    return sp.Matrix([
        [qw**2 + qx**2 - qy**2 - qz**2, 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy)],
        [2 * (qx * qy + qw * qz), qw**2 - qx**2 + qy**2 - qz**2, 2 * (qy * qz - qw * qx)],
        [2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), qw**2 - qx**2 - qy**2 + qz**2],
    ]) / n2


@dataclass
class TruthDerivation:
    P: Program
    inputs: dict
    x_dot: list         # d/dt of (p_R, v_R, quat, w_R)
    f_L: sp.Expr
    acc: sp.Matrix      # accelerometer (ideal): R_R^T (p_ddot + g e_z)
    l: sp.Expr
    l_dot: sp.Expr


def derive(extended: bool = False) -> TruthDerivation:
    """The rigid-link truth. `extended` adds an input (the `truth_air` function of the rigidx truth,
    derivation/truths.py): an external force F_air on the vehicle's CoM (world frame: drag), summed into
    F_ext, so F_air = 0 reproduces the plain truth's arithmetic (the downstream expressions keep their
    symbols and order). Drum friction needs no input: the caller passes tau_W_bar - f_fric as tau_W."""
    P = Program()
    p, v, w = vec("p_R"), vec("v_R"), vec("w_R")
    quat = sp.Matrix(sp.symbols("q_w q_x q_y q_z", real=True))
    f_R, tau_W = sp.symbols("f_R tau_W", real=True)
    tau = vec("tau_R")
    p_C, p_C_dot, p_C_ddot = vec("p_C"), vec("p_C_dot"), vec("p_C_ddot")
    m, g, J_W_bar = sp.symbols("m_R g J_W_bar", positive=True)
    J = vec("J_R")
    o = vec("o")
    Jm = sp.diag(*J)

    R = P.let_matrix("R", quat_to_R(*quat))
    Ro = P.let_matrix("Ro", R * o)
    wxo = P.let_matrix("wxo", w.cross(o))
    r = P.let_matrix("r", p + Ro - p_C)
    r_dot = P.let_matrix("r_dot", v + R * wxo - p_C_dot)
    l = P.let("l", sp.sqrt((r.T * r)[0]))
    u = P.let_matrix("u", r / l)
    l_dot = P.let("l_dot", (u.T * r_dot)[0])
    F_air = vec("F_air")
    if extended:
        F = P.let_matrix("F_ext", P.let_matrix("F_0", f_R * R * E_Z - m * g * E_Z) + F_air)
    else:
        F = P.let_matrix("F_ext", f_R * R * E_Z - m * g * E_Z)
    M = P.let_matrix("M_ext", -w.cross(Jm * w) + tau)
    n = P.let_matrix("n", o.cross(R.T * u))                     # torque arm of -f_L u

    f_L = sp.Symbol("f_L_unknown", real=True)
    p_ddot = (F - f_L * u) / m                                  # Newton
    w_dot = Jm.inv() * (M - f_L * n)                            # Euler
    r_ddot = p_ddot + R * (w_dot.cross(o) + w.cross(wxo)) - p_C_ddot
    l_ddot = (u.T * r_ddot)[0] + ((r_dot.T * r_dot)[0] - l_dot**2) / l
    residual = J_W_bar * l_ddot - tau_W - f_L                  # winch (5), affine in f_L
    slope = sp.diff(residual, f_L)
    if slope.has(f_L) or slope == 0:
        raise RuntimeError("winch-constraint equation is not affine in f_L")
    f_L_sol = P.let("f_L", -residual.xreplace({f_L: 0}) / slope)
    p_dd = P.let_matrix("p_ddot", p_ddot.xreplace({f_L: f_L_sol}))
    w_d = P.let_matrix("w_dot", w_dot.xreplace({f_L: f_L_sol}))
    qw, qx, qy, qz = quat
    quat_dot = sp.Rational(1, 2) * sp.Matrix([          # q_dot = 1/2 q (x) [0, w], body rates
        -qx * w[0] - qy * w[1] - qz * w[2],
        qw * w[0] + qy * w[2] - qz * w[1],
        qw * w[1] + qz * w[0] - qx * w[2],
        qw * w[2] + qx * w[1] - qy * w[0],
    ])
    acc = P.let_matrix("acc", R.T * (p_dd + g * E_Z))
    inputs = {"x": list(p) + list(v) + list(quat) + list(w), "u": [f_R, *tau, tau_W],
              "platform": list(p_C) + list(p_C_dot) + list(p_C_ddot),
              "params": [m, *J, J_W_bar, g, *o]}
    if extended:
        inputs["air"] = list(F_air)
    x_dot = list(v) + list(p_dd) + list(quat_dot) + list(w_d)
    return TruthDerivation(P, inputs, x_dot, f_L_sol, acc, l, l_dot)


@dataclass
class RelativeDerivation:
    P: Program
    inputs: dict
    q: list
    q_dot: list
    R_R: list


def derive_relative() -> RelativeDerivation:
    """Link coordinates q = (l, phi, delta) and q_dot of the attachment point in the platform frame."""
    P = Program()
    p, v, w = vec("p_R"), vec("v_R"), vec("w_R")
    quat = sp.Matrix(sp.symbols("q_w q_x q_y q_z", real=True))
    p_C, p_C_dot, w_C = vec("p_C"), vec("p_C_dot"), vec("w_C")
    R_C = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"R_C_{i}{j}", real=True))
    o = vec("o")
    R = P.let_matrix("R", quat_to_R(*quat))
    rC = P.let_matrix("r_C", R_C.T * (p + R * o - p_C))
    rC_dot = P.let_matrix("r_C_dot", R_C.T * (v + R * w.cross(o) - p_C_dot) - w_C.cross(rC))
    l = P.let("l", sp.sqrt((rC.T * rC)[0]))
    rho = P.let("rho", sp.sqrt(rC[0] ** 2 + rC[2] ** 2))
    phi = P.let("phi", sp.atan2(rC[2], rC[0]))
    delta = P.let("delta", sp.atan2(-rC[1], rho))
    # r_C = l d(phi, delta): invert r_C_dot = J_q q_dot with the orthogonal columns of J_q.
    d = sp.Matrix([rC[0] / l, rC[1] / l, rC[2] / l])
    d_phi = sp.Matrix([-rC[2] / l, 0, rC[0] / l])                         # = c_delta (-s_phi, 0, c_phi)
    d_delta = sp.Matrix([rC[1] * rC[0] / (l * rho), -rho / l, rC[1] * rC[2] / (l * rho)])  # dd/ddelta
    l_dot = (d.T * rC_dot)[0]
    phi_dot = (d_phi.T * rC_dot)[0] / (rho**2 / l)
    delta_dot = (d_delta.T * rC_dot)[0] / l
    inputs = {"x": list(p) + list(v) + list(quat) + list(w), "p_C": list(p_C), "p_C_dot": list(p_C_dot),
              "R_C": list(R_C), "w_C": list(w_C), "o": list(o)}
    return RelativeDerivation(P, inputs, [l, phi, delta], [l_dot, phi_dot, delta_dot],
                              list(R))
