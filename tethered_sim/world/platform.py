"""Moving-platform motion as smooth analytic functions of time, with exact derivatives.

Frames: world F_W with z up (gravity -g e_z); platform frame F_C at O_C (the winch),
x forward.  Attitude is R_C = Rz(yaw) Ry(pitch) Rx(roll) (Z-Y-X Euler, platform ->
world); omega_C is expressed in F_C, dR_C/dt = R_C [omega_C]_x.  Everything is
computed with time jets (:mod:`tethered_sim.jets`), so p_C up to its 4th derivative
and omega_C up to its 3rd are exact, as the controller needs (paper's X_C^4).

Kinds (``cfg["kind"]``) and their parameter tables ``cfg[kind]`` (units, meaning)
are listed in ``_SPEC`` / :data:`PLATFORM_DOCS` and the ``_motion_*`` docstrings; ``recorded``
replays a CSV motion log through a smoothing spline (:mod:`tethered_sim.world.recorded`), with the
same exact derivatives of that spline.  A user's object with ``sample(t)`` may replace the
configured platform (:class:`UserPlatform` checks what it returns).  Heading along the
velocity is singular at zero horizontal speed, hence ``road`` and ``line`` need
``speed > 0`` and ``expr`` with no ``yaw`` needs a path that never stops.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Callable, NamedTuple

import numpy as np

from ..errors import PlatformConfigError
from ..layout import layout
from . import jets as J
from .jets import Jet
from .memo import SampleMemo
from .recorded import clear_caches as clear_recorded
from .recorded import load_recorded

__all__ = ["PlatformSample", "PlatformJets", "Platform", "PlatformConfigError", "UserPlatform",
           "PLATFORM_DEFAULTS", "PLATFORM_DOCS", "PLATFORM_KINDS", "make_platform"]

ORDER = 4  # derivatives of p_C carried (omega_C gets ORDER - 1)
SAMPLE_BLOCK = 8192  # samples per block in Platform.sample (performance only)
TWO_PI = 2.0 * math.pi

# kind -> (table description, {key: (default, "unit, meaning")}); one source for
# PLATFORM_DEFAULTS and the one-line PLATFORM_DOCS the config module prints.
_SPEC = {
    "road": ("ground robot on a road: sinusoidal S-curves, rolling hills, small bumps; yaw and pitch along the velocity", {
        "speed": (1.0, "m/s, speed along the mean road direction (> 0); path speed up to speed/cos(turn_amplitude)"),
        "heading": (0.0, "rad, mean road direction in the world x-y plane"),
        "turn_amplitude": (0.5, "rad, peak heading deviation from the mean direction (< pi/2)"),
        "turn_period": (40.0, "s, period of the S-curves"),
        "slope_amplitude": (0.3, "m, height amplitude of the hills"),
        "slope_period": (30.0, "s, period of the hills"),
        "bump_amplitude": (0.02, "m, height amplitude of the bumps"),
        "bump_period": (3.0, "s, period of the bumps"),
        "roll_amplitude": (0.03, "rad, cross-slope roll amplitude"),
        "roll_period": (7.0, "s, period of the roll"),
    }),
    "line": ("straight flat line through the origin at constant speed", {
        "speed": (1.0, "m/s, speed (> 0)"),
        "heading": (0.0, "rad, direction of travel and yaw"),
    }),
    "ship": ("vessel under way in a swell: heave, roll and pitch sinusoids", {
        "speed": (0.5, "m/s, speed (>= 0)"),
        "heading": (0.0, "rad, course and yaw"),
        "heave_amplitude": (0.2, "m, heave amplitude"),
        "heave_period": (8.0, "s, heave period"),
        "roll_amplitude": (0.08, "rad, roll amplitude"),
        "roll_period": (10.0, "s, roll period"),
        "pitch_amplitude": (0.04, "rad, pitch amplitude"),
        "pitch_period": (6.0, "s, pitch period"),
    }),
    "hover": ("hovering aerial vehicle: horizontal loop around (0, 0, altitude), attitude wobble, yaw 0", {
        "altitude": (5.0, "m, height of the loop centre"),
        "radius": (0.5, "m, loop radius (>= 0)"),
        "period": (20.0, "s, loop period; roll/pitch wobble at 3x/4x its frequency"),
        "tilt_amplitude": (0.05, "rad, roll/pitch wobble amplitude"),
    }),
    "recorded": ("motion recorded in a CSV file (t, x, y, z, qw, qx, qy, qz [, vx, vy, vz] [, wx, wy, wz]), "
                 "smoothed and differentiated (tethered_sim.world.recorded)", {
        "file": ("", "CSV path, relative to the working directory (required when kind = 'recorded')"),
        "cutoff": (0.0, "Hz, smoothing cutoff (gain 1/2 there); 0 = a quarter of the median sample rate, <= 10 Hz"),
        "time_offset": (0.0, "s, subtracted from the file's t (simulation time = t - time_offset)"),
    }),
    "expr": ("expressions of t (sqrt sin cos tan exp log tanh atan2 arcsin arccos, pi); "
             "x, y, z required; optional roll, pitch (default 0), yaw (default: heading of the horizontal velocity)", {
        "x": ("t", "m, x(t) in the world frame"),
        "y": ("0", "m, y(t)"),
        "z": ("0", "m, z(t), up"),
    }),
}
PLATFORM_DEFAULTS: dict = {"kind": "road", **{k: {n: v for n, (v, _) in tab.items()} for k, (_, tab) in _SPEC.items()}}
PLATFORM_DOCS: dict = {
    "platform": "moving platform carrying the winch at O_C; world z up",
    "platform.kind": "road | line | ship | hover | recorded | expr, which sub-table below is used",
    **{f"platform.{k}": doc for k, (doc, _) in _SPEC.items()},
    **{f"platform.{k}.{n}": d for k, (_, tab) in _SPEC.items() for n, (_, d) in tab.items()},
}
PLATFORM_KINDS = ("road", "line", "ship", "hover", "recorded", "expr")
_EXPR_KEYS = ("x", "y", "z", "roll", "pitch", "yaw")
_EXPR_REQUIRED = ("x", "y", "z")


@dataclass(frozen=True)
class PlatformSample:
    """Platform state at N times (world frame unless noted)."""

    t: np.ndarray       # (N,) [s]
    p: np.ndarray       # (N,3) position of O_C [m]
    p_dot: np.ndarray   # (N,3) velocity [m/s]
    p_ddot: np.ndarray  # (N,3) acceleration [m/s^2]
    R: np.ndarray       # (N,3,3) R_C, platform -> world
    v: np.ndarray       # (N,4,3) v_C = R_C^T p_dot (platform frame) and its 1st..3rd time derivatives
    w: np.ndarray       # (N,4,3) omega_C (platform frame) [rad/s] and its 1st..3rd derivatives
    yaw: np.ndarray     # (N,3) Z-Y-X yaw of R_C [rad], 1st, 2nd derivative (continuous, unwrapped)


class PlatformJets(NamedTuple):
    """Underlying jets (exact derivatives up to ``order``) of a platform motion."""

    p: Jet      # (N,3) world position, order
    R: Jet      # (N,3,3) R_C, order
    omega: Jet  # (N,3) omega_C in F_C, order - 1
    roll: Jet   # Euler angles [rad], order
    pitch: Jet
    yaw: Jet


Motion = Callable[[Jet], tuple[Jet, Jet, Jet, Jet]]


class Platform:
    """A platform motion; ``sample(t)`` evaluates it (vectorized) at times t [s]."""

    def __init__(self, kind: str, params: dict, motion: Motion):
        self.kind = kind
        self.params = params
        self._motion = motion  # time jet of order K+1 -> (p, roll, pitch, yaw), orders >= K
        self._memo_key = None  # set by make_platform: (kind, params) determine the motion

    def memo_key(self):
        """What determines the motion (None: do not memoize its samples)."""
        return self._memo_key

    def generated(self, yaw_offset: float = 0.0) -> tuple[str, np.ndarray] | None:
        """(name, parameter vector) of the generated function of this motion (derivation/exo.py, the same
        motion in closed form: what runs use; it also writes the plan's psi = platform yaw + yaw_offset), or
        None (expr, and any other platform: sample() only)."""
        if type(self) is not Platform or self._memo_key is None or self.kind not in _GENERATED:
            return None
        name = f"platform_{self.kind}"
        return name, layout(name).pack(**_GENERATED[self.kind](self.params), yaw_offset=yaw_offset)

    def jets(self, t, order: int = ORDER) -> PlatformJets:
        """Position, rotation and angular-velocity jets at times t."""
        p, roll, pitch, yaw = self._motion(Jet.time(t, order + 1))
        p, roll, pitch, yaw = (x.truncate(order) for x in (p, roll, pitch, yaw))
        R, omega = _attitude(roll, pitch, yaw)
        return PlatformJets(p, R, omega, roll, pitch, yaw)

    def sample(self, t) -> PlatformSample:
        """Platform state and derivatives at times t, shape (N,) [s]."""
        t = np.array(t, dtype=float, ndmin=1)  # own copy: the sample is immutable
        hit = _SAMPLE_MEMO.get(self._memo_key, t)
        if hit is not None:          # the memo's arrays are read-only, so they can be shared
            return PlatformSample(t=t, **{k: getattr(hit, k) for k in _SAMPLE_ARRAYS})
        out = self._sample(t)
        for k in _SAMPLE_ARRAYS:
            getattr(out, k).flags.writeable = False
        _SAMPLE_MEMO.put(self._memo_key, t, out)
        return out

    def _sample(self, t: np.ndarray) -> PlatformSample:
        n = len(t)
        out = PlatformSample(t=t, p=np.empty((n, 3)), p_dot=np.empty((n, 3)), p_ddot=np.empty((n, 3)),
                             R=np.empty((n, 3, 3)), v=np.empty((n, 4, 3)), w=np.empty((n, 4, 3)),
                             yaw=np.empty((n, 3)))
        # Every quantity is per sample, so the jets are evaluated block by block: the same
        # numbers, with the working set of a block kept in cache.
        for lo in range(0, max(n, 1), SAMPLE_BLOCK):
            b = slice(lo, lo + SAMPLE_BLOCK)
            j = self.jets(t[b], ORDER)
            v = j.R.T @ j.p.diff()  # order 3: v_C = R_C^T p_dot and three derivatives
            pd = j.p.derivs
            out.p[b], out.p_dot[b], out.p_ddot[b] = pd[0], pd[1], pd[2]
            out.R[b] = j.R.value
            out.v[b] = np.moveaxis(v.derivs, 0, 1)
            out.w[b] = np.moveaxis(j.omega.derivs, 0, 1)
            out.yaw[b] = j.yaw.derivs[:3].T
        for name in ("p", "R", "v", "w", "yaw"):
            a = getattr(out, name)
            if not np.all(np.isfinite(a)):
                bad = t[~np.isfinite(a).reshape(len(t), -1).all(axis=1)][0]
                raise PlatformConfigError(
                    f"platform.{self.kind}", f"non-finite {name} at t = {bad:g} s "
                    "(expression undefined there, or heading of a stopped path)")
        return out

    def __repr__(self) -> str:
        return f"Platform(kind={self.kind!r}, params={self.params!r})"


_SAMPLE_ARRAYS = ("p", "p_dot", "p_ddot", "R", "v", "w", "yaw")
_SAMPLE_SHAPES = {"p": (3,), "p_dot": (3,), "p_ddot": (3,), "R": (3, 3), "v": (4, 3), "w": (4, 3), "yaw": (3,)}
_SAMPLE_MEMO = SampleMemo()


class UserPlatform:
    """A user's platform object (anything with ``sample(t) -> PlatformSample``, values at a time not
    depending on the other times asked for), its results checked: shapes, finite values, R_C a rotation."""

    def __init__(self, obj):
        if not callable(getattr(obj, "sample", None)):
            raise PlatformConfigError("platform", f"a platform object needs a method sample(t); "
                                                  f"{type(obj).__name__} has none")
        self.obj = obj
        self.kind = f"object {type(obj).__name__}"
        self._memo_key = None

    def sample(self, t) -> PlatformSample:
        t = np.array(t, dtype=float, ndmin=1)
        out = self.obj.sample(t)
        name, n = type(self.obj).__name__, len(t)
        arrays = {}
        for field, shape in _SAMPLE_SHAPES.items():
            a = getattr(out, field, None)
            if a is None:
                raise PlatformConfigError("platform", f"{name}.sample() returned {type(out).__name__} without {field!r}")
            a = np.asarray(a, dtype=float)
            if a.shape != (n, *shape):
                raise PlatformConfigError("platform", f"{name}.sample(): {field} has shape {a.shape}, "
                                                      f"expected {(n, *shape)}")
            bad = ~np.isfinite(a.reshape(n, -1)).all(axis=1)
            if bad.any():
                raise PlatformConfigError("platform", f"{name}.sample(): {field} is not finite at t = {t[bad][0]:g} s")
            arrays[field] = a
        err = np.abs(np.einsum("nji,njk->nik", arrays["R"], arrays["R"]) - np.eye(3)).max(axis=(1, 2))
        if np.any(err > 1e-9):
            k = int(np.argmax(err > 1e-9))
            raise PlatformConfigError("platform", f"{name}.sample(): R is not a rotation at t = {t[k]:g} s "
                                                  f"(|R^T R - I| = {err[k]:.2g})")
        return PlatformSample(t=t, **arrays)

    def __repr__(self) -> str:
        return f"UserPlatform({self.obj!r})"


def clear_caches() -> None:
    """Forget the cached platform samples (the next sample recomputes its jets) and fitted records."""
    _SAMPLE_MEMO.clear()
    clear_recorded()


def _memo_key(kind: str, params: Mapping):
    return (kind, tuple(sorted((k, repr(v)) for k, v in params.items())))   # repr: -0.0 != 0.0


# ---- kinematics -----------------------------------------------------------------------

def _attitude(roll: Jet, pitch: Jet, yaw: Jet) -> tuple[Jet, Jet]:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (order K, product expanded) and the body angular
    velocity from the Z-Y-X Euler rates (order K-1)."""
    (sr, cr), (sp, cp), (sy, cy) = J.sincos(roll), J.sincos(pitch), J.sincos(yaw)
    spsr, spcr = sp * sr, sp * cr
    R = J.matrix([
        [cy * cp, cy * spsr - sy * cr, cy * spcr + sy * sr],
        [sy * cp, sy * spsr + cy * cr, sy * spcr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])
    k = roll.order - 1
    sr, cr, sp, cp = (x.truncate(k) for x in (sr, cr, sp, cp))
    dr, dp, dy = roll.diff(), pitch.diff(), yaw.diff()
    omega = J.stack([dr - sp * dy, cr * dp + sr * cp * dy, -sr * dp + cr * cp * dy])
    return R, omega


def _slope_pitch(vel: Jet) -> Jet:
    """Pitch making R e_x point along the velocity: nose up (negative pitch) when climbing."""
    vh = J.sqrt(vel[0] * vel[0] + vel[1] * vel[1])
    return -J.atan2(vel[2], vh)


def _sine(tj: Jet, amplitude: float, period: float, phase: float = 0.0) -> Jet:
    return amplitude * J.sin(tj * (TWO_PI / period) + phase)


# ---- motions (each maps a time jet of order K+1 to p, roll, pitch, yaw of order >= K) ------

def _motion_road(c: dict) -> Motion:
    """Sinusoidal road: along-road x_r = speed t, lateral y_r = A sin(2 pi t / turn_period)
    with A chosen so the heading deviation peaks at turn_amplitude; height = hills + bumps;
    yaw along the horizontal velocity, pitch from the slope along it, small roll sinusoid."""
    speed, w_turn = c["speed"], TWO_PI / c["turn_period"]
    lateral = speed * math.tan(c["turn_amplitude"]) / w_turn  # [m]
    ch, sh = math.cos(c["heading"]), math.sin(c["heading"])

    def motion(tj: Jet):
        xr = speed * tj
        yr = lateral * J.sin(w_turn * tj)
        z = _sine(tj, c["slope_amplitude"], c["slope_period"]) + _sine(tj, c["bump_amplitude"], c["bump_period"])
        p = J.stack([ch * xr - sh * yr, sh * xr + ch * yr, z])
        yaw = c["heading"] + J.arctan(yr.diff() / speed)  # along-road velocity is speed > 0
        return p, _sine(tj, c["roll_amplitude"], c["roll_period"]), _slope_pitch(p.diff()), yaw

    return motion


def _motion_line(c: dict) -> Motion:
    """Straight flat line through the origin at constant speed, yaw = heading."""
    d = np.array([math.cos(c["heading"]), math.sin(c["heading"]), 0.0])

    def motion(tj: Jet):
        zero = 0.0 * tj
        return J.stack([tj * (c["speed"] * d[0]), tj * (c["speed"] * d[1]), zero]), zero, zero, zero + c["heading"]

    return motion


def _motion_ship(c: dict) -> Motion:
    """Constant course and speed plus heave, roll and pitch sinusoids; yaw = heading."""
    ch, sh = math.cos(c["heading"]), math.sin(c["heading"])

    def motion(tj: Jet):
        s = c["speed"] * tj
        p = J.stack([ch * s, sh * s, _sine(tj, c["heave_amplitude"], c["heave_period"])])
        roll = _sine(tj, c["roll_amplitude"], c["roll_period"])
        pitch = _sine(tj, c["pitch_amplitude"], c["pitch_period"])
        return p, roll, pitch, 0.0 * tj + c["heading"]

    return motion


def _motion_hover(c: dict) -> Motion:
    """Horizontal circle of ``radius`` around (0, 0, altitude); roll/pitch wobble, yaw 0."""
    w = TWO_PI / c["period"]
    a, r = c["tilt_amplitude"], c["radius"]

    def motion(tj: Jet):
        th = w * tj
        s, co = J.sincos(th)
        p = J.stack([r * co, r * s, 0.0 * tj + c["altitude"]])
        return p, a * J.sin(3.0 * th), a * J.sin(4.0 * th + 0.5 * math.pi), 0.0 * tj

    return motion


def _motion_expr(c: dict) -> Motion:
    """User expressions; default yaw = unwrapped heading of the horizontal velocity."""
    f = {k: J.parse_expr(c[k]) for k in c}
    unwrap = None if "yaw" in f else _HeadingUnwrapper(
        lambda t: _heading(J.stack([f["x"](Jet.time(t, 1)), f["y"](Jet.time(t, 1))]).diff()).value)

    def motion(tj: Jet):
        p = J.stack([f["x"](tj), f["y"](tj), f["z"](tj)])
        zero = 0.0 * tj
        roll = f["roll"](tj) if "roll" in f else zero
        pitch = f["pitch"](tj) if "pitch" in f else zero
        if unwrap is None:
            yaw = f["yaw"](tj)
        else:
            yaw = _heading(p.diff())
            yaw = yaw + unwrap.offset(tj.value, yaw.value)
        return p, roll, pitch, yaw

    return motion


def _heading(vel: Jet) -> Jet:
    """Wrapped heading atan2(vy, vx) in (-pi, pi] of a velocity jet."""
    return J.atan2(vel[1], vel[0])


class _HeadingUnwrapper:
    """Chunk-independent unwrapping of a wrapped heading h(t).

    The unwrapped heading is tracked on a fixed grid t = i * STEP anchored at t = 0
    (cached, grown on demand); a sample takes the 2*pi branch nearest to its grid
    point, so the result does not depend on how the caller chunks the times.
    """

    STEP = 0.02  # [s]; valid while the heading turns by < pi/2 per step (~78 rad/s)

    def __init__(self, wrapped: Callable[[np.ndarray], np.ndarray]):
        self._wrapped = wrapped
        self._lo = 0                                   # grid index of _ref[0]
        self._ref = self._checked(wrapped(np.zeros(1)))

    def _checked(self, h: np.ndarray) -> np.ndarray:
        if not np.all(np.isfinite(h)):
            raise PlatformConfigError("platform.expr.yaw", "heading undefined; give yaw explicitly")
        return h

    def _grow(self, ids: np.ndarray, seed: float) -> np.ndarray:
        h = self._checked(self._wrapped(ids * self.STEP))
        u = np.unwrap(np.concatenate([[seed], h]))
        if np.any(np.abs(np.diff(u)) > 0.5 * math.pi):
            raise PlatformConfigError(
                "platform.expr.yaw", "heading of the horizontal velocity turns too fast to "
                "track (path nearly stops?); give yaw explicitly")
        return u[1:]

    def offset(self, t: np.ndarray, wrapped: np.ndarray) -> np.ndarray:
        """Multiple of 2*pi to add to ``wrapped`` (heading at times t) to unwrap it."""
        i = np.rint(t / self.STEP).astype(np.int64)
        hi = self._lo + len(self._ref) - 1
        if i.max() > hi:
            self._ref = np.concatenate([self._ref, self._grow(np.arange(hi + 1, i.max() + 1), self._ref[-1])])
        if i.min() < self._lo:
            left = self._grow(np.arange(self._lo - 1, i.min() - 1, -1), self._ref[0])[::-1]
            self._ref = np.concatenate([left, self._ref])
            self._lo = int(i.min())
        ref = self._ref[i - self._lo]
        return TWO_PI * np.rint((ref - wrapped) / TWO_PI)


def _generated_road(c: dict) -> dict:
    w_turn = TWO_PI / c["turn_period"]
    return {"speed": c["speed"], "inv_speed": 1.0 / c["speed"], "heading": c["heading"],
            "cos_heading": math.cos(c["heading"]), "sin_heading": math.sin(c["heading"]),
            "lateral": c["speed"] * math.tan(c["turn_amplitude"]) / w_turn, "w_turn": w_turn,
            "slope_amplitude": c["slope_amplitude"], "w_slope": TWO_PI / c["slope_period"],
            "bump_amplitude": c["bump_amplitude"], "w_bump": TWO_PI / c["bump_period"],
            "roll_amplitude": c["roll_amplitude"], "w_roll": TWO_PI / c["roll_period"]}


def _generated_line(c: dict) -> dict:
    ch, sh = math.cos(c["heading"]), math.sin(c["heading"])
    return {"v_x": c["speed"] * ch, "v_y": c["speed"] * sh, "heading": c["heading"], "cos_heading": ch,
            "sin_heading": sh}


def _generated_ship(c: dict) -> dict:
    return {"speed": c["speed"], "heading": c["heading"], "cos_heading": math.cos(c["heading"]),
            "sin_heading": math.sin(c["heading"]),
            **{f"{k}_amplitude": c[f"{k}_amplitude"] for k in ("heave", "roll", "pitch")},
            **{f"w_{k}": TWO_PI / c[f"{k}_period"] for k in ("heave", "roll", "pitch")}}


def _generated_hover(c: dict) -> dict:
    return {"w": TWO_PI / c["period"], "radius": c["radius"], "altitude": c["altitude"],
            "tilt_amplitude": c["tilt_amplitude"]}


# kind -> the parameters (layout platform_<kind>) of its generated function, from the kind's table
_GENERATED = {"road": _generated_road, "line": _generated_line, "ship": _generated_ship, "hover": _generated_hover}

_MOTIONS = {"road": _motion_road, "line": _motion_line, "ship": _motion_ship,
            "hover": _motion_hover, "expr": _motion_expr, "recorded": load_recorded}


# ---- configuration ----------------------------------------------------------------------

def _number(key: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise PlatformConfigError(key, f"must be a number, got {type(v).__name__} {v!r}")
    if not math.isfinite(v):
        raise PlatformConfigError(key, f"must be finite, got {v!r}")
    return float(v)


_POS = (lambda x: x > 0, "must be > 0")
_NONNEG = (lambda x: x >= 0, "must be >= 0")
_ANGLE_AMP = (lambda x: 0 <= x < 0.5 * math.pi, "must be in [0, pi/2)")
_ANY = (lambda x: True, "")
_RULES = {
    "road": {"speed": _POS, "heading": _ANY, "turn_amplitude": _ANGLE_AMP, "turn_period": _POS,
             "slope_amplitude": _NONNEG, "slope_period": _POS, "bump_amplitude": _NONNEG,
             "bump_period": _POS, "roll_amplitude": _ANGLE_AMP, "roll_period": _POS},
    "line": {"speed": _POS, "heading": _ANY},
    "ship": {"speed": _NONNEG, "heading": _ANY, "heave_amplitude": _NONNEG, "heave_period": _POS,
             "roll_amplitude": _ANGLE_AMP, "roll_period": _POS, "pitch_amplitude": _ANGLE_AMP,
             "pitch_period": _POS},
    "hover": {"altitude": _ANY, "radius": _NONNEG, "period": _POS, "tilt_amplitude": _ANGLE_AMP},
}


def _table(cfg: Mapping, name: str) -> Mapping:
    tab = cfg.get(name, {})
    if not isinstance(tab, Mapping):
        raise PlatformConfigError(f"platform.{name}", f"must be a table, got {type(tab).__name__}")
    return tab


def _numeric_params(kind: str, tab: Mapping) -> dict:
    rules = _RULES[kind]
    out = dict(PLATFORM_DEFAULTS[kind])
    for k, v in tab.items():
        key = f"platform.{kind}.{k}"
        if k not in rules:
            raise PlatformConfigError(key, f"unknown key (allowed: {', '.join(rules)})")
        out[k] = _number(key, v)
    for k, (ok, msg) in rules.items():
        if not ok(out[k]):
            raise PlatformConfigError(f"platform.{kind}.{k}", f"{msg} (got {out[k]!r})")
    return out


def _expr_params(tab: Mapping, required: bool) -> dict:
    out = {}
    for k, v in tab.items():
        key = f"platform.expr.{k}"
        if k not in _EXPR_KEYS:
            raise PlatformConfigError(key, f"unknown key (allowed: {', '.join(_EXPR_KEYS)})")
        if isinstance(v, bool) or not isinstance(v, (str, int, float)):
            raise PlatformConfigError(key, f"must be an expression string, got {type(v).__name__}")
        try:
            J.parse_expr(str(v))
        except ValueError as e:
            raise PlatformConfigError(key, str(e)) from None
        out[k] = str(v)
    missing = [k for k in _EXPR_REQUIRED if k not in out]
    if required and missing:
        raise PlatformConfigError(f"platform.expr.{missing[0]}", "required when kind = 'expr'")
    return out


def _recorded_params(tab: Mapping, required: bool) -> dict:
    out = dict(PLATFORM_DEFAULTS["recorded"])
    for k, v in tab.items():
        key = f"platform.recorded.{k}"
        if k not in out:
            raise PlatformConfigError(key, f"unknown key (allowed: {', '.join(out)})")
        out[k] = v if k == "file" else _number(key, v)
    if not isinstance(out["file"], str):
        raise PlatformConfigError("platform.recorded.file", f"must be a path (a string), got {out['file']!r}")
    if required and not out["file"]:
        raise PlatformConfigError("platform.recorded.file", "required when kind = 'recorded'")
    if not out["cutoff"] >= 0:
        raise PlatformConfigError("platform.recorded.cutoff", f"must be >= 0 (got {out['cutoff']!r})")
    return out


def make_platform(cfg: Mapping | None = None) -> Platform:
    """Build the platform from the [platform] table (missing numeric keys take defaults).

    Every sub-table present is validated, not only the selected one, so typos surface early.
    """
    cfg = {} if cfg is None else cfg
    if not isinstance(cfg, Mapping):
        raise PlatformConfigError("platform", f"must be a table, got {type(cfg).__name__}")
    for k in cfg:
        if k != "kind" and k not in PLATFORM_KINDS:
            raise PlatformConfigError(f"platform.{k}", f"unknown key (allowed: kind, {', '.join(PLATFORM_KINDS)})")
    kind = cfg.get("kind", PLATFORM_DEFAULTS["kind"])
    if not isinstance(kind, str) or kind not in PLATFORM_KINDS:
        raise PlatformConfigError("platform.kind", f"unknown kind {kind!r} (allowed: {', '.join(PLATFORM_KINDS)})")
    params = {}
    for name in PLATFORM_KINDS:
        if name in cfg or name == kind:
            tab = _table(cfg, name)
            if name == "expr":
                params[name] = _expr_params(tab, name == kind)
            elif name == "recorded":
                params[name] = _recorded_params(tab, name == kind)
            else:
                params[name] = _numeric_params(name, tab)
    motion = _MOTIONS[kind](params[kind])
    platform = Platform(kind, params[kind], motion)
    # what determines the motion: the parameters, or for a record its content
    platform._memo_key = motion.key if kind == "recorded" else _memo_key(kind, params[kind])
    return platform
