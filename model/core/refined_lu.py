"""Dense solves K x = b in float64 from a float32 LU: mixed-precision iterative refinement, for
the foundation's reduced Newton matrix (Section 3.3, `model.foundation.reduction`).

K is equilibrated by powers of two, S = D_r K D_c (D_r scales each row of K to a largest
|entry| in [½, 1), then D_c each column of D_r K), so the scaling is exact in binary; S is
rounded to float32 and factored (LU with partial pivoting, in place), and

    x₀ = 0,   x_{k+1} = x_k + D_c S⁻¹ D_r (b − K x_k),

the residual b − K x_k in float64 against the unscaled K (Wilkinson's iterative refinement;
Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., §12.1). A correction
contracts the error by about cond(S) u₃₂ (u₃₂ = 2⁻²⁴); x_k is accepted once its componentwise
backward error (Oettli–Prager, Higham §7.1)

    ω(x) = max_i |b − K x|_i / (|K| |x| + |b|)_i

is at most ``bound`` (`BACKWARD_ERROR`). When it is not within ``max_steps`` corrections, or a
correction fails to halve ω (the float32 LU too inaccurate for refinement to contract), the
float64 LU of K solves instead (`double_solve`): the answer is never the refinement's when it
has not met the bound. ω's denominator is evaluated with |S| in float32 (its relative
error ~u₃₂ changes ω by as little)."""

from __future__ import annotations

import logging
import warnings
from collections import Counter

import numpy as np
import scipy.linalg as sla

log = logging.getLogger(__name__)

# Measured on the foundation's Newton matrices, n = 806 ... 3146 (Figure 9's scene on the grid
# study's grids, benchmarks/mixed_precision_lu.py): the float64 LU of the unscaled K leaves
# ω = 1.0e-10 ... 4.7e-7, refinement reaches 6e-16 ... 5.1e-14 in 3-5 corrections (figure grid:
# cond(K) 1.7e11 and 6.5e14, cond(S) 6.2e5 and 6.6e5). The bound lies between: below the
# float64 LU's ω on every matrix measured, above the floor refinement reaches.
BACKWARD_ERROR = 1.0e-13  # accept a refined x at this componentwise backward error
MAX_STEPS = 10  # corrections before the float64 LU solves instead


def double_solve(K: np.ndarray, b: np.ndarray) -> np.ndarray:
    """K⁻¹b by the float64 LU of K with partial pivoting, K (Fortran-ordered) factored in
    place."""
    lu = sla.lu_factor(K, overwrite_a=True, check_finite=False)
    return sla.lu_solve(lu, b, check_finite=False)


def componentwise_backward_error(K: np.ndarray, x: np.ndarray, b: np.ndarray) -> float:
    """ω(x) = max_i |b − K x|_i / (|K| |x| + |b|)_i in float64 (the check of a solve, by
    the tests and benchmarks/mixed_precision_lu.py; `RefinedLU` estimates it in float32)."""
    return float(np.max(np.abs(b - K @ x) / (np.abs(K) @ np.abs(x) + np.abs(b))))


def powers_of_two(largest: np.ndarray) -> np.ndarray:
    """2⁻ᵉ with largest = f 2ᵉ, f ∈ [½, 1): the exact scale that brings each ``largest`` into
    [½, 1) (1 where it is 0, inf or NaN)."""
    _, e = np.frexp(largest)
    return np.ldexp(np.ones(largest.shape, largest.dtype), -e)


class RefinedLU:
    """Solves of n × n float64 systems by a float32 LU refined in float64 (module docstring),
    with the two float32 buffers (S and |S|) reused by every solve; ``counts`` of the solves
    accepted refined ("refined"), of those solved by the float64 LU ("fallback") and of the
    corrections of both ("corrections")."""

    def __init__(self, n: int, bound: float = BACKWARD_ERROR, max_steps: int = MAX_STEPS):
        self.S = np.empty((n, n), dtype=np.float32, order="F")
        self.abs_S = np.empty_like(self.S)
        self.bound, self.max_steps = bound, max_steps
        self.counts = Counter()
        self.last_omega = []  # ω after each correction of the last solve

    def equilibrate(self, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """S = D_r K D_c in float32 and |S| (the buffers); returns (D_r, D_c) as float64."""
        S = self.S
        np.copyto(S, K, casting="same_kind")  # rounded, then scaled by powers of 2 (exact)
        d_r = powers_of_two(np.maximum(S.max(axis=1), -S.min(axis=1)))
        S *= d_r[:, None]
        d_c = powers_of_two(np.maximum(S.max(axis=0), -S.min(axis=0)))
        S *= d_c
        np.abs(S, out=self.abs_S)
        return d_r.astype(np.float64), d_c.astype(np.float64)

    def backward_error(self, r, x, d_r, d_c, scaled_b) -> float:
        """ω(x) for the residual r = b − K x, in the equilibrated rows: max |D_r r|_i /
        (|S| |D_c⁻¹ x| + |D_r b|)_i (a row with zero denominator: 0 if its residual is 0)."""
        v = np.abs(x / d_c)
        top = float(v.max())
        if not np.isfinite(top):
            return np.inf
        den = scaled_b.copy()
        if top > 0:  # |S| v in float32, v normalised to [0, 1] (no overflow)
            den += top * (self.abs_S @ (v / top).astype(np.float32))
        num = np.abs(d_r * r)
        ratio = np.divide(num, den, out=np.where(num > 0, np.inf, 0.0), where=den > 0)
        return float(ratio.max())

    def solve(self, K: np.ndarray, b: np.ndarray) -> np.ndarray:
        """K⁻¹b, refined to ω ≤ ``bound`` or else by `double_solve` (which overwrites K; K is
        left unchanged otherwise)."""
        d_r, d_c = self.equilibrate(K)
        with warnings.catch_warnings():  # a singular S: the corrections are not finite
            warnings.simplefilter("ignore", sla.LinAlgWarning)
            lu = sla.lu_factor(self.S, overwrite_a=True, check_finite=False)
        scaled_b = np.abs(d_r * b)
        x, r = np.zeros_like(b), b.copy()
        self.last_omega, previous = [], np.inf
        for _ in range(self.max_steps):
            x += d_c * sla.lu_solve(lu, (d_r * r).astype(np.float32), check_finite=False)
            np.subtract(b, K @ x, out=r)
            omega = self.backward_error(r, x, d_r, d_c, scaled_b)
            self.last_omega.append(omega)
            self.counts["corrections"] += 1
            if omega <= self.bound:
                self.counts["refined"] += 1
                return x
            if not omega <= previous / 2:  # stalled or diverging (or not finite)
                break
            previous = omega
        self.counts["fallback"] += 1
        log.info("float32 LU refinement of a %d-row system left backward error %.3g after %d "
                 "corrections (bound %.3g): float64 LU", b.size, self.last_omega[-1]
                 if self.last_omega else 1.0, len(self.last_omega), self.bound)  # fmt: skip
        return double_solve(K, b)
