"""Lane-batched C of the fused steps: LANES independent runs per instruction (SIMD across runs).

CasADi's C evaluates one run at a time; a Monte Carlo sweep has thousands of
independent runs of the same step.  This module walks the instruction list of
an SX step function (derivation/step.py, expanded) and writes each instruction
once for a vector of LANES doubles (GCC/clang vector extensions), so the
compiler emits packed AVX arithmetic.  Transcendental functions, fmin/fmax and
pow are applied lane by lane with the same libm calls as the scalar code, and
every other operation is an IEEE-exact vector operation in the same order, so
each lane reproduces the scalar step bit for bit (tests/test_batch.py).

Kernel (one per step function; S = step name):
  int tethered_batch_S(long long n, double *const *x, double *const *c,
                       const double *const *exo_int, const double *const *exo_half,
                       const double *const *noise, const double *const *par,
                       const double *dt, [const double *const *flags, const double *T_c,]
                       double *const *res_log, double *const *res_code, double *const *res_diag)
Every pointer array has LANES entries, one per run.  n steps are taken; lane l
reads exo rows k, k + 1 of exo_int[l] (rows of 75) and row k of exo_half[l],
noise[l], flags[l] at step k = 0..n-1, and writes log[l], code[l], diag[l] row
k.  x[l] (13) and c[l] (36) are the state in and out.  Each lane may point at
a different run and a different time; a lane's runs are independent of the
others'.
"""
from __future__ import annotations

import math
from pathlib import Path

import casadi as ca

LANES = 8
PREFIX = "tsb_"

# operation -> C expression of the vector operands (a, b): exact vector operations
_VECTOR = {
    ca.OP_ASSIGN: "{a}", ca.OP_ADD: "{a} + {b}", ca.OP_SUB: "{a} - {b}", ca.OP_MUL: "{a} * {b}",
    ca.OP_DIV: "{a} / {b}", ca.OP_NEG: "-{a}", ca.OP_TWICE: "2. * {a}", ca.OP_SQ: "{a} * {a}",
    ca.OP_INV: "1. / {a}",
    ca.OP_LT: PREFIX + "bool({a} < {b})", ca.OP_LE: PREFIX + "bool({a} <= {b})",
    ca.OP_EQ: PREFIX + "bool({a} == {b})", ca.OP_NE: PREFIX + "bool({a} != {b})",
    ca.OP_NOT: PREFIX + "bool({a} == 0.)",
    ca.OP_AND: PREFIX + "bool(({a} != 0.) & ({b} != 0.))",
    ca.OP_OR: PREFIX + "bool(({a} != 0.) | ({b} != 0.))",
    ca.OP_IF_ELSE_ZERO: PREFIX + "select({a}, {b})",
}
# operation -> libm function applied lane by lane (the scalar code's own call)
_LANEWISE1 = {
    ca.OP_SQRT: "sqrt", ca.OP_SIN: "sin", ca.OP_COS: "cos", ca.OP_TAN: "tan", ca.OP_ASIN: "asin",
    ca.OP_ACOS: "acos", ca.OP_ATAN: "atan", ca.OP_EXP: "exp", ca.OP_LOG: "log", ca.OP_FABS: "fabs",
    ca.OP_FLOOR: "floor", ca.OP_CEIL: "ceil", ca.OP_SINH: "sinh", ca.OP_COSH: "cosh",
    ca.OP_TANH: "tanh", ca.OP_ASINH: "asinh", ca.OP_ACOSH: "acosh", ca.OP_ATANH: "atanh",
    ca.OP_ERF: "erf", ca.OP_LOG1P: "log1p", ca.OP_EXPM1: "expm1",
}
_LANEWISE2 = {
    ca.OP_ATAN2: "atan2", ca.OP_POW: "pow", ca.OP_CONSTPOW: "pow", ca.OP_FMIN: "fmin",
    ca.OP_FMAX: "fmax", ca.OP_FMOD: "fmod", ca.OP_COPYSIGN: "copysign", ca.OP_HYPOT: "hypot",
}

