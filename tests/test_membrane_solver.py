"""The Section 2.3 membrane solver (model.membrane.solver): convergence, Jacobian, balance,
symmetry, belt and capstan limits, gauge and ε, parameter checks."""

import math
import warnings
from dataclasses import replace

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import sympy as sp

from model.core.errors import ConvergenceError, ParameterError
from model.membrane.belt import belt_nu_F, capstan_nu_F
from model.membrane.scene import Numerics, Scene
from model.membrane.solver import MembraneProblem, solve

warnings.filterwarnings("ignore", message="divide by zero", category=RuntimeWarning)
BASE = Scene()
COARSE = Numerics(n1=17, n2=25)  # the default friction: kinetic
MEDIUM = Numerics(n1=33, n2=49)
LAW8 = replace(COARSE, friction="law8")


@pytest.mark.parametrize("friction", ["kinetic", "law8"])
def test_newton_converges_quadratically(friction):
    sol = solve(BASE, replace(MEDIUM, friction=friction, reuse_factorisation=False))
    r = sol.history
    assert r[-1] < 1e-10
    # residual r_{k+1} <= C r_k^2 over the last contracting steps (C measured ~ 1e2..1e5)
    k = next(i for i in range(len(r)) if r[i] < 1e-2)
    assert r[k + 1] < 1e6 * r[k] ** 2 and r[k + 1] < 1e-3 * r[k], r


@pytest.mark.parametrize("friction", ["kinetic", "law8"])
def test_jacobian_matches_finite_differences(friction):
    prob = MembraneProblem(replace(BASE, c=0.1), replace(COARSE, friction=friction))
    sol = prob.solve()
    X = np.concatenate([sol.U, [sol.nu_F, sol.slack]])
    rng = np.random.default_rng(1)
    v = rng.standard_normal(X.size) * np.concatenate([np.full(sol.U.size, 1e-4), [1e-2, 1e-3]])
    h = 1e-3
    fd = (prob.full_residual(X + h * v) - prob.full_residual(X - h * v)) / (2 * h)
    jv = prob.full_jacobian(X) @ v
    assert np.max(np.abs(fd - jv)) < 1e-6 * np.max(np.abs(jv))


@pytest.mark.parametrize("symmetric", [True, False])
def test_collocation_jacobian_is_the_sparse_one_filled_in(symmetric):
    """The dense collocation Jacobian, assembled from each direction's entries and ∂₁∂₂ whole
    into the bordered matrix (`model.core.operator.derivative_rows`), equals the CSR one of
    the same operator, entry by entry, and the finite differences of the residual."""
    num = Numerics(n1=13, n2=9, accuracy="spectral", symmetric=symmetric)
    prob = MembraneProblem(replace(BASE, c=0.1), num)
    sol = prob.solve()
    X = np.concatenate([sol.U, [sol.nu_F, sol.slack]])
    dense = prob.full_jacobian(X)
    prob.spectral = False  # the same rows through the CSR path
    sparse = prob.full_jacobian(X).toarray()
    prob.spectral = True
    assert np.max(np.abs(dense - sparse)) <= 1e-13 * np.max(np.abs(sparse))
    v = np.random.default_rng(2).standard_normal(X.size) * np.concatenate(
        [np.full(sol.U.size, 1e-4), [1e-2, 1e-3]])
    fd = (prob.full_residual(X + 1e-3 * v) - prob.full_residual(X - 1e-3 * v)) / 2e-3
    assert np.max(np.abs(fd - dense @ v)) < 1e-6 * np.max(np.abs(dense @ v))


def test_bordered_jacobian_is_nonsingular_at_the_solution():
    prob = MembraneProblem(BASE, COARSE)
    sol = prob.solve()
    X = np.concatenate([sol.U, [sol.nu_F, sol.slack]])
    lu = spla.splu(prob.full_jacobian(X))
    assert np.all(np.abs(lu.U.diagonal()) > 0)


def test_kinetic_reading_at_c0_is_the_belt_equation():
    """Kinetic friction on the cylinder: the 2-D ν_F converges (order 2) to the belt value."""
    num = replace(COARSE, friction="kinetic")
    a, b = (solve(BASE, n).nu_F for n in (num, replace(MEDIUM, friction="kinetic")))
    belt = belt_nu_F(1.5, rho=0.01, V=0.01, g=9.81)
    assert abs(b - belt) < 1e-5
    assert abs(a - belt) / abs(b - belt) > 3.0  # second order: ratio ~4


def test_law8_with_zero_poisson_ratio_tends_to_the_belt_equation():
    """ν = 0: u¹ ≡ 0 and law (8) points along x²; first-order convergence (the friction
    direction jumps on ∂ω_T0 where u² = 0) toward the belt value."""
    scene = replace(BASE, nu=0.0)
    a, b = (solve(scene, replace(n, friction="law8")).nu_F for n in (COARSE, MEDIUM))
    belt = belt_nu_F(1.5, rho=0.01, V=0.01, g=9.81)
    assert abs(b - belt) < abs(a - belt) < 5e-3
    assert abs(b - belt) < 2.5e-3


