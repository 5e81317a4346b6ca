"""Independent numpy references of the truth models of issue 14 (not from derivation/: written from the
equations of the README's "Truth models" section), for tests/test_truths.py."""
from __future__ import annotations

import numpy as np

from tethered_sim.physics.rotations import skew

E_Z = np.array([0.0, 0.0, 1.0])


def quat_R(q):
    """Body->world R of a quaternion of any norm (normalized first)."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def quat_dot(q, w):
    qw, qx, qy, qz = q
    return 0.5 * np.array([-qx * w[0] - qy * w[1] - qz * w[2], qw * w[0] + qy * w[2] - qz * w[1],
                           qw * w[1] + qz * w[0] - qx * w[2], qw * w[2] + qx * w[1] - qy * w[0]])


def actuators(act, u, a):
    """(applied, act_dot): clip, then first-order lags (rotor tau on f_R, tau_R; winch tau on tau_W_bar)."""
    lo = np.r_[a["thrust_min"], -np.asarray(a["torque_max"]), -a["winch_max"]]
    hi = np.r_[a["thrust_max"], np.asarray(a["torque_max"]), a["winch_max"]]
    sat = np.clip(u, lo, hi)
    tau = np.r_[[a["rotor_tau"]] * 4, a["winch_tau"]]
    lag = tau > 0
    applied = np.where(lag, act, sat)
    act_dot = np.where(lag, (sat - act) / np.where(lag, tau, 1.0), 0.0)
    return applied, act_dot


def friction(speed, a):
    return a["drum_coulomb"] * np.tanh(speed / a["drum_speed"]) + a["drum_viscous"] * speed


def drag(v, wind, c1, c2):
    rel = v - wind
    return -(c1 + c2 * np.linalg.norm(rel)) * rel


def tension(L, L_dot, rest, rest_dot, ea, c_u):
    e = L - rest
    if e <= 0:
        return 0.0
    return max(0.0, (ea * e + c_u * (L_dot - rest_dot)) / rest)


def elastic_rates(x, u, p_C, p_C_dot, wind, m, J, J_W_bar, g, o, ea, c_u, a, c1, c2):
    """x = (p, v, q, w, l0, l0_dot, act (5)) -> (x_dot, f_L, accelerometer, applied)."""
    p, v, q, w = x[0:3], x[3:6], x[6:10], x[10:13]
    l0, l0_dot, act = x[13], x[14], x[15:20]
    app, act_dot = actuators(act, u, a)
    R = quat_R(q)
    A, A_dot = p + R @ o, v + R @ np.cross(w, o)
    r = A - p_C
    L = np.linalg.norm(r)
    n = r / L
    f_L = tension(L, n @ (A_dot - p_C_dot), l0, l0_dot, ea, c_u)
    F_A = -f_L * n
    F = app[0] * R @ E_Z - m * g * E_Z + drag(v, wind, c1, c2) + F_A
    p_dd = F / m
    w_dot = (-np.cross(w, J * w) + app[1:4] + np.cross(o, R.T @ F_A)) / J
    l0_dd = (app[4] - friction(l0_dot, a) + f_L) / J_W_bar
    acc = R.T @ (p_dd + g * E_Z)
    return np.r_[v, p_dd, quat_dot(q, w), w_dot, l0_dot, l0_dd, act_dot], f_L, acc, app


def rigid_air_rates(x, u, p_C, p_C_dot, p_C_ddot, wind, m, J, J_W_bar, g, o, a, c1, c2):
    """The rigid link with actuators, drum friction and drag: Newton, Euler and the winch with the length
    constraint l = |A - p_C| solved as one linear system in (p_ddot, w_dot, f_L) (numpy)."""
    p, v, q, w, act = x[0:3], x[3:6], x[6:10], x[10:13], x[13:18]
    app, act_dot = actuators(act, u, a)
    R = quat_R(q)
    A, A_dot = p + R @ o, v + R @ np.cross(w, o)
    r, r_dot = A - p_C, A_dot - p_C_dot
    l = np.linalg.norm(r)
    n = r / l
    l_dot = n @ r_dot
    tau_W = app[4] - friction(l_dot, a)
    F0 = app[0] * R @ E_Z - m * g * E_Z + drag(v, wind, c1, c2)
    # unknowns z = (p_ddot (3), w_dot (3), f_L): m p_dd + f_L n = F0; J w_dot + f_L o x R^T n = -w x Jw + tau;
    # J_W_bar l_dd - f_L = tau_W with l_dd = n . (p_dd + R (w_dot x o) + R w x (w x o) - p_C_ddot)
    #                                        + (|r_dot|^2 - l_dot^2) / l
    M = np.zeros((7, 7))
    b = np.zeros(7)
    M[0:3, 0:3] = m * np.eye(3)
    M[0:3, 6] = n
    b[0:3] = F0
    M[3:6, 3:6] = np.diag(J)
    M[3:6, 6] = np.cross(o, R.T @ n)
    b[3:6] = -np.cross(w, J * w) + app[1:4]
    M[6, 0:3] = J_W_bar * n
    M[6, 3:6] = J_W_bar * (n @ R @ -skew(o))           # n . R (w_dot x o) = n . R (-[o]x) w_dot
    M[6, 6] = -1.0
    b[6] = tau_W - J_W_bar * (n @ (R @ np.cross(w, np.cross(w, o)) - p_C_ddot) + (r_dot @ r_dot - l_dot**2) / l)
    z = np.linalg.solve(M, b)
    p_dd, w_dot, f_L = z[0:3], z[3:6], z[6]
    acc = R.T @ (p_dd + g * E_Z)
    return np.r_[v, p_dd, quat_dot(q, w), w_dot, act_dot], f_L, acc, app


def segment_forces(pts, vel, l0, l0_dot, wind, ea, c_u, mu, drag_per_length, g):
    """Forces on the N+1 points of N segments (rest length l0 / N), and the tensions."""
    n = len(pts) - 1
    s, s_dot = l0 / n, l0_dot / n
    F = np.zeros_like(pts)
    T = np.zeros(n)
    for i in range(1, n + 1):
        d = pts[i] - pts[i - 1]
        L = np.linalg.norm(d)
        u = d / L
        T[i - 1] = tension(L, u @ (vel[i] - vel[i - 1]), s, s_dot, ea, c_u)
        rel = wind - (vel[i] + vel[i - 1]) / 2
        rel_n = rel - (rel @ u) * u
        Fd = drag_per_length * L * np.sqrt(rel_n @ rel_n + 1e-8) * rel_n
        W = -mu * s * g * E_Z
        F[i - 1] += T[i - 1] * u + Fd / 2 + W / 2
        F[i] += -T[i - 1] * u + Fd / 2 + W / 2
    return F, T
