"""Quadrature on the nodes of a grid: the integral of the piecewise-linear interpolant
(accuracy 2, any nodes), or composite Simpson with one 3/8 panel for an odd number of
intervals (accuracy 4, equally spaced nodes; the panels of `derivations.stencils`). On nodes
x(ξ) of a smooth map of uniform ξ, ∫ f dx = ∫ f x'(ξ) dξ by the same rules in ξ (``jacobian``:
x'(ξ) at the nodes), which keeps their order. On Chebyshev–Gauss–Lobatto nodes (accuracy
``spectral``) the Clenshaw–Curtis rule (`model.core.chebyshev`)."""

from __future__ import annotations

import numpy as np

from model.core import chebyshev
from model.generated import stencils


def trapezoid_weights(axis, lo: float | None = None, hi: float | None = None) -> np.ndarray:
    """w_i = ∫_lo^hi φ_i dt for the hat functions φ_i of the increasing nodes ``axis`` (default
    [lo, hi] = [axis[0], axis[-1]]: the composite trapezoidal rule): the exact integral of the
    piecewise-linear interpolant over [lo, hi], also when lo and hi are not nodes."""
    axis = np.asarray(axis, dtype=float)
    lo = axis[0] if lo is None else float(lo)
    hi = axis[-1] if hi is None else float(hi)
    fine = np.union1d(axis, [lo, hi])
    fine = fine[(fine >= lo) & (fine <= hi)]
    hats = np.stack([np.interp(fine, axis, e) for e in np.eye(axis.size)], axis=1)
    seg = np.diff(fine)
    return 0.5 * (seg @ hats[:-1] + seg @ hats[1:])


def simpson_weights(axis) -> np.ndarray:
    """Composite Simpson on the equally spaced nodes ``axis`` (at least 3), the last three
    intervals by the 3/8 rule when their number is odd: exact on cubics."""
    axis = np.asarray(axis, dtype=float)
    n, h = axis.size, float(axis[1] - axis[0])
    if n < 3 or not np.allclose(np.diff(axis), h, rtol=1e-9, atol=0):
        raise ValueError(f"Simpson's rule needs at least 3 equally spaced nodes, not {axis}")
    w = np.zeros(n)
    simpson_end = n - 1 - (3 if (n - 1) % 2 else 0)
    for start in range(0, simpson_end, 2):
        w[start : start + 3] += stencils.quadrature_simpson(h)
    if simpson_end < n - 1:
        w[simpson_end:] += stencils.quadrature_three_eighths(h)
    return w


def axis_weights(axis, accuracy=2, jacobian=None) -> np.ndarray:
    """The 1-D weights of ``accuracy`` 2 (`trapezoid_weights`), 4 (`simpson_weights`) or
    ``spectral`` (Clenshaw–Curtis); with ``jacobian`` (x'(ξ) at the nodes of a map of uniform
    ξ, step 1/(n − 1) from 0) the finite-difference rule in ξ times x'(ξ)."""
    if accuracy == "spectral":
        return chebyshev.clenshaw_curtis_weights(axis)
    if jacobian is None:
        return simpson_weights(axis) if accuracy == 4 else trapezoid_weights(axis)
    xi = np.arange(len(axis)) / (len(axis) - 1.0)
    return axis_weights(xi, accuracy) * np.asarray(jacobian, dtype=float)


def grid_weights(axes, accuracy=2, jacobians=None) -> np.ndarray:
    """Weights of the tensor-product rule of `axis_weights` on the nodes ``axes`` (flat, C
    order); ``jacobians``: per direction x'(ξ) or None (uniform)."""
    out = np.ones(1)
    for axis, jac in zip(axes, jacobians or (None,) * len(axes), strict=True):
        out = np.outer(out, axis_weights(axis, accuracy, jac)).ravel()
    return out
