"""Section 2.3: the error estimate of a 2-D ν_F from its grid sequence, and the sequence
itself: which sequences are valid (`check_sequence`), how one is refined (`next_grid`), the
estimate (`richardson`, with the order it may use, `error_order`) and whether a sequence is
in its asymptotic range (`in_asymptotic_range`); `model.membrane.grid_sequence` applies them."""

from __future__ import annotations

import math

import numpy as np

from model.core.convergence import observed_order
from model.core.errors import ParameterError
from model.core.fd import SPECTRAL
from model.membrane.scene import Numerics

P_MIN = 0.5  # observed orders are clamped to [P_MIN, p + 2] for a scheme of accuracy p
ASYMPTOTIC = 0.5  # orders within p ± this are the asymptotic range of a scheme of accuracy p


def check_sequence(grids, accuracy) -> None:
    """At least three grids (an error estimate with a check of it), each the previous one
    refined in both directions: for finite differences with the spacing halved (n − 1
    doubles), as Richardson's estimate assumes; for collocation with more nodes in both."""
    if len(grids) < 3:
        raise ParameterError("membrane.numerics.grids needs at least three grids (an error "
                             "estimate and its check)")
    for coarse, fine in zip(grids, grids[1:], strict=False):
        if accuracy == SPECTRAL:
            bad = any(f <= c for c, f in zip(coarse, fine, strict=True))
            need = "add nodes in both directions"
        else:
            bad = any(f - 1 != 2 * (c - 1) for c, f in zip(coarse, fine, strict=True))
            need = "halve the spacing (n - 1 must double from one grid to the next)"
        if bad:
            raise ParameterError(f"membrane.numerics.grids: {list(coarse)} -> {list(fine)} "
                                 f"does not {need}")


def next_grid(grids, accuracy) -> tuple:
    """The refinement after the last grid: the spacing halved (finite differences), or the
    last step in n − 1 repeated (collocation)."""
    if accuracy == SPECTRAL:
        return tuple(2 * f - c for c, f in zip(grids[-2], grids[-1], strict=True))
    return tuple(2 * (f - 1) + 1 for f in grids[-1])


def _order(values, grids=None) -> float:
    """The observed order of the last three values of a refinement sequence in h = 1/(n₁ − 1)
    (halvings when ``grids`` is None; NaN: no monotone convergence)."""
    h = (4.0, 2.0, 1.0) if grids is None else tuple(1.0 / (g[0] - 1) for g in grids[-3:])
    return observed_order(h, values[-3:])


UNIFORM_P4_ERROR_ORDER = 2  # see `richardson`


def error_order(numerics: Numerics) -> int | None:
    """The order `richardson`'s error uses at most: the scheme's, but 2 for fourth-order
    differences on uniform nodes (None for collocation)."""
    if numerics.accuracy == SPECTRAL:
        return None
    uniform = tuple(numerics.grading) == (0.0, 0.0)
    return UNIFORM_P4_ERROR_ORDER if numerics.accuracy == 4 and uniform else numerics.accuracy


def richardson(values, accuracy=2, grids=None, order=None) -> tuple[float, float]:
    """(error of the last value, observed order) from values on a refinement sequence.

    Finite differences (grids of halving spacing): the order clamped to [P_MIN, accuracy + 2]
    (``accuracy`` with fewer than three values or a zero difference). The error uses an order
    of at most ``accuracy``: an observed order above the scheme's is a pre-asymptotic mix of
    terms, and with it the estimate falls short of the true error (measured at c = 0 against
    the belt equation: order 2.07, estimate 3.20e-6, error 3.32e-6 on 65x13 -> 257x49); with
    ``order`` (`error_order`) at most that. On uniform nodes fourth order is limited by the
    corners where a traction edge meets a free edge: at c = 0 its orders against the belt
    equation fall 4.3, 3.2, 2.7 on 13x7 … 97x49, and the stress suite's 13x7 -> 25x13 -> 49x25
    estimate with order 4 fell 1.9x short, so its error uses order 2. When
    the last two differences change sign (not in the asymptotic range) the error is the
    largest difference and the order is reported as 0. Fourth order outside its asymptotic
    range (order not within 4 ± ASYMPTOTIC) takes the larger of the last two differences: the
    stress suite's graded sequence 33x9 -> 65x17 -> 129x33 at c = 0 (order above 4.5) gave
    1.3e-9 against an error of 5.7e-9 from the belt equation.

    Collocation (``spectral``, ``grids`` the sequence): the error is the larger of the last
    two differences. For an algebraic rate k (a corner singularity) and grids in the ratio r
    the last value's error is |d|/(r^k − 1), below |d| once r^k ≥ 2: r = 5/4 needs k ≥ 3.1,
    measured k ≈ 4.4; the earlier difference covers an oscillating sequence (measured on
    Figure 7's scenes against 65x33: the error of 49x25 is at most 3.8e-8, 0.2-1x the larger
    difference of 33x17 -> 41x21 -> 49x25). The order is the observed one in h = 1/(n₁ − 1),
    0 when the differences change sign."""
    d = np.diff(np.asarray(values, dtype=float))
    if accuracy == SPECTRAL:
        p = _order(values, grids) if len(d) >= 2 else math.nan
        return float(np.max(np.abs(d[-2:]))), (0.0 if math.isnan(p) else float(p))
    if len(d) >= 2 and d[-1] * d[-2] < 0:
        return float(np.max(np.abs(d))), 0.0
    p = _order(values) if len(d) >= 2 and d[-1] != 0 and d[-2] != 0 else float(accuracy)
    p = min(max(p, P_MIN), accuracy + 2.0)
    if accuracy == 4 and len(d) >= 2 and not in_asymptotic_range(values, accuracy):
        return float(np.max(np.abs(d[-2:]))), p
    return abs(d[-1]) / (2 ** min(p, accuracy if order is None else order) - 1), p


def in_asymptotic_range(values, accuracy=2, noise: float = 0.0) -> bool:
    """Finite differences: the last two differences have one sign and their ratio gives an
    order within ``accuracy`` ± ASYMPTOTIC (or both are at most ``noise``, the Newton
    tolerance: converged to it). Collocation: the last difference is at most half the one
    before (the sequence contracts)."""
    d = np.diff(np.asarray(values[-3:], dtype=float))
    if len(d) < 2:
        return False
    if np.all(np.abs(d) <= noise):  # e.g. nu = 0 at c = 0: the 2-D problem is 1-D, exactly
        return True
    if accuracy == SPECTRAL:
        return abs(d[-1]) <= 0.5 * abs(d[-2])
    return abs(_order(values) - accuracy) <= ASYMPTOTIC