def test_rho_zero_gives_capstan():
    """ϱ = 0 (kinetic reading, c = 0): ν_F -> ln(3/2)/(π/2) at second order."""
    scene = replace(BASE, rho=0.0)
    a, b = (solve(scene, replace(n, friction="kinetic")).nu_F for n in (COARSE, MEDIUM))
    capstan = capstan_nu_F(1.5)
    assert abs(b - capstan) < 5e-5 and abs(a - capstan) / abs(b - capstan) > 3.0


@pytest.mark.parametrize("friction, c", [("law8", 0.0), ("kinetic", 0.1)])
def test_solution_symmetric_about_midline_and_half_grid_agrees(friction, c):
    scene = replace(BASE, c=c)
    full = solve(scene, replace(COARSE, symmetric=False, friction=friction))
    u1, u2 = full.u1, full.u2
    scale = np.max(np.abs(u2))
    assert np.max(np.abs(u1 + u1[::-1, :])) < 1e-8 * scale
    assert np.max(np.abs(u2 - u2[::-1, :])) < 1e-8 * scale
    half = solve(scene, replace(COARSE, friction=friction))
    # same spacing; the half grid's one-sided symmetry rows differ at O(h^2) (law (8): its
    # O(h) error at the gauge dominates)
    assert abs(full.nu_F - half.nu_F) < (2e-3 if friction == "law8" else 1e-6)


def test_global_moment_balance_holds_to_discretisation_accuracy():
    """With the balance row dropped (ν_F from the discrete compatibility), the moment
    balance (5) evaluated on the solution -> 0 at second order (kinetic reading, smooth)."""
    out = []
    for n in (COARSE, MEDIUM):
        num = replace(n, balance="none", friction="kinetic")
        prob = MembraneProblem(BASE, num)
        sol = prob.solve()
        out.append(abs(prob.balance(sol.U, sol.nu_F)))
    assert out[1] < 2e-4 * 0.5 and out[0] / out[1] > 3.0


def test_slack_vanishes_under_refinement():
    s = [abs(solve(BASE, replace(n, friction="kinetic")).slack) for n in (COARSE, MEDIUM)]
    assert s[0] / s[1] > 3.0 and s[1] < 1e-3


def test_nu_F_independent_of_eps():
    a = solve(BASE, replace(LAW8, eps=1e-7)).nu_F
    b = solve(BASE, replace(LAW8, eps=1e-11)).nu_F
    assert abs(a - b) < 1e-10


def test_regularised_law_is_finite_where_the_slip_vanishes():
    """Eqs. (6)–(7) at u = 0 (the initial guess's gauge edge): the generated residual and
    Jacobian evaluate no singular branch, so no floating-point error is raised there."""
    problem = MembraneProblem(BASE, LAW8)
    X = problem.initial_guess(0.2)
    assert np.min(np.hypot(*(problem.op.split(X[: problem.op.size])))) == 0.0
    with np.errstate(all="raise"):
        F, J = problem.full_residual(X), problem.full_jacobian(X)
    assert np.all(np.isfinite(F)) and np.all(np.isfinite(J.data))


def test_gauge_dependence_is_monotone_and_kinetic_limit():
    """ν_F falls as the rigid rotation lifts u² on ∂ω_T0; a large lift gives the kinetic value."""
    nus = [solve(BASE, replace(LAW8, gauge="t0_mean", gauge_offset=o)).nu_F
           for o in (-1e-4, 0.0, 1e-4, 1e-2)]
    assert all(a > b for a, b in zip(nus, nus[1:], strict=False))
    kinetic = solve(BASE, replace(COARSE, friction="kinetic")).nu_F
    assert abs(nus[-1] - kinetic) < 1e-5


@pytest.mark.parametrize("gauge", ["t0_max", "t0_corner"])
def test_gauge_keeps_u2_nonpositive_on_T0_for_barrel_shapes(gauge):
    sol = solve(replace(BASE, c=0.1), replace(LAW8, gauge=gauge))
    assert np.max(sol.u2[:, 0]) <= 1e-15 * np.max(np.abs(sol.u2))


@pytest.mark.parametrize("c", [0.0, 0.1, -0.1])
def test_kinetic_reading_is_gauge_independent(c):
    """Friction against the velocity does not see the rigid rotation: ν_F is the same to
    round-off whatever value u² is fixed to on ∂ω_T0 (law (8): see the test above)."""
    nus = [solve(replace(BASE, c=c), replace(COARSE, gauge="t0_mean", gauge_offset=o)).nu_F
           for o in (-1e-3, 0.0, 1e-3)]
    assert max(nus) - min(nus) < 1e-12


