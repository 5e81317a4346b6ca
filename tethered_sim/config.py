"""Configuration: commented TOML defaults, case presets, loading and validation.

The commented text (``default_config.toml`` plus the [platform] and [trajectory]
sections generated from their own modules) is the single source of truth:
``default_config()`` is that text parsed.  ``load_config`` layers defaults <
case preset < user file < ``--set`` overrides and validates the result;
every problem is a one-line ``ConfigError`` naming the dotted key.
"""

from __future__ import annotations

import copy
import functools
import difflib
import fnmatch
import importlib
import importlib.util
import json
import math
import re
import tomllib
from collections.abc import Iterable
from importlib import resources

__all__ = [
    "AVAILABLE_CASES",
    "CASES",
    "CASE_DESCRIPTIONS",
    "ConfigError",
    "default_config",
    "default_config_text",
    "load_config",
    "parse_set",
    "to_toml",
    "validate",
]


class ConfigError(ValueError):
    """Invalid configuration; the message is one line naming the dotted key."""

    def __init__(self, message: str):
        super().__init__(" ".join(str(message).splitlines()))


# --------------------------------------------------------------------------
# Sections owned by other modules ([platform], [trajectory]).
# --------------------------------------------------------------------------

# section -> (module, defaults attribute, optional per-key docs attribute, factory)
DELEGATED = {
    "platform": ("tethered_sim.platform", "PLATFORM_DEFAULTS", "PLATFORM_DOCS", "make_platform"),
    "trajectory": ("tethered_sim.trajectory", "TRAJECTORY_DEFAULTS", "TRAJECTORY_DOCS", "make_trajectory"),
}

# Used only while tethered_sim/platform.py and trajectory.py do not exist yet.
_FALLBACK_DEFAULTS = {
    "platform": {
        "kind": "road",
        "road": {"speed": 1.0, "amplitude": 2.0, "wavelength": 30.0, "bump_height": 0.05, "bump_wavelength": 4.0},
        "line": {"velocity": [1.0, 0.0, 0.0]},
        "ship": {"speed": 2.0, "heave": 0.3, "roll": 0.05, "pitch": 0.03, "period": 8.0},
        "hover": {"position": [0.0, 0.0, 1.0]},
        "expr": {"x": "t", "y": "0", "z": "0", "yaw": "0"},
    },
    "trajectory": {
        "t0": 0.0, "t_circ": 10.0, "t_land": 45.0, "landing_duration": 10.0, "l_min": 0.3,
        "altitude": 3.0, "radius": 1.5, "circle_period": 12.0, "f_L_low": 0.5, "f_L_high": 3.0,
        "yaw_offset": 0.0,
    },
}
_FALLBACK_DOCS = {
    "platform": "moving platform carrying the winch (provisional defaults: tethered_sim/platform.py not available)",
    "platform.kind": "road | line | ship | hover | expr, which sub-table below is used",
    "platform.road": "ground robot on a winding road",
    "platform.road.speed": "m/s, forward speed",
    "platform.road.amplitude": "m, lateral amplitude of the road",
    "platform.road.wavelength": "m, wavelength of the road bends",
    "platform.road.bump_height": "m, height of the road bumps",
    "platform.road.bump_wavelength": "m, distance between bumps",
    "platform.line": "constant velocity along a straight line",
    "platform.line.velocity": "m/s, velocity in the world frame",
    "platform.ship": "ship moving forward while heaving, rolling and pitching",
    "platform.ship.speed": "m/s, forward speed",
    "platform.ship.heave": "m, heave amplitude",
    "platform.ship.roll": "rad, roll amplitude",
    "platform.ship.pitch": "rad, pitch amplitude",
    "platform.ship.period": "s, wave period",
    "platform.hover": "platform at rest",
    "platform.hover.position": "m, position in the world frame",
    "platform.expr": "position and yaw given as expressions of t",
    "platform.expr.x": "m, x(t)",
    "platform.expr.y": "m, y(t)",
    "platform.expr.z": "m, z(t)",
    "platform.expr.yaw": "rad, yaw(t)",
    "trajectory": "desired takeoff, circling and landing (provisional defaults: tethered_sim/trajectory.py not available)",
    "trajectory.t0": "s, takeoff starts",
    "trajectory.t_circ": "s, circling above the platform starts",
    "trajectory.t_land": "s, landing starts",
    "trajectory.landing_duration": "s, duration of the landing",
    "trajectory.l_min": "m, link length on the platform (takeoff and landing)",
    "trajectory.altitude": "m, circling altitude above the platform",
    "trajectory.radius": "m, circle radius",
    "trajectory.circle_period": "s, period of one circle",
    "trajectory.f_L_low": "N, link tension at takeoff and landing",
    "trajectory.f_L_high": "N, link tension while circling",
    "trajectory.yaw_offset": "rad, desired vehicle yaw minus platform yaw",
}