# inputs of the step functions: how the kernel feeds them
#   state: carried across steps in vector registers; row: per-lane pointer advanced by its
#   size each step (exo_c is row k + 1 of exo_int); fixed: gathered once per call
_SOURCES = {
    "x": ("state", "X"), "c": ("state", "C"),
    "exo_a": ("row", "exo_int", 0), "exo_b": ("row", "exo_half", 0), "exo_c": ("row", "exo_int", 1),
    "noise": ("row", "noise", 0), "flags": ("row", "flags", 0),
    "par": ("fixed", "par"), "dt": ("scalar", "dt"), "T_c": ("scalar", "T_c"),
}
_RESULTS = {"x_next": ("state", "X"), "c_next": ("state", "C"),
            "log": ("row", "log"), "code": ("row", "code"), "diag": ("row", "diag")}

HEADER = f"""#define _GNU_SOURCE      /* sincos (glibc) */
#include <math.h>

#define TSB_LANES {LANES}
typedef double {PREFIX}vd __attribute__((vector_size(8 * TSB_LANES)));
typedef long long {PREFIX}vl __attribute__((vector_size(8 * TSB_LANES)));

/* comparison mask (-1 / 0 per lane) -> 1.0 / 0.0, as the scalar C's (a < b) */
static inline {PREFIX}vd {PREFIX}bool({PREFIX}vl m) {{ return __builtin_convertvector(-m, {PREFIX}vd); }}
/* c ? x : 0 per lane, bitwise (x is kept as is where c != 0, also when x is inf or nan) */
static inline {PREFIX}vd {PREFIX}select({PREFIX}vd c, {PREFIX}vd x) {{
  return ({PREFIX}vd)(({PREFIX}vl)x & (c != 0.));
}}
"""


def _lanewise_helpers(names1: set[str], names2: set[str]) -> str:
    out = [f"static inline void {PREFIX}sincos({PREFIX}vd a, {PREFIX}vd *s, {PREFIX}vd *c) {{\n"
           "  for (int i = 0; i < TSB_LANES; ++i) {\n"
           "#ifdef __GLIBC__\n"
           "    double si, co; sincos(a[i], &si, &co);\n"
           "#else\n"
           "    double si = sin(a[i]), co = cos(a[i]);\n"
           "#endif\n"
           "    (*s)[i] = si; (*c)[i] = co;\n"
           "  }\n}"]
    for f in sorted(names1):
        out.append(f"static inline {PREFIX}vd {PREFIX}{f}({PREFIX}vd a) {{ {PREFIX}vd r; "
                   f"for (int i = 0; i < TSB_LANES; ++i) r[i] = {f}(a[i]); return r; }}")
    for f in sorted(names2):
        out.append(f"static inline {PREFIX}vd {PREFIX}{f}({PREFIX}vd a, {PREFIX}vd b) {{ {PREFIX}vd r; "
                   f"for (int i = 0; i < TSB_LANES; ++i) r[i] = {f}(a[i], b[i]); return r; }}")
    return "\n".join(out) + "\n"


def _const(v: float) -> str:
    if math.isnan(v):
        s = "NAN"
    elif math.isinf(v):
        s = "INFINITY" if v > 0 else "-INFINITY"
    else:
        s = repr(float(v))                  # shortest round-trip decimal: exact
    return "(" + PREFIX + "vd){" + ", ".join([s] * LANES) + "}"


def _lanes(fmt: str) -> str:
    return ", ".join(fmt.format(l=l) for l in range(LANES))


def used_libm(f: ca.Function) -> tuple[set[str], set[str]]:
    ids = {f.instruction_id(k) for k in range(f.n_instructions())}
    return {_LANEWISE1[i] for i in ids if i in _LANEWISE1}, {_LANEWISE2[i] for i in ids if i in _LANEWISE2}


