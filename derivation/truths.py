"""The truth models beside RigidTruth (derivation/step.py), for a world that differs from the controller's
model (issue 14); their physics is in derivation/tether.py.

* RigidAirTruth (`_rigidx`): today's rigid link (derivation/truth.py, with an external-force input) plus the
  actuators, drum friction and drag on the vehicle. With everything off (no lag, no limits, zero friction and
  drag) it does today's arithmetic: its runs equal the rigid truth's bit for bit (tests/test_truths.py).
* ElasticTruth (`_elastic`): the unilateral spring-damper tether; the winch pays out the unstretched length
  l0 (its own state). Integrated by the step's RK4 at sim.dt (the axial mode is resolved: see
  tethered_sim/sim/truth.py, which refuses a step too long for it).
* SegmentsTruth (`_segments`): N lumped masses; a linearly implicit update of the tether at the start of every
  step (`pre_step`), its forces then held over the step's RK4 of the vehicle and the drum.

A truth model (the interface derivation/step.py uses): `name` (suffix of its step functions), `x` (layout of
its state; the first blocks are x's), `log` (layout of its log row; the first blocks are log's),
`rates(x, u, E, P)` -> (x_dot, f_L, accelerometer) for the commanded input u, `link` (link coordinates of the
attachment point: the log's and the state feedback's), `encoders(x, E, P, q)` (what the winch encoder and the
gimbal measure: the paid-out length and the tether direction at the exit), `log_row(log, x, u, E, P)` (the
truth's log blocks appended), `normalize(x_next)`, `pre_step` (None, or an SX function (x, u, exo_a, exo_c,
par, dt) -> x called once per step before the RK4), `batch_modes` (modes that get lane-batched kernels).
All actuator, friction and air terms are switched by parameters (par blocks actuators, air, tether), so one
generated step serves every combination.
"""
from __future__ import annotations

import casadi as ca

from . import tether as tt
from .layout import (LOG, LOG_ELASTIC, LOG_RIGIDX, LOG_SEGMENTS, N_SEGMENTS, PARAMS, TRUTH_PARAMS, U, X, X_ELASTIC,
                     X_RIGIDX, X_SEGMENTS)

_ACT_BLOCKS = ("act_f_R", "act_tau_R", "act_tau_W_bar")


class _ExtendedTruth:
    """What the three new truths share: the vehicle's blocks first, actuators, link and log helpers."""

    name = ""
    x = X
    log = LOG
    batch_modes: tuple = ()
    pre_step = None

    def __init__(self, fn):
        self.fn = fn

    # -- pieces ------------------------------------------------------------------------------------------
    def base_x(self, x):
        return x[:X.size]

    @staticmethod
    def _params(P):
        pt = TRUTH_PARAMS.split(P["params_truth"])
        par = PARAMS.split(pt["params"])
        return par["m_R"], par["J_R"], par["J_W_bar"], par["g"], pt["o"]

    def _actuators(self, x, u, P):
        b = self.x.split(x)
        _, A, _ = tt.params_split(P)
        act = ca.vertcat(*(b[k] for k in _ACT_BLOCKS))
        return tt.actuators(act, u, A)

    def _act_rates(self, rates):
        return {"act_f_R": rates[0], "act_tau_R": rates[1:4], "act_tau_W_bar": rates[4]}

    def applied(self, x, u, P):
        """The input the actuators apply (f_R, tau_R, tau_W_bar at the true drum) for the command u."""
        return self._actuators(x, u, P)[0]

    # -- the interface -----------------------------------------------------------------------------------
    def link(self, x, E, P):
        o = TRUTH_PARAMS.split(P["params_truth"])["o"]
        return self.fn["relative"](self.base_x(x), E["p_C"], E["p_C_dot"], E["R_C"], E["w_C"], o)

    def encoders(self, x, E, P, q):
        return q[0], q[1], q[2]

    def normalize(self, x_next):
        b = self.x.split(x_next)
        return self.x.cat(**{**b, "q_R": b["q_R"] / ca.norm_2(b["q_R"])})

    def _extra_log(self, x, u, E, P) -> dict:
        return {"u_applied": self.applied(x, u, P), "wind": E["wind"]}

    def log_row(self, log, x, u, E, P, base=LOG, out=None):
        """The truth's log row: the controller's log blocks (layout `base`: log, or log_ext for the extended law),
        then the truth's own, in the layout `out` (default: the truth's log; the extended law's: log_ext_<truth>,
        derivation/layout.py LOG_EXT_TRUTHS)."""
        return (out or self.log).cat(**base.split(log), **self._extra_log(x, u, E, P))

    def rates_function(self) -> ca.Function:
        """rates<name>(x, u, exo, par) -> (x_dot, f_L, acc, u_applied): the truth alone, as generated for the
        tests (u as the truth receives it: tau_W_bar at the true drum)."""
        from .layout import EXO, PAR

        x, u, exo, par = self.x.sym("x"), U.sym("u"), EXO.sym("exo"), PAR.sym("par")
        P, E = PAR.split(par), EXO.split(exo)
        x_dot, f_L, acc = self.rates(x, u, E, P)
        return ca.Function("rates" + self.name, [x, u, exo, par], [x_dot, f_L, acc, self.applied(x, u, P)],
                           ["x", "u", "exo", "par"], ["x_dot", "f_L", "acc", "u_applied"], {"cse": True})


