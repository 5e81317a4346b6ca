"""Your own law compiled into the fused step, as the baseline is: `python -m derivation.user_controller LAW.py --out DIR`.

LAW.py defines the law with the baseline's signature (without gains), in CasADi or in SymPy:

    def law(x_bar, f_L_hat, platform, yd, params):         # CasADi SX column vectors in, SX (5) out
        ...                                                 # (layouts x_bar, platform, yd, params of derivation/layout.py)
        return casadi.vertcat(f_R, tau_R, tau_W_bar)

or ``sympy_law(x_bar, f_L_hat, platform, yd, params)`` with SymPy column matrices of symbols in and a list
(or Matrix) of 5 expressions out. The output u = (f_R [N], tau_R (3, body) [N m], tau_W_bar [N]) is
applied directly and held between controller updates (sampled mode) or evaluated at every RK4 stage
(continuous mode), with the simulator's sensors, attitude reconstruction W_R, observer (the state fed
back) and truth — exactly the fused step of the baseline with its law replaced (derivation/step.py
UserLaw).

DIR gets `user_step.c` (generated, with banner and stamp: never edit it) and `manifest.json` (its
functions and layouts, the law file's SHA-256, and the stamp of the project's generated/ it was built
against). `controller.kind = "compiled"` with `controller.library = DIR` runs it; the runtime compiles
DIR's C on first use with the same flags as the project's library (a C compiler is needed then, once).
Generating needs the derivation toolchain (a source checkout with the `derive` extra).
"""
from __future__ import annotations

import argparse
import hashlib
import importlib.util
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

import casadi as ca

from . import step
from .codegen import CSE, SXTranslator, arithmetic_ops, source_stamp, write_c
from .generate import ROOT, building_blocks, layouts_of
from .layout import PARAMS, PLATFORM, U, X_BAR, YD, manifest_entry
from .program import Program

MODULE = "user_step"


OUTPUTS = (f"{MODULE}.c", "manifest.json")   # what this tool writes into --out, and nothing else


class LawError(ValueError):
    """LAW.py does not define a law of the expected form."""


def foreign_outputs(out: Path) -> list[str]:
    """The files of OUTPUTS in `out` that this tool did not write (a user's own files of those names): a
    user_step.c without the generated banner, a manifest.json without the law's hash."""
    foreign = []
    for name in OUTPUTS:
        f = out / name
        if not f.exists():
            continue
        try:
            ours = (f.read_text(errors="replace").startswith("/* GENERATED FILE -- DO NOT EDIT.") if name.endswith(".c")
                    else "law_sha256" in json.loads(f.read_text()))
        except (OSError, ValueError, TypeError):
            ours = False
        if not ours:
            foreign.append(name)
    return foreign


def _load(path: Path):
    spec = importlib.util.spec_from_file_location("user_law_module", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def law_function(path: Path) -> ca.Function:
    """casadi.Function user_law(x_bar, f_L_hat, platform, yd, params) -> u from LAW.py."""
    module = _load(path)
    ins = [X_BAR.sym("x_bar"), ca.SX.sym("f_L_hat"), PLATFORM.sym("platform"), YD.sym("yd"), PARAMS.sym("params")]
    if hasattr(module, "law"):
        u = ca.vertcat(module.law(*ins))
    elif hasattr(module, "sympy_law"):
        import sympy as sp

        sym_ins = [sp.Matrix(sp.symbols(f"{n}_0:{x.numel()}", real=True)) for n, x in
                   zip(("x_bar", "f_L_hat", "platform", "yd", "params"), ins)]
        exprs = list(sp.Matrix(module.sympy_law(*sym_ins)))
        leaves = {s: x[i] for m, x in zip(sym_ins, ins) for i, s in enumerate(m)}
        tr = SXTranslator(Program(), leaves)
        u = ca.vertcat(*[tr(e) for e in exprs])
    else:
        raise LawError(f"{path}: defines neither law(x_bar, f_L_hat, platform, yd, params) (CasADi) nor "
                       "sympy_law(...) (SymPy)")
    if u.numel() != U.size:
        raise LawError(f"{path}: the law returns {u.numel()} values; it must return {U.size} "
                       "(f_R, tau_R (3), tau_W_bar)")
    return ca.Function("user_law", ins, [u], ["x_bar", "f_L_hat", "platform", "yd", "params"], ["u"], CSE)


def generate(law_path: Path, out: Path) -> dict:
    """Write DIR/user_step.c and DIR/manifest.json for the law in law_path; returns the manifest."""
    law = law_function(law_path)                 # a bad LAW.py fails before the (slower) building blocks
    fn = building_blocks()
    fn["user_law"] = law
    steps = step.build(fn, controllers=(step.UserLaw,))
    stamp = source_stamp()
    out.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{MODULE}.tmp-", dir=out))    # written there, then renamed into out
    try:
        _write(tmp, law_path, fn, steps, stamp)
        for name in OUTPUTS:
            os.replace(tmp / name, out / name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return json.loads((out / "manifest.json").read_text())


def _write(out: Path, law_path: Path, fn: dict, steps: list, stamp: str) -> None:
    write_c(out, MODULE, [fn["user_law"], *steps], stamp,
            origin=f"{law_path.name} by `python -m derivation.user_controller` (the fused step of derivation/step.py)")
    project = json.loads((ROOT / "generated" / "manifest.json").read_text())
    man = {
        "stamp": stamp,
        "project_stamp": project["stamp"],          # the layouts must be those of the project's generated/
        "law_file": str(law_path),
        "law_sha256": hashlib.sha256(law_path.read_bytes()).hexdigest(),
        "functions": {f.name(): {"file": f"{MODULE}.c",
                                 "inputs": [[f.name_in(i), f.nnz_in(i)] for i in range(f.n_in())],
                                 "outputs": [[f.name_out(i), f.nnz_out(i)] for i in range(f.n_out())],
                                 "layouts": layouts_of(f), "arithmetic_ops": arithmetic_ops(f)}
                      for f in [fn["user_law"], *steps]},
        **manifest_entry(),
        "constants": {"chunk": step.CHUNK},
    }
    (out / "manifest.json").write_text(json.dumps(man, indent=2, sort_keys=True) + "\n")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m derivation.user_controller",
                                     description="Compile your own law into the fused simulation step.")
    parser.add_argument("law", type=Path, help="LAW.py defining law(x_bar, f_L_hat, platform, yd, params)")
    parser.add_argument("--out", type=Path, required=True, help="output directory (controller.library)")
    args = parser.parse_args(argv)
    def fail(message: str) -> int:
        print(f"{parser.prog}: error: {message}", file=sys.stderr)
        return 2

    if not args.law.is_file():
        return fail(f"{args.law}: no such file")
    if args.out.exists() and not args.out.is_dir():
        return fail(f"--out {args.out}: exists and is not a directory")
    foreign = foreign_outputs(args.out) if args.out.is_dir() else []
    if foreign:
        return fail(f"--out {args.out}: holds {', '.join(foreign)} that this tool did not write; "
                    "refusing to replace (choose another --out)")
    try:
        man = generate(args.law, args.out)
    except LawError as exc:
        return fail(str(exc))
    ops = man["functions"]["user_law"]["arithmetic_ops"]
    print(f"user law: {ops} arithmetic ops; steps {', '.join(n for n in man['functions'] if n.startswith('chunk_'))} "
          f"in {args.out / (MODULE + '.c')}")
    print(f'run it with: --set controller.kind=\'"compiled"\' --set controller.library=\'"{args.out}"\'')
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
