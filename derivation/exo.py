"""Exogenous inputs in closed form: the built-in platform motions and the paper's task, with exact time
derivatives, as generated functions of t (evaluated for a block of samples in one call).

The runtime samples them at every step and mid-step of a run (tethered_sim/sim/inputs.py). The same
motions are written with numpy time jets in tethered_sim/world/platform.py and trajectory.py (Taylor
mode AD); those stay the reference the generated functions are tested against (tests/test_exo.py).

Each motion is a straight-line SymPy program in t and the motion's parameters (derivation/program.py),
and its time derivatives are exact: `TimeDerivatives` differentiates the program symbol by symbol
(forward mode, as Program.differentiate does for the model), with every division, square root and
inverse tangent its own assignment whose derivative is written with that assignment (d(1/u) = -(1/u)^2 u',
d sqrt(u) = u' / (2 sqrt(u)), d atan(u) = u' / (1 + u^2), ...), so higher derivatives add products, not
divisions.

Platform (``platform_<kind>``, kinds road, line, ship, hover): inputs t and the kind's parameters (layout
platform_<kind>, derived constants such as 2 pi / period computed once by the runtime); outputs the exo
blocks of one instant: w_1 exact (R_C, v_C = R_C^T p_C_dot and three derivatives, omega_C and three
derivatives, layout platform), p_C, p_C_dot, p_C_ddot, the true R_C and omega_C, and the plan's psi:
the platform yaw plus the plan's yaw offset (the last parameter of every platform), with two derivatives.
``platform_<kind>_position``: p_C, p_C_dot, p_C_ddot only (what a sampled step reads at mid-steps).
Plan (``plan_task``): inputs t and layout plan_task; outputs (l, phi, delta) with derivatives 0..4 and
f_L with derivatives 0..2 (exo block yd).

Conventions as in platform.py: R_C = Rz(yaw) Ry(pitch) Rx(roll), omega_C in F_C from the Z-Y-X Euler
rates, road and line yaw along the horizontal velocity, road pitch from the slope along it.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import sympy as sp

from .codegen import CSE, SXTranslator
from .layout import EXO, PLAN_TASK, PLATFORM_HOVER, PLATFORM_LINE, PLATFORM_ROAD, PLATFORM_SHIP, YD
from .program import Program

T = sp.Symbol("t", real=True)
KINDS = ("road", "line", "ship", "hover")
PARAM_LAYOUTS = {"road": PLATFORM_ROAD, "line": PLATFORM_LINE, "ship": PLATFORM_SHIP, "hover": PLATFORM_HOVER}
# the degree-9 smoothstep of the plan's blends: s(x) = 126 x^5 - 420 x^6 + 540 x^7 - 315 x^8 + 70 x^9
SMOOTHSTEP = (0, 0, 0, 0, 0, 126, -420, 540, -315, 70)
PLAN_ORDER = 4          # derivatives of (l, phi, delta); f_L gets 2

# exo columns of each output block: exo blocks by name, the plan's blocks as yd_<block>
_YD0 = EXO["yd"].start


def exo_columns(block: str) -> range:
    """The exo columns an output block of these functions fills."""
    if block.startswith("yd_"):
        s = YD[block[3:]]
        return range(_YD0 + s.start, _YD0 + s.stop)
    s = EXO[block]
    return range(s.start, s.stop)


class TimeDerivatives:
    """Exact time derivatives of the symbols of a Program, created on demand (D(x), D(D(x)), ...).

    `leaf_derivs` gives the derivatives of the leaves (t: 1; a leaf missing from it is constant).
    Non-polynomial operations are made assignments by the helpers below, and their derivatives are
    written with them (no new division, root or arctangent per derivative order).
    """

    def __init__(self, program: Program, leaf_derivs: dict):
        self.P = program
        self.d = {k: sp.sympify(v) for k, v in leaf_derivs.items()}
        self.defs = dict(program.assignments)

    def let(self, name: str, expr):
        sym = self.P.let(name, expr)
        if sym != sp.sympify(expr):
            self.defs[sym] = sp.sympify(expr)
        return sym

    def rec(self, name: str, expr):
        return self.let(name, 1 / sp.sympify(expr))

    def sqrt(self, name: str, expr):
        return self.let(name, sp.sqrt(expr))

    def atan(self, name: str, expr):
        return self.let(name, sp.atan(expr))

    def atan2(self, name: str, y, x):
        return self.let(name, sp.atan2(y, x))

    def _rule(self, sym, e):
        """d/dt of the assignment sym := e."""
        if e.is_Pow and e.exp == -1:
            return -sym * sym * self(e.base)
        if e.is_Pow and e.exp == sp.Rational(1, 2):
            return self(e.base) / 2 * self.rec(sym.name + "_inv", sym)
        if isinstance(e, sp.atan):
            u = e.args[0]
            return self(u) * self.rec(sym.name + "_r", 1 + u * u)
        if isinstance(e, sp.atan2):
            y, x = e.args
            return (x * self(y) - y * self(x)) * self.rec(sym.name + "_r", x * x + y * y)
        return self._chain(e)

    def _chain(self, e):
        total = sp.Integer(0)
        for s in sorted(e.free_symbols, key=lambda s: s.name):
            ds = self(s)
            if ds != 0:
                total += sp.diff(e, s) * ds
        return total

    def __call__(self, e):
        """d/dt of a program symbol, leaf or polynomial expression of them."""
        e = sp.sympify(e)
        if e.is_Number:
            return sp.Integer(0)
        if not e.is_Symbol:
            if e.is_Pow and not (e.exp.is_Integer and e.exp > 0) or isinstance(e, (sp.atan, sp.atan2)):
                raise ValueError(f"make {e} an assignment first (TimeDerivatives.rec / sqrt / atan / atan2)")
            return self._chain(e)
        if e in self.d:
            return self.d[e]
        if e not in self.defs:
            return sp.Integer(0)                       # a parameter
        de = sp.sympify(self._rule(e, self.defs[e]))
        self.d[e] = de if de.is_Number else self.let(e.name + "_d", de)
        return self.d[e]

    def series(self, e, order: int) -> list:
        """[e, e', ..., e^(order)]."""
        out = [sp.sympify(e)]
        for _ in range(order):
            out.append(self(out[-1]))
        return out


class _Translator(SXTranslator):
    """SX of the program with each reciprocal 1/u kept a value of its own: CasADi rewrites x * (1/u) into x / u,
    one division per product; (2 / u) * 0.5 (the same double) stays one division, and its products
    multiplications."""

    def _convert(self, e) -> ca.SX:
        if e.is_Pow and e.exp == -1:
            return (2.0 / self(e.base)) * 0.5
        return super()._convert(e)


@dataclass
class ExoProgram:
    """A motion as a program: its parameter symbols (in layout order), extra leaves computed in SX, and
    the output blocks."""

    name: str
    program: Program
    params: list                 # SymPy symbols, in the order of the parameter layout
    layout: object               # the parameter layout (derivation/layout.py)
    sx_leaves: dict              # SymPy symbol -> f(t SX, params SX) -> SX, for leaves computed in CasADi
    outputs: list                # [(block, [expressions])]

    def function(self) -> ca.Function:
        t = ca.SX.sym("t")
        par = ca.SX.sym(self.layout.name, self.layout.size)
        leaves = {T: t, **{s: par[i] for i, s in enumerate(self.params)}}
        for sym, make in self.sx_leaves.items():
            leaves[sym] = make(t, par)
        tr = _Translator(self.program, leaves)
        outs = [ca.vertcat(*[tr(e) for e in exprs]) for _, exprs in self.outputs]
        return ca.Function(self.name, [t, par], outs, ["t", self.layout.name], [b for b, _ in self.outputs], CSE)


def _params(layout) -> list:
    """One symbol per block of a layout of scalars, named as the block."""
    if any(n != 1 for _, n in layout.blocks):
        raise ValueError(f"layout {layout.name}: parameter blocks are scalars")
    return [sp.Symbol(b, real=True) for b, _ in layout.blocks]


def _motion(kind: str, D: TimeDerivatives, p: dict):
    """(position [3], roll, pitch, yaw, trig) of a platform kind, with its parameters p (symbols by name);
    trig: {angle: (sin, cos)} known algebraically (no sine or cosine call for them)."""
    t = T
    if kind == "road":
        xr = p["speed"] * t
        yr = D.let("yr", p["lateral"] * sp.sin(p["w_turn"] * t))
        z = D.let("z", p["slope_amplitude"] * sp.sin(t * p["w_slope"]) + p["bump_amplitude"] * sp.sin(t * p["w_bump"]))
        pos = [D.let("px", p["cos_heading"] * xr - p["sin_heading"] * yr),
               D.let("py", p["sin_heading"] * xr + p["cos_heading"] * yr), z]
        u = D.let("u", D(yr) * p["inv_speed"])                        # tan of the deviation (along-road speed > 0)
        yaw = D.let("yaw", p["heading"] + D.atan("yaw_dev", u))
        roll = D.let("roll", p["roll_amplitude"] * sp.sin(t * p["w_roll"]))
        v = [D(c) for c in pos]
        vh = D.sqrt("vh", v[0] * v[0] + v[1] * v[1])
        pitch = D.let("pitch", -D.atan2("climb", v[2], vh))             # nose up when climbing
        # sin and cos of the heading plus atan(u), and of -atan2(v_z, vh), without evaluating the angles
        ru = D.rec("ru", D.sqrt("nu", 1 + u * u))
        rv = D.rec("rv", D.sqrt("nv", vh * vh + v[2] * v[2]))
        trig = {yaw: (D.let("sy", (p["sin_heading"] + p["cos_heading"] * u) * ru),
                      D.let("cy", (p["cos_heading"] - p["sin_heading"] * u) * ru)),
                pitch: (D.let("sp", -v[2] * rv), D.let("cp", vh * rv))}
        return pos, roll, pitch, yaw, trig
    if kind == "line":
        return [t * p["v_x"], t * p["v_y"], sp.Integer(0)], sp.Integer(0), sp.Integer(0), p["heading"], {}
    if kind == "ship":
        s = p["speed"] * t
        pos = [p["cos_heading"] * s, p["sin_heading"] * s,
               D.let("heave", p["heave_amplitude"] * sp.sin(t * p["w_heave"]))]
        roll = D.let("roll", p["roll_amplitude"] * sp.sin(t * p["w_roll"]))
        pitch = D.let("pitch", p["pitch_amplitude"] * sp.sin(t * p["w_pitch"]))
        return pos, roll, pitch, p["heading"], {}
    if kind == "hover":
        th = D.let("th", p["w"] * t)
        pos = [D.let("px", p["radius"] * sp.cos(th)), D.let("py", p["radius"] * sp.sin(th)), p["altitude"]]
        roll = D.let("roll", p["tilt_amplitude"] * sp.sin(3 * th))
        pitch = D.let("pitch", p["tilt_amplitude"] * sp.sin(4 * th + sp.pi / 2))
        return pos, roll, pitch, sp.Integer(0), {}
    raise ValueError(f"no closed-form motion for platform kind {kind!r}")


def platform_program(kind: str, position_only: bool = False) -> ExoProgram:
    """The exo blocks of the platform motion `kind` at time t (or p_C and two derivatives only)."""
    P = Program()
    D = TimeDerivatives(P, {T: 1})
    layout = PARAM_LAYOUTS[kind]
    params = _params(layout)
    p = {s.name: s for s in params}
    pos, roll, pitch, yaw, trig = _motion(kind, D, p)
    if yaw == p.get("heading"):                     # constant yaw: its cos and sin are parameters
        trig[yaw] = (p["sin_heading"], p["cos_heading"])
    ps = [D.series(c, 2) for c in pos]
    world = [("p_C", [ps[i][0] for i in range(3)]), ("p_C_dot", [ps[i][1] for i in range(3)]),
             ("p_C_ddot", [ps[i][2] for i in range(3)])]
    name = f"platform_{kind}" + ("_position" if position_only else "")
    if position_only:
        return ExoProgram(name, P, params, layout, {}, world)
    (sr, cr), (sp_, cp), (sy, cy) = (trig[a] if a in trig else (D.let("s" + n, sp.sin(a)), D.let("c" + n, sp.cos(a)))
                                     for n, a in (("r", roll), ("p", pitch), ("y", yaw)))
    spsr, spcr = D.let("spsr", sp_ * sr), D.let("spcr", sp_ * cr)
    R = sp.Matrix([[cy * cp, cy * spsr - sy * cr, cy * spcr + sy * sr],
                   [sy * cp, sy * spsr + cy * cr, sy * spcr - cy * sr],
                   [-sp_, cp * sr, cp * cr]])
    R = sp.Matrix(3, 3, lambda i, j: D.let(f"R{i}{j}", R[i, j]))
    dr, dp, dy = D(roll), D(pitch), D(yaw)
    w = [D.let(f"w{i}", e) for i, e in enumerate([dr - sp_ * dy, cr * dp + sr * cp * dy, -sr * dp + cr * cp * dy])]
    v = [D.let(f"v{i}", e) for i, e in enumerate(R.T * sp.Matrix([ps[i][1] for i in range(3)]))]
    vs, ws = [D.series(c, 3) for c in v], [D.series(c, 3) for c in w]
    platform = list(R) + [vs[i][k] for k in range(4) for i in range(3)] + [ws[i][k] for k in range(4) for i in range(3)]
    outputs = [("platform", platform), *world, ("R_C", list(R)), ("w_C", [ws[i][0] for i in range(3)]),
               ("yd_psi", [p["yaw_offset"] + yaw] + D.series(yaw, 2)[1:])]
    return ExoProgram(name, P, params, layout, {}, outputs)


def _polyder(coeffs: tuple, k: int) -> list:
    c = list(coeffs)
    for _ in range(k):
        c = [i * c[i] for i in range(1, len(c))]
    return c


def _horner(coeffs: list, x):
    out = sp.Integer(0)
    for c in reversed(coeffs):
        out = out * x + c
    return out


def plan_program() -> ExoProgram:
    """The paper's task (tethered_sim/world/trajectory.py): (l, phi, delta) with four derivatives, f_L with two."""
    P = Program()
    params = _params(PLAN_TASK)
    p = {s.name: s for s in params}
    leaf_derivs, sx_leaves = {T: 1}, {}
    blends = {}
    for name in ("climb", "spread", "shrink", "descend", "up", "down"):
        # s(x), x = (t - start) / duration clipped to [0, 1]: s^(k)(t) = s^(k)(x) inside / duration^k
        x = sp.Symbol(f"x_{name}", real=True)
        inside = sp.Symbol(f"in_{name}", real=True)
        i0, i1 = PLAN_TASK[name + "_start"].start, PLAN_TASK[name + "_duration"].start
        inv = p[name + "_inv_duration"]
        sx_leaves[x] = lambda t, par, i0=i0, i1=i1: ca.fmin(ca.fmax((t - par[i0]) / par[i1], 0), 1)
        sx_leaves[inside] = lambda t, par, i0=i0, i1=i1: ca.logic_and((t - par[i0]) / par[i1] >= 0,
                                                                        (t - par[i0]) / par[i1] <= 1)
        s = [P.let(f"s_{name}_{k}", _horner(_polyder(SMOOTHSTEP, k), x)) for k in range(PLAN_ORDER + 1)]
        for k in range(PLAN_ORDER):
            leaf_derivs[s[k]] = s[k + 1] * inside * inv
        blends[name] = s[0]
    D = TimeDerivatives(P, leaf_derivs)
    rho = D.let("rho", p["radius"] * (blends["spread"] - blends["shrink"]))
    z = D.let("z", p["l_min"] + p["height"] * (blends["climb"] - blends["descend"]))
    th = D.let("th", (T - p["t_circ"]) * p["w_circ"])
    r = [D.let("rx", rho * sp.cos(th)), D.let("ry", rho * sp.sin(th)), z]
    rxz = D.let("rxz", r[0] * r[0] + r[2] * r[2])
    l = D.sqrt("l", rxz + r[1] * r[1])
    phi = D.atan2("phi", r[2], r[0])
    delta = D.atan2("delta", -r[1], D.sqrt("rxz_norm", rxz))
    f_L = D.let("f_L", p["f_L_low"] + p["f_L_rise"] * (blends["up"] - blends["down"]))
    outputs = [("yd_l", D.series(l, PLAN_ORDER)), ("yd_phi", D.series(phi, PLAN_ORDER)),
               ("yd_delta", D.series(delta, PLAN_ORDER)), ("yd_f_L", D.series(f_L, 2))]
    return ExoProgram("plan_task", P, params, PLAN_TASK, sx_leaves, outputs)


def programs() -> list[ExoProgram]:
    """Every generated exogenous-input function."""
    out = [platform_program(kind) for kind in KINDS]
    out += [platform_program(kind, position_only=True) for kind in KINDS]
    return out + [plan_program()]


def build() -> list[ca.Function]:
    return [prog.function() for prog in programs()]


def kernel_columns(f: ca.Function) -> list[list[int]]:
    """For each output of an exo function, the exo columns its entries go to."""
    out = []
    for i in range(f.n_out()):
        cols = list(exo_columns(f.name_out(i)))
        if len(cols) != f.nnz_out(i):
            raise ValueError(f"{f.name()}: output {f.name_out(i)} has {f.nnz_out(i)} values for {len(cols)} columns")
        out.append(cols)
    return out

