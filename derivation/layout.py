"""The vector layouts of every generated function: one named list of blocks each, the single source.

`make generate` writes them into generated/manifest.json ("layouts"), and the runtime builds its slices
from there (tethered_sim/layout.py); nothing else spells an index. A layout is an ordered list of
(block, size); a block named like another layout holds a vector of that layout (exo's `yd` is a `yd`).
Matrices are row-major. Names follow the paper's symbols.

On the derivation side a layout makes CasADi symbols (`sym`), splits a vector into its named blocks
(`split`) and concatenates named blocks back (`cat`, every block exactly once, sizes checked).
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca


@dataclass(frozen=True)
class Layout:
    name: str
    blocks: tuple                  # ((block, size), ...)
    doc: str = ""

    @property
    def size(self) -> int:
        return sum(n for _, n in self.blocks)

    def slices(self) -> dict[str, slice]:
        out, k = {}, 0
        for block, n in self.blocks:
            out[block] = slice(k, k + n)
            k += n
        return out

    def __getitem__(self, block: str) -> slice:
        return self.slices()[block]

    def names(self) -> list[str]:
        return [b for b, _ in self.blocks]

    def sym(self, name: str | None = None, kind=ca.SX):
        return kind.sym(name or self.name, self.size)

    def split(self, v) -> dict:
        """{block: v[slice]} of a vector of this layout (SX, MX or numpy)."""
        if v.shape[0] != self.size:
            raise ValueError(f"layout {self.name}: a vector of {self.size}, got {v.shape[0]}")
        return {block: v[s] for block, s in self.slices().items()}

    def cat(self, **parts):
        """The vector of this layout from its named blocks (every block, each of its size)."""
        missing = [b for b, _ in self.blocks if b not in parts]
        extra = [b for b in parts if b not in dict(self.blocks)]
        if missing or extra:
            raise ValueError(f"layout {self.name}: missing blocks {missing}, unknown blocks {extra}")
        out = []
        for block, n in self.blocks:
            v = ca.vertcat(*parts[block]) if isinstance(parts[block], (list, tuple)) else parts[block]
            if v.numel() != n:
                raise ValueError(f"layout {self.name}: block {block} needs {n} values, got {v.numel()}")
            out.append(ca.reshape(v, n, 1))
        return ca.vertcat(*out)


def _layout(name: str, doc: str, *blocks) -> Layout:
    return Layout(name, tuple(blocks), doc)


# ---- the model's vectors (Sec. II-IV) ---------------------------------------------------------

X_BAR = _layout("x_bar", "the controller's state x_bar of (14): link coordinates, vehicle attitude and rate, "
                "the compensator's thrust and winch states [m, rad, N, N]",
                ("q", 3), ("q_dot", 3), ("R_R", 9), ("w_R", 3),
                ("f_R", 1), ("f_R_dot", 1), ("tau_W_bar", 1), ("tau_W_bar_dot", 1))
PLATFORM = _layout("platform", "w_1, the platform as the controller knows it, in the platform frame: R_C "
                   "(platform -> world), v_C = R_C^T p_C_dot and three derivatives, w_C and three derivatives",
                   ("R_C", 9), ("v_C", 3), ("v_C_dot", 3), ("v_C_ddot", 3), ("v_C_dddot", 3),
                   ("w_C", 3), ("w_C_dot", 3), ("w_C_ddot", 3), ("w_C_dddot", 3))
PARAMS = _layout("params", "physical parameters of the model (SI)",
                 ("m_R", 1), ("J_R", 3), ("J_W_bar", 1), ("g", 1))
TRUTH_PARAMS = _layout("truth_params", "the truth's parameters: params and the link offset o (body frame)",
                       ("params", 6), ("o", 3))
YD = _layout("yd", "desired outputs: (l, phi, delta) with derivatives 0..4, (f_L, psi) with derivatives 0..2",
             ("l", 5), ("phi", 5), ("delta", 5), ("f_L", 3), ("psi", 3))
GAINS = _layout("gains", "outer-loop gains (18): k_q (3x4, each row on [xi^(3), xi_ddot, xi_dot, xi]), "
                "k_fp (2x2 on [xi_dot, xi]), integral gains k_I of (l, phi, delta, f_L, psi)",
                ("k_q", 12), ("k_fp", 4), ("k_I", 5))
BASELINE_GAINS = _layout("baseline_gains", "gains of the hierarchical baseline (Sec. V f; tethered_sim/physics/"
                         "baseline.py): position PD, attitude, rate, winch PD, tension feedback; the rest unused",
                         ("K_p", 3), ("K_d", 3), ("k_R", 3), ("k_w", 3), ("k_pl", 1), ("k_dl", 1), ("k_f", 1),
                         ("unused", 6))
U_BAR = _layout("u_bar", "the law's input u_bar = (f_R_ddot, tau_R, tau_W_bar_ddot) of (16)",
                ("f_R_ddot", 1), ("tau_R", 3), ("tau_W_bar_ddot", 1))
U = _layout("u", "inputs applied to the vehicle and the winch: thrust [N], body torque [N m], tau_W / r_W [N]",
            ("f_R", 1), ("tau_R", 3), ("tau_W_bar", 1))

# ---- the fused simulation step (derivation/step.py) --------------------------------------------

X = _layout("x", "truth state: vehicle position and velocity (world), attitude quaternion (scalar first, "
            "body -> world), body rates", ("p_R", 3), ("v_R", 3), ("q_R", 4), ("w_R", 3))
COMP = _layout("comp", "the law's dynamic compensator (double integrators of f_R and tau_W_bar)",
               ("f_R", 1), ("f_R_dot", 1), ("tau_W_bar", 1), ("tau_W_bar_dot", 1))
Z_HAT = _layout("z_hat", "the high-gain observers' state (21)",
                ("l", 1), ("l_dot", 1), ("phi", 1), ("phi_dot", 1), ("delta", 1), ("delta_dot", 1))
# one block per sensor of Table I (w_2 .. w_7), named as the [sensors.*] config tables
MEAS = _layout("meas", "measurements w_2..w_7 of Table I (winch and gimbal encoders, accelerometer, "
               "gyroscope, magnetometer)", ("encoder_l", 1), ("encoder_phi", 1), ("encoder_delta", 1),
               ("accelerometer", 3), ("gyroscope", 3), ("magnetometer", 3))
C = _layout("c", "controller state: compensator, observer, integral of xi, the held output (continuous: the "
            "input applied at the last step; sampled: what the controller holds), the held measurements, the "
            "attitude filter's quaternion", ("comp", 4), ("z_hat", 6), ("s_int", 5), ("u_hold", 5),
            ("meas", 12), ("q_att", 4))
EXO = _layout("exo", "exogenous inputs at one instant: the platform as the controller knows it, the platform's "
              "world motion, its true attitude and rate (for the truth), the desired outputs, the air velocity "
              "(world frame, mean wind plus gust; zero unless [truth.wind] is on)",
              ("platform", 33), ("p_C", 3), ("p_C_dot", 3), ("p_C_ddot", 3), ("R_C", 9), ("w_C", 3), ("yd", 21),
              ("wind", 3))
NOISE = _layout("noise", "additive sensor errors (bias + noise), in the layout of meas", *MEAS.blocks)
PAR = _layout("par", "run parameters: nominal and true parameters, gains (the law's or the baseline's), observer "
              "gains (alpha_1/eps, alpha_2/eps^2), magnetic field, switches, drum-radius ratio r_W,nom/r_W,true, "
              "attitude filter gain k_att [1/s] (0: W_R used directly); the truth models' parameters (tether, "
              "actuators, air: read only by the truths of derivation/truths.py)",
              ("params_nom", 6), ("params_truth", 9), ("gains", 21), ("hgo", 2), ("h_W", 3),
              ("feedback_observer", 1), ("stop_on_slack", 1), ("tau_scale", 1), ("k_att", 1),
              ("tether", 4), ("actuators", 11), ("air", 2))
FLAGS = _layout("flags", "sampled mode, per step: update the controller | a fresh sample of each channel (meas)",
                ("update", 1), ("fresh", 12))
LOG = _layout("log", "per step: truth state, link coordinates and rates, tension, yaw, the inputs applied, the "
              "observer state, the tension estimate w_8, the yaw estimate",
              ("x", 13), ("q", 3), ("q_dot", 3), ("f_L", 1), ("psi", 1), ("u", 5), ("z_hat", 6), ("w_8", 1),
              ("psi_hat", 1))
DIAG = _layout("diag", "per step, minimum over the RK4 stages: tension, thrust, link length, cos(delta), w_8, "
               "|s_1 x h| (the stop conditions)",
               ("f_L", 1), ("f_R", 1), ("l", 1), ("cos_delta", 1), ("w_8", 1), ("s1_x_h", 1))

# ---- the extensions beyond the paper (derivation/extensions.py; issue 13) -------------------------
# The step of the extended law (step_<mode>_ext) reads and writes these: each is the paper's layout with
# blocks appended, so its vectors are the default ones followed by the extensions' (the default steps
# keep the default layouts, and their generated C is unchanged).

FAITHFUL_GAINS = _layout("faithful_gains", "gains of the faithful hierarchical baseline (derivation/baseline.py): "
                         "position PID in the platform frame, attitude, rate, winch PD, tension feedback",
                         ("K_p", 3), ("K_d", 3), ("K_i", 3), ("k_R", 3), ("k_w", 3), ("k_pl", 1), ("k_dl", 1),
                         ("k_f", 1), ("unused", 3))
Z_WINCH = _layout("z_winch", "the winch observer's state: link length, its rate, the tension (nominal-radius units) "
                  "[m, m/s, N]", ("l", 1), ("l_dot", 1), ("f_L", 1))
Z_PLATFORM = _layout("z_platform", "the platform-IMU observer's state (platform frame): v_C_dot and two derivatives "
                     "from the specific force, omega_C and two derivatives from the rate; then the states the "
                     "one-beyond chains add (observer.platform_observer_chains): v_C's fourth derivative, omega_C's "
                     "third and fourth (zero with the third-order chains)",
                     ("v_C_dot", 3), ("v_C_ddot", 3), ("v_C_dddot", 3), ("w_C", 3), ("w_C_dot", 3), ("w_C_ddot", 3),
                     ("v_C_d4", 3), ("w_C_dddot", 3), ("w_C_d4", 3))
EXT_STATE = _layout("ext_state", "the extensions' controller state: winch observer, mass estimate [kg], integral of "
                    "the platform-frame position error [m s], torque observer (body rate [rad/s], disturbance torque "
                    "[N m]), platform-IMU observer", ("z_winch", 3), ("m_hat", 1), ("s_cart", 3), ("w_dob", 3),
                    ("tau_d", 3), ("z_platform", Z_PLATFORM.size))
MEAS_EXTRA = _layout("meas_extra", "the extensions' sensors: winch load cell f_L [N], platform IMU specific force "
                     "R_C^T (p_C_ddot + g e_z) [m/s^2] and angular rate omega_C [rad/s] (platform frame)",
                     ("load_cell", 1), ("platform_imu_accel", 3), ("platform_imu_gyro", 3))
EXT_PAR = _layout("ext_par", "the extensions' switches (0/1) and parameters: mass estimate, tension source "
                  "(0 winch observer, 1 load cell), mass-estimate rate [1/s], winch-observer pole [1/s], Cartesian "
                  "integral, torque observer and its pole [1/s], platform IMU and its pole [1/s], the platform-IMU "
                  "observer's chains (0 third-order, 1 one beyond the law's highest derivative)",
                  ("mass_estimate", 1), ("load_cell", 1), ("k_mass", 1), ("omega_winch", 1), ("cartesian_integral", 1),
                  ("torque_observer", 1), ("omega_torque", 1), ("platform_imu", 1), ("omega_platform", 1),
                  ("platform_chains", 1))
MEAS_EXT = _layout("meas_ext", "measurements of the extended law: Table I's, then the extensions' sensors",
                   *MEAS.blocks, *MEAS_EXTRA.blocks)
C_EXT = _layout("c_ext", "controller state of the extended law: c, then the extensions' state and their held "
                "measurements", *C.blocks, *EXT_STATE.blocks, ("meas_extra", MEAS_EXTRA.size))
NOISE_EXT = _layout("noise_ext", "additive sensor errors in the layout of meas_ext", *MEAS_EXT.blocks)
PAR_EXT = _layout("par_ext", "run parameters of the extended law: par, then the extensions' (ext_par)",
                  *PAR.blocks, *EXT_PAR.blocks)
FLAGS_EXT = _layout("flags_ext", "sampled mode, per step: update | a fresh sample of each channel (meas_ext)",
                    ("update", 1), ("fresh", MEAS_EXT.size))
LOG_EXT = _layout("log_ext", "per step: log, then the extensions' state at t (ext_state)", *LOG.blocks,
                  *EXT_STATE.blocks)

# ---- the exogenous inputs in closed form (derivation/exo.py): parameters of the platform motions and the
# plan, as the runtime computes them once per run (tethered_sim/world/platform.py, trajectory.py); every
# platform's last block is the plan's yaw offset (the desired vehicle yaw psi_d = platform yaw + yaw_offset)


def _scalars(name: str, doc: str, *blocks: str) -> Layout:
    return _layout(name, doc, *((b, 1) for b in blocks))


PLATFORM_ROAD = _scalars("platform_road", "platform kind road: speed [m/s], 1/speed, mean heading [rad] with its cos "
                         "and sin, lateral amplitude speed tan(turn_amplitude) / w_turn [m], angular frequencies "
                         "2 pi / period [rad/s] and amplitudes of the turns, hills, bumps and roll",
                         "speed", "inv_speed", "heading", "cos_heading", "sin_heading", "lateral", "w_turn",
                         "slope_amplitude", "w_slope", "bump_amplitude", "w_bump", "roll_amplitude", "w_roll", "yaw_offset")
PLATFORM_LINE = _scalars("platform_line", "platform kind line: velocity speed (cos, sin)(heading) [m/s], heading [rad] "
                         "with its cos and sin", "v_x", "v_y", "heading", "cos_heading", "sin_heading", "yaw_offset")
PLATFORM_SHIP = _scalars("platform_ship", "platform kind ship: speed [m/s], heading [rad] with its cos and sin, "
                         "amplitudes and angular frequencies 2 pi / period [rad/s] of heave, roll and pitch",
                         "speed", "heading", "cos_heading", "sin_heading", "heave_amplitude", "w_heave",
                         "roll_amplitude", "w_roll", "pitch_amplitude", "w_pitch", "yaw_offset")
PLATFORM_HOVER = _scalars("platform_hover", "platform kind hover: angular frequency 2 pi / period [rad/s] of the loop, "
                          "its radius [m], altitude [m], the roll/pitch wobble amplitude [rad]",
                          "w", "radius", "altitude", "tilt_amplitude", "yaw_offset")
_BLENDS = ("climb", "spread", "shrink", "descend", "up", "down")
PLAN_TASK = _scalars("plan_task", "the paper's task: each smoothstep blend (climb, spread, shrink, descend of the "
                     "position; up, down of the tension) by its start [s], duration [s] and 1/duration; circle "
                     "radius, l_min, altitude - l_min [m], t_circ [s], 2 pi / circle_period [rad/s], f_L_low, "
                     "f_L_high - f_L_low [N]",
                     *(f"{b}_{k}" for b in _BLENDS for k in ("start", "duration", "inv_duration")),
                     "radius", "l_min", "height", "t_circ", "w_circ", "f_L_low", "f_L_rise")

# ---- the truth models of derivation/truths.py (issue 14): their parameters, states and log blocks ---------

N_SEGMENTS = 6     # tether segments of the `segments` truth, fixed at generation (N - 1 interior lumped masses)
TETHER_PARAMS = _layout("tether_params", "elastic tether: axial stiffness EA [N], unit damping c_u [N s] (tension "
                        "(EA e + c_u e_dot) / l0 for a stretch e = L - l0 > 0), mass per length [kg/m], drag per "
                        "length 1/2 rho C_d d [N s^2/m^3] (segments only)",
                        ("ea", 1), ("damping", 1), ("mass_per_length", 1), ("drag_per_length", 1))
ACTUATOR_PARAMS = _layout("actuator_params", "actuators: rotor and winch time constants [s] (0: no lag), thrust "
                          "limits [N], body-torque limits [N m], winch limit on tau_W_bar at the true drum [N], drum "
                          "friction (Coulomb [N], viscous [N s/m], Coulomb regularization speed [m/s])",
                          ("rotor_tau", 1), ("winch_tau", 1), ("thrust_min", 1), ("thrust_max", 1), ("torque_max", 3),
                          ("winch_max", 1), ("drum_coulomb", 1), ("drum_viscous", 1), ("drum_speed", 1))
AIR_PARAMS = _layout("air_params", "drag on the vehicle: F = -(c_1 + c_2 |v - w|) (v - w) with c_1 [N s/m], "
                     "c_2 [N s^2/m^2]", ("drag_linear", 1), ("drag_quadratic", 1))
_ACT = (("act_f_R", 1), ("act_tau_R", 3), ("act_tau_W_bar", 1))
X_RIGIDX = _layout("x_rigidx", "truth state of the rigid link with actuators and air: x, then the actuator "
                   "outputs (thrust [N], body torque [N m], tau_W_bar [N]; held at the command when there is no lag)",
                   *X.blocks, *_ACT)
X_ELASTIC = _layout("x_elastic", "truth state of the elastic tether: x, the unstretched length l0 paid out by the "
                    "winch and its rate [m, m/s], the actuator outputs", *X.blocks, ("l0", 1), ("l0_dot", 1), *_ACT)
_NODES = 3 * (N_SEGMENTS - 1)
X_SEGMENTS = _layout("x_segments", "truth state of the lumped-mass tether: x_elastic, the interior node positions and "
                     "velocities (world), then values held over a step (set by the step's implicit tether update at "
                     "its start, zero rate in the RK4): tether force on the vehicle at A [N], on the drum [N], the "
                     "node position and velocity rates, the tension at the vehicle end [N] and the sag [m] (for "
                     "the log)", *X_ELASTIC.blocks, ("r_nodes", _NODES), ("v_nodes", _NODES),
                     ("held_F_A", 3), ("held_f_W", 1), ("held_r_rate", _NODES), ("held_v_rate", _NODES),
                     ("held_f_L_vehicle", 1), ("held_sag", 1))
_LOG_AIR = (("u_applied", 5), ("wind", 3))
LOG_RIGIDX = _layout("log_rigidx", "log, then the inputs applied by the actuators and the air velocity at the "
                     "vehicle", *LOG.blocks, *_LOG_AIR)
LOG_ELASTIC = _layout("log_elastic", "log_rigidx, then l0 and l0_dot", *LOG_RIGIDX.blocks, ("l0", 1), ("l0_dot", 1))
LOG_SEGMENTS = _layout("log_segments", "log_elastic, then the tension at the vehicle end [N] and the sag (largest "
                       "distance of a node from the chord winch-attachment point) [m]",
                       *LOG_ELASTIC.blocks, ("f_L_vehicle", 1), ("sag", 1))

# the extended law (derivation/step_ext.py) on a truth model: the truth's log row, then the extensions' state at t
# (the blocks of log_ext after log's); keyed by the truth's log layout
LOG_EXT_TRUTHS = {lay.name: _layout("log_ext" + lay.name[len("log"):], f"{lay.name}, then the extensions' state at t "
                                    "(ext_state): the extended law's log on that truth", *lay.blocks, *EXT_STATE.blocks)
                  for lay in (LOG_RIGIDX, LOG_ELASTIC, LOG_SEGMENTS)}

LAYOUTS = (X_BAR, PLATFORM, PARAMS, TRUTH_PARAMS, YD, GAINS, BASELINE_GAINS, U_BAR, U,
           X, COMP, Z_HAT, MEAS, C, EXO, NOISE, PAR, FLAGS, LOG, DIAG,
           FAITHFUL_GAINS, Z_WINCH, Z_PLATFORM, EXT_STATE, MEAS_EXTRA, EXT_PAR, MEAS_EXT, C_EXT, NOISE_EXT, PAR_EXT,
           FLAGS_EXT, LOG_EXT,
           PLATFORM_ROAD, PLATFORM_LINE, PLATFORM_SHIP, PLATFORM_HOVER, PLAN_TASK,
           TETHER_PARAMS, ACTUATOR_PARAMS, AIR_PARAMS, X_RIGIDX, X_ELASTIC, X_SEGMENTS,
           LOG_RIGIDX, LOG_ELASTIC, LOG_SEGMENTS, *LOG_EXT_TRUTHS.values())

# stop codes of the step (bit sum)
CODES = {"slack": 1, "thrust": 2, "singular": 4, "nonfinite": 8}


def manifest_entry() -> dict:
    """{"layouts": {name: {"doc", "blocks": [[block, size], ...]}}, "codes": {...}} for the manifest."""
    names = [l.name for l in LAYOUTS]
    if len(set(names)) != len(names):
        raise ValueError(f"duplicate layout names: {names}")
    return {"layouts": {l.name: {"doc": l.doc, "blocks": [list(b) for b in l.blocks]} for l in LAYOUTS},
            "codes": dict(CODES)}
