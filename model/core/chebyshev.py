"""Chebyshev collocation on an interval: the Chebyshev–Gauss–Lobatto nodes, the differentiation
matrices of the polynomial interpolant through all of them, and the Clenshaw–Curtis weights.

On [lo, hi] the n nodes are x_k = lo + (hi − lo)(1 − cos(πk/(n − 1)))/2, k = 0 … n − 1
(increasing; clustered toward both ends as (n − 1)⁻²). Every derivative is that of the
interpolating polynomial of degree n − 1 (Trefethen, *Spectral Methods in MATLAB*, ch. 6), in
the barycentric form with weights w_k = (−1)^k δ_k, δ = ½ at the ends, 1 inside:

    D_ij = (w_j/w_i)/(x_i − x_j)  (i ≠ j),    D_ii = −Σ_{j≠i} D_ij   (rows annihilate constants);
    D2_ij = 2 D_ij (D_ii − 1/(x_i − x_j))  (i ≠ j),  D2_ii = −Σ_{j≠i} D2_ij   (Welfert 1997).

For a smooth field the error falls faster than any power of 1/n; with a corner singularity of
the field it falls algebraically at a rate set by the singularity. The Clenshaw–Curtis rule
integrates the same interpolant exactly.
"""

from __future__ import annotations

import numpy as np

MIN_NODES = 3


def nodes(lo: float, hi: float, n: int) -> np.ndarray:
    """The n Chebyshev–Gauss–Lobatto nodes of [lo, hi], increasing, the ends exact."""
    if n < MIN_NODES:
        raise ValueError(f"{n} Chebyshev nodes; at least {MIN_NODES} are needed")
    x = lo + (hi - lo) * (1.0 - np.cos(np.pi * np.arange(n) / (n - 1))) / 2.0
    x[0], x[-1] = lo, hi
    return x


def is_lobatto(x) -> bool:
    """True when x are the Chebyshev–Gauss–Lobatto nodes of [x[0], x[-1]] (to 1e-12)."""
    x = np.asarray(x, dtype=float)
    return x.size >= MIN_NODES and np.allclose(
        x, nodes(x[0], x[-1], x.size), rtol=0, atol=1e-12 * (x[-1] - x[0]))


def _check(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if not is_lobatto(x):
        raise ValueError("Chebyshev collocation needs the Chebyshev-Gauss-Lobatto nodes of "
                         "the interval (model.core.chebyshev.nodes)")
    return x


def differentiation_matrix(x, order: int) -> np.ndarray:
    """The dense matrix of d^order/dx^order (order 0, 1 or 2) on the Lobatto nodes x."""
    x = _check(x)
    n = x.size
    if order == 0:
        return np.eye(n)
    if order not in (1, 2):
        raise ValueError(f"derivative order {order} not in (0, 1, 2)")
    w = (-1.0) ** np.arange(n)
    w[[0, -1]] *= 0.5
    dx = x[:, None] - x[None, :]
    np.fill_diagonal(dx, 1.0)
    D = (w[None, :] / w[:, None]) / dx
    np.fill_diagonal(D, 0.0)
    np.fill_diagonal(D, -D.sum(axis=1))
    if order == 1:
        return D
    D2 = 2.0 * D * (np.diag(D)[:, None] - 1.0 / dx)
    np.fill_diagonal(D2, 0.0)
    np.fill_diagonal(D2, -D2.sum(axis=1))
    return D2


def clenshaw_curtis_weights(x) -> np.ndarray:
    """Weights w with Σ w_k f(x_k) = ∫ p(x) dx over [x[0], x[-1]], p the interpolant on the
    Lobatto nodes x (exact for polynomials of degree n − 1; Trefethen's ``clencurt``)."""
    x = _check(x)
    N = x.size - 1
    theta = np.pi * np.arange(N + 1) / N
    w = np.zeros(N + 1)
    v = np.ones(N - 1)
    inner = theta[1:-1]
    if N % 2 == 0:
        w[0] = w[N] = 1.0 / (N * N - 1)
        for k in range(1, N // 2):
            v -= 2.0 * np.cos(2 * k * inner) / (4 * k * k - 1)
        v -= np.cos(N * inner) / (N * N - 1)
    else:
        w[0] = w[N] = 1.0 / (N * N)
        for k in range(1, (N - 1) // 2 + 1):
            v -= 2.0 * np.cos(2 * k * inner) / (4 * k * k - 1)
    w[1:-1] = 2.0 * v / N
    return w * (x[-1] - x[0]) / 2.0
