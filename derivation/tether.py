"""Truth terms the controller's model does not have (issue 14), in CasADi SX: an elastic, slack-capable
tether (one spring-damper, or a chain of lumped masses), actuator dynamics and limits, drum friction, drag.

Conventions as everywhere (README): world z up, gravity -g e_z, thrust f_R R_R e_z, w_R in the body frame,
the tether attached at A = p_R + R_R o (o = vehicle.link_offset, body frame), the winch exit at p_C.

Elastic tether (one segment between p_C and A). The winch pays out the unstretched length l0, its own degree
of freedom: J_W_bar l0_ddot = tau_W_bar + f_L. With L = |A - p_C| the stretched length, e = L - l0 the
stretch, the tension is
    f_L = max(0, (EA e + c_u e_dot) / l0)   if e > 0,   f_L = 0 (slack) otherwise,
EA the axial stiffness [N] and c_u the unit damping [N s] (the material's strain-rate damping, KiteUtils.jl's
`axial_damping`): stiffness EA / l0 and damping c_u / l0 on the stretch. With the vehicle and the drum as the
two masses of the axial mode (m_eff = m_R J_W_bar / (m_R + J_W_bar)) its damping ratio is
zeta = c_u / (2 sqrt(EA l0 m_eff)). The tension pulls the vehicle towards p_C at A (-f_L u, u = (A - p_C)/L),
with the torque o x R_R^T (-f_L u).

Lumped masses (`segments`, N = layout.N_SEGMENTS segments). Nodes 0..N: node 0 the winch exit p_C (prescribed),
node N the attachment point A, nodes 1..N-1 lumped masses mu s, s = l0 / N the rest length of each segment
(paying out scales every segment: a fixed N over the whole length). Segment i (nodes i-1, i) has the
elastic-tether tension with rest length s (stiffness EA / s, damping c_u / s on its stretch rate
L_i_dot - l0_dot / N), zero when slack, and a cross-flow drag 1/2 rho C_d d L_i |v_n| v_n (v_n the normal part
of the air velocity relative to the segment's mean velocity), half to each of its nodes. The drum feels the
first segment's tension (the tension at the winch, reported as f_L); the vehicle the last one's plus half a
segment's weight and drag. Node masses follow l0 (mu l0 / N); momentum carried by the paid-out tether is not
modelled.

Integration of the segments. The nodes are light (mu s ~ 1 g against k = EA / s ~ 1e6 N/m: axial modes near
1e5 rad/s), far beyond an explicit step at 1 ms. `segments_update` takes one implicit Euler step of the
nodes together with the attachment point (effective inverse mass W_A of the vehicle at A, non-tether
acceleration a_A held) and the drum (inverse inertia, non-tether acceleration held):
    y' = y + h (a_slow + M^-1 G(q + h y', y')),   q' = q + h y'
with G(q, y) the tether forces on (nodes, A, drum) at the end of the step (winch exit at t + h), solved by
NEWTON Newton iterations from y' = y, the Jacobians exact (CasADi), each linear system block tridiagonal
plus the drum's row and column. One iteration is the linearly implicit step of Baraff and Witkin (1998);
the second removes its geometric error, which a stiff tether cannot afford: EA / s ~ 2e6 N/m turns the
~1e-6 m length error of one linearization into newtons. The step's RK4 then moves the vehicle and the drum with the tether forces of the new
state held over the step; on a linear spring this scheme is unconditionally stable, with a numerical damping
ratio h omega / 4 of the vehicle's axial mode (implicit Euler: h omega / 2 for the nodes' modes).
"""
from __future__ import annotations

import casadi as ca

from .layout import ACTUATOR_PARAMS, AIR_PARAMS, N_SEGMENTS, TETHER_PARAMS

E_Z = ca.DM([0.0, 0.0, 1.0])
SPEED_EPS = 1e-4     # m/s: |v| -> sqrt(|v|^2 + eps^2) in the segments' drag (a finite Jacobian at v = 0)
NEWTON = 2           # Newton iterations of the segments' implicit Euler step (the first is Baraff-Witkin's)
LINE_SEARCH = (0.5, 0.25)   # shorter Newton steps tried (the one of least residual is taken)


def skew(v):
    return ca.vertcat(ca.horzcat(0, -v[2], v[1]), ca.horzcat(v[2], 0, -v[0]), ca.horzcat(-v[1], v[0], 0))


