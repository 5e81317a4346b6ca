"""The truth models of issue 14 at run time ([truth.tether], [truth.actuators], [truth.wind]): which
generated step a config runs, the truth's parameter blocks, the initial state of the new truth states, the
step-size check of the elastic tether, the extra log columns and the run statistics (slack intervals, snap
loads, saturation events, wind).

Off (tether rigid, actuators and wind disabled) nothing here changes a run: the step is today's, the par
blocks are inert and the log has today's columns only.
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import PlanError
from ..layout import ACTUATOR_PARAMS, AIR_PARAMS, EXO, PARAMS, TETHER_PARAMS, TRUTH_PARAMS, U, X
from ..native import evaluate
from ..world.wind import GustStream

__all__ = ["MAX_OMEGA_DT", "NO_LIMIT", "SNAP_WINDOW", "TruthStats", "WindBlocks", "check_step", "truth_stats", "extend_state", "extra_log",
           "initial_input", "par_blocks", "truth_suffix", "wind_on"]

NO_LIMIT = float(np.finfo(float).max)   # the actuator limits when the actuators are off
MAX_OMEGA_DT = 1.0       # elastic: RK4 at omega dt <= 1 (numerical damping ratio <= 0.006, frequency error <= 0.6 %)
SNAP_WINDOW = 0.25       # s: the snap load is the peak tension within this time after the tether re-tensions
MAX_LISTED = 50          # slack intervals and snap loads listed in the summary (all are counted)
_SUFFIX = {"rigid": "", "elastic": "_elastic", "segments": "_segments"}


def truth_suffix(cfg: dict) -> str:
    """The suffix of the generated step of the configured truth ('' = today's rigid truth)."""
    t = cfg["truth"]
    kind = t["tether"]["kind"]
    if kind == "rigid":
        return "_rigidx" if (t["actuators"]["enabled"] or t["wind"]["enabled"]) else ""
    return _SUFFIX[kind]


def wind_on(cfg: dict) -> bool:
    return bool(cfg["truth"]["wind"]["enabled"])


def par_blocks(cfg: dict, r_W_true: float) -> dict:
    """The par blocks tether, actuators, air (inert when the models are off)."""
    t = cfg["truth"]
    te, a, w = t["tether"], t["actuators"], t["wind"]
    drag = 0.5 * w["air_density"] * te["drag_coefficient"] * te["diameter"] if w["enabled"] else 0.0
    tether = TETHER_PARAMS.pack(ea=te["ea"], damping=te["damping"], mass_per_length=te["mass_per_length"],
                                drag_per_length=drag)
    if a["enabled"]:
        act = ACTUATOR_PARAMS.pack(rotor_tau=a["rotor_time_constant"], winch_tau=a["winch_time_constant"],
                                   thrust_min=a["thrust_min"], thrust_max=a["thrust_max"], torque_max=a["torque_max"],
                                   winch_max=a["winch_torque_max"] / r_W_true, drum_coulomb=a["drum_coulomb"],
                                   drum_viscous=a["drum_viscous"], drum_speed=a["drum_friction_speed"])
    else:                     # no lag, no limits (fmin/fmax with +-DBL_MAX are exact for every finite value; finite
        inf = NO_LIMIT        # so that par stays finite: evaluate() refuses non-finite inputs), no friction
        act = ACTUATOR_PARAMS.pack(rotor_tau=0.0, winch_tau=0.0, thrust_min=-inf, thrust_max=inf,
                                   torque_max=[inf] * 3, winch_max=inf, drum_coulomb=0.0, drum_viscous=0.0,
                                   drum_speed=1.0)
    air = AIR_PARAMS.pack(drag_linear=w["drag_linear"] if w["enabled"] else 0.0,
                          drag_quadratic=w["drag_quadratic"] if w["enabled"] else 0.0)
    return {"tether": tether, "actuators": act, "air": air}


class WindBlocks:
    """The air velocity at the steps and mid-steps of consecutive blocks (mean + Dryden gusts): one gust stream
    on the half-step grid, so the blocks give the values of one block over the whole run."""

    def __init__(self, spec: dict, dt: float, seed: int):
        self.mean = np.asarray(spec["mean"], dtype=float)
        self.stream = (GustStream(spec["sigma"], spec["length_scale"], self.mean, dt / 2, seed)
                       if spec["turbulence"] == "dryden" else None)
        self.k = 0                                   # the next block's first step

    def fill(self, k0: int, n: int, rows_int: np.ndarray, rows_half: np.ndarray) -> None:
        """The wind block of the exo rows at t_k0 .. t_{k0+n} (rows_int) and t_k + dt/2 (rows_half)."""
        if k0 != self.k:
            raise ValueError(f"wind: blocks must come in order (step {k0}, expected {self.k})")
        rows_int[:, EXO["wind"]] = self.mean
        rows_half[:, EXO["wind"]] = self.mean
        if self.stream is not None:
            g = self.stream.next(2 * n)              # half-grid samples 2 k0 .. 2 (k0 + n) - 1
            rows_int[:n, EXO["wind"]] += g[0::2]
            rows_half[:, EXO["wind"]] += g[1::2]
            rows_int[n, EXO["wind"]] += self.stream.peek()       # t_{k0+n}: the next block's first sample
        self.k = k0 + n


def _m_eff(params) -> float:
    """The axial mode's effective mass: the vehicle and the drum in series."""
    p = PARAMS.split(np.asarray(params))
    m, J = float(p["m_R"][0]), float(p["J_W_bar"][0])
    return m * J / (m + J)


def check_step(cfg: dict, l_min: float, params_truth: np.ndarray) -> None:
    """Refuse an elastic tether whose axial mode the step cannot resolve: omega dt <= MAX_OMEGA_DT with
    omega = sqrt(ea / (l_min m_eff)) at the shortest planned length (RK4 is stable to omega dt = 2.8)."""
    if cfg["truth"]["tether"]["kind"] != "elastic":
        return
    ea, dt = cfg["truth"]["tether"]["ea"], cfg["sim"]["dt"]
    omega = math.sqrt(ea / (l_min * _m_eff(TRUTH_PARAMS.split(params_truth)["params"])))
    if omega * dt > MAX_OMEGA_DT:
        raise PlanError(f"truth.tether.ea = {ea:.6g} N: the axial mode (omega = {omega:.4g} rad/s at l = {l_min:.3g} m) "
                        f"needs sim.dt <= {MAX_OMEGA_DT / omega:.3g} s (omega dt <= {MAX_OMEGA_DT}), got {dt:.3g} s")


def extend_state(cfg: dict, lay, x: np.ndarray, u0: np.ndarray, exo0: np.ndarray, par: dict) -> np.ndarray:
    """The truth's initial state (layout `lay`) from today's x at t0 and the input u0 applied at t0 (at the
    true drum). The actuators start at the saturated u0; the elastic tether at the static stretch of the
    tension the rigid truth has in that state (e_dot = 0); the lumped masses evenly on the chord (every
    segment at that stretch: the tether then sags under its weight within the first steps, ~0.2 mm for
    the defaults); the held values those of that state (the step's tether update sets them at every step;
    in sampled mode the controller's first update reads them)."""
    if lay.name == X.name:
        return x
    e = EXO.split(exo0)
    A = ACTUATOR_PARAMS.split(par["actuators"])
    u_sat = np.concatenate([np.clip(u0[0:1], A["thrust_min"], A["thrust_max"]),
                            np.clip(u0[1:4], -A["torque_max"], A["torque_max"]),
                            np.clip(u0[4:5], -A["winch_max"], A["winch_max"])])
    blocks = {**X.split(x), "act_f_R": u_sat[0:1], "act_tau_R": u_sat[1:4], "act_tau_W_bar": u_sat[4:5]}
    if "l0" in lay:
        pt = TRUTH_PARAMS.split(par["params_truth"])
        o = pt["o"]
        xb = X.split(x)
        from ..physics.rotations import quat_to_R

        R = quat_to_R(xb["q_R"])
        Ap, Av = xb["p_R"] + R @ o, xb["v_R"] + R @ np.cross(xb["w_R"], o)
        r, r_dot = Ap - e["p_C"], Av - e["p_C_dot"]
        L = float(np.linalg.norm(r))
        L_dot = float(r @ r_dot) / L
        plat_w = np.concatenate([e["p_C"], e["p_C_dot"], e["p_C_ddot"]])
        f_L0 = float(evaluate("truth", x, u0, plat_w, par["params_truth"])[1][0])
        T = TETHER_PARAMS.split(par["tether"])
        ea = float(T["ea"][0])
        if "r_nodes" in lay:
            n = (lay["r_nodes"].stop - lay["r_nodes"].start) // 3 + 1        # segments
            s = np.arange(1, n) / n
            nodes = e["p_C"] + s[:, None] * r[None, :]     # on the chord: every segment at the same stretch
            vel = e["p_C_dot"] + s[:, None] * r_dot[None, :]
            blocks.update(r_nodes=nodes.ravel(), v_nodes=vel.ravel())
            f0 = max(f_L0, 0.0)                      # what the sensors of the first step see (sampled mode)
            blocks.update(held_F_A=-f0 * r / L, held_f_W=[f0], held_f_L_vehicle=[f0], held_sag=[0.0],
                          held_r_rate=vel.ravel(), held_v_rate=np.zeros(vel.size))
        l0 = L / (1 + max(f_L0, 0.0) / ea)
        blocks.update(l0=[l0], l0_dot=[L_dot * l0 / L])
    return lay.pack(**blocks)


# ---- after the run -----------------------------------------------------------------------------------------

_U_NAMES = ("f_R", "tau_x", "tau_y", "tau_z", "tau_W_bar")


def extra_log(cfg: dict, lay, step_log: np.ndarray) -> dict:
    """The truth's extra log columns {name: values} for the logged rows (none when the models are off):
    the applied inputs (actuators on), the air velocity (wind on), l0, l0_dot (elastic, segments), the
    tension at the vehicle end and the sag (segments)."""
    if lay.name == "log":
        return {}
    b = lay.split(step_log)
    out = {}
    if cfg["truth"]["actuators"]["enabled"]:
        out.update({f"{n}_applied": b["u_applied"][:, i] for i, n in enumerate(_U_NAMES)})
    if wind_on(cfg):
        out.update({f"wind_{a}": b["wind"][:, i] for i, a in enumerate("xyz")})
    for k in ("l0", "l0_dot", "f_L_vehicle", "sag"):
        if k in lay:
            out[k] = b[k][:, 0]
    return out


class TruthStats:
    """The truth statistics of a run for summary.json (metrics), accumulated from every step's log row block by
    block (the loop keeps only the logged rows): slack intervals (f_L <= 0) and snap loads (the peak tension
    within SNAP_WINDOW after re-tensioning), saturation events (entries into saturation) and time saturated
    per input of the commands, and the air velocity and airspeed at the vehicle."""

    def __init__(self, cfg: dict, lay, dt: float, r_W_nominal: float):
        self.dt = dt
        self.tether = cfg["truth"]["tether"]["kind"] != "rigid"
        self.act = bool(cfg["truth"]["actuators"]["enabled"])
        self.wind = wind_on(cfg)
        self.lay = lay
        a = cfg["truth"]["actuators"]
        self.lo = np.array([a["thrust_min"], *(-np.asarray(a["torque_max"])), -a["winch_torque_max"] / r_W_nominal])
        self.hi = np.array([a["thrust_max"], *a["torque_max"], a["winch_torque_max"] / r_W_nominal])
        self.window = max(1, int(round(SNAP_WINDOW / dt)))
        self.slack_start: int | None = None          # the open slack run's first step
        self.snap: dict | None = None                 # the open snap window: {step, peak, at, left}
        self.intervals, self.snaps = [], []
        self.slack_count, self.slack_steps, self.max_f_L, self.n = 0, 0, -math.inf, 0
        self.sat_prev = np.zeros(5, dtype=bool)
        self.sat_events, self.sat_steps = np.zeros(5, dtype=int), np.zeros(5, dtype=int)
        self.w_sum, self.w_sq, self.air_max = np.zeros(3), np.zeros(3), 0.0

    def add(self, k0: int, step_log: np.ndarray) -> None:
        """The step log rows of steps k0, k0 + 1, ... (every step, in order)."""
        if len(step_log) == 0:
            return
        b = self.lay.split(step_log)
        self.n += len(step_log)
        if self.tether:
            self._tether(k0, b["f_L"][:, 0])
        if self.act:
            sat = (b["u"] < self.lo) | (b["u"] > self.hi)
            prev = np.vstack([self.sat_prev, sat[:-1]])
            self.sat_events += np.sum(sat & ~prev, axis=0)
            self.sat_steps += np.sum(sat, axis=0)
            self.sat_prev = sat[-1]
        if self.wind:
            w = b["wind"]
            self.w_sum += w.sum(axis=0)
            self.w_sq += (w * w).sum(axis=0)
            air = np.linalg.norm(X.split(b["x"])["v_R"] - w, axis=1)
            self.air_max = max(self.air_max, float(air.max()))

    def _tether(self, k0: int, f: np.ndarray) -> None:
        self.max_f_L = max(self.max_f_L, float(f.max()))
        slack = f <= 0
        self.slack_steps += int(slack.sum())
        for i in range(len(f)):                       # the transitions only: a few per block
            k = k0 + i
            if self.snap is not None:
                if slack[i] or self.snap["left"] == 0:
                    self._close_snap()
                else:
                    if f[i] > self.snap["peak"]:
                        self.snap["peak"], self.snap["at"] = float(f[i]), k
                    self.snap["left"] -= 1
            if slack[i] and self.slack_start is None:
                self.slack_start = k
                self.slack_count += 1
            elif not slack[i] and self.slack_start is not None:
                self.intervals.append([self.slack_start * self.dt, k * self.dt])
                self.slack_start = None
                self.snap = {"step": k, "peak": float(f[i]), "at": k, "left": self.window - 1}

    def _close_snap(self) -> None:
        s = self.snap
        self.snaps.append({"t": s["step"] * self.dt, "t_peak": s["at"] * self.dt, "peak_f_L": s["peak"]})
        self.snap = None

    def result(self) -> dict:
        out = {}
        if self.tether:
            intervals = list(self.intervals)
            if self.slack_start is not None:          # slack at the end
                intervals.append([self.slack_start * self.dt, self.n * self.dt])
            if self.snap is not None:
                self._close_snap()
            out["tether"] = {"slack_count": self.slack_count, "slack_time": self.slack_steps * self.dt,
                             "slack_intervals": intervals[:MAX_LISTED], "snap_loads": self.snaps[:MAX_LISTED],
                             "max_snap_load": max((s["peak_f_L"] for s in self.snaps), default=None),
                             "max_f_L": self.max_f_L if self.n else None}
        if self.act:
            act = {name: {"events": int(self.sat_events[i]), "time": float(self.sat_steps[i] * self.dt)}
                   for i, name in enumerate(_U_NAMES)}
            act["events"] = int(self.sat_events.sum())
            out["actuators"] = act
        if self.wind:
            n = max(self.n, 1)
            mean = self.w_sum / n
            out["wind"] = {"mean": mean.tolist(), "std": np.sqrt(np.maximum(self.w_sq / n - mean**2, 0)).tolist(),
                           "max_airspeed": self.air_max}
        return out


def truth_stats(cfg: dict, lay, dt: float, r_W_nominal: float) -> TruthStats | None:
    """The accumulator of the configured truth's statistics (None: today's truth, nothing to record)."""
    return None if lay.name == "log" else TruthStats(cfg, lay, dt, r_W_nominal)


def initial_input(u_hold0: np.ndarray, tau_scale: float) -> np.ndarray:
    """The input applied at t0 as the truth receives it (the winch torque at the true drum): both controllers
    apply the plan's u0, held in c0's u_hold."""
    u = np.array(u_hold0, dtype=float)
    u[U.index("tau_W_bar")] *= tau_scale
    return u
