"""Independent references: plain numpy written from the conventions, not from derivation/.

The conventions (README, issue #16): world z up, gravity -g e_z; thrust f_R R_R e_z; link direction in
the platform frame d(phi, delta) = [c_delta c_phi, -s_delta, c_delta s_phi], p_R = p_C + l R_C d; the
tension on the vehicle -f_L u (u: unit vector from the winch to the attachment point A = p_R + R_R o);
winch J_W_bar l_ddot = tau_W_bar + f_L; R_dot = R [w]x, J w_dot = -w x J w + tau_R + o x (R_R^T F) with
F = -f_L u; quaternions scalar-first, body->world; yaw psi = Z-Y-X yaw of R_R; accelerometer at O_R:
R_R^T (p_ddot_R + g e_z); magnetometer R_R^T h^W.

Nothing here imports derivation/ or tethered_sim.physics: the tests compare the generated code with
these functions (the third corner of the triangle derivation - generated C - reference; test_generated
is the first). Each function solves the equations as written (a linear system for the accelerations and
the tension) rather than eliminating unknowns the way the SymPy program does.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

E_Z = np.array([0.0, 0.0, 1.0])


def skew(a) -> np.ndarray:
    """[a]x, with [a]x b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def vee(M) -> np.ndarray:
    """a of a skew-symmetric [a]x (antisymmetric part)."""
    return 0.5 * np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])


