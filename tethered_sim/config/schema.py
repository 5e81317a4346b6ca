"""Validation of a full configuration: unknown and missing keys, types, ranges, enums, cross-key rules.

Every problem is a one-line :class:`~tethered_sim.errors.ConfigError` naming the dotted key.
"""
from __future__ import annotations

import copy
import fnmatch
import math
import re

import numpy as np

from ..errors import ConfigError
from ..layout import LOG_COLUMNS
from .defaults import DELEGATED, default_config, delegate, unknown_key_message

__all__ = ["ENUMS", "EXTENSIONS", "LOG_WIDTH", "MAX_LOG_BYTES", "describe", "log_rows", "validate"]

# The log of one run (LOG_COLUMNS float64 columns, one row every sim.log_every steps) is held in memory and
# written as CSV (about 2.4 times as many bytes): a run whose log would exceed MAX_LOG_BYTES is refused
# before it starts.
LOG_WIDTH = len(LOG_COLUMNS)
MAX_LOG_BYTES = 256 * 2**20

_TYPE_NAMES = {bool: "boolean", int: "integer", float: "number", str: "string", list: "list", dict: "table"}


def describe(value) -> str:
    name = _TYPE_NAMES.get(type(value), type(value).__name__)
    text = repr(value)
    return f"{name} {text if len(text) <= 60 else text[:57] + '...'}"


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_value(value, default, key: str):
    """Type-check `value` against the type of `default`; ints become floats."""
    if isinstance(default, dict):
        return _check_table(value, default, key)
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ConfigError(f"{key}: expected true or false, got {describe(value)}")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{key}: expected an integer, got {describe(value)}")
        return value
    if isinstance(default, float):
        if not _is_number(value):
            raise ConfigError(f"{key}: expected a number, got {describe(value)}")
        if not math.isfinite(value):
            raise ConfigError(f"{key}: must be finite, got {value!r}")
        return float(value)
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ConfigError(f"{key}: expected a string, got {describe(value)}")
        return value
    if isinstance(default, list):
        n = len(default)
        if not isinstance(value, list):
            raise ConfigError(f"{key}: expected a list of {n} numbers, got {describe(value)}")
        if len(value) != n:
            raise ConfigError(f"{key}: expected a list of {n} numbers, got {len(value)} items {value!r}")
        if not all(_is_number(v) for v in value):
            raise ConfigError(f"{key}: expected a list of {n} numbers, got {describe(value)}")
        if not all(math.isfinite(v) for v in value):
            raise ConfigError(f"{key}: every entry must be finite, got {value!r}")
        return [float(v) for v in value]
    raise TypeError(f"{key}: unsupported default type {type(default).__name__}")


def _check_table(value, default: dict, path: str) -> dict:
    if not isinstance(value, dict):
        raise ConfigError(f"{path}: expected a table, got {describe(value)}")
    for key in value:
        if key not in default:
            raise ConfigError(unknown_key_message(f"{path}.{key}"))
    out = {}
    for key, dflt in default.items():
        dotted = f"{path}.{key}"
        if key not in value:
            raise ConfigError(f"{dotted}: missing key")
        out[key] = _check_value(value[key], dflt, dotted)
    return out


def _check_delegated(section: str, value, factory) -> None:
    """Let the section's own factory validate it; wrap its error as ConfigError."""
    if not isinstance(value, dict):
        raise ConfigError(f"{section}: expected a table, got {describe(value)}")
    try:
        with np.errstate(all="ignore"):       # the checks sample the motion; non-finite values are refused
            factory(copy.deepcopy(value))
    except (ValueError, TypeError) as exc:
        msg = " ".join(str(exc).split()) or type(exc).__name__
        if not msg.startswith(section + ".") and not msg.startswith(section + ":"):
            msg = f"{section}.{msg}" if re.match(r"^[A-Za-z0-9_.\[\]-]+:", msg) else f"{section}: {msg}"
        raise ConfigError(msg) from exc