def _delegate(section: str):
    """Return (defaults, docs, factory-or-None) of a delegated section."""
    module_name, defaults_attr, docs_attr, factory_attr = DELEGATED[section]
    module = None
    if importlib.util.find_spec(module_name) is not None:
        module = importlib.import_module(module_name)
    if module is not None and hasattr(module, defaults_attr):
        defaults = copy.deepcopy(getattr(module, defaults_attr))
        docs = dict(getattr(module, docs_attr, None) or {})
        docs.setdefault(section, f"see tethered_sim/{module_name.rsplit('.', 1)[-1]}.py")
    else:
        defaults = copy.deepcopy(_FALLBACK_DEFAULTS[section])
        docs = {k: v for k, v in _FALLBACK_DOCS.items() if k == section or k.startswith(section + ".")}
    factory = getattr(module, factory_attr, None) if module is not None else None
    return defaults, docs, factory


# --------------------------------------------------------------------------
# Default text and TOML emitter.
# --------------------------------------------------------------------------

def default_config_text() -> str:
    """The full commented default configuration, as printed by `tethered-sim config`."""
    text = resources.files("tethered_sim").joinpath("default_config.toml").read_text("utf-8")
    parts = [text.rstrip("\n")]
    for section in DELEGATED:
        defaults, docs, _ = _delegate(section)
        parts.append(to_toml({section: defaults}, docs).rstrip("\n"))
    return "\n\n".join(parts) + "\n"


def default_config() -> dict:
    """The defaults: `default_config_text()` parsed (a fresh dict each call)."""
    return copy.deepcopy(_parsed_defaults())


@functools.cache
def _parsed_defaults() -> dict:
    return tomllib.loads(default_config_text())      # parsed once per process (sweeps load many configs)


_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _toml_key(key: str) -> str:
    return key if _BARE_KEY.match(key) else _toml_str(key)


def _toml_str(text: str) -> str:
    return json.dumps(text, ensure_ascii=False).replace("\x7f", "\\u007f")


