"""`make generate`: derive everything with SymPy and write generated/*.c and manifest.json.

Usage: python -m derivation.generate [OUT_DIR]   (default: generated/)
The vector layouts (derivation/layout.py) are recorded in manifest.json, with the layout of every
input and output of the step functions; the runtime (tethered_sim/layout.py) builds its slices from
there.
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from dataclasses import dataclass

import casadi as ca

from . import baseline, batch, decoupling, exo, extensions, flatness, layout, observer, step, step_ext, tether, truth
from .codegen import CSE, arithmetic_ops, source_stamp, sx_function, write_c

ROOT = Path(__file__).resolve().parent.parent


@dataclass
class Spec:
    """One generated function straight from a SymPy program: leaf inputs and output expressions."""

    module: str
    name: str
    program: object
    inputs: list       # [(name, [leaf symbols])]
    outputs: list      # [(name, [expressions])]

    def function(self) -> ca.Function:
        return sx_function(self.name, self.program, self.inputs, self.outputs)


def specs() -> dict[str, Spec]:
    """The SymPy-level functions (tests evaluate these against the compiled C)."""
    C = decoupling.derive()
    lv, o = C.leaves, C.outer
    base = [("x_bar", lv["x_bar"]), ("platform", lv["platform"]), ("params", lv["params"])]
    yd = list(o["yd_q"]) + list(o["yd_fp"])
    gains = list(o["K_q"]) + list(o["K_fp"]) + list(o["K_I"])
    M = observer.derive_model()
    F = flatness.derive()
    A = observer.derive_attitude()
    a = A.inputs
    T = truth.derive()
    t = T.inputs
    Ta = truth.derive(extended=True)
    ta = Ta.inputs
    Rl = truth.derive_relative()
    r = Rl.inputs
    out = [
        Spec("decoupling", "decoupling", C.P, base,
             [("b_bar", list(C.b_bar)), ("E_bar", list(C.E_bar)), ("y", C.y_derivs[0]),
              ("y_dot", C.y_derivs[1]), ("q_ddd", C.y_derivs[3])]),
        Spec("decoupling", "control_parts", C.P,
             [base[0], base[1], ("yd", yd), ("s_int", list(o["s_int"])), ("gains", gains), base[2]],
             [("b_bar", list(C.b_bar)), ("E_bar", list(C.E_bar)), ("v", list(o["v"])),
              ("xi", list(o["xi"]))]),
        Spec("model", "model", M.P, base, [("Y", list(M.Y))]),
        Spec("flatness", "flatness", F.P,
             [("yd", list(F.yd_q) + list(F.yd_fp)), base[1], base[2]],
             [("x_bar", F.x_bar), ("u", F.u), ("u_bar", F.u_bar)]),
        Spec("observer", "attitude", A.P,
             [("R_C", a["R_C"]), ("w_34", [a["w_3"], a["w_4"]]), ("w_5", a["w_5"]), ("w_7", a["w_7"]),
              ("f_R", [a["f_R"]]), ("m_R", [a["m_R"]]), ("h_W", a["h_W"])],
             [("R_R", list(A.R_R)), ("w_8", [A.w_8]), ("s1_x_h", [A.s1_cross_h])]),
        Spec("truth", "truth", T.P,
             [("x", t["x"]), ("u", t["u"]), ("platform_w", t["platform"]), ("params_t", t["params"])],
             [("x_dot", T.x_dot), ("f_L", [T.f_L]), ("acc", list(T.acc)), ("l", [T.l]),
              ("l_dot", [T.l_dot])]),
        Spec("truth", "truth_air", Ta.P,
             [("x", ta["x"]), ("u", ta["u"]), ("platform_w", ta["platform"]), ("params_t", ta["params"]),
              ("F_air", ta["air"])],
             [("x_dot", Ta.x_dot), ("f_L", [Ta.f_L]), ("acc", list(Ta.acc)), ("l", [Ta.l]),
              ("l_dot", [Ta.l_dot])]),
        Spec("truth", "relative", Rl.P,
             [("x", r["x"]), ("p_C", r["p_C"]), ("p_C_dot", r["p_C_dot"]), ("R_C", r["R_C"]),
              ("w_C", r["w_C"]), ("o", r["o"])],
             [("q", Rl.q), ("q_dot", Rl.q_dot), ("R_R", Rl.R_R)]),
    ]
    return {s.name: s for s in out}


def control_function(parts: ca.Function) -> ca.Function:
    """The law (16): u_bar = E_bar^-1 (v - b_bar), E_bar solved numerically (5x5), not inverted symbolically."""
    ins = [ca.SX.sym(parts.name_in(i), parts.nnz_in(i)) for i in range(parts.n_in())]
    b_bar, E_flat, v, xi = parts(*ins)
    E = ca.reshape(E_flat, 5, 5).T                      # row-major -> matrix
    u_bar = ca.solve(E, v - b_bar)
    return ca.Function("control", ins, [u_bar, xi],
                       [parts.name_in(i) for i in range(parts.n_in())], ["u_bar", "xi"], CSE)


def observer_function(model: ca.Function) -> ca.Function:
    """High-gain observer (21): z_hat_dot = A z + B sigma(z, u, W_R, w_1) + H (w_z - C z)."""
    z = ca.SX.sym("z_hat", 6)                 # (l, l_dot, phi, phi_dot, delta, delta_dot)
    R_hat = ca.SX.sym("R_hat", 9)
    fu = ca.SX.sym("f_tau", 2)                # f_R, tau_W_bar
    plat = ca.SX.sym("platform", 33)
    w_z = ca.SX.sym("w_z", 3)
    par = ca.SX.sym("params", 6)
    hgo = ca.SX.sym("hgo", 2)                 # alpha_1/eps, alpha_2/eps^2
    x_hat = ca.vertcat(z[0], z[2], z[4], z[1], z[3], z[5], R_hat, ca.SX.zeros(3), fu[0], 0, fu[1], 0)
    sigma = model(x_hat, plat, par)[0:3]
    zdot = []
    for i in range(3):
        e = w_z[i] - z[2 * i]
        zdot += [z[2 * i + 1] + hgo[0] * e, sigma[i] + hgo[1] * e]
    return ca.Function("observer_rhs", [z, R_hat, fu, plat, w_z, par, hgo], [ca.vertcat(*zdot)],
                       ["z_hat", "R_hat", "f_tau", "platform", "w_z", "params", "hgo"], ["z_hat_dot"], CSE)


def building_blocks() -> dict[str, ca.Function]:
    """Every generated function but the steps, by name (what the steps are composed of)."""
    sp_ = specs()
    fn = {name: s.function() for name, s in sp_.items()}
    fn["control"] = control_function(fn["control_parts"])
    fn["observer_rhs"] = observer_function(fn["model"])
    fn["baseline"] = baseline.baseline_function()
    fn["faithful_baseline"] = baseline.faithful_function()
    return fn


def build_functions() -> dict[str, list[ca.Function]]:
    """All generated functions, grouped by the C file (named for its derivation module)."""
    fn = building_blocks()
    return {
        "decoupling": [fn["decoupling"], fn["control"]],
        "model": [fn["model"]],
        "flatness": [fn["flatness"]],
        "observer": [fn["attitude"], fn["observer_rhs"]],
        "truth": [fn["truth"], fn["relative"], fn["truth_air"], tether.segments_function()],
        "baseline": [fn["baseline"], fn["faithful_baseline"]],
        "step": step.build(fn),
        "extensions": extensions.functions(),
        "step_ext": step_ext.build(fn),     # the opt-in controller variants (generated/step.c is the paper's)
        "exo": exo.build(),                 # the exogenous inputs in closed form (derivation/exo.py)
        # the truth models of derivation/truths.py: their steps and their rates alone (for the tests)
        "truths": step.build(fn, truths=step.NEW_TRUTHS) + [T(fn).rates_function() for T in step.NEW_TRUTHS],
        # the controller variants (extended law, faithful baseline) on the truth models: steps only, no batch kernels
        "truths_ext": step_ext.build_truths(fn),
    }


def layouts_of(f: ca.Function) -> dict:
    """{input/output name: layout name} of a generated function, each checked against its size.

    A step (or chunk: CHUNK steps stacked) has the layouts step.STEP_LAYOUTS recorded for it; any other function's
    input or output named like a layout holds a vector of that layout (for the parts of a step: the
    controller's layout of that name, step.PART_LAYOUTS)."""
    by_name = {l.name: l for l in layout.LAYOUTS}
    per_step = f.name().startswith(("step_", "chunk_"))
    chunk = f.name().startswith("chunk_")
    out = {}
    for names, sizes, carried in (
            ([f.name_in(i) for i in range(f.n_in())], [f.nnz_in(i) for i in range(f.n_in())], ("x", "c")),
            ([f.name_out(i) for i in range(f.n_out())], [f.nnz_out(i) for i in range(f.n_out())], ())):
        for name, size in zip(names, sizes):
            lay = (step.STEP_LAYOUTS[f.name()] if per_step
                   else {**by_name, **step.PART_LAYOUTS.get(f.name(), {})}).get(name)
            if lay is None:
                continue
            rows = step.CHUNK if chunk and name not in carried else 1   # a chunk carries x, c, stacks the rest
            if size != rows * lay.size:
                raise ValueError(f"{f.name()}: {name} has {size} values, layout {lay.name} needs {rows} x {lay.size}")
            out[name] = lay.name
    return out


def _exo_reads(f: ca.Function) -> dict:
    """{exo input: [exo blocks some output depends on]} of an SX step function (structurally: a block not
    listed is never read, e.g. a sampled step reads only p_C, p_C_dot, p_C_ddot at mid-steps)."""
    out = {}
    for i in range(f.n_in()):
        if step.STEP_LAYOUTS[f.name()].get(f.name_in(i)) is not layout.EXO:
            continue
        cols = set()
        for o in range(f.n_out()):
            cols.update(f.sparsity_jac(i, o).get_col())
        out[f.name_in(i)] = [b for b, sl in layout.EXO.slices().items() if cols & set(range(sl.start, sl.stop))]
    return out


def manifest(groups: dict[str, list[ca.Function]], stamp: str) -> dict:
    """The manifest of generated files: every function's signature, layouts and op count, the layouts."""
    funcs = {}
    steps = {f.name(): f for g in ("step", "step_ext", "truths", "truths_ext") for f in groups[g] if f.name().startswith("step_")}
    for module, fs in groups.items():
        for f in fs:
            funcs[f.name()] = {
                "file": f"{module}.c",
                "inputs": [[f.name_in(i), f.nnz_in(i)] for i in range(f.n_in())],
                "outputs": [[f.name_out(i), f.nnz_out(i)] for i in range(f.n_out())],
                "layouts": layouts_of(f),
                "arithmetic_ops": arithmetic_ops(f),
            }
            if f.name().startswith(("step_", "chunk_")):        # a chunk reads what its step reads
                funcs[f.name()]["reads"] = _exo_reads(steps["step_" + f.name().split("_", 1)[1]])
            if module == "exo":
                funcs[f.name()]["kernel"] = "tethered_exo_" + f.name()
    return {"stamp": stamp, "functions": funcs, **layout.manifest_entry(),
            "constants": {"chunk": step.CHUNK, "lanes": batch.LANES,
                                                               "n_segments": layout.N_SEGMENTS}}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0]) if argv else ROOT / "generated"
    t0 = time.perf_counter()
    stamp = source_stamp()
    groups = build_functions()
    for module, fs in groups.items():
        write_c(out, module, fs, stamp)
    # lane-batched kernels for the steps sweeps run (not the external controller's: it is called from Python;
    # of the truth models' only those in their batch_modes)
    batch.write(out, [f for g in ("step", "truths") for f in groups[g]
                      if f.name() in step.BATCHED and step.External.name not in f.name()], stamp)
    batch.write_maps(out, groups["exo"], {f.name(): exo.kernel_columns(f) for f in groups["exo"]}, stamp)
    man = manifest(groups, stamp)
    (out / "manifest.json").write_text(json.dumps(man, indent=2, sort_keys=True) + "\n")
    for name, info in sorted(man["functions"].items()):
        ops = info["arithmetic_ops"]
        print(f"  {name:18s} {'composed' if ops is None else ops:>8} ops  ({info['file']})")
    print(f"generated {len(groups)} files into {out} in {time.perf_counter() - t0:.1f} s (stamp {stamp})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