_POSITIVE = (
    "vehicle.m_R", "vehicle.J_R", "winch.r_W", "winch.J_W", "environment.g", "truth.*_scale",
    "truth.tether.ea", "truth.tether.mass_per_length", "truth.tether.diameter", "truth.actuators.thrust_max",
    "truth.actuators.torque_max", "truth.actuators.winch_torque_max", "truth.actuators.drum_friction_speed",
    "truth.wind.length_scale", "truth.wind.air_density",
    "observer.epsilon", "observer.winch_observer_bandwidth", "observer.mass_rate",
    "observer.torque_observer_bandwidth", "observer.platform_observer_bandwidth", "controller.faithful_bandwidth",
    "sim.duration", "sim.dt", "sim.control_rate", "sensors.*.rate",
    "limits.thrust_max", "limits.winch_torque_max", "metrics.observer_tolerance",
)
_NON_NEGATIVE = ("sensors.*.noise_std", "sensors.platform.*_noise_std", "sensors.platform_imu.*_noise_std", "sim.log_every", "sim.seed", "metrics.settle_time",
                 "observer.attitude_filter_gain", "truth.tether.damping", "truth.tether.drag_coefficient",
                 "truth.actuators.*_time_constant", "truth.actuators.thrust_min", "truth.actuators.drum_coulomb",
                 "truth.actuators.drum_viscous", "truth.wind.sigma", "truth.wind.drag_*")
_NEGATIVE_POLES = ("controller.poles_q", "controller.poles_fpsi", "controller.integral_pole", "observer.roots")
#: The switches of the extensions beyond the paper (issue 13): any of them on runs the extended law's step.
EXTENSIONS = ("controller.mass_estimate", "controller.cartesian_integral", "controller.torque_observer",
              "controller.platform_imu")
ENUMS = {
    "sim.mode": ("continuous", "sampled"),
    "sim.feedback": ("observer", "state"),
    "sim.on_slack": ("stop", "continue"),
    "controller.kind": ("decoupling", "baseline", "faithful_baseline", "python", "compiled"),
    "observer.tension_source": ("winch", "load_cell"),
    "observer.platform_observer_chains": ("third_order", "one_beyond"),
    "controller.baseline_gains": ("high", "low"),
    "truth.tether.kind": ("rigid", "elastic", "segments"),
    "truth.wind.turbulence": ("none", "dryden"),
}


def _flat(tree: dict, prefix: str = "") -> dict:
    out = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(_flat(value, prefix + key + "."))
        else:
            out[prefix + key] = value
    return out


def _matches(key: str, patterns) -> bool:
    return any(fnmatch.fnmatchcase(key, p) for p in patterns)


def _check_rules(cfg: dict) -> None:
    """Range, sign, enum and cross-key rules on an already type-checked config."""
    flat = _flat({k: v for k, v in cfg.items() if k not in DELEGATED})
    for key, value in flat.items():
        items = value if isinstance(value, list) else [value]
        if isinstance(value, bool) or not all(_is_number(v) for v in items):
            continue
        what = "every entry must be" if isinstance(value, list) else "must be"
        if _matches(key, _POSITIVE) and not all(v > 0 for v in items):
            raise ConfigError(f"{key}: {what} > 0, got {value!r}")
        if _matches(key, _NON_NEGATIVE) and not all(v >= 0 for v in items):
            raise ConfigError(f"{key}: {what} >= 0, got {value!r}")
        if _matches(key, _NEGATIVE_POLES) and not all(v < 0 for v in items):
            raise ConfigError(f"{key}: poles must be strictly negative real numbers, got {value!r}")
    for key, choices in ENUMS.items():
        if flat[key] not in choices:
            raise ConfigError(f"{key}: must be one of {', '.join(map(repr, choices))}, got {flat[key]!r}")

    kind = flat["controller.kind"]
    if kind == "python" and flat["sim.mode"] != "sampled":
        raise ConfigError('controller.kind = "python": a Python controller runs at sim.control_rate; '
                          'set sim.mode = "sampled"')
    if kind == "compiled" and not flat["controller.library"]:
        raise ConfigError('controller.library: controller.kind = "compiled" needs the directory of a generated '
                          'controller (python -m derivation.user_controller LAW.py --out DIR)')
    if flat["controller.kind"] != "decoupling":
        for key in EXTENSIONS:
            if flat[key]:
                raise ConfigError(f"{key}: the extensions apply to the paper's law (controller.kind = "
                                  f"\"decoupling\"), got controller.kind = {flat['controller.kind']!r}")
    nd = flat["controller.platform_derivatives"]
    if not 0 <= nd <= 3:
        raise ConfigError(f"controller.platform_derivatives: must be 0, 1, 2 or 3, got {nd!r}")
    norm = math.sqrt(sum(v * v for v in flat["environment.h_W"]))
    if abs(norm - 1.0) > 1e-6:
        raise ConfigError(f"environment.h_W: must have unit norm (within 1e-6), got norm {norm!r}")
    delta_max = flat["limits.delta_max"]
    if not 0 < delta_max < math.pi / 2:
        raise ConfigError(f"limits.delta_max: must be in (0, pi/2), got {delta_max!r}")
    dt, duration = flat["sim.dt"], flat["sim.duration"]
    if duration < dt:
        raise ConfigError(f"sim.duration: must be at least sim.dt = {dt!r}, got {duration!r}")
    _check_truth_rules(flat)
    if flat["sim.mode"] == "sampled":
        rate = flat["sim.control_rate"]
        steps = 1.0 / (dt * rate)
        if round(steps) < 1 or abs(steps - round(steps)) > 1e-9 * max(1.0, steps):
            raise ConfigError(
                f"sim.control_rate: {rate!r} Hz must divide 1/sim.dt = {1.0 / dt!r} Hz into an integer "
                f"number of steps (got {steps!r} steps per control period)"
            )


