"""Vector layouts of the generated functions (mirrors derivation/generate.py; matrices row-major).

x_bar    (22): q = (l, phi, delta), q_dot, R_R (9, row-major, body->world), w_R (body),
               f_R, f_R_dot, tau_W_bar, tau_W_bar_dot                       [m, rad, N, N m/m]
platform (33): R_C (9), v_C and 1st..3rd derivatives (12, platform frame), w_C and 1st..3rd (12)
params    (6): m_R, J_Rx, J_Ry, J_Rz, J_W_bar = J_W / r_W^2, g
yd       (21): (l, phi, delta) x derivatives 0..4 (row-major 3x5), (f_L, psi) x 0..2 (2x3)
gains    (21): k_q (3x4: each row multiplies [xi^(3), xi_ddot, xi_dot, xi]), k_fp (2x2: [xi_dot, xi]),
               k_I (5: integral gains of l, phi, delta, f_L, psi)
u_bar     (5): f_R_ddot, tau_Rx, tau_Ry, tau_Rz, tau_W_bar_ddot
truth x  (13): p_R (world), v_R (world), quaternion (scalar first, body->world), w_R (body)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

N_XBAR, N_PLATFORM, N_PARAMS, N_YD, N_GAINS = 22, 33, 6, 21, 21
SL_Q, SL_QDOT, SL_R, SL_W = slice(0, 3), slice(3, 6), slice(6, 15), slice(15, 18)
I_FR, I_FRDOT, I_TW, I_TWDOT = 18, 19, 20, 21


@dataclass(frozen=True)
class Params:
    """Physical parameters (SI): vehicle mass and diagonal inertia, winch radius and inertia, gravity."""

    m_R: float = 1.0
    J_R: tuple = (0.25, 0.25, 0.25)
    r_W: float = 0.2
    J_W: float = 0.15
    g: float = 9.81

    @property
    def J_W_bar(self) -> float:
        return self.J_W / self.r_W**2

    def vector(self) -> np.ndarray:
        return np.array([self.m_R, *self.J_R, self.J_W_bar, self.g], dtype=float)


def pack_xbar(q, q_dot, R, w, f_R, f_R_dot, tau_W_bar, tau_W_bar_dot) -> np.ndarray:
    return np.concatenate([np.ravel(q), np.ravel(q_dot), np.ravel(R), np.ravel(w),
                           [f_R, f_R_dot, tau_W_bar, tau_W_bar_dot]]).astype(float)


def pack_platform(R_C, v, w) -> np.ndarray:
    """R_C (3,3), v (4,3): v_C and derivatives, w (4,3): w_C and derivatives -> (33,)."""
    return np.concatenate([np.ravel(R_C), np.ravel(v), np.ravel(w)]).astype(float)


def pack_yd(q_derivs, f_L_derivs, psi_derivs) -> np.ndarray:
    """q_derivs (3,5), f_L_derivs (3,), psi_derivs (3,) -> (21,)."""
    return np.concatenate([np.ravel(q_derivs), np.ravel(f_L_derivs), np.ravel(psi_derivs)]).astype(float)