def sincos_pairs(f: ca.Function) -> dict[int, tuple[int, int]]:
    """sin and cos of the same value: {first instruction: (pair number, partner instruction)} and
    {partner: (pair number, first)}, so both come from one sincos call (as GCC merges them in the
    scalar C; glibc's sincos gives sin's and cos's values)."""
    pairs: dict[int, tuple[int, int]] = {}
    n = f.n_instructions()
    ops = [f.instruction_id(k) for k in range(n)]
    partner = {ca.OP_SIN: ca.OP_COS, ca.OP_COS: ca.OP_SIN}
    count = 0
    for k1 in range(n):
        if ops[k1] not in partner or k1 in pairs:
            continue
        slot = f.instruction_input(k1)[0]
        for k2 in range(k1, n):
            if k2 > k1 and ops[k2] == partner[ops[k1]] and f.instruction_input(k2)[0] == slot and k2 not in pairs:
                pairs[k1], pairs[k2] = (count, k2), (count, k1)
                count += 1
                break
            if ops[k2] not in (ca.OP_OUTPUT,) and f.instruction_output(k2)[0] == slot:
                break                                  # the value is overwritten: no partner
    return pairs


def instructions(f: ca.Function, read, write, indent: str = "    ") -> list[str]:
    """C lines evaluating the instructions of SX function f on LANES-vectors: work variables w<i>
    (declared here), `read(instruction_input)` the C expression of an input element,
    `write(instruction_output, value)` the C statement storing an output element."""
    L = [f"{indent}{PREFIX}vd " + ", ".join(f"w{i}" for i in range(f.sz_w())) + ";"]
    pairs = sincos_pairs(f)
    if pairs:
        L.append(f"{indent}{PREFIX}vd " + ", ".join(f"sc{p}_s, sc{p}_c" for p in sorted({v[0] for v in pairs.values()})) + ";")
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        i_in, i_out = f.instruction_input(k), f.instruction_output(k)
        if k in pairs:
            p, other = pairs[k]
            which = "s" if op == ca.OP_SIN else "c"
            if other > k:                              # the first of the pair: one sincos for both
                L.append(f"{indent}{PREFIX}sincos(w{i_in[0]}, &sc{p}_s, &sc{p}_c);")
            L.append(f"{indent}w{i_out[0]} = sc{p}_{which};")
            continue
        if op == ca.OP_INPUT:
            L.append(f"{indent}w{i_out[0]} = {read(i_in)};")
        elif op == ca.OP_OUTPUT:
            L.append(indent + write(i_out, f"w{i_in[0]}"))
        elif op == ca.OP_CONST:
            L.append(f"{indent}w{i_out[0]} = {_const(f.instruction_constant(k))};")
        elif op in _VECTOR:
            a = f"w{i_in[0]}"
            b = f"w{i_in[1]}" if len(i_in) > 1 else ""
            L.append(f"{indent}w{i_out[0]} = {_VECTOR[op].format(a=a, b=b)};")
        elif op in _LANEWISE1:
            L.append(f"{indent}w{i_out[0]} = {PREFIX}{_LANEWISE1[op]}(w{i_in[0]});")
        elif op in _LANEWISE2:
            L.append(f"{indent}w{i_out[0]} = {PREFIX}{_LANEWISE2[op]}(w{i_in[0]}, w{i_in[1]});")
        else:
            raise ValueError(f"{f.name()}: SX operation {op} has no batch translation")
    return L