def _check_truth_rules(flat: dict) -> None:
    """Cross-key rules of [truth.tether], [truth.actuators] and [truth.wind] (issue 14)."""
    models = (flat["truth.tether.kind"] != "rigid" or flat["truth.actuators.enabled"] or flat["truth.wind.enabled"])
    # generated steps on the truth models: the law (with or without the extensions) and both baselines
    if models and flat["controller.kind"] not in ("decoupling", "baseline", "faithful_baseline"):
        raise ConfigError(f"controller.kind: the truth models ([truth.tether] kind other than rigid, [truth.actuators], "
                          f"[truth.wind]) run with decoupling, baseline or faithful_baseline, got "
                          f"{flat['controller.kind']!r}")
    dt = flat["sim.dt"]
    for key in ("truth.actuators.rotor_time_constant", "truth.actuators.winch_time_constant"):
        tau = flat[key]
        if 0 < tau < dt:
            raise ConfigError(f"{key}: a lag of {tau!r} s is shorter than sim.dt = {dt!r} s (use 0 for no lag)")
    lo, hi = flat["truth.actuators.thrust_min"], flat["truth.actuators.thrust_max"]
    if not lo < hi:
        raise ConfigError(f"truth.actuators.thrust_max: must be above thrust_min = {lo!r}, got {hi!r}")
    if flat["truth.wind.enabled"] and flat["truth.wind.turbulence"] == "dryden":
        mean = flat["truth.wind.mean"]
        if math.hypot(mean[0], mean[1]) <= 0:
            raise ConfigError("truth.wind.mean: Dryden turbulence is carried by the mean wind: it needs a horizontal "
                              f"mean wind, got {mean!r}")


def log_rows(sim: dict) -> tuple[int, int]:
    """(steps, logged rows at most) of a validated [sim] table (log_every 0: about 100 Hz)."""
    steps = int(round(sim["duration"] / sim["dt"]))
    every = int(sim["log_every"]) or max(1, int(round(0.01 / sim["dt"])))
    return steps, steps // every + 1


