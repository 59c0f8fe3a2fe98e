"""Differential geometry of an immersed surface σ(x¹, x²) ⊂ E³, in SymPy.

Conventions (the paper's Section 2.2):

- tangent basis σ_α = ∂_α σ; unit normal N = (σ₁ × σ₂)/|σ₁ × σ₂|;
- first fundamental form a_αβ = σ_α · σ_β (the paper's F_[I]) and its inverse a^αβ;
- second fundamental form b_αβ = N · ∂_αβ σ (the paper's F_[II]), mixed b^α_β = a^αγ b_γβ;
- Christoffel symbols of the second kind Γ^γ_αβ = ½ a^γδ (∂_α a_δβ + ∂_β a_δα − ∂_δ a_αβ),
  stored as ``christoffel[γ][α][β]`` (0-based indices);
- Gaussian curvature K = det(b)/det(a); mean curvature H = ½ b^α_α. With this N the sphere
  σ = a(sin s cos t, sin s sin t, cos s) has the outward normal and H = −1/a; the paper's
  surface of revolution also has the outward normal (its printed F_[II]^2_2 < 0).

Simplification is kept cheap: `cancel` on everything, `trigsimp` only where trigonometric
functions appear.
"""

from __future__ import annotations

from functools import cached_property

import sympy as sp

x1, x2 = sp.symbols("x1 x2", real=True)
c, r0, ell, a = sp.symbols("c r0 l a")


def simp(expr):
    """Cheap canonical form: `trigsimp` if trigonometric functions occur, then `cancel`."""
    expr = sp.sympify(expr)
    if expr.has(sp.sin, sp.cos, sp.tan):
        expr = sp.trigsimp(expr)
    return sp.cancel(expr)