class RigidAirTruth(_ExtendedTruth):
    """The rigid link with actuators, drum friction and drag on the vehicle."""

    name = "_rigidx"
    x = X_RIGIDX
    log = LOG_RIGIDX

    def rates(self, x, u, E, P):
        b = self.x.split(x)
        m, J, J_W_bar, g, o = self._params(P)
        _, A, air = tt.params_split(P)
        u_app, act_rate, _ = self._actuators(x, u, P)
        Ap, Av, _ = tt.attachment(b["p_R"], b["v_R"], b["q_R"], b["w_R"], o)
        r = Ap - E["p_C"]
        l_dot = ca.dot(r, Av - E["p_C_dot"]) / ca.norm_2(r)
        F_air = tt.vehicle_drag(b["v_R"], E["wind"], air)
        tau_W = u_app[4] - tt.drum_friction(l_dot, A)
        plat_w = ca.vertcat(E["p_C"], E["p_C_dot"], E["p_C_ddot"])
        x_dot, f_L, acc, _, _ = self.fn["truth_air"](self.base_x(x), ca.vertcat(u_app[0:4], tau_W), plat_w,
                                                     P["params_truth"], F_air)
        xd = X.split(x_dot)
        return self.x.cat(**xd, **self._act_rates(act_rate)), f_L, acc


class ElasticTruth(_ExtendedTruth):
    """The unilateral spring-damper tether between the winch exit and the attachment point."""

    name = "_elastic"
    x = X_ELASTIC
    log = LOG_ELASTIC
    batch_modes = ("continuous",)

    def tension(self, x, E, P):
        """(f_L, u) of the state: tension [N] and the unit vector from the winch exit to A."""
        b = self.x.split(x)
        _, _, _, _, o = self._params(P)
        T, _, _ = tt.params_split(P)
        Ap, Av, _ = tt.attachment(b["p_R"], b["v_R"], b["q_R"], b["w_R"], o)
        r = Ap - E["p_C"]
        L = ca.norm_2(r)
        u = r / L
        return tt.elastic_tension(L, ca.dot(u, Av - E["p_C_dot"]), b["l0"], b["l0_dot"], T), u

    def _tether(self, x, E, P):
        """(force on the vehicle at A, force on the drum, tension at the winch)."""
        f_L, u = self.tension(x, E, P)
        return -f_L * u, f_L, f_L

    def rates(self, x, u, E, P):
        b = self.x.split(x)
        m, J, J_W_bar, g, o = self._params(P)
        _, A, air = tt.params_split(P)
        u_app, act_rate, _ = self._actuators(x, u, P)
        F_A, f_W, f_L = self._tether(x, E, P)
        R = tt.rot(b["q_R"])
        F = u_app[0] * R @ tt.E_Z - m * g * tt.E_Z + tt.vehicle_drag(b["v_R"], E["wind"], air)
        p_dd, w_dot = tt.rigid_body_rates(R, b["w_R"], F, u_app[1:4], F_A, o, m, J)
        l0_dd = (u_app[4] - tt.drum_friction(b["l0_dot"], A) + f_W) / J_W_bar
        acc = R.T @ (p_dd + g * tt.E_Z)
        blocks = dict(p_R=b["v_R"], v_R=p_dd, q_R=tt.quat_rate(b["q_R"], b["w_R"]), w_R=w_dot, l0=b["l0_dot"],
                      l0_dot=l0_dd, **self._act_rates(act_rate))
        return self.x.cat(**self._more_rates(x, blocks)), f_L, acc

    def _more_rates(self, x, blocks: dict) -> dict:
        return blocks

    def encoders(self, x, E, P, q):
        """The winch encoder reads the paid-out (unstretched) length l0; the gimbal the tether's direction."""
        return self.x.split(x)["l0"], q[1], q[2]

    def _extra_log(self, x, u, E, P) -> dict:
        b = self.x.split(x)
        return {**super()._extra_log(x, u, E, P), "l0": b["l0"], "l0_dot": b["l0_dot"]}