def rot(q):
    """R (3x3) of a scalar-first quaternion (body -> world), exact for any non-zero norm (as truth.quat_to_R:
    the RK4 stages see quaternions slightly off the unit sphere)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    n2 = w * w + x * x + y * y + z * z
    return ca.vertcat(ca.horzcat(w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)),
                      ca.horzcat(2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)),
                      ca.horzcat(2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z)) / n2


def quat_rate(q, w):
    """q_dot = 1/2 q (x) [0, w] for body rates w."""
    return 0.5 * ca.vertcat(-q[1] * w[0] - q[2] * w[1] - q[3] * w[2],
                            q[0] * w[0] + q[2] * w[2] - q[3] * w[1],
                            q[0] * w[1] + q[3] * w[0] - q[1] * w[2],
                            q[0] * w[2] + q[1] * w[1] - q[2] * w[0])


# ---- actuators --------------------------------------------------------------------------------------------

def _clip(v, lo, hi):
    return ca.fmin(ca.fmax(v, lo), hi)


def _lag(state, target, tau):
    """(output, state rate) of a first-order lag tau state_dot = target - state; tau = 0: no lag (output =
    target, the state frozen)."""
    on = tau > 0
    return ca.if_else(on, state, target), ca.if_else(on, (target - state) / ca.if_else(on, tau, 1), 0)


def actuators(act, u_cmd, A: dict):
    """(applied u (f_R, tau_R, tau_W_bar), rates of the actuator state act (5), saturated command (5)).

    Saturation first (thrust in [thrust_min, thrust_max], |tau_R_i| <= torque_max_i, |tau_W_bar| <= winch_max),
    then the lags: the rotor time constant on thrust and body torques (both come from the rotor speeds), the
    winch motor's on tau_W_bar."""
    f = _clip(u_cmd[0], A["thrust_min"], A["thrust_max"])
    tau = _clip(u_cmd[1:4], -A["torque_max"], A["torque_max"])
    tw = _clip(u_cmd[4], -A["winch_max"], A["winch_max"])
    sat = ca.vertcat(f, tau, tw)
    outs, rates = [], []
    for i in range(5):
        o, r = _lag(act[i], sat[i], A["winch_tau"] if i == 4 else A["rotor_tau"])
        outs.append(o)
        rates.append(r)
    return ca.vertcat(*outs), ca.vertcat(*rates), sat


def drum_friction(speed, A: dict):
    """Friction force on the drum surface opposing its motion [N]: Coulomb (tanh-regularized) + viscous."""
    return A["drum_coulomb"] * ca.tanh(speed / A["drum_speed"]) + A["drum_viscous"] * speed


def vehicle_drag(v, wind, air: dict):
    """Drag on the vehicle (world frame): -(c_1 + c_2 |v - w|) (v - w)."""
    rel = v - wind
    return -(air["drag_linear"] + air["drag_quadratic"] * ca.norm_2(rel)) * rel


# ---- elastic tether -----------------------------------------------------------------------------------------

def elastic_tension(L, L_dot, rest, rest_dot, T: dict):
    """Tension [N] of an elastic segment of rest length `rest`: (EA e + c_u e_dot) / rest when stretched
    (e = L - rest > 0), never negative (the damper does not push), zero when slack."""
    e = L - rest
    raw = (T["ea"] * e + T["damping"] * (L_dot - rest_dot)) / rest
    return ca.if_else(e > 0, ca.fmax(raw, 0), 0)


def attachment(p, v, q, w, o):
    """A, A_dot (world) of the attachment point and R_R."""
    R = rot(q)
    return p + R @ o, v + R @ ca.cross(w, o), R


def rigid_body_rates(R, w, F, tau, F_A, o, m, J):
    """p_ddot and w_dot of the vehicle under the force F at the CoM, F_A at A, body torque tau."""
    p_dd = (F + F_A) / m
    M = -ca.cross(w, J * w) + tau + ca.cross(o, R.T @ F_A)
    return p_dd, M / J


# ---- lumped-mass tether --------------------------------------------------------------------------------------

def _segment_forces(pts, vel, l0, l0_dot, wind, T: dict, g):
    """Forces of the N segments between the N+1 points (nodes 0..N): (forces on the points (3, N+1),
    tensions (N)). Each point also carries the weight of its share of the tether (half a segment at the
    ends, one segment at interior nodes) and half the drag of its adjacent segments."""
    n = N_SEGMENTS
    s, s_dot = l0 / n, l0_dot / n
    m_seg = T["mass_per_length"] * s
    F = [ca.SX.zeros(3, 1) for _ in range(n + 1)]
    tensions = []
    for i in range(1, n + 1):
        d = pts[i] - pts[i - 1]
        L = ca.norm_2(d)
        u = d / L
        dv = vel[i] - vel[i - 1]
        Ti = elastic_tension(L, ca.dot(u, dv), s, s_dot, T)
        tensions.append(Ti)
        rel = wind - (vel[i] + vel[i - 1]) / 2
        rel_n = rel - ca.dot(rel, u) * u
        drag = T["drag_per_length"] * L * ca.sqrt(ca.dot(rel_n, rel_n) + SPEED_EPS**2) * rel_n
        weight = -m_seg * g * E_Z
        F[i - 1] = F[i - 1] + Ti * u + drag / 2 + weight / 2
        F[i] = F[i] - Ti * u + drag / 2 + weight / 2
    return F, tensions


