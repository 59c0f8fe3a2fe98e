"""Checks that a SymPy expression vanishes: symbolically, or at random points."""

import numpy as np
import sympy as sp


def vanishes_at_random_points(expr, n=50, seed=0, low=0.3, high=1.7, rtol=1e-12):
    """expr (in symbols and applied functions) is zero to rtol relative to the sizes of its
    terms at n random points: every applied function and derivative becomes an independent
    symbol, every symbol a number in (low, high)."""
    expr = sp.expand(expr)
    atoms = sorted(expr.atoms(sp.Derivative), key=str) + sorted(
        expr.atoms(sp.core.function.AppliedUndef), key=str
    )
    dummies = {a: sp.Dummy() for a in atoms}
    expr = expr.xreplace(dummies)
    syms = sorted(expr.free_symbols, key=str)
    terms = sp.Add.make_args(expr)
    f = sp.lambdify(syms, terms, "numpy")
    rng = np.random.default_rng(seed)
    for _ in range(n):
        vals = np.array(f(*rng.uniform(low, high, len(syms))), dtype=float)
        assert abs(vals.sum()) <= rtol * np.abs(vals).sum(), (expr, vals.sum())
    return True