def quat_to_R(q) -> np.ndarray:
    """Body->world rotation of the scalar-first quaternion q (normalized here)."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    # R v = q (x) [0, v] (x) q*, written out
    return np.array([[w*w + x*x - y*y - z*z, 2*(x*y - w*z), 2*(x*z + w*y)],
                     [2*(x*y + w*z), w*w - x*x + y*y - z*z, 2*(y*z - w*x)],
                     [2*(x*z - w*y), 2*(y*z + w*x), w*w - x*x - y*y + z*z]])


def quat_mul(a, b) -> np.ndarray:
    """Hamilton product a (x) b, scalar first."""
    a0, av, b0, bv = a[0], np.asarray(a[1:]), b[0], np.asarray(b[1:])
    return np.concatenate([[a0 * b0 - av @ bv], a0 * bv + b0 * av + np.cross(av, bv)])


def axis_rotation(axis, angle) -> np.ndarray:
    """exp(angle [axis]x) for a unit axis (Rodrigues)."""
    K = skew(np.asarray(axis, dtype=float) / np.linalg.norm(axis))
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def rotation_log(R) -> np.ndarray:
    """Rotation vector v with exp([v]x) = R (angle below pi)."""
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    th = np.arccos(c)
    v = vee(R)
    return v if th < 1e-12 else v * th / np.sin(th)


def yaw(R) -> float:
    """Z-Y-X Euler yaw: R = Rz(psi) Ry(theta) Rx(phi) has R[1,0] / R[0,0] = tan(psi)."""
    return float(np.arctan2(R[1, 0], R[0, 0]))


def link_direction(phi, delta) -> np.ndarray:
    return np.array([np.cos(delta) * np.cos(phi), -np.sin(delta), np.cos(delta) * np.sin(phi)])


def direction_partials(phi, delta) -> dict:
    """d and its first and second partial derivatives in phi and delta (by hand)."""
    cp, sp, cd, sd = np.cos(phi), np.sin(phi), np.cos(delta), np.sin(delta)
    return {"d": np.array([cd * cp, -sd, cd * sp]),
            "p": np.array([-cd * sp, 0.0, cd * cp]),             # dd/dphi
            "t": np.array([-sd * cp, -cd, -sd * sp]),            # dd/ddelta
            "pp": np.array([-cd * cp, 0.0, -cd * sp]),
            "pt": np.array([sd * sp, 0.0, -sd * cp]),
            "tt": np.array([-cd * cp, sd, -cd * sp])}


def link_coordinates(r_C) -> np.ndarray:
    """(l, phi, delta) of a position r_C = l d(phi, delta) in the platform frame."""
    x, y, z = r_C
    return np.array([np.linalg.norm(r_C), np.arctan2(z, x), np.arctan2(-y, np.hypot(x, z))])


# ----------------------------------------------------------------------------------------
# Truth: Newton-Euler of the vehicle, the winch, the link as the constraint l = |A - p_C|
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class TruthParams:
    m: float
    J: np.ndarray            # diagonal of J_R
    J_W_bar: float           # J_W / r_W^2 (true)
    g: float
    o: np.ndarray            # link offset, body frame

    def vector(self) -> np.ndarray:
        """The simulator's truth parameter vector (m_R, J_R, J_W_bar, g, o): the wrapper's layout."""
        return np.concatenate([[self.m], self.J, [self.J_W_bar, self.g], self.o])


def truth(x, u, p_C, p_C_dot, p_C_ddot, P: TruthParams) -> dict:
    """Accelerations, tension and the specific force at O_R of the truth at state x under inputs u.

    x = (p_R, v_R, quaternion, w_R); u = (f_R, tau_R (3), tau_W_bar). Unknowns (p_ddot, w_dot, f_L):
        m p_ddot + f_L u_L                   = f_R R e_z - m g e_z          (Newton)
        J w_dot  - o x (R^T (-f_L u_L))      = -w x J w + tau_R             (Euler, torque at A)
        J_W_bar l_ddot - f_L                 = tau_W_bar                    (winch)
    with l_ddot = u_L . A_ddot_rel + (|A_dot_rel|^2 - l_dot^2) / l, A_ddot_rel = p_ddot +
    R (w_dot x o + w x (w x o)) - p_ddot_C; solved as one 7x7 linear system.
    """
    x = np.asarray(x, dtype=float)
    p, v, quat, w = x[0:3], x[3:6], x[6:10], x[10:13]
    f_R, tau, tau_W = u[0], np.asarray(u[1:4], dtype=float), u[4]
    R = quat_to_R(quat)
    o, J, m = P.o, np.asarray(P.J, dtype=float), P.m
    rel = p + R @ o - p_C
    l = np.linalg.norm(rel)
    uL = rel / l
    rel_dot = v + R @ np.cross(w, o) - p_C_dot
    l_dot = uL @ rel_dot
    M, b = np.zeros((7, 7)), np.zeros(7)
    M[0:3, 0:3], M[0:3, 6] = m * np.eye(3), uL
    b[0:3] = f_R * R @ E_Z - m * P.g * E_Z
    M[3:6, 3:6] = np.diag(J)
    M[3:6, 6] = np.cross(o, R.T @ uL)             # moves -o x (-f_L R^T u) to the left side
    b[3:6] = -np.cross(w, J * w) + tau
    # u_L . R (w_dot x o) = (R^T u_L) . (w_dot x o) = w_dot . (o x R^T u_L)
    M[6, 0:3], M[6, 3:6], M[6, 6] = P.J_W_bar * uL, P.J_W_bar * np.cross(o, R.T @ uL), -1.0
    known = uL @ (R @ np.cross(w, np.cross(w, o)) - p_C_ddot) + (rel_dot @ rel_dot - l_dot**2) / l
    b[6] = tau_W - P.J_W_bar * known
    sol = np.linalg.solve(M, b)
    p_ddot, w_dot, f_L = sol[0:3], sol[3:6], sol[6]
    quat_dot = 0.5 * quat_mul(quat, np.concatenate([[0.0], w]))
    return {"x_dot": np.concatenate([v, p_ddot, quat_dot, w_dot]), "f_L": f_L, "p_ddot": p_ddot,
            "w_dot": w_dot, "u": uL, "R": R, "l": l, "l_dot": l_dot,
            "acc": R.T @ (p_ddot + P.g * E_Z)}


def link_length(x, p_C, o) -> float:
    """l = |p_R + R_R o - p_C| of a truth state."""
    return float(np.linalg.norm(x[0:3] + quat_to_R(x[6:10]) @ o - p_C))


# ----------------------------------------------------------------------------------------
# The model of Sec. II in link coordinates: [q_ddot; f_L] from Newton in the platform frame + winch
# ----------------------------------------------------------------------------------------

def model(x_bar, platform, params) -> tuple[np.ndarray, float]:
    """(q_ddot, f_L) at x_bar (22) on platform (33) with params (m, J (3), J_W_bar, g).

    With r = l d the position of O_R in the platform frame, p_R = p_C + R_C r, p_dot_C = R_C v_C:
        R_C^T p_ddot_R = v_C_dot + w_C x v_C + w_C_dot x r + w_C x (w_C x r) + 2 w_C x r_dot + r_ddot,
        r_ddot = l_ddot d + l (phi_ddot d_phi + delta_ddot d_delta) + (terms in q_dot only),
        m R_C^T p_ddot_R = f_R R_C^T R_R e_z - f_L d - m g R_C^T e_z,     J_W_bar l_ddot = tau_W_bar + f_L,
    four linear equations in (l_ddot, phi_ddot, delta_ddot, f_L), solved numerically.
    """
    x_bar, platform = np.asarray(x_bar, dtype=float), np.asarray(platform, dtype=float)
    (l, phi, delta), (l_d, phi_d, delta_d) = x_bar[0:3], x_bar[3:6]
    R_R, f_R, tau_W = x_bar[6:15].reshape(3, 3), x_bar[18], x_bar[20]
    R_C, v, v_dot = platform[0:9].reshape(3, 3), platform[9:12], platform[12:15]
    w, w_dot = platform[21:24], platform[24:27]
    m, J_W_bar, g = params[0], params[4], params[5]
    D = direction_partials(phi, delta)
    r = l * D["d"]
    tangent = phi_d * D["p"] + delta_d * D["t"]
    r_dot = l_d * D["d"] + l * tangent
    r_ddot_known = 2 * l_d * tangent + l * (phi_d**2 * D["pp"] + 2 * phi_d * delta_d * D["pt"]
                                            + delta_d**2 * D["tt"])
    a_known = v_dot + np.cross(w, v) + np.cross(w_dot, r) + np.cross(w, np.cross(w, r)) \
        + 2 * np.cross(w, r_dot) + r_ddot_known
    M, b = np.zeros((4, 4)), np.zeros(4)
    M[0:3, 0], M[0:3, 1], M[0:3, 2], M[0:3, 3] = m * D["d"], m * l * D["p"], m * l * D["t"], D["d"]
    b[0:3] = f_R * R_C.T @ R_R @ E_Z - m * g * R_C.T @ E_Z - m * a_known
    M[3, 0], M[3, 3], b[3] = J_W_bar, -1.0, tau_W
    sol = np.linalg.solve(M, b)
    return sol[0:3], float(sol[3])


# ----------------------------------------------------------------------------------------
# Smooth test signals with exact derivatives
# ----------------------------------------------------------------------------------------

def sine_derivs(t, a, f, phase, offset, n):
    """offset + a sin(f t + phase) and its first n derivatives, (n + 1,)."""
    k = np.arange(n + 1)
    out = a * f**k * np.sin(f * t + phase + k * np.pi / 2)
    out[0] += offset
    return out


class Plan:
    """A desired y(t) = (l, phi, delta, f_L, psi) of sinusoids, in the flat map's yd layout (21)."""

    Q = ((2.0, 0.3, 1.3, 0.0), (1.2, 0.2, 0.9, 0.4), (0.1, 0.25, 1.1, 1.0))   # offset, amplitude, freq, phase
    F = (2.0, 0.5, 0.7, 0.2)
    PSI = (0.3, 0.4, 0.5, 0.3)

    def yd(self, t) -> np.ndarray:
        q = [sine_derivs(t, a, f, ph, c, 4) for c, a, f, ph in self.Q]
        fl = sine_derivs(t, self.F[1], self.F[2], self.F[3], self.F[0], 2)
        psi = sine_derivs(t, self.PSI[1], self.PSI[2], self.PSI[3], self.PSI[0], 2)
        return np.concatenate([*q, fl, psi])


