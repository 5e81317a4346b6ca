"""The extensions beyond the paper (issue 13 section 3): their switches, the runs that target b, c and e, and
case b's 16 sign combinations.

Each extension is one switch on top of the case it targets (b: mass estimate and Cartesian integral, with the
tension from the winch observer or from a load cell; c: the platform IMU with the one-beyond chains; e: the
torque observer), next to the case as the paper has it and to the diagnostic that isolates the effect the
extension targets. The report (`tethered-sim cases`) runs the target runs (runs.RUNS b_ext, b_ext_winch, c_ext, e_ext), the sign combinations
and the cause diagnostics (scans.py) and measures their claims (claims.py, variant "extension"); the figures are
the claims' (measures.run_figures, after metrics.settle_time). Targets (fixed, as the claims'): position
<= 0.05 m, tension <= 0.25 N, yaw <= 2 deg (c), no slack.

RUNS below are further runs for examples/extension_figures.py (references, one switch at a time, the noise of d).
"""
from __future__ import annotations

import itertools

from ..config import NOISE, load_config
from .measures import run_figures

__all__ = ["MASS", "CART", "LOAD_CELL", "TORQUE", "IMU", "ONE_BEYOND", "STATE", "FLAT_ROAD", "NOISY", "SWITCHES", "RUNS",
           "SIGN_SOURCES", "SIGN_PARAMETERS", "sign_tags", "sign_sets", "sign_name", "SIGN_RUNS", "run_named"]

MASS = ["controller.mass_estimate=true"]
CART = ["controller.cartesian_integral=true"]
LOAD_CELL = ["observer.tension_source='load_cell'"]
TORQUE = ["controller.torque_observer=true"]
IMU = ["controller.platform_imu=true"]
#: the platform-IMU observer's chains one derivative beyond the highest the law reads (derivation/extensions.py)
ONE_BEYOND = ["observer.platform_observer_chains='one_beyond'"]
STATE = ["sim.feedback='state'"]
FLAT_ROAD = ["platform.road.bump_amplitude=0.0", "platform.road.roll_amplitude=0.0",
             "platform.road.turn_amplitude=0.0", "platform.road.slope_amplitude=0.0"]
# the new sensors with datasheet-like noise (default_config.toml): load cell 0.01 N at 80 Hz, platform IMU as the vehicle's
NEW_SENSOR_NOISE = ["sensors.load_cell.noise_std=0.01", "sensors.load_cell.rate=80.0",
                    "sensors.platform_imu.accel_noise_std=0.03", "sensors.platform_imu.gyro_noise_std=0.0007"]
NOISY = [f"sensors.{name}.{k}={v!r}" for name, spec in NOISE.items() for k, v in spec.items()] + \
    ["sim.mode='sampled'", "observer.attitude_filter_gain=1.0"] + NEW_SENSOR_NOISE

#: the switches of each extension target, as --set items (the claim rows name them)
SWITCHES = {"b": MASS + CART + LOAD_CELL, "b_winch": MASS + CART, "c": IMU + ONE_BEYOND, "e": TORQUE}