class Surface:
    """Geometry of the immersion ``immersion`` (a 3-vector) in the coordinates ``coords``.

    ``area_element`` is |σ₁ × σ₂| (= √det a); pass it when SymPy cannot take the square root
    of |σ₁ × σ₂|² itself (it is checked against |σ₁ × σ₂|²).
    """

    def __init__(self, immersion, coords, area_element=None):
        self.sigma = sp.Matrix(immersion)
        self.coords = tuple(coords)
        if self.sigma.shape != (3, 1) or len(self.coords) != 2:
            raise ValueError("need a 3-vector immersion in two coordinates")
        if area_element is not None:
            area_element = sp.sympify(area_element)
            if simp(area_element**2 - self._cross.dot(self._cross)) != 0:
                raise ValueError(f"area_element {area_element} is not |σ₁ × σ₂|")
        self._area_element = area_element

    def d(self, expr, alpha):
        """∂_α of an expression (α 0-based)."""
        return sp.diff(expr, self.coords[alpha])

    @cached_property
    def tangents(self) -> tuple[sp.Matrix, sp.Matrix]:
        """(σ₁, σ₂) = (∂₁σ, ∂₂σ)."""
        return tuple(self.sigma.diff(x) for x in self.coords)

    @cached_property
    def _cross(self) -> sp.Matrix:
        s1, s2 = self.tangents
        return s1.cross(s2)

    @cached_property
    def area_element(self):
        """|σ₁ × σ₂| = √det(a_αβ)."""
        if self._area_element is not None:
            return self._area_element
        return sp.sqrt(sp.factor(simp(self._cross.dot(self._cross))))

    @cached_property
    def normal(self) -> sp.Matrix:
        """N = (σ₁ × σ₂)/|σ₁ × σ₂|."""
        return (self._cross / self.area_element).applyfunc(simp)

    @cached_property
    def metric(self) -> sp.Matrix:
        """a_αβ = σ_α · σ_β."""
        t = self.tangents
        return sp.Matrix(2, 2, lambda i, j: simp(t[i].dot(t[j])))

    @cached_property
    def metric_inv(self) -> sp.Matrix:
        """a^αβ."""
        return self.metric.inv().applyfunc(simp)

    @cached_property
    def second_form(self) -> sp.Matrix:
        """b_αβ = N · ∂_αβ σ."""
        n = self.normal
        return sp.Matrix(2, 2, lambda i, j: simp(n.dot(self.tangents[i].diff(self.coords[j]))))

    @cached_property
    def second_form_mixed(self) -> sp.Matrix:
        """b^α_β = a^αγ b_γβ (row α, column β)."""
        return (self.metric_inv * self.second_form).applyfunc(simp)

    @cached_property
    def christoffel(self) -> tuple:
        """Γ^γ_αβ as ``christoffel[γ][α][β]``."""
        a_, ainv = self.metric, self.metric_inv
        da = [[[self.d(a_[i, j], k) for k in range(2)] for j in range(2)] for i in range(2)]

        def gamma(g, al, be):
            s = sum(
                ainv[g, dl] * (da[dl][be][al] + da[dl][al][be] - da[al][be][dl]) for dl in range(2)
            )
            return simp(s / 2)

        return tuple(
            tuple(tuple(gamma(g, al, be) for be in range(2)) for al in range(2)) for g in range(2)
        )

    @cached_property
    def gaussian_curvature(self):
        """K = det(b_αβ)/det(a_αβ)."""
        return simp(self.second_form.det() / self.metric.det())

    @cached_property
    def mean_curvature(self):
        """H = ½ b^α_α."""
        return simp(self.second_form_mixed.trace() / 2)

    def lower(self, u):
        """u_α = a_αβ u^β."""
        return tuple(sum(self.metric[i, j] * u[j] for j in range(2)) for i in range(2))

    def raise_index(self, w):
        """w^α = a^αβ w_β."""
        return tuple(sum(self.metric_inv[i, j] * w[j] for j in range(2)) for i in range(2))

    def covariant_derivative(self, u) -> sp.Matrix:
        """∇_α u^β = ∂_α u^β + Γ^β_αγ u^γ of a contravariant field; entry [α, β]."""
        G = self.christoffel
        return sp.Matrix(
            2,
            2,
            lambda al, be: self.d(u[be], al) + sum(G[be][al][g] * u[g] for g in range(2)),
        )

    def divergence(self, T) -> tuple:
        """∇_α T^αβ = ∂_α T^αβ + Γ^α_αγ T^γβ + Γ^β_αγ T^αγ of a contravariant 2-tensor."""
        G = self.christoffel
        r = range(2)
        return tuple(
            sum(self.d(T[al, be], al) for al in r)
            + sum(G[al][al][g] * T[g, be] for al in r for g in r)
            + sum(G[be][al][g] * T[al, g] for al in r for g in r)
            for be in r
        )

    def components(self, vector) -> tuple:
        """(v¹, v², v³) with vector = v^α σ_α + v³ N (v^α contravariant)."""
        v = sp.Matrix(vector)
        cov = [v.dot(t) for t in self.tangents]
        return tuple(simp(e) for e in self.raise_index(cov)) + (simp(v.dot(self.normal)),)


def paper_profile(x=x1):
    """φ(x¹) = r₀ − 16c(x¹/l − ½)⁴ (Section 2.3)."""
    return r0 - 16 * c * (x / ell - sp.Rational(1, 2)) ** 4


def revolution_surface(profile=None, coords=(x1, x2)) -> Surface:
    """σ = (x¹, φ(x¹) sin x², φ(x¹) cos x²) (Section 2.3), φ = `paper_profile` by default.

    ``profile`` may be any expression in x¹, e.g. an undefined ``Function('phi')(x1)``. The area
    element φ(1 + φ'²)^{1/2} assumes φ > 0 (true for the paper's φ when c < r₀).
    """
    xa, xb = coords
    phi = paper_profile(xa) if profile is None else sp.sympify(profile)
    area = phi * sp.sqrt(1 + sp.diff(phi, xa) ** 2)
    return Surface((xa, phi * sp.sin(xb), phi * sp.cos(xb)), coords, area_element=area)


def cylinder(radius=a, coords=(x1, x2)) -> Surface:
    """σ = (x, a sin θ, a cos θ), the cylinder r = a in coordinates (x, θ) (Section 3)."""
    return revolution_surface(radius, coords)
