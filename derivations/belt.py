"""The c = 0 belt equation of Section 2: a membrane strip on the cylinder of radius r0, in SymPy.

A strip element between x² = θ and θ + dθ (arc length r0 dθ, per unit width) on the circle
σ(θ) = (0, r0 sin θ, r0 cos θ), with unit tangent t = σ'/r0 and outward normal N, carries the
tension T(θ) t at its ends, the normal reaction f_n N and friction f_t t of the rigid surface, its
weight ϱ (0, 0, −g) and moves at the constant speed V along the circle (acceleration −V²/r0 N).
Newton's second law per unit dθ,

    d(T t)/dθ + r0 (f_n N + f_t t + ϱ g_E) = r0 ϱ (−V²/r0) N,

projected on t and N gives the tangential and normal balances (the paper's eqs. (2), (3) for a
string). The strip slides in the +θ direction (toward x² = 0, where τ_max pulls), so Coulomb's
slip law (8) takes the friction against the slip: f_t = −ν_F f_n. Eliminating f_n gives the
linear first-order belt equation

    dT/dθ = ν_F (T + ϱ g r0 cos θ − ϱ V²) − ϱ g r0 sin θ,   T(−π/2) = τ0,

and ν_F is fixed by T(−π/2 + θ) = τ_max over the arc of contact θ ∈ (0, π]: the strip leaves
the hanging side vertically at x² = −π/2 and the pulled side at x² = −π/2 + θ (the paper's
Section 2.3 takes θ = π/2, the pulled end horizontal; the rig of Table 1 has θ = 127π/360).
For ϱ = 0 it is the capstan equation (1), ν_F = ln(τ_max/τ0)/θ.

`closed_forms` generates ``model/generated/belt.py`` (T(x²) and f_n(x²)); the solver
root-finds on T(−π/2 + θ; ν_F) without SymPy. `reduction_of_membrane` checks that this is
the x²-equation of the 2-D membrane model at c = 0 for a displacement u = (0, u²(x²)), with
T = (Λ + 2μ) ∂₂u² the physical tension τ^2_2 (the reduction assumes τ^11 plays no part: the
lateral zero-Robin condition τ^11 = Λ ∂₂u² = 0 holds only for Λ = 0, i.e. Poisson's ratio ν = 0).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derivations.codegen import Function, FunctionSet

theta = sp.Symbol("x2", real=True)  # the angle x², in (−π/2, −π/2 + arc)
arc = sp.Symbol("arc", positive=True)  # the arc of contact θ
r0, rho, g, V, nu_F, tau0, tau_max = sp.symbols("r0 rho g V nu_F tau0 tau_max", real=True)
f_n, f_t = sp.symbols("f_n f_t", real=True)
T = sp.Function("T")


@cache
def element_balance() -> tuple[sp.Expr, sp.Expr]:
    """(tangential, normal) components of the element's momentum balance, as residuals."""
    sigma = sp.Matrix([0, r0 * sp.sin(theta), r0 * sp.cos(theta)])
    t = sigma.diff(theta) / r0
    N = sp.Matrix([0, sp.sin(theta), sp.cos(theta)])
    assert sp.simplify(t.dot(N)) == 0 and sp.simplify(N.dot(N) - 1) == 0
    assert sp.simplify(t.diff(theta) + N) == sp.zeros(3, 1)  # outward N: the circle is convex
    gravity = sp.Matrix([0, 0, -g])
    acceleration = -(V**2 / r0) * N
    balance = (T(theta) * t).diff(theta) + r0 * (f_n * N + f_t * t + rho * gravity)
    balance -= r0 * rho * acceleration
    return sp.simplify(balance.dot(t)), sp.simplify(balance.dot(N))


@cache
def normal_reaction() -> sp.Expr:
    """f_n from the normal balance: T/r0 + ϱ g cos θ − ϱ V²/r0 (the paper's f³_r at c = 0)."""
    _, normal = element_balance()
    return sp.simplify(sp.solve(normal, f_n)[0])


@cache
def belt_rhs() -> sp.Expr:
    """dT/dθ from the tangential balance with the slip friction f_t = −ν_F f_n."""
    tangential, _ = element_balance()
    eq = tangential.subs(f_t, -nu_F * f_n).subs(f_n, normal_reaction())
    dT = sp.Symbol("dT")
    return sp.expand(sp.solve(eq.subs(T(theta).diff(theta), dT), dT)[0])


@cache
def belt_tension() -> sp.Expr:
    """Closed-form T(θ) solving the belt equation with T(−π/2) = τ0."""
    ode = sp.Eq(T(theta).diff(theta), belt_rhs())
    sol = sp.dsolve(ode, T(theta), ics={T(-sp.pi / 2): tau0})
    out = sp.simplify(sol.rhs)
    assert sp.simplify(out.diff(theta) - belt_rhs().subs(T(theta), out)) == 0
    assert sp.simplify(out.subs(theta, -sp.pi / 2) - tau0) == 0
    return out


@cache
def end_tension(contact=arc) -> sp.Expr:
    """T(−π/2 + θ; ν_F): the tension the belt equation gives where the strip leaves the arc
    of contact θ (``contact``; to be set equal to τ_max). The solver evaluates the generated
    ``tension`` at x² = −π/2 + θ, which at θ = π/2 is x² = 0 exactly in floating point."""
    return sp.simplify(belt_tension().subs(theta, -sp.pi / 2 + contact))


def capstan_limit(contact=arc) -> sp.Expr:
    """ν_F solving T(−π/2 + θ) = τ_max at ϱ = 0: the capstan value ln(τ_max/τ0)/θ."""
    sols = sp.solve(sp.Eq(end_tension(contact).subs(rho, 0), tau_max), nu_F)
    if len(sols) != 1:
        raise ValueError(f"expected one capstan solution, got {sols}")
    return sp.simplify(sols[0])


@cache
def closed_forms() -> FunctionSet:
    """``tension(x2, nu_F, tau0, r0, rho, g, V)`` = T(x²) and ``normal_reaction(x2, ...)`` =
    f_n(x²), for ``model/generated/belt.py``."""
    args = (nu_F, tau0, r0, rho, g, V)
    return FunctionSet(
        name="belt",
        functions=(
            Function("tension", (theta, *args), (belt_tension(),),
                     "T(θ) of the belt equation with T(−π/2) = τ0 (Section 2, c = 0)."),
            Function("normal_reaction", (theta, *args),
                     (sp.simplify(normal_reaction().subs(T(theta), belt_tension())),),
                     "f_n(θ) = T/r0 + ϱ g cos θ − ϱ V²/r0: positive while the strip presses "
                     "on the cylinder."),
        ),
    )  # fmt: skip