def kernel(f: ca.Function, name: str) -> str:
    """C source of the lane-batched kernel `tethered_batch_<name>` for the SX step function f."""
    if not f.is_a("SXFunction"):
        raise TypeError(f"{f.name()}: the batch kernel needs an SX function (expand() it)")
    ins = [f.name_in(i) for i in range(f.n_in())]
    outs = [f.name_out(i) for i in range(f.n_out())]
    for n in ins:
        if n not in _SOURCES:
            raise ValueError(f"{f.name()}: input {n!r} has no batch source")
    for n in ("x", "c", "par", "dt"):
        if n not in ins:
            raise ValueError(f"{f.name()}: a step function needs input {n!r}")
    for n in ("x_next", "c_next"):
        if n not in outs:
            raise ValueError(f"{f.name()}: a step function needs output {n!r}")
    for n in outs:
        if n not in _RESULTS:
            raise ValueError(f"{f.name()}: output {n!r} has no batch destination")
    size_in = {n: f.nnz_in(i) for i, n in enumerate(ins)}
    size_out = {n: f.nnz_out(i) for i, n in enumerate(outs)}
    if size_in["x"] != size_out["x_next"] or size_in["c"] != size_out["c_next"]:
        raise ValueError(f"{f.name()}: state sizes in and out differ")
    row_arrays = sorted({_SOURCES[n][1] for n in ins if _SOURCES[n][0] == "row"})
    row_size = {}
    for n in ins:
        kind = _SOURCES[n]
        if kind[0] == "row":
            row_size.setdefault(kind[1], size_in[n])
            if row_size[kind[1]] != size_in[n]:
                raise ValueError(f"{f.name()}: rows of {kind[1]} have two sizes")
    out_rows = [n for n in outs if _RESULTS[n][0] == "row"]

    params = ["long long n", "double *const *x", "double *const *c"]
    for n in ("exo_int", "exo_half", "noise", "par"):
        if n in row_arrays or n == "par":
            params.append(f"const double *const *{n}")
    params.append("const double *dt")
    if "flags" in row_arrays:
        params += ["const double *const *flags", "const double *T_c"]
    params += [f"double *const *res_{n}" for n in out_rows]

    nx, nc, npar = size_in["x"], size_in["c"], size_in["par"]
    L = []
    L.append(f"int tethered_batch_{name}({', '.join(params)}) {{")
    L.append(f"  {PREFIX}vd X[{nx}], C[{nc}], XN[{nx}], CN[{nc}], P[{npar}], DT, TC;")
    L.append(f"  for (int i = 0; i < {nx}; ++i) X[i] = ({PREFIX}vd){{{_lanes('x[{l}][i]')}}};")
    L.append(f"  for (int i = 0; i < {nc}; ++i) C[i] = ({PREFIX}vd){{{_lanes('c[{l}][i]')}}};")
    L.append(f"  for (int i = 0; i < {npar}; ++i) P[i] = ({PREFIX}vd){{{_lanes('par[{l}][i]')}}};")
    L.append(f"  DT = ({PREFIX}vd){{{_lanes('dt[{l}]')}}};")
    L.append(f"  TC = " + (f"({PREFIX}vd){{{_lanes('T_c[{l}]')}}};" if "flags" in row_arrays else "DT;"))
    L.append("  (void)TC;")
    L.append("  for (long long k = 0; k < n; ++k) {")
    for a in row_arrays:
        L.append(f"    const double *{a}_k[{LANES}] = {{{_lanes(a + '[{l}] + k * ' + str(row_size[a]))}}};")
    for r in out_rows:
        L.append(f"    double *{r}_k[{LANES}] = {{{_lanes('res_' + r + '[{l}] + k * ' + str(size_out[r]))}}};")

    def read(i_in) -> str:
        src = _SOURCES[ins[i_in[0]]]
        j = i_in[1]
        if src[0] == "state":
            return f"{src[1]}[{j}]"
        if src[0] == "fixed":
            return f"P[{j}]"
        if src[0] == "scalar":
            return "DT" if src[1] == "dt" else "TC"
        arr, shift = src[1], src[2] * row_size[src[1]]
        return f"({PREFIX}vd){{{_lanes(arr + '_k[{l}][' + str(j + shift) + ']')}}}"

    def write(i_out, value: str) -> str:
        dst = _RESULTS[outs[i_out[0]]]
        j = i_out[1]
        if dst[0] == "state":
            return f"{dst[1]}N[{j}] = {value};"
        return " ".join(f"{dst[1]}_k[{l}][{j}] = {value}[{l}];" for l in range(LANES))

    L += instructions(f, read, write)
    L.append(f"    for (int i = 0; i < {nx}; ++i) X[i] = XN[i];")
    L.append(f"    for (int i = 0; i < {nc}; ++i) C[i] = CN[i];")
    L.append("  }")
    L.append(f"  for (int i = 0; i < {nx}; ++i) {{ " + " ".join(f"x[{l}][i] = X[i][{l}];" for l in range(LANES)) + " }")
    L.append(f"  for (int i = 0; i < {nc}; ++i) {{ " + " ".join(f"c[{l}][i] = C[i][{l}];" for l in range(LANES)) + " }")
    L.append("  return 0;")
    L.append("}")
    return "\n".join(L) + "\n"


