"""The float32 LU refined in float64 (`model.core.refined_lu`) for the foundation's Newton
systems (Section 3.3): it meets its componentwise backward-error bound on a badly scaled
matrix, falls back to the float64 LU where refinement cannot converge, and the foundation's
solve with it (``mixed_precision_n`` lowered to a small grid) gives the float64 solve's
answers."""

import dataclasses

import numpy as np
import pytest

# the config's numerics on test_contact's small grid (N_x × N_θ × N_r = 9 × 33 × 7: 104
# reduced unknowns, a limiting zone)
from test_contact import COARSE, CONFIG

from model.core.errors import ParameterError
from model.core.refined_lu import RefinedLU, componentwise_backward_error, double_solve
from model.foundation.contact import ContactSolver
from model.foundation.products import measures, numerics, scenes


def badly_scaled(n: int, decades: float, singular_decades: float = 0.0, seed: int = 0):
    """(K, b): D₁ Q Σ Q' D₂ with Q, Q' random orthogonal, Σ spanning ``singular_decades``,
    D₁, D₂ random powers of ten over ``decades`` (Fortran-ordered K)."""
    rng = np.random.default_rng(seed)
    q1, _ = np.linalg.qr(rng.standard_normal((n, n)))
    q2, _ = np.linalg.qr(rng.standard_normal((n, n)))
    core = (q1 * np.logspace(0, -singular_decades, n)) @ q2
    d1, d2 = (10.0 ** rng.uniform(-decades / 2, decades / 2, n) for _ in range(2))
    return np.asfortranarray(d1[:, None] * core * d2), rng.standard_normal(n)


def test_refinement_meets_its_bound_on_a_badly_scaled_matrix():
    """Rows and columns scaled over 20 decades (cond(K) ~ 1e20; after the power-of-2
    equilibration cond(S) ~ 1e3): the refined x is accepted, meets ω ≤ bound and leaves K
    unchanged."""
    K, b = badly_scaled(300, 20.0, singular_decades=3.0)
    kept = K.copy(order="F")
    lu = RefinedLU(K.shape[0])
    x = lu.solve(K, b)
    assert lu.counts["refined"] == 1 and lu.counts["fallback"] == 0, dict(lu.counts)
    assert np.array_equal(K, kept), "the refined solve changed K"
    omega = componentwise_backward_error(K, x, b)
    assert omega <= lu.bound, f"backward error {omega:.3g} above the bound {lu.bound}"
    assert lu.last_omega[-1] == pytest.approx(omega, rel=1e-3)  # its float32 |S| estimate


@pytest.mark.parametrize("how", ["ill-conditioned", "no corrections"])
def test_refinement_that_cannot_converge_falls_back_to_the_float64_lu(how):
    """cond(S) ~ 1e10 > 1/u₃₂ (the float32 LU cannot contract), or ``max_steps`` 0: the step
    is the float64 LU's, bit for bit."""
    K, b = badly_scaled(200, 6.0, singular_decades=10.0 if how == "ill-conditioned" else 0.0)
    expected = double_solve(K.copy(order="F"), b)
    lu = RefinedLU(K.shape[0], max_steps=0 if how == "no corrections" else 10)
    x = lu.solve(K, b)
    assert lu.counts["fallback"] == 1 and lu.counts["refined"] == 0, dict(lu.counts)
    assert np.array_equal(x, expected), "the fallback is not the float64 LU's step"


def solve_both(**changes):
    """The Figure 9 scene (a₀ = 0.25) on the COARSE grid by the float64 LU and with every
    Newton matrix refined from float32 (``mixed_precision_n`` 1): (solver, solution) each."""
    scene = scenes(CONFIG, "figure9")[0][1]
    out = {}
    for kind, threshold in (("double", None), ("mixed", 1)):
        solver = ContactSolver(scene, numerics(CONFIG, "figure9", **COARSE,
                                               mixed_precision_n=threshold))  # fmt: skip
        for key, value in changes.get(kind, {}).items():
            setattr(solver.mixed_lu, key, value)
        out[kind] = (solver, solver.solve())
    return out


def test_mixed_precision_solve_gives_the_float64_answers():
    """Every step refined (no fallback); the limiting set equal and every measure of the
    figure tables within 1e-12 relative (measured: 1.3e-15), the force imbalance (a small
    difference of resultants) within 1e-13 absolute (measured: 1.7e-15), the residual (its
    round-off) below 1e-12 of the edge loads both ways."""
    (_, d), (solver, m) = solve_both().values()
    assert solver.mixed_lu.counts["refined"] == m.newton_iterations
    assert solver.mixed_lu.counts["fallback"] == 0
    assert np.array_equal(d.limiting, m.limiting)
    md, mm = measures(d), measures(m)
    for key in md.keys() - {"residual", "force_imbalance"}:
        assert mm[key] == pytest.approx(md[key], rel=1e-12, abs=0), key
    assert abs(mm["force_imbalance"] - md["force_imbalance"]) <= 1e-13
    assert mm["residual"] <= 1e-12 and md["residual"] <= 1e-12


def test_the_fallback_step_is_taken_when_refinement_cannot_converge():
    """With no corrections allowed every Newton step falls back: the float64 solve's load,
    bit for bit."""
    (_, d), (solver, m) = solve_both(mixed={"max_steps": 0}).values()
    assert solver.mixed_lu.counts["fallback"] == m.newton_iterations > 1
    assert solver.mixed_lu.counts["refined"] == 0
    assert np.array_equal(d.load, m.load)


def test_the_threshold_selects_the_mixed_precision_solve():
    """Below ``mixed_precision_n`` rows the float64 LU (no float32 buffers); a threshold
    that is not positive is refused naming it."""
    scene = scenes(CONFIG, "figure9")[0][1]
    num = numerics(CONFIG, "figure9", **COARSE)
    n = ContactSolver(scene, num.but(mixed_precision_n=1)).K_b.shape[0]
    assert ContactSolver(scene, num.but(mixed_precision_n=n)).mixed_lu is not None
    assert ContactSolver(scene, num.but(mixed_precision_n=n + 1)).mixed_lu is None
    with pytest.raises(ParameterError, match="mixed_precision_n"):
        dataclasses.replace(num, mixed_precision_n=0)