def _inv3(M):
    """Inverse of a 3x3 SX matrix by cofactors."""
    a, b, c = M[0, 0], M[0, 1], M[0, 2]
    d, e, f = M[1, 0], M[1, 1], M[1, 2]
    g, h, i = M[2, 0], M[2, 1], M[2, 2]
    A, B, C = e * i - f * h, f * g - d * i, d * h - e * g
    inv_det = 1 / (a * A + b * B + c * C)
    return inv_det * ca.vertcat(ca.horzcat(A, c * h - b * i, b * f - c * e),
                                ca.horzcat(B, a * i - c * g, c * d - a * f),
                                ca.horzcat(C, b * g - a * h, a * e - b * d))


def _solve_banded(M, rhs, nb):
    """Solve M x = rhs for M block tridiagonal in nb blocks of 3 plus one border row and column (the drum):
    block Thomas on the tridiagonal part for two right-hand sides (rhs and the border column), then the
    scalar Schur complement."""
    n3 = 3 * nb
    D = [M[3 * i:3 * i + 3, 3 * i:3 * i + 3] for i in range(nb)]
    Lo = [None] + [M[3 * i:3 * i + 3, 3 * i - 3:3 * i] for i in range(1, nb)]
    Up = [M[3 * i:3 * i + 3, 3 * i + 3:3 * i + 6] for i in range(nb - 1)] + [None]
    R = [ca.horzcat(rhs[3 * i:3 * i + 3], M[3 * i:3 * i + 3, n3]) for i in range(nb)]
    Cp, Yp = [], []
    for i in range(nb):
        Mi = D[i] if i == 0 else D[i] - Lo[i] @ Cp[i - 1]
        Mi_inv = _inv3(Mi)
        Cp.append(Mi_inv @ Up[i] if Up[i] is not None else None)
        Yp.append(Mi_inv @ (R[i] if i == 0 else R[i] - Lo[i] @ Yp[i - 1]))
    X = [None] * nb
    X[nb - 1] = Yp[nb - 1]
    for i in range(nb - 2, -1, -1):
        X[i] = Yp[i] - Cp[i] @ X[i + 1]
    Y = ca.vertcat(*X)                       # columns: T^-1 rhs_top, T^-1 border column
    c, d, g = M[n3, :n3], M[n3, n3], rhs[n3]
    w = (g - c @ Y[:, 0]) / (d - c @ Y[:, 1])
    return ca.vertcat(Y[:, 0] - Y[:, 1] * w, w)