def map_kernel(f: ca.Function, name: str, columns: list[list[int]]) -> str:
    """C source of `tethered_exo_<name>`: SX function f(t, par) evaluated at n times, LANES at once, its
    outputs written into rows of a table (output i, entry j into column columns[i][j] of each row):

        int tethered_exo_<name>(long long n, const double *t, const double *par, double *rows,
                                long long stride)

    reads t[0..n-1] and par (f's second input, the same for every time) and writes row k at
    rows + k * stride (doubles). Lanes past n repeat the last time (and write the last row again)."""
    if not f.is_a("SXFunction") or f.n_in() != 2 or f.nnz_in(0) != 1:
        raise ValueError(f"{f.name()}: a map kernel needs an SX function of (t, par)")
    npar = f.nnz_in(1)
    L = [f"int tethered_exo_{name}(long long n, const double *t, const double *par, double *rows, long long stride) {{",
         f"  {PREFIX}vd P[{max(npar, 1)}];",
         f"  for (int i = 0; i < {npar}; ++i) P[i] = ({PREFIX}vd){{{_lanes('par[i]')}}};",
         f"  for (long long k = 0; k < n; k += {LANES}) {{",
         f"    long long r[{LANES}];",
         f"    for (int l = 0; l < {LANES}; ++l) r[l] = k + l < n ? k + l : n - 1;",
         f"    const {PREFIX}vd T = {{{_lanes('t[r[{l}]]')}}};",
         f"    double *o[{LANES}] = {{{_lanes('rows + r[{l}] * stride')}}};"]

    def read(i_in) -> str:
        return "T" if i_in[0] == 0 else f"P[{i_in[1]}]"

    def write(i_out, value: str) -> str:
        col = columns[i_out[0]][i_out[1]]
        return " ".join(f"o[{l}][{col}] = {value}[{l}];" for l in range(LANES))

    L += instructions(f, read, write)
    L += ["  }", "  return 0;", "}"]
    return "\n".join(L) + "\n"


def write_maps(out_dir, functions: list[ca.Function], columns: dict[str, list[list[int]]], stamp: str,
               module: str = "exo"):
    """generated/<module>_batch.c: one map kernel tethered_exo_<name> per function (columns: {name: ...})."""
    from .codegen import banner

    m1, m2 = set(), set()
    for f in functions:
        a, b = used_libm(f)
        m1 |= a
        m2 |= b
    head = banner(module, stamp, functions).replace(
        " * Functions (inputs -> outputs, dense column vectors, doubles):",
        f" * Map kernels tethered_exo_<name>(n, t, par, rows, stride): the functions below at n times, {LANES}\n"
        " * times per instruction, each output entry written to its column of a row (derivation/batch.py):")
    body = [HEADER, _lanewise_helpers(m1, m2)] + [map_kernel(f, f.name(), columns[f.name()]) for f in functions]
    path = Path(out_dir) / f"{module}_batch.c"
    path.write_text(head + "\n".join(body))
    return path


def source(functions: dict[str, ca.Function]) -> str:
    """The whole batch.c body (without the banner) for {kernel name: SX step function}."""
    m1, m2 = set(), set()
    for f in functions.values():
        a, b = used_libm(f)
        m1 |= a
        m2 |= b
    parts = [HEADER, _lanewise_helpers(m1, m2)]
    parts += [kernel(f, name) for name, f in functions.items()]
    parts.append(f"int tethered_batch_lanes(void) {{ return TSB_LANES; }}\n")
    return "\n".join(parts)


def write(out_dir, steps: list[ca.Function], stamp: str):
    """generated/batch.c: one kernel per step function step_<name> -> tethered_batch_<name>."""
    from .codegen import banner

    kernels = {f.name()[len("step_"):]: f for f in steps}
    head = banner("batch", stamp, steps).replace(
        " * Functions (inputs -> outputs, dense column vectors, doubles):",
        f" * Lane-batched ({LANES} runs per call) kernels tethered_batch_<name> of the step functions\n"
        " * below (derivation/step.py); each lane reproduces the scalar step bit for bit:")
    path = Path(out_dir) / "batch.c"
    path.write_text(head + source(kernels))
    return path