def _check_log_size(flat: dict) -> None:
    dt, duration, every = flat["sim.dt"], flat["sim.duration"], flat["sim.log_every"]
    steps = duration / dt
    if not math.isfinite(steps) or steps > 2**62:
        raise ConfigError(f"sim.duration: {duration!r} s is {steps:.3g} steps of sim.dt = {dt!r} s; "
                          "too many to count")
    steps, rows = log_rows({"duration": duration, "dt": dt, "log_every": every})
    if every > max(steps, 1):
        raise ConfigError(f"sim.log_every: {every} is more than the run's {steps} steps "
                          "(sim.duration / sim.dt); log at least the first and one more row")
    size = rows * LOG_WIDTH * 8
    if size > MAX_LOG_BYTES:
        need = -(-steps * LOG_WIDTH * 8 // MAX_LOG_BYTES)
        raise ConfigError(f"sim.log_every: the log would hold {rows} rows x {LOG_WIDTH} columns = "
                          f"{size / 2**20:.0f} MiB, above the limit of {MAX_LOG_BYTES // 2**20} MiB; "
                          f"log fewer rows with --log-every {need} (sim.log_every) or more")


def _derived(fn) -> np.ndarray:
    """A derived quantity in floating point (inf where it overflows or divides by zero)."""
    try:
        with np.errstate(all="ignore"):
            return np.atleast_1d(np.asarray(fn(), dtype=float))
    except (OverflowError, ZeroDivisionError):
        return np.array([math.inf])


def _check_derived(cfg: dict) -> None:
    """Quantities the simulation computes from the configuration, finite and positive where they must
    be: a huge or tiny value passes its own range check but overflows (or underflows to 0) here."""
    from ..physics.control import Gains
    from ..physics.observer import hgo_gains

    v, w, t, o, c = cfg["vehicle"], cfg["winch"], cfg["truth"], cfg["observer"], cfg["controller"]
    checks = [
        ("truth.m_R_scale", "vehicle.m_R * truth.m_R_scale", lambda: v["m_R"] * t["m_R_scale"], True),
        ("truth.J_R_scale", "vehicle.J_R * truth.J_R_scale", lambda: [j * t["J_R_scale"] for j in v["J_R"]], True),
        ("truth.r_W_scale", "winch.r_W * truth.r_W_scale", lambda: w["r_W"] * t["r_W_scale"], True),
        ("truth.J_W_scale", "winch.J_W * truth.J_W_scale", lambda: w["J_W"] * t["J_W_scale"], True),
        ("winch.r_W", "J_W / r_W^2 (the winch inertia seen by the link)", lambda: w["J_W"] / w["r_W"] ** 2, True),
        ("truth.r_W_scale", "the true J_W / r_W^2",
         lambda: (w["J_W"] * t["J_W_scale"]) / (w["r_W"] * t["r_W_scale"]) ** 2, True),
        ("truth.r_W_scale", "the drum-radius ratio 1 / truth.r_W_scale", lambda: 1.0 / t["r_W_scale"], True),
        ("observer.epsilon", "an observer gain (alpha_1 / epsilon, alpha_2 / epsilon^2)",
         lambda: hgo_gains(o["roots"], o["epsilon"]), True),
        ("controller.poles_q", "a controller gain from the poles",
         lambda: Gains(tuple(c["poles_q"]), tuple(c["poles_fpsi"]), bool(c["integral"]),
                       float(c["integral_pole"])).vector(), False),
    ]
    for key, what, fn, positive in checks:
        values = _derived(fn)
        bad = ~np.isfinite(values) | ((values <= 0) if positive else False)
        if bad.any():
            raise ConfigError(f"{key}: out of range: {what} is {float(values[bad][0])!r} "
                              f"({'finite and > 0' if positive else 'finite'} needed)")


def _floats_like(value, default):
    """Turn ints into floats where the default is a float (keeps module-owned sections tidy)."""
    if isinstance(value, dict) and isinstance(default, dict):
        return {k: _floats_like(v, default.get(k)) for k, v in value.items()}
    if isinstance(default, float) and _is_number(value):
        return float(value)
    if isinstance(default, list) and isinstance(value, list) and len(default) == len(value):
        return [_floats_like(v, d) for v, d in zip(value, default)]
    return value


def validate(cfg: dict) -> dict:
    """Check a full config (unknown/missing keys, types, rules); return a normalized copy."""
    if not isinstance(cfg, dict):
        raise ConfigError(f"configuration: expected a table, got {describe(cfg)}")
    defaults = default_config()
    for section in cfg:
        if section not in defaults:
            raise ConfigError(unknown_key_message(section))
    out = {}
    for section, dflt in defaults.items():
        if section not in cfg:
            raise ConfigError(f"{section}: missing section")
        factory = delegate(section)[2] if section in DELEGATED else None
        if factory is not None:
            _check_delegated(section, cfg[section], factory)
            out[section] = _floats_like(copy.deepcopy(cfg[section]), dflt)
        else:
            out[section] = _check_table(cfg[section], dflt, section)
    _check_rules(out)
    _check_log_size(_flat(out["sim"], "sim."))
    _check_derived(out)
    return out