def _manufactured_error(n1, n2):
    """Max error, modulo the rigid rotation, of the discrete solution for the forcing of a
    smooth u* (interior, boundary and symmetry rows, ν_F fixed, no gauge or balance row)."""
    x1, x2 = sp.symbols("x1 x2")
    u1s = 2e-4 * sp.sin(2 * sp.pi * x1) * (1 + x2)
    u2s = 1e-3 * (2 + x2 + 0.3 * sp.cos(2 * sp.pi * x1) * sp.sin(x2))
    prob = MembraneProblem(replace(BASE, c=0.1), Numerics(n1=n1, n2=n2, balance="none",
                                                          friction="law8"))
    g = prob.grid
    X1, X2 = g.coords
    jets = {}
    for name, f in (("u1", u1s), ("u2", u2s)):
        for idx in ((), (0,), (1,), (0, 0), (0, 1), (1, 1)):
            d = sp.diff(f, *[(x1, x2)[i] for i in idx]) if idx else f
            key = name + ("_" + "".join(str(i + 1) for i in idx) if idx else "")
            jets[key] = sp.lambdify((x1, x2), d, "numpy")(X1, X2) * np.ones_like(X1)
    nu_F = 0.2
    params = prob.op._params({"nu_F": nu_F}, np.arange(g.size))
    exact = np.concatenate([jets["u1"], jets["u2"]])
    forcing = []
    for nodes, key in prob.blocks:
        p = {k: (v[nodes] if np.ndim(v) else v) for k, v in params.items()}
        jn = {k: v[nodes] for k, v in jets.items()}
        forcing.append(getattr(prob.module, f"{key}_residual")(X1[nodes], X2[nodes], jn, p))
    forcing.append(np.zeros(len(prob.sym_u1) + len(prob.sym_d1u2)))
    forcing = np.concatenate(forcing)
    U = exact.copy()
    for _ in range(8):
        F, J = prob._pde(U, nu_F, True)
        dU = spla.spsolve(J.tocsc(), -(F - forcing))
        U += dU
        if np.max(np.abs(dU)) < 1e-14:
            break
    e = U - exact
    n = g.size
    e[n:] -= np.mean(e[n:])  # modulo the rigid rotation u² + const (weakly fixed by friction)
    return np.max(np.abs(e))


def test_manufactured_solution_second_order_with_boundary_and_symmetry_rows():
    errs = [_manufactured_error(n1, n2) for n1, n2 in ((17, 25), (33, 49))]
    order = math.log2(errs[0] / errs[1])
    assert abs(order - 2) < 0.2, (errs, order)


@pytest.mark.parametrize(
    "scene, numerics",
    [
        (dict(c=1.0), {}),
        (dict(c=1.5), {}),
        (dict(tau_max=1.0), {}),
        (dict(tau_max=0.5), {}),
        (dict(nu=0.5), {}),
        (dict(nu=-1.0), {}),
        (dict(E=0.0), {}),
        (dict(rho=-0.01), {}),
        ({}, dict(n1=3, n2=25)),
        ({}, dict(n1=16, n2=25)),
        ({}, dict(gauge="none")),
        ({}, dict(n1=5, n2=25)),
        ({}, dict(symmetric=False)),  # kinetic at c = 0: the axial translation is free
    ],
)
def test_bad_parameters_raise_before_any_solve(scene, numerics):
    with pytest.raises(ParameterError):
        MembraneProblem(replace(BASE, **scene), replace(COARSE, **numerics))


def test_newton_failure_raises_with_history():
    with pytest.raises(ConvergenceError) as info:
        solve(BASE, replace(COARSE, max_iter=2))
    assert len(info.value.history) == 2


@pytest.mark.parametrize(
    "tau_max, rho, nu, V",
    [(1.25, 0.01, 0.25, 0.01), (2.0, 0.03, 0.25, 0.01), (2.0, 0.01, 0.45, 0.01),
     (2.0, 0.01, 0.25, 1.0)],
)
def test_belt_equation_answers_c0_scenes_within_the_2d_error(tau_max, rho, nu, V):
    """Why `belt_at_c0` may answer c = 0 scenes (kinetic, derived): the 2-D solver's ν_F on a
    grid sequence agrees with the belt equation to well below the 1e-4 target and to within
    its own Richardson error estimate (measured: the extrapolated 2-D value matches to 2e-7;
    u¹ = x¹ f(x²) makes x¹ non-trivial, so the grid refines both directions)."""
    from model.membrane.grid_sequence import Plan, nu_F_on_grids

    scene = replace(BASE, tau_max=tau_max, rho=rho, nu=nu, V=V)
    plan = Plan(Numerics(n1=17, n2=25), ((17, 25), (33, 49), (65, 97)), False, 0.0, 0, 0.1, 0.05)
    r = nu_F_on_grids(scene, plan)
    belt = belt_nu_F(tau_max, rho=rho, V=V, g=9.81)
    assert abs(r.value - belt) < 2e-5
    assert abs(r.value - belt) <= r.error, (r.grid_values, belt)