class SegmentsTruth(ElasticTruth):
    """N lumped masses joined by elastic unilateral segments, with drag; implicit tether update per step."""

    name = "_segments"
    x = X_SEGMENTS
    log = LOG_SEGMENTS
    batch_modes = ()

    def __init__(self, fn):
        super().__init__(fn)
        self.pre_step = self._pre_step_function()

    def _tether(self, x, E, P):
        b = self.x.split(x)
        return b["held_F_A"], b["held_f_W"], b["held_f_W"]

    def _more_rates(self, x, blocks: dict) -> dict:
        b = self.x.split(x)
        zero = {k: ca.SX.zeros(n, 1) for k, n in self.x.blocks if k.startswith("held_")}
        return {**blocks, "r_nodes": b["held_r_rate"], "v_nodes": b["held_v_rate"], **zero}

    def encoders(self, x, E, P, q):
        """The winch encoder reads l0; the gimbal the direction of the first segment (platform frame)."""
        b = self.x.split(x)
        R_C = ca.reshape(E["R_C"], 3, 3).T
        r = R_C.T @ (b["r_nodes"][0:3] - E["p_C"])
        return b["l0"], ca.atan2(r[2], r[0]), ca.atan2(-r[1], ca.sqrt(r[0] ** 2 + r[2] ** 2))

    def _extra_log(self, x, u, E, P) -> dict:
        b = self.x.split(x)
        return {**super()._extra_log(x, u, E, P), "f_L_vehicle": b["held_f_L_vehicle"], "sag": b["held_sag"]}

    def _pre_step_function(self) -> ca.Function:
        """(x, u, exo_a, exo_c, par, dt) -> x with the held blocks of the implicit tether update over dt."""
        from .layout import EXO, PAR

        x, u, ea, ec, par, h = (self.x.sym("x"), U.sym("u"), EXO.sym("exo_a"), EXO.sym("exo_c"), PAR.sym("par"),
                                ca.SX.sym("dt"))
        P, Ea, Ec = PAR.split(par), EXO.split(ea), EXO.split(ec)
        b = self.x.split(x)
        m, J, J_W_bar, g, o = self._params(P)
        T, A, air = tt.params_split(P)
        u_app = self.applied(x, u, P)
        R = tt.rot(b["q_R"])
        w = b["w_R"]
        Ap, Av, _ = tt.attachment(b["p_R"], b["v_R"], b["q_R"], w, o)
        F = u_app[0] * R @ tt.E_Z - m * g * tt.E_Z + tt.vehicle_drag(b["v_R"], Ea["wind"], air)
        w_dot = (-ca.cross(w, J * w) + u_app[1:4]) / J
        a_A = F / m + R @ (ca.cross(w_dot, o) + ca.cross(w, ca.cross(w, o)))
        S = tt.skew(o)
        W_A = ca.SX.eye(3) / m - R @ S @ ca.diag(1 / J) @ S @ R.T
        a_l0 = (u_app[4] - tt.drum_friction(b["l0_dot"], A)) / J_W_bar
        out = tt.segments_update(h, b["r_nodes"], b["v_nodes"], Ec["p_C"], Ec["p_C_dot"], Ap, Av, a_A, W_A, b["l0"],
                                 b["l0_dot"], a_l0, 1 / J_W_bar, Ec["wind"], T, g)
        held = {"held_F_A": out["F_A"], "held_f_W": out["f_W"], "held_r_rate": out["v_nodes"],
                "held_v_rate": (out["v_nodes"] - b["v_nodes"]) / h, "held_f_L_vehicle": out["f_L_vehicle"],
                "held_sag": out["sag"]}
        return ca.Function("pre_step" + self.name, [x, u, ea, ec, par, h], [self.x.cat(**{**b, **held})],
                           ["x", "u", "exo_a", "exo_c", "par", "dt"], ["x_pre"], {"cse": True})


NEW_TRUTHS = (RigidAirTruth, ElasticTruth, SegmentsTruth)
