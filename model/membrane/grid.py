"""Section 2.3: the membrane's node grid over (0, l) × (−π/2, −π/2 + θ) (over (0, l/2) on the
symmetric half domain) for each scheme, and the factorisation of its bordered Jacobian.

The scheme is finite differences of ``accuracy`` 2 or 4, or Chebyshev collocation
(``accuracy: spectral``, `model.core.chebyshev`: every direction on its Lobatto nodes, the
derivatives of the interpolant through all of them, Clenshaw–Curtis quadrature, dense LU).
The finite-difference nodes are uniform, or with ``grading`` (s₁, s₂) clustered toward the
edges by the smooth map of `model.core.fd.sine_map` per direction (toward x¹ = 0 only on the
half domain): the corners where a traction edge meets a free edge limit the order on a uniform
grid (measured at τ_max = 1.5, c = −0.1 with accuracy 4: order ≈ 3.4 in x¹, pre-asymptotic in
x² up to n2 = 97; graded (0.8, 0.95): order 4 in x¹ and 4.7–5 in x²). Collocation has no
fixed order: its error falls as a high power of 1/n set by the corner singularity (measured
≈ 4.4 in n₁ near 49x25, errors below 1e-7 there).
"""

from __future__ import annotations

import functools
import math

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from model.core import chebyshev
from model.core.fd import SPECTRAL, Grid, sine_map
from model.membrane.scene import Numerics, Scene


def membrane_grid(scene: Scene, num: Numerics) -> tuple[Grid, tuple | None]:
    """(the grid, x'(ξ) per direction for the quadrature of a graded grid, else None)."""
    n1 = (num.n1 + 1) // 2 if num.symmetric else num.n1
    upper1 = scene.l / 2 if num.symmetric else scene.l
    lower, upper, shape = (0.0, -math.pi / 2), (upper1, scene.end), (n1, num.n2)
    if num.accuracy == SPECTRAL:
        nodes = tuple(chebyshev.nodes(lo, hi, n) for lo, hi, n in zip(lower, upper, shape,
                                                                        strict=True))
        return Grid(lower, upper, shape, nodes=nodes, accuracy=SPECTRAL), None
    s1, s2 = num.grading
    if s1 == 0 and s2 == 0:
        return Grid(lower, upper, shape, accuracy=num.accuracy), None
    x1, jac1 = sine_map(0.0, upper1, n1, s1, half=num.symmetric)
    x2, jac2 = sine_map(-math.pi / 2, scene.end, num.n2, s2)
    return Grid(lower, upper, shape, nodes=(x1, x2), accuracy=num.accuracy), (jac1, jac2)


@functools.lru_cache(maxsize=16)
def symmetry_rows(grid: Grid):
    """The half domain's symmetry rows u¹ = 0 (on x¹ = l/2, ends included) and ∂₁u² = 0 (off
    its ends): (∂₁ at the latter nodes, the rows' Jacobian), constant, made once per grid;
    dense for collocation."""
    n = grid.size
    u1, d1u2 = grid.where(x1="max"), grid.where(x1="max", x2="interior")
    d1 = grid.derivative((0,))[d1u2, :]
    rows = [sps.hstack([sps.identity(n, format="csr")[u1, :], sps.csr_matrix((len(u1), n))]),
            sps.hstack([sps.csr_matrix((len(d1u2), n)), d1])]
    return d1, ([r.toarray() for r in rows] if grid.accuracy == SPECTRAL
                else [sps.csr_matrix(r) for r in rows])


class DenseLU:
    """LAPACK's LU of a dense matrix, with SuperLU's ``solve``: the Jacobian of Chebyshev
    collocation couples every node of a row and a column of the grid (and all of them through
    ∂₁∂₂), so it is dense, and dense LU is faster than sparse on it."""

    def __init__(self, A):
        self.factors = sla.lu_factor(A if isinstance(A, np.ndarray) else A.toarray(),
                                     check_finite=False)  # fmt: skip

    def solve(self, b):
        return sla.lu_solve(self.factors, b, check_finite=False)


def factorise(A, dense: bool):
    """LU factors of the bordered Jacobian A: `DenseLU` for collocation, else SciPy's sparse
    LU."""
    return DenseLU(A) if dense else spla.splu(A)
