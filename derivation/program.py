"""Straight-line SymPy programs and their exact time derivatives.

A `Program` is an ordered list of assignments ``z := f(leaves, earlier z)``.
Differentiating it along the dynamics is forward-mode differentiation done
symbolically: each assignment gets a derivative assignment
``z_d := sum_s df/ds * D(s)``, where D(s) is the time derivative of a leaf
(given by the dynamics) or of an earlier assignment. Keeping the named
intermediates instead of expanding them is what keeps b_bar and E_bar small
(the expanded expressions are several times larger and `simplify` never ends).
"""
from __future__ import annotations

import sympy as sp


def _sorted_symbols(expr) -> list[sp.Symbol]:
    """Free symbols in a deterministic order (set order depends on the hash seed)."""
    return sorted(expr.free_symbols, key=lambda s: s.name)


class Program:
    """Ordered SymPy assignments with unique symbol names."""

    def __init__(self) -> None:
        self.assignments: list[tuple[sp.Symbol, sp.Expr]] = []
        self._names: set[str] = set()

    def __len__(self) -> int:
        return len(self.assignments)

    def let(self, name: str, expr) -> sp.Expr:
        """Assign `expr` to a new symbol called `name`; atoms are returned as they are."""
        expr = sp.sympify(expr)
        if expr.is_Atom:
            return expr
        if name in self._names:
            raise ValueError(f"program symbol {name!r} assigned twice")
        sym = sp.Symbol(name, real=True)
        self._names.add(name)
        self.assignments.append((sym, expr))
        return sym

    def let_matrix(self, name: str, mat) -> sp.Matrix:
        """Assign every entry of a matrix (names name_i or name_ij)."""
        mat = sp.Matrix(mat)
        if mat.cols == 1:
            return sp.Matrix([self.let(f"{name}_{i}", mat[i]) for i in range(mat.rows)])
        return sp.Matrix(mat.rows, mat.cols,
                         lambda i, j: self.let(f"{name}_{i}{j}", mat[i, j]))

    def forward(self, tangents: dict, start: int = 0, stop: int | None = None, suffix: str = "_d") -> dict:
        """Forward-mode pass over assignments[start:stop]: append z_suffix := sum_s dz/ds * tangents[s].

        `tangents` maps symbols to their tangents (symbols missing from it have none) and gets
        the tangent of every differentiated assignment added; it is returned for convenience.
        """
        stop = len(self.assignments) if stop is None else stop
        for sym, expr in self.assignments[start:stop]:
            total = sp.Integer(0)
            for s in _sorted_symbols(expr):
                ts = tangents.get(s, 0)
                if ts != 0:
                    total += sp.diff(expr, s) * ts
            tangents[sym] = self.let(sym.name + suffix, total)
        return tangents

    def differentiate(self, derivs: dict, start: int = 0, stop: int | None = None,
                      suffix: str = "_d") -> None:
        """Append the time derivatives of assignments[start:stop].

        `derivs` maps leaves to their time derivatives along the dynamics (leaves missing
        from it are constants); the derivative symbols of the assignments are added to it.
        """
        self.forward(derivs, start, stop, suffix)

    def tangent(self, seeds: dict, start: int = 0, stop: int | None = None,
                suffix: str = "_t") -> dict:
        """Directional derivative of assignments[start:stop] for leaf tangents `seeds`.

        Returns the map of every touched symbol to its tangent; used for the
        input columns of E_bar (the ū-directions of the second derivative).
        """
        return self.forward(dict(seeds), start, stop, suffix)

    def expr_of(self, sym: sp.Symbol) -> sp.Expr:
        """The expression assigned to program symbol `sym`."""
        for s, e in self.assignments:
            if s == sym:
                return e
        raise KeyError(sym)

    def inline(self, expr):
        """Substitute all assignments back into `expr` (for tests; may be large)."""
        expr = sp.sympify(expr)
        for sym, e in reversed(self.assignments):
            if sym in expr.free_symbols:
                expr = expr.xreplace({sym: e})
        return expr

    def evaluator(self, outputs: list):
        """Float evaluation of `outputs` by running the needed assignments in order (for tests).

        Returns f(values: dict[Symbol, float]) -> list[float]. Each assignment is
        lambdified once, so large programs stay fast and nothing is expanded.
        """
        outputs = [sp.sympify(o) for o in outputs]
        defs = dict(self.assignments)
        needed, stack = set(), [s for o in outputs for s in o.free_symbols]
        while stack:
            s = stack.pop()
            if s in defs and s not in needed:
                needed.add(s)
                stack.extend(defs[s].free_symbols)
        steps = [(sym, sp.lambdify(_sorted_symbols(e), e, "math"), _sorted_symbols(e))
                 for sym, e in self.assignments if sym in needed]
        out_fns = [(sp.lambdify(_sorted_symbols(o), o, "math"), _sorted_symbols(o)) for o in outputs]

        def evaluate(values: dict) -> list[float]:
            env = dict(values)
            for sym, fn, args in steps:
                env[sym] = fn(*[env[a] for a in args])
            return [float(fn(*[env[a] for a in args])) for fn, args in out_fns]

        return evaluate