class Platform:
    """R_C(t) = Rz(th1(t)) Rx(th2(t)), v_C(t) sinusoids: every input of the platform vector exact.

    omega_C = vee(R_C^T R_C_dot) = (th2', sin(th2) th1', cos(th2) th1') and its derivatives are
    differentiated symbolically once (plain calculus on this closed form, not the derivation program).
    """

    V = ((1.0, 0.6, 0.8, 0.0), (0.0, 0.4, 0.9, 0.5), (0.0, 0.3, 1.3, 1.0))

    def __init__(self):
        import sympy as sp
        t = sp.Symbol("t", real=True)
        th1 = 0.4 * t + 0.3 * sp.sin(0.7 * t)
        th2 = 0.2 + 0.25 * sp.sin(1.1 * t + 0.3)
        w = sp.Matrix([sp.diff(th2, t), sp.sin(th2) * sp.diff(th1, t), sp.cos(th2) * sp.diff(th1, t)])
        self._w = sp.lambdify(t, [w.diff(t, k) if k else w for k in range(4)], "numpy")
        self._th = sp.lambdify(t, [th1, th2], "numpy")

    def R(self, t) -> np.ndarray:
        th1, th2 = self._th(t)
        return axis_rotation([0, 0, 1], th1) @ axis_rotation([1, 0, 0], th2)

    def vector(self, t) -> np.ndarray:
        """(33,): R_C, v_C and 3 derivatives, omega_C and 3 derivatives (platform frame)."""
        v = np.array([sine_derivs(t, a, f, ph, c, 3) for c, a, f, ph in self.V]).T     # (4, 3)
        w = np.array([np.ravel(np.asarray(wk, dtype=float)) for wk in self._w(t)])    # (4, 3)
        return np.concatenate([self.R(t).ravel(), v.ravel(), w.ravel()])


def fd_derivative(f, t, h):
    """First derivative of f at t by the 5-point central stencil (error h^4 f^(5) / 30)."""
    return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h)


def fd_second(f, t, h):
    """Second derivative of f at t by the 5-point central stencil (error h^4 f^(6) / 90)."""
    return (-f(t - 2 * h) + 16 * f(t - h) - 30 * f(t) + 16 * f(t + h) - f(t + 2 * h)) / (12 * h * h)