#: name -> (case, --set items, label); "target" runs are the extension rows, the others references and diagnostics
RUNS = {
    "b": ("b", [], "b as in the paper (integral term)"),
    "b_ext": ("b", MASS + CART + LOAD_CELL, "b + mass estimate (load cell) + Cartesian integral  [target]"),
    "b_ext_winch": ("b", MASS + CART, "b + mass estimate (winch observer) + Cartesian integral"),
    "b_mass": ("b", MASS, "b + mass estimate (winch observer) only"),
    "b_mass_load_cell": ("b", MASS + LOAD_CELL, "b + mass estimate (load cell) only"),
    "b_cart": ("b", CART, "b + Cartesian integral only"),
    "b_state": ("b", STATE, "diagnostic: b, state feedback"),
    "b_state_mass": ("b", STATE + MASS, "diagnostic: b, state feedback + mass estimate (winch observer)"),
    "b_state_mass_load_cell": ("b", STATE + MASS + LOAD_CELL, "diagnostic: b, state feedback + mass estimate (load cell)"),
    "b_ext_winch_noisy": ("b", MASS + CART + NOISY, "b + extensions (winch observer), noise of d"),
    "b_ext_noisy": ("b", MASS + CART + LOAD_CELL + NOISY, "b + extensions (load cell), noise of d"),
    "c": ("c", [], "c as in the paper (bumpy road, derivatives above v_C, w_C zeroed)"),
    "c_ext": ("c", IMU + ONE_BEYOND, "c + platform IMU observer, one-beyond chains  [target]"),
    "c_ext_third_order": ("c", IMU, "c + platform IMU observer, third-order chains (the previous estimator)"),
    "c_flat": ("c", FLAT_ROAD, "diagnostic: c on a straight flat road"),
    "c_flat_ext": ("c", FLAT_ROAD + IMU + ONE_BEYOND,
                   "diagnostic: c on a straight flat road + platform IMU observer, one-beyond chains"),
    "c_ext_noisy": ("c", IMU + ONE_BEYOND + NOISY, "c + platform IMU observer, one-beyond chains, noise of d"),
    "c_ext_third_order_noisy": ("c", IMU + NOISY, "c + platform IMU observer, third-order chains, noise of d"),
    "e": ("e", [], "e as in the paper (5 cm offset)"),
    "e_ext": ("e", TORQUE, "e + torque observer  [target]"),
    "e_state": ("e", STATE, "diagnostic: e, state feedback"),
    "e_state_ext": ("e", STATE + TORQUE, "diagnostic: e, state feedback + torque observer"),
    "e_ext_cart": ("e", TORQUE + CART + ["controller.integral=true"], "e + torque observer + Cartesian integral"),
    "e_ext_noisy": ("e", TORQUE + NOISY, "e + torque observer, noise of d"),
}

#: the sign groups of case b: (group name, tension source, --set items of the extension)
SIGN_SOURCES = (("b_ext", "load cell", SWITCHES["b"]), ("b_ext_winch", "winch encoder", SWITCHES["b_winch"]))
SIGN_PARAMETERS = ("m_R", "J_R", "r_W", "J_W")


def sign_tags() -> list[str]:
    """The 16 sign combinations of (m_R, J_R, r_W, J_W), as '+-+-' tags."""
    return ["".join(s) for s in itertools.product("-+", repeat=len(SIGN_PARAMETERS))]


def sign_sets(tag: str) -> list[str]:
    """--set items: the truth 5 % off the nominal with the signs of `tag`."""
    return [f"truth.{k}_scale={1 + 0.05 * (1 if s == '+' else -1)!r}" for k, s in zip(SIGN_PARAMETERS, tag)]


def sign_name(group: str, tag: str) -> str:
    """The name of sign combination `tag` of a sign group (SIGN_SOURCES), as the report's scans name it."""
    return f"{group}[{tag}]"


def _signs() -> dict:
    """Case b's 5 % on m_R, J_R, r_W, J_W with all 16 sign combinations, for both tension sources."""
    return {sign_name(group, tag): ("b", sets + sign_sets(tag), f"{group}, (m_R, J_R, r_W, J_W) x (1 {tag} 5 %)")
            for group, _, sets in SIGN_SOURCES for tag in sign_tags()}


SIGN_RUNS = _signs()


def run_named(specs: dict) -> dict:
    """{name: figures (+ the extension's final estimates)} of the named runs (case, sets, label)."""
    from ..sim import run_simulation

    out = {}
    for name, (case, sets, label) in specs.items():
        cfg = load_config(case=case, sets=sets)
        r = run_simulation(cfg)
        fig = {"label": label, **run_figures({"log": r.log, "status": r.status, "config": cfg},
                                             cfg["metrics"]["settle_time"])}
        if cfg["controller"]["mass_estimate"] and len(r.log):
            fig["m_hat_end"] = float(r.extension["m_hat"][-1, 0])
            fig["m_true"] = r.params["m_R"]
        out[name] = fig
    return out