def segments_update(h, r_nodes, v_nodes, p_C, p_C_dot, A, v_A, a_A, W_A, l0, l0_dot, a_l0, inv_J_W, wind, T: dict,
                    g):
    """One linearly implicit Euler step of the lumped-mass tether (see the module docstring).

    r_nodes, v_nodes: (3 (N-1)) interior nodes; p_C, p_C_dot: the winch exit at t + h; A, v_A: the attachment
    point; a_A: its acceleration from everything but the tether; W_A (3x3): the vehicle's inverse mass at A
    (0: a fixed end); l0, l0_dot, a_l0: the drum (its non-tether acceleration); inv_J_W: 1 / J_W_bar (0: a
    locked drum). Returns a dict: the new r_nodes, v_nodes, A, v_A, l0, l0_dot, the tether force on the
    vehicle at A and on the drum (the tension at the winch) at the new state, the tension at the vehicle end,
    and the sag (largest distance of a node from the chord p_C -> A)."""
    n = N_SEGMENTS
    k = n - 1
    q = ca.vertcat(r_nodes, A, l0)
    y = ca.vertcat(v_nodes, v_A, l0_dot)
    qs, ys = ca.SX.sym("q", q.numel()), ca.SX.sym("y", y.numel())

    def points(qq, yy):
        pts = [p_C] + [qq[3 * j:3 * j + 3] for j in range(k)] + [qq[3 * k:3 * k + 3]]
        vel = [p_C_dot] + [yy[3 * j:3 * j + 3] for j in range(k)] + [yy[3 * k:3 * k + 3]]
        return pts, vel

    def forces(qq, yy):
        """G: forces on the interior nodes, on A, and the generalized force on l0 (tension at the winch)."""
        pts, vel = points(qq, yy)
        F, tens = _segment_forces(pts, vel, qq[-1], yy[-1], wind, T, g)
        return ca.vertcat(*F[1:n], F[n], tens[0]), tens

    G_s, _ = forces(qs, ys)
    jac = [G_s, ca.jacobian(G_s, qs), ca.jacobian(G_s, ys)]
    m_node = T["mass_per_length"] * l0 / n
    blocks = [ca.SX.eye(3) / m_node] * k + [W_A, inv_J_W]
    Minv = ca.diagcat(*blocks)
    a_slow = ca.vertcat(ca.SX.zeros(3 * k, 1), a_A, a_l0)
    # Newton on R(y') = y' - y - h (a_slow + M^-1 G(q + h y', y')) = 0 from y' = y (the positions then
    # predicted by the current velocities: a uniform motion has no spurious stretch)
    weight = ca.vertcat(ca.repmat(m_node, 3 * k, 1), ca.SX.ones(4, 1))      # of the residual's merit

    def residual(yy):
        return yy - y - h * (a_slow + Minv @ ca.substitute(G_s, ca.vertcat(qs, ys), ca.vertcat(q + h * yy, yy)))

    def merit(yy):
        r = residual(yy)
        return ca.dot(weight * r, r)

    y_new = y
    for _ in range(NEWTON):
        G, Gq, Gy = ca.substitute(jac, [qs, ys], [q + h * y_new, y_new])
        lhs = ca.SX.eye(q.numel()) - h * Minv @ (h * Gq + Gy)
        res = y_new - y - h * (a_slow + Minv @ G)
        step = _solve_banded(lhs, res, k + 1)
        # backtracking on the residual's merit: the full step unless a shorter one does better (a segment
        # switching between slack and taut makes the full Newton step overshoot)
        best, best_m = y_new - step, merit(y_new - step)
        for frac in LINE_SEARCH:
            cand = y_new - frac * step
            m_c = merit(cand)
            better = m_c < best_m
            best, best_m = ca.if_else(better, cand, best), ca.if_else(better, m_c, best_m)
        y_new = best
    q_new = q + h * y_new
    G_new, tens = forces(q_new, y_new)
    pts, _ = points(q_new, y_new)
    chord = pts[n] - pts[0]
    u_c = chord / ca.norm_2(chord)
    sag = 0
    for j in range(1, n):
        sag = ca.fmax(sag, ca.norm_2(ca.cross(pts[j] - pts[0], u_c)))
    return {"r_nodes": q_new[:3 * k], "v_nodes": y_new[:3 * k], "A": q_new[3 * k:3 * k + 3],
            "v_A": y_new[3 * k:3 * k + 3], "l0": q_new[-1], "l0_dot": y_new[-1],
            "F_A": G_new[3 * k:3 * k + 3], "f_W": tens[0], "f_L_vehicle": tens[-1], "sag": sag}


def segments_function() -> ca.Function:
    """`segments_update` as a generated function (tests drive it between fixed ends: the catenary)."""
    s = {name: ca.SX.sym(name, n) for name, n in (
        ("h", 1), ("r_nodes", 3 * (N_SEGMENTS - 1)), ("v_nodes", 3 * (N_SEGMENTS - 1)), ("p_C", 3),
        ("p_C_dot", 3), ("A", 3), ("v_A", 3), ("a_A", 3), ("W_A", 9), ("l0", 1), ("l0_dot", 1), ("a_l0", 1),
        ("inv_J_W", 1), ("wind", 3), ("tether", TETHER_PARAMS.size), ("g", 1))}
    T = TETHER_PARAMS.split(s["tether"])
    W_A = ca.reshape(s["W_A"], 3, 3).T
    out = segments_update(s["h"], s["r_nodes"], s["v_nodes"], s["p_C"], s["p_C_dot"], s["A"], s["v_A"], s["a_A"],
                          W_A, s["l0"], s["l0_dot"], s["a_l0"], s["inv_J_W"], s["wind"], T, s["g"])
    names_out = ["r_nodes", "v_nodes", "A", "v_A", "l0", "l0_dot", "F_A", "f_W", "f_L_vehicle", "sag"]
    return ca.Function("segments_update", list(s.values()), [out[n] for n in names_out], list(s),
                       [n + "_next" if n in s else n for n in names_out], {"cse": True})


def params_split(P):
    """The truth models' parameter dicts from the par blocks."""
    return TETHER_PARAMS.split(P["tether"]), ACTUATOR_PARAMS.split(P["actuators"]), AIR_PARAMS.split(P["air"])
