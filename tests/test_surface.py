"""derivations/surface.py against closed forms (sphere, torus, polar plane, cylinder) and the
paper's surface of revolution (Section 2.3)."""

import pytest
import sympy as sp

from derivations.surface import Surface, cylinder, paper_profile, revolution_surface, simp, x1, x2

s, t, r, th = sp.symbols("s t r theta", real=True)
a, b = sp.symbols("a b", positive=True)


def is_zero(expr):
    return simp(expr) == 0


def test_sphere_curvatures_outward_normal():
    sph = Surface(
        a * sp.Matrix([sp.sin(s) * sp.cos(t), sp.sin(s) * sp.sin(t), sp.cos(s)]),
        (s, t),
        area_element=a**2 * sp.sin(s),
    )
    assert is_zero(sph.gaussian_curvature - 1 / a**2)
    assert is_zero(sph.mean_curvature + 1 / a)  # N = σ₁×σ₂/|σ₁×σ₂| is outward here
    assert is_zero((sph.normal - sph.sigma / a).norm() ** 2)
    G = sph.christoffel
    assert is_zero(G[0][1][1] + sp.sin(s) * sp.cos(s))
    assert is_zero(G[1][0][1] - sp.cos(s) / sp.sin(s))


def test_torus_gaussian_curvature():
    rho = b + a * sp.cos(s)
    tor = Surface((rho * sp.cos(t), rho * sp.sin(t), a * sp.sin(s)), (s, t), area_element=a * rho)
    assert is_zero(tor.gaussian_curvature - sp.cos(s) / (a * rho))
    # σ₁×σ₂ points inwards (towards the tube's core circle) for this parametrisation
    assert is_zero(tor.mean_curvature - (b + 2 * a * sp.cos(s)) / (2 * a * rho))


def test_plane_polar_christoffels():
    pl = Surface((r * sp.cos(th), r * sp.sin(th), 0), (r, th), area_element=r)
    G = pl.christoffel
    assert is_zero(G[0][1][1] + r)
    assert is_zero(G[1][0][1] - 1 / r)
    assert is_zero(G[1][1][0] - 1 / r)
    assert all(is_zero(G[0][i][j]) for i, j in [(0, 0), (0, 1), (1, 0)])
    assert is_zero(G[1][0][0]) and is_zero(G[1][1][1])
    assert pl.gaussian_curvature == 0 and pl.mean_curvature == 0


def test_cylinder():
    cyl = cylinder()
    assert cyl.gaussian_curvature == 0
    assert is_zero(cyl.mean_curvature + 1 / (2 * sp.Symbol("a")))
    assert cyl.metric == sp.diag(1, sp.Symbol("a") ** 2)
    assert all(g == 0 for gg in cyl.christoffel for row in gg for g in row)


@pytest.mark.slow  # 5 s of simplification
def test_components_of_ambient_vector_reconstruct_it():
    surf = revolution_surface()
    v = sp.Matrix([sp.Symbol("p"), sp.Symbol("q"), sp.Symbol("w")])
    comp = surf.components(v)
    back = comp[0] * surf.tangents[0] + comp[1] * surf.tangents[1] + comp[2] * surf.normal
    assert all(is_zero(e) for e in back - v)


def test_divergence_of_metric_inverse_vanishes():
    surf = revolution_surface(sp.Function("phi")(x1))
    assert all(is_zero(e) for e in surf.divergence(surf.metric_inv))


def test_paper_surface_first_and_second_forms():
    """Section 2.3: F_[I] = diag(ψ₁², ψ₂²), ψ₁ = (1 + φ'²)^{1/2}, ψ₂ = φ; b₁₂ = 0."""
    phi = sp.Function("phi")(x1)
    surf = revolution_surface(phi)
    psi1 = sp.sqrt(1 + phi.diff(x1) ** 2)
    assert surf.metric == sp.diag(psi1**2, phi**2)
    assert surf.second_form[0, 1] == 0 and surf.second_form[1, 0] == 0
    assert is_zero(surf.second_form[0, 0] - phi.diff(x1, 2) / psi1)
    assert is_zero(surf.second_form[1, 1] + phi / psi1)
    # K = −φ''/(φ ψ₁⁴): zero for c = 0, positive (barrel) for c > 0
    assert is_zero(surf.gaussian_curvature + phi.diff(x1, 2) / (phi * psi1**4))
    K = revolution_surface().gaussian_curvature
    c, ell, r0 = sp.symbols("c l r0")
    assert K.subs(c, 0) == 0
    assert K.subs({c: sp.Rational(1, 8), ell: 1, r0: 1, x1: sp.Rational(1, 3)}) > 0
    assert K.subs({c: -sp.Rational(1, 40), ell: 1, r0: 1, x1: sp.Rational(1, 3)}) < 0
    assert paper_profile().subs(x1, ell / 2) == r0
    assert x2 not in K.free_symbols
