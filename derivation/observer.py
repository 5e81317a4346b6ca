"""Sec. IV observer algebra in our signs: W_R, the tension estimate w_8, sigma of (20)-(21).

Newton (4) with the accelerometer w_5 = R_R^T (p_ddot_R + g e_z) gives
    f_L R_R^T R_C d = f_R e_z - m_R w_5,
so w_8 = |f_R e_z - m_R w_5| estimates f_L and s_1^R = (f_R e_z - m_R w_5)/w_8
is the link direction in the body frame, s_1^W = R_C d(w_3, w_4) in the world
frame. With the magnetometer w_7 = R_R^T h^W, the bases
    s_2 = s_1 x h / |s_1 x h|,  s_3 = s_1 x s_2
give R_R = S^W S^R^T (undefined when the link is parallel to h^W or f_L = 0).
sigma(z, u, W_R, w_1) is the q_ddot of the model (9) at the estimated state.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .model import E_Z, Symbols, add_model, link_direction, vec
from .program import Program


@dataclass
class AttitudeDerivation:
    P: Program
    inputs: dict
    R_R: sp.Matrix
    w_8: sp.Expr
    s1_cross_h: sp.Expr     # |s_1^W x h^W| (conditioning of W_R)


def derive_attitude() -> AttitudeDerivation:
    S = Symbols.make()
    P = Program()
    phi, delta = sp.Symbol("w_3", real=True), sp.Symbol("w_4", real=True)
    w5, w7, h = vec("w_5"), vec("w_7"), vec("h_W")
    f_R, m = S.f_R, S.m_R
    fvec = P.let_matrix("fl_R", f_R * E_Z - m * w5)
    w_8 = P.let("w_8", sp.sqrt((fvec.T * fvec)[0]))
    s1R = P.let_matrix("s1_R", fvec / w_8)
    s1W = P.let_matrix("s1_W", S.R_C * link_direction(phi, delta))

    def basis(s1, field, tag):
        c = P.let_matrix(f"c_{tag}", s1.cross(field))
        n = P.let(f"n_{tag}", sp.sqrt((c.T * c)[0]))
        s2 = P.let_matrix(f"s2_{tag}", c / n)
        s3 = P.let_matrix(f"s3_{tag}", s1.cross(s2))
        return sp.Matrix.hstack(s1, s2, s3), n

    SR, _ = basis(s1R, w7, "R")
    SW, nW = basis(s1W, h, "W")
    R = P.let_matrix("W_R", SW * SR.T)
    inputs = {"R_C": list(S.R_C), "w_3": phi, "w_4": delta, "w_5": list(w5), "w_7": list(w7),
              "f_R": f_R, "m_R": m, "h_W": list(h)}
    return AttitudeDerivation(P, inputs, R, w_8, nW)


@dataclass
class ModelDerivation:
    P: Program
    S: Symbols
    Y: sp.Matrix       # [q_ddot; f_L]: sigma (first three) and the model tension


def derive_model() -> ModelDerivation:
    """Eq. (9) alone (sigma and f_L), used by the observer (21) and by tests."""
    S = Symbols.make()
    P = Program()
    Y, _ = add_model(P, S)
    return ModelDerivation(P, S, Y)
