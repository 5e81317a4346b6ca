"""Sec. II model in our signs: link direction, J_q, W and the closed form of (9).

Conventions (DEVELOPERS.md): z up, gravity -g e_z, thrust +f_R R_R e_z,
d(phi, delta) = [c_delta c_phi, -s_delta, c_delta s_phi], p_R = p_C + l R_C d,
tension on the vehicle -f_L R_C d, winch J_W_bar l_ddot = tau_W_bar + f_L.
The platform enters through R_C, its velocity in its own frame v_C (the paper's
dot p_C^C) with derivatives, and omega_C (body frame) with derivatives.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .program import Program

E_Z = sp.Matrix([0, 0, 1])


def vec(name: str, n: int = 3) -> sp.Matrix:
    return sp.Matrix([sp.Symbol(f"{name}_{i}", real=True) for i in range(n)])


def mat3(name: str) -> sp.Matrix:
    """Rotation matrix symbols, R[i, j] named name_ij (row-major)."""
    return sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"{name}_{i}{j}", real=True))


def skew(w) -> sp.Matrix:
    """[w]_x, so that [w]_x a = w x a."""
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def link_direction(phi, delta) -> sp.Matrix:
    """d^C(phi, delta) (Sec. II)."""
    return sp.Matrix([sp.cos(delta) * sp.cos(phi), -sp.sin(delta), sp.cos(delta) * sp.sin(phi)])


def J_q(l, phi, delta) -> sp.Matrix:
    """J_q = d(l d)/dq, eq. (6): columns d, l dd/dphi, l dd/ddelta (mutually orthogonal)."""
    d = link_direction(phi, delta)
    return sp.Matrix.hstack(d, l * d.diff(phi), l * d.diff(delta))


@dataclass
class Symbols:
    """Leaf symbols of the model: state, inputs, platform motion X_C^4, parameters."""

    q: sp.Matrix = None
    q_dot: sp.Matrix = None
    R_R: sp.Matrix = None
    w_R: sp.Matrix = None
    f_R: sp.Symbol = None
    f_R_dot: sp.Symbol = None
    tau_W: sp.Symbol = None          # tau_W_bar = tau_W / r_W
    tau_W_dot: sp.Symbol = None
    u_bar: sp.Matrix = None          # (f_R_ddot, tau_Rx, tau_Ry, tau_Rz, tau_W_bar_ddot)
    R_C: sp.Matrix = None
    v_C: list = None                 # v_C and its 1st..3rd derivatives (platform frame)
    w_C: list = None                 # omega_C and its 1st..3rd derivatives (platform frame)
    m_R: sp.Symbol = None
    J_R: sp.Matrix = None            # diagonal entries
    J_W_bar: sp.Symbol = None        # J_W / r_W^2
    g: sp.Symbol = None

    @classmethod
    def make(cls) -> "Symbols":
        s = sp.Symbol
        return cls(
            q=sp.Matrix([s("l", positive=True), s("phi", real=True), s("delta", real=True)]),
            q_dot=sp.Matrix([s("l_dot", real=True), s("phi_dot", real=True), s("delta_dot", real=True)]),
            R_R=mat3("R_R"), w_R=vec("w_R"),
            f_R=s("f_R", real=True), f_R_dot=s("f_R_dot", real=True),
            tau_W=s("tau_W", real=True), tau_W_dot=s("tau_W_dot", real=True),
            u_bar=vec("u_bar", 5),
            R_C=mat3("R_C"),
            v_C=[vec(f"v_C{k}") for k in range(4)],
            w_C=[vec(f"w_C{k}") for k in range(4)],
            m_R=s("m_R", positive=True), J_R=vec("J_R"), J_W_bar=s("J_W_bar", positive=True),
            g=s("g", positive=True),
        )

    def omega_dot(self, with_torque: bool = True) -> sp.Matrix:
        """J_R w_dot = -w x J_R w + tau_R (Euler, body frame)."""
        J = sp.diag(*self.J_R)
        tau = sp.Matrix(self.u_bar[1:4]) if with_torque else sp.zeros(3, 1)
        return J.inv() * (-self.w_R.cross(J * self.w_R) + tau)

    def platform_rules(self, order: int = 3) -> dict:
        """Time derivatives of the platform leaves: dR_C/dt = R_C [w_C]x, chains of v_C, w_C."""
        rules = dict(zip(self.R_C, self.R_C * skew(self.w_C[0])))
        for k in range(order):
            rules.update(zip(self.v_C[k], self.v_C[k + 1]))
            rules.update(zip(self.w_C[k], self.w_C[k + 1]))
        return rules


def a_bar_x(S: Symbols) -> sp.Matrix:
    """ā_x of eq. (6) written out from J_q by SymPy differentiation (reference for tests)."""
    l, phi, delta = S.q
    Jq = J_q(l, phi, delta)
    r = l * link_direction(phi, delta)
    r_dot = Jq * S.q_dot
    Jq_dot_q_dot = r_dot.jacobian(S.q) * S.q_dot          # (d/dt J_q) q_dot
    Om, Om_dot = skew(S.w_C[0]), skew(S.w_C[1])
    return Om * (S.v_C[0] + Om * r + 2 * r_dot) + S.v_C[1] + Om_dot * r + Jq_dot_q_dot


def add_kinematics(P: Program, q, q_dot, v_C: list, w_C: list) -> dict:
    """Append d, dd/dphi, dd/ddelta and ā_x (eq. (6)) as named intermediates.

    The trigonometric functions of phi, delta are named once, so every time
    derivative taken later is a short polynomial in named symbols.
    """
    l, phi, delta = q
    l_dot, phi_dot, delta_dot = q_dot
    c_p, s_p = P.let("c_phi", sp.cos(phi)), P.let("s_phi", sp.sin(phi))
    c_d, s_d = P.let("c_delta", sp.cos(delta)), P.let("s_delta", sp.sin(delta))
    d = P.let_matrix("d", sp.Matrix([c_d * c_p, -s_d, c_d * s_p]))
    d_phi = P.let_matrix("d_phi", sp.Matrix([-c_d * s_p, 0, c_d * c_p]))            # dd/dphi
    d_delta = P.let_matrix("d_delta", sp.Matrix([-s_d * c_p, -c_d, -s_d * s_p]))    # dd/ddelta
    d_pp = -c_d * sp.Matrix([c_p, 0, s_p])                                          # d2d/dphi2
    d_pd = s_d * sp.Matrix([s_p, 0, -c_p])                                          # d2d/dphi ddelta
    r = P.let_matrix("r", l * d)                                                    # l d
    tang = P.let_matrix("r_tan", phi_dot * d_phi + delta_dot * d_delta)
    r_dot = P.let_matrix("r_dot", l_dot * d + l * tang)                             # J_q q_dot
    Jq_dot_q_dot = P.let_matrix(                                                    # (d/dt J_q) q_dot
        "Jqd_qd", 2 * l_dot * tang + l * (phi_dot**2 * d_pp + 2 * phi_dot * delta_dot * d_pd
                                          - delta_dot**2 * d))
    Om, Om_dot = skew(w_C[0]), skew(w_C[1])
    a_bar = P.let_matrix("a_bar_x", Om * (v_C[0] + Om * r + 2 * r_dot) + v_C[1] + Om_dot * r
                         + Jq_dot_q_dot)                                            # eq. (6)
    return {"d": d, "d_phi": d_phi, "d_delta": d_delta, "a_bar_x": a_bar, "c_delta": c_d}


def add_model(P: Program, S: Symbols) -> tuple[sp.Matrix, sp.Matrix]:
    """Append [q_ddot; f_L] = W^-1 (a + a_u), eq. (9), in closed form; returns (Y, F).

    With F = -a_x - a_g + a_fR (eq. (7), our sign of a_fR = f_R R_C^T R_R e_z),
    eq. (8) projected on the orthogonal columns of J_q gives
      (m + J_W_bar) l_ddot = d.F + tau_W_bar,    f_L = J_W_bar l_ddot - tau_W_bar,
      m l c_delta^2 phi_ddot = (dd/dphi).F,      m l delta_ddot = (dd/ddelta).F.
    """
    l = S.q[0]
    m = S.m_R
    k = add_kinematics(P, S.q, S.q_dot, S.v_C, S.w_C)
    a_g = m * S.g * S.R_C.T * E_Z                                      # eq. (7)
    z_R = P.let_matrix("z_R", S.R_C.T * S.R_R * E_Z)                   # thrust axis, platform frame
    F = P.let_matrix("F", -m * k["a_bar_x"] - a_g + S.f_R * z_R)
    dF = P.let("dF", (k["d"].T * F)[0])
    # Divisions only in named reciprocals: their derivatives are then products.
    inv_mJ = P.let("inv_mJ", 1 / (m + S.J_W_bar))
    inv_ml = P.let("inv_ml", 1 / (m * l))
    inv_c2 = P.let("inv_c2", 1 / k["c_delta"] ** 2)
    l_ddot = P.let("l_ddot", (dF + S.tau_W) * inv_mJ)
    phi_ddot = P.let("phi_ddot", (k["d_phi"].T * F)[0] * inv_ml * inv_c2)
    delta_ddot = P.let("delta_ddot", (k["d_delta"].T * F)[0] * inv_ml)
    f_L = P.let("f_L", S.J_W_bar * l_ddot - S.tau_W)
    return sp.Matrix([l_ddot, phi_ddot, delta_ddot, f_L]), F


def W_matrix(S: Symbols) -> sp.Matrix:
    """W of eq. (8) in our signs (used only by tests: the generated code never inverts it)."""
    l, phi, delta = S.q
    top = sp.Matrix.hstack(S.m_R * J_q(l, phi, delta), link_direction(phi, delta))
    return sp.Matrix.vstack(top, sp.Matrix([[S.J_W_bar, 0, 0, -1]]))


def rhs_vector(S: Symbols) -> sp.Matrix:
    """a + a_u of eq. (8): [-a_x - a_g + a_fR; tau_W_bar]."""
    a_x = S.m_R * a_bar_x(S)
    a_g = S.m_R * S.g * S.R_C.T * E_Z
    a_fR = S.f_R * S.R_C.T * S.R_R * E_Z
    return sp.Matrix.vstack(-a_x - a_g + a_fR, sp.Matrix([S.tau_W]))


def yaw(R) -> sp.Expr:
    """Z-Y-X Euler yaw psi of R."""
    return sp.atan2(R[1, 0], R[0, 0])


def add_yaw_rate(P: Program, R, w) -> sp.Expr:
    """psi_dot of psi = atan2(R_10, R_00) with R_dot = R [w]x, over a named 1/(R_00^2 + R_10^2)."""
    R_dot = R * skew(w)
    inv_c2 = P.let("inv_cos2_pitch", 1 / (R[0, 0] ** 2 + R[1, 0] ** 2))
    return P.let("psi_dot", (R[0, 0] * R_dot[1, 0] - R[1, 0] * R_dot[0, 0]) * inv_c2)


def state_rules(S: Symbols, Y: sp.Matrix, with_torque: bool = True, w_dot=None) -> dict:
    """Time derivatives of the extended-state leaves x_bar along the dynamics (1), (2), (9).

    `w_dot` may be named program symbols for the Euler equation (2) (keeps divisions out).
    """
    rules = dict(zip(S.q, S.q_dot))
    rules.update(zip(S.q_dot, Y[0:3]))
    rules.update(zip(S.R_R, S.R_R * skew(S.w_R)))
    rules.update(zip(S.w_R, S.omega_dot(with_torque) if w_dot is None else w_dot))
    rules[S.f_R] = S.f_R_dot
    rules[S.tau_W] = S.tau_W_dot
    if with_torque:
        rules[S.f_R_dot] = S.u_bar[0]
        rules[S.tau_W_dot] = S.u_bar[4]
    return rules