def _toml_value(value) -> str:
    if hasattr(value, "item") and not isinstance(value, (str, list, tuple, dict)):
        value = value.item()  # numpy scalar
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(float(value))
    if isinstance(value, str):
        return _toml_str(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write a {type(value).__name__} as a TOML value")


def to_toml(data: dict, docs: dict | None = None) -> str:
    """Write nested dicts of scalars, lists and strings as TOML.

    `docs` maps dotted keys (tables or values) to a one-line comment.
    """
    docs = docs or {}
    lines: list[str] = []

    def comment(dotted: str) -> str:
        doc = docs.get(dotted)
        return " ".join(str(doc).split()) if doc else ""

    def emit(table: dict, path: list[str]) -> None:
        values = [(k, v) for k, v in table.items() if not isinstance(v, dict)]
        tables = [(k, v) for k, v in table.items() if isinstance(v, dict)]
        dotted = ".".join(path)
        if path and (values or not tables or comment(dotted)):
            lines.append("")
            if comment(dotted):
                lines.append(f"# {comment(dotted)}")
            lines.append("[" + ".".join(_toml_key(p) for p in path) + "]")
        for key, value in values:
            line = f"{_toml_key(key)} = {_toml_value(value)}"
            doc = comment(f"{dotted}.{key}" if path else key)
            lines.append(f"{line:<29} # {doc}" if doc else line)
        for key, value in tables:
            emit(value, path + [key])

    emit(data, [])
    while lines and lines[0] == "":
        lines.pop(0)
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------
# Case presets (paper Sec. V, cases a-f).
# --------------------------------------------------------------------------

CASE_DESCRIPTIONS = {
    "a": "initial position and estimation errors",
    "b": "5 % parametric variation",
    "c": "platform known only up to v_C and omega_C",
    "d": "Gaussian measurement noise",
    "e": "5 cm vertical link offset",
    "f": "baseline hierarchical controller",
}

# Case d noise: datasheet-like values of common parts, one standard deviation per sample.
#   encoders: 14-bit absolute magnetic encoder (AS5048A class): resolution 0.022 deg,
#     noise ~0.02 deg = 3.5e-4 rad; winch length: that angle times r_W = 0.2 m = 7e-5 m.
#   accelerometer: MPU-6000 class, 400 ug/sqrt(Hz) = 0.0039 m/s^2/sqrt(Hz) over its 44 Hz
#     low-pass (equivalent noise bandwidth ~69 Hz): 0.0039 * sqrt(69) = 0.03 m/s^2.
#     (RotorPy's IMU model uses 0.038 m/s^2/sqrt(Hz): ten times more, vibration included.)
#   gyroscope: MPU-6000 class, 0.005 deg/s/sqrt(Hz) over the same band: 7e-4 rad/s.
#   magnetometer: HMC5883L class, 2 mG on a ~0.5 G field: 0.004 per component, 75 Hz.
# With noise, W_R is fused with the gyroscope (observer.attitude_filter_gain, as the
# paper's Sec. IV suggests with its ref. [11]).
_NOISE = {
    "encoder_l": {"noise_std": 7e-5},
    "encoder_phi": {"noise_std": 3.5e-4},
    "encoder_delta": {"noise_std": 3.5e-4},
    "accelerometer": {"noise_std": 0.03},
    "gyroscope": {"noise_std": 7e-4},
    "magnetometer": {"noise_std": 0.004, "rate": 75.0},
    # w_1 from a GNSS-aided INS on the ground robot at 100 Hz: velocity 0.02 m/s, attitude
    # 1e-3 rad (0.06 deg), angular rate as the gyroscope above.
    "platform": {"velocity_noise_std": 0.02, "attitude_noise_std": 1e-3, "rate_noise_std": 7e-4,
                 "rate": 100.0},
}
_NOISY = {"sim": {"mode": "sampled"}, "sensors": _NOISE, "observer": {"attitude_filter_gain": 1.0}}

# Overrides on top of the defaults (tethered-sim config --case X prints the result).
CASES: dict[str, dict] = {
    "a": {},
    # 5 %: lighter and stiffer-to-spin truth, larger drum, heavier winch; signs via --set truth.*
    "b": {
        "truth": {"m_R_scale": 0.95, "J_R_scale": 1.05, "r_W_scale": 1.05, "J_W_scale": 0.95},
        "controller": {"integral": True},
    },
    "c": {"controller": {"platform_derivatives": 0}},
    "d": copy.deepcopy(_NOISY),
    "e": {"vehicle": {"link_offset": [0.0, 0.0, -0.05]}},
    "f": {**copy.deepcopy(_NOISY), "controller": {"kind": "baseline"}},
}
AVAILABLE_CASES = frozenset(CASES)


# --------------------------------------------------------------------------
# Loading.
# --------------------------------------------------------------------------

def load_config(path: str | None = None, sets: Iterable[str] = (), case: str = "a") -> dict:
    """Resolve defaults < case preset < TOML file `path` < `sets` ("KEY=VALUE"), validated."""
    if case not in CASES:
        raise ConfigError(f"case {case!r}: unknown case; choose one of {', '.join(CASES)}")
    if case not in AVAILABLE_CASES:
        raise ConfigError(
            f"case {case!r} ({CASE_DESCRIPTIONS[case]}) is not available yet: its preset is "
            f"completed by a later issue; available cases: {', '.join(sorted(AVAILABLE_CASES))}"
        )
    if isinstance(sets, str):
        sets = [sets]
    cfg = default_config()
    known = _known_tree(cfg)
    _merge(cfg, CASES[case], known, f"case {case!r}")
    if path is not None:
        _merge(cfg, read_config_file(path), known, f"file {str(path)!r}")
    for item in sets:
        key, value = parse_set(item)
        nested: dict = value
        for part in reversed(key.split(".")):
            nested = {part: nested}
        _merge(cfg, nested, known, f"--set {item!r}")
    return validate(cfg)


def read_config_file(path: str) -> dict:
    """Parse a user TOML file; I/O and syntax problems become ConfigError."""
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except OSError as exc:
        raise ConfigError(f"config file {str(path)!r}: cannot read it: {exc.strerror or exc}") from exc
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ConfigError(f"config file {str(path)!r}: invalid TOML: {exc}") from exc


_DOTTED_KEY = re.compile(r"^[A-Za-z0-9_-]+(\.[A-Za-z0-9_-]+)*$")


def parse_set(item: str) -> tuple[str, object]:
    """Split "KEY=VALUE"; VALUE is a TOML value, else taken as a bare string."""
    if "=" not in item:
        raise ConfigError(f"--set {item!r}: expected KEY=VALUE, e.g. --set sim.dt=0.002")
    key, _, text = item.partition("=")
    key, text = key.strip(), text.strip()
    if not _DOTTED_KEY.match(key):
        raise ConfigError(f"--set {item!r}: {key!r} is not a dotted key such as sim.dt")
    if "\n" in text or "\r" in text:
        return key, text
    try:
        return key, tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return key, text


def _known_tree(defaults: dict) -> dict:
    """Defaults with delegated sections marked open (their module checks keys)."""
    known = dict(defaults)
    for section in DELEGATED:
        if _delegate(section)[2] is not None:
            known[section] = None  # None: any key allowed
    return known


def _merge(dst: dict, src: dict, known: dict | None, source: str, prefix: str = "") -> None:
    """Deep-merge `src` into `dst`; unknown keys and table/value clashes raise."""
    for key, value in src.items():
        dotted = prefix + key
        if known is not None and key not in known:
            raise ConfigError(_unknown_key_message(dotted, source))
        sub_known = known.get(key) if known is not None else None
        if isinstance(dst.get(key), dict):
            if not isinstance(value, dict):
                raise ConfigError(f"{dotted}: expected a table, got {_describe(value)} ({source})")
            _merge(dst[key], value, sub_known if isinstance(sub_known, dict) else None, source, dotted + ".")
        else:
            dst[key] = copy.deepcopy(value)


def _all_keys(tree: dict, prefix: str = "") -> list[str]:
    keys = []
    for key, value in tree.items():
        keys.append(prefix + key)
        if isinstance(value, dict):
            keys.extend(_all_keys(value, prefix + key + "."))
    return keys


def _unknown_key_message(dotted: str, source: str = "") -> str:
    known = _all_keys(default_config())
    leaf = dotted.rsplit(".", 1)[-1].lower()
    same_depth = [k for k in known if k.count(".") == dotted.count(".")]
    match = [k for k in known if k.rsplit(".", 1)[-1].lower() == leaf][:1]  # key in the wrong section
    match = match or difflib.get_close_matches(dotted, same_depth, n=1, cutoff=0.6)
    match = match or difflib.get_close_matches(dotted, known, n=1, cutoff=0.6)
    hint = f" (did you mean {match[0]!r}?)" if match else ""
    where = f" in {source}" if source else ""
    return f"{dotted}: unknown key{where}{hint}"


# --------------------------------------------------------------------------
# Validation.
# --------------------------------------------------------------------------

_TYPE_NAMES = {bool: "boolean", int: "integer", float: "number", str: "string", list: "list", dict: "table"}


def _describe(value) -> str:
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
            raise ConfigError(f"{key}: expected true or false, got {_describe(value)}")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{key}: expected an integer, got {_describe(value)}")
        return value
    if isinstance(default, float):
        if not _is_number(value):
            raise ConfigError(f"{key}: expected a number, got {_describe(value)}")
        if not math.isfinite(value):
            raise ConfigError(f"{key}: must be finite, got {value!r}")
        return float(value)
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ConfigError(f"{key}: expected a string, got {_describe(value)}")
        return value
    if isinstance(default, list):
        n = len(default)
        if not isinstance(value, list):
            raise ConfigError(f"{key}: expected a list of {n} numbers, got {_describe(value)}")
        if len(value) != n:
            raise ConfigError(f"{key}: expected a list of {n} numbers, got {len(value)} items {value!r}")
        if not all(_is_number(v) for v in value):
            raise ConfigError(f"{key}: expected a list of {n} numbers, got {_describe(value)}")
        if not all(math.isfinite(v) for v in value):
            raise ConfigError(f"{key}: every entry must be finite, got {value!r}")
        return [float(v) for v in value]
    raise TypeError(f"{key}: unsupported default type {type(default).__name__}")


def _check_table(value, default: dict, path: str) -> dict:
    if not isinstance(value, dict):
        raise ConfigError(f"{path}: expected a table, got {_describe(value)}")
    for key in value:
        if key not in default:
            raise ConfigError(_unknown_key_message(f"{path}.{key}"))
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
        raise ConfigError(f"{section}: expected a table, got {_describe(value)}")
    try:
        factory(copy.deepcopy(value))
    except (ValueError, TypeError) as exc:
        msg = " ".join(str(exc).split()) or type(exc).__name__
        if not msg.startswith(section + ".") and not msg.startswith(section + ":"):
            msg = f"{section}.{msg}" if re.match(r"^[A-Za-z0-9_.\[\]-]+:", msg) else f"{section}: {msg}"
        raise ConfigError(msg) from exc


_POSITIVE = (
    "vehicle.m_R", "vehicle.J_R", "winch.r_W", "winch.J_W", "environment.g", "truth.*",
    "observer.epsilon", "sim.duration", "sim.dt", "sim.control_rate", "sensors.*.rate",
    "limits.thrust_max", "limits.winch_torque_max", "metrics.observer_tolerance",
)
_NON_NEGATIVE = ("sensors.*.noise_std", "sensors.platform.*_noise_std", "sim.log_every", "sim.seed", "metrics.settle_time",
                 "observer.attitude_filter_gain")
_NEGATIVE_POLES = ("controller.poles_q", "controller.poles_fpsi", "controller.integral_pole", "observer.roots")
ENUMS = {
    "sim.mode": ("continuous", "sampled"),
    "sim.feedback": ("observer", "state"),
    "sim.on_slack": ("stop", "continue"),
    "controller.kind": ("decoupling", "baseline"),
    "controller.baseline_gains": ("high", "low"),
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
    if flat["sim.mode"] == "sampled":
        rate = flat["sim.control_rate"]
        steps = 1.0 / (dt * rate)
        if round(steps) < 1 or abs(steps - round(steps)) > 1e-9 * max(1.0, steps):
            raise ConfigError(
                f"sim.control_rate: {rate!r} Hz must divide 1/sim.dt = {1.0 / dt!r} Hz into an integer "
                f"number of steps (got {steps!r} steps per control period)"
            )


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
        raise ConfigError(f"configuration: expected a table, got {_describe(cfg)}")
    defaults = default_config()
    for section in cfg:
        if section not in defaults:
            raise ConfigError(_unknown_key_message(section))
    out = {}
    for section, dflt in defaults.items():
        if section not in cfg:
            raise ConfigError(f"{section}: missing section")
        factory = _delegate(section)[2] if section in DELEGATED else None
        if factory is not None:
            _check_delegated(section, cfg[section], factory)
            out[section] = _floats_like(copy.deepcopy(cfg[section]), dflt)
        else:
            out[section] = _check_table(cfg[section], dflt, section)
    _check_rules(out)
    return out
