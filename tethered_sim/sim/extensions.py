"""Set-up of the opt-in controller variants (issue 13): the extended law's appended vectors and the faithful
baseline's gains.

The extended law's step (step_<mode>_ext, derivation/step_ext.py) reads the paper's vectors followed by the
extensions' blocks (layouts c_ext, noise_ext, par_ext, flags_ext, log_ext): here they are built by appending
to what :func:`tethered_sim.sim.prepared.prepare` builds for the paper's step, so the paper's part of every
vector is the same as the paper's step gets.
"""
from __future__ import annotations

import numpy as np

from ..config.schema import EXTENSIONS
from ..layout import C, EXO, PARAMS, PLATFORM, X, YD, Z_HAT, layout
from ..physics.baseline import FaithfulGains

__all__ = ["append_blocks", "enabled", "extension_log", "faithful_gains_of"]


def enabled(cfg: dict) -> bool:
    """Whether any extension beyond the paper is switched on."""
    return any(cfg[k.split(".")[0]][k.split(".")[1]] for k in EXTENSIONS)


def faithful_gains_of(cfg: dict) -> FaithfulGains:
    return FaithfulGains.from_bandwidth(float(cfg["controller"]["faithful_bandwidth"]), tuple(cfg["vehicle"]["J_R"]))


def _par(cfg: dict) -> np.ndarray:
    c, o = cfg["controller"], cfg["observer"]
    return layout("ext_par").pack(
        mass_estimate=float(c["mass_estimate"]), load_cell=float(o["tension_source"] == "load_cell"),
        k_mass=o["mass_rate"], omega_winch=o["winch_observer_bandwidth"],
        cartesian_integral=float(c["cartesian_integral"]), torque_observer=float(c["torque_observer"]),
        omega_torque=o["torque_observer_bandwidth"], platform_imu=float(c["platform_imu"]),
        omega_platform=o["platform_observer_bandwidth"],
        platform_chains=float(o["platform_observer_chains"] == "one_beyond"))


def _state(c0: np.ndarray, x0: np.ndarray, exact0: np.ndarray, m_nom: float) -> np.ndarray:
    """The extensions' initial state: the winch observer at the observer's (l, l_dot) and the planned tension,
    the nominal mass, no integral, the torque observer at the initial rate and no disturbance, the platform
    observer at the first noise-free IMU reading (v_C_dot, omega_C) with zero higher derivatives (every chain)."""
    z = Z_HAT.split(C.split(c0)["z_hat"])
    e = EXO.split(exact0)
    p = PLATFORM.split(e["platform"])
    zeros = np.zeros(3)
    ext = layout("ext_state").pack(
        z_winch=[z["l"][0], z["l_dot"][0], YD.split(e["yd"])["f_L"][0]], m_hat=m_nom, s_cart=zeros,
        w_dob=X.split(x0)["w_R"], tau_d=zeros,
        z_platform=layout("z_platform").pack(v_C_dot=p["v_C_dot"], v_C_ddot=zeros, v_C_dddot=zeros,
                                             w_C=p["w_C"], w_C_dot=zeros, w_C_ddot=zeros, v_C_d4=zeros,
                                             w_C_dddot=zeros, w_C_d4=zeros))
    n_meas = layout("meas_extra").size
    return np.concatenate([ext, np.zeros(n_meas)])


def append_blocks(cfg: dict, par, c0, x0, exact0, nominal) -> tuple:
    """(par, c0) of the extended law's step: the paper's step's with the extensions' blocks appended (the
    extensions' sensor errors and flags are appended block by block: tethered_sim.sim.inputs, extra_sensors)."""
    par = np.concatenate([par, _par(cfg)])
    c0 = np.concatenate([c0, _state(c0, x0, exact0, PARAMS.split(nominal.vector())["m_R"][0])])
    return par, c0


def extension_log(step_logs: np.ndarray, log_layout) -> dict | None:
    """{block: rows} of the extensions' state in a step log of the extended law (layout log_ext, or
    log_ext_<truth> on a truth model: the blocks of ext_state by name; None for the other steps)."""
    state = layout("ext_state")
    if not all(b in log_layout for b in state.names()):
        return None
    return {b: np.array(step_logs[:, log_layout[b]]) for b in state.names()}
