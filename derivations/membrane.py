"""Section 2 (Eqs. 2–10): a dynamic membrane on a static rigid surface of revolution, in SymPy.

Surface σ = (x¹, φ sin x², φ cos x²), x¹ ∈ (0, l), x² ∈ (−π/2, −π/2 + θ) for the arc of contact
θ (the paper's π/2), φ = r₀ − 16c(x¹/l − ½)⁴,
ψ₁ = (1 + φ'²)^{1/2}, ψ₂ = φ, a_αβ = diag(ψ₁², ψ₂²), outward unit normal N (`surface.py`).
Unknowns: the residual displacement u^α(x¹, x²) (contravariant). Steady motion: ∂_tt u = 0,
∂_t u = v = (0, V/ψ₂).

`Membrane` holds the derivation (valid for any profile φ, by default an undefined φ(x¹));
`Printed` transcribes the component forms the paper prints in Section 2.3. `membrane_equations`
gives both, with the paper's φ substituted, in the shared `EquationSet` format, and
`integral_relation` the two closures that fix ν_F (`CLOSURES`: the derived balance, the printed
relation (10)); other readings of the tangential operator are `derivations.readings`. Building
a `Membrane` from cold takes about a second; results are cached per profile.
"""

from __future__ import annotations

from functools import cache, cached_property

import sympy as sp

from derivations.jet import EquationSet
from derivations.surface import c, ell, paper_profile, r0, revolution_surface, simp, x1, x2

u1 = sp.Function("u1")(x1, x2)
u2 = sp.Function("u2")(x1, x2)
U = (u1, u2)
Lambda, mu, rho, g, V, nu_F, tau0, tau_max, eps = sp.symbols(
    "Lambda mu rho g V nu_F tau0 tau_max eps"
)  # Λ, μ: the plane-stress moduli of `derivations.elasticity`
PHI = sp.Function("phi")(x1)
arc = sp.Symbol("arc", positive=True)  # the arc of contact θ ∈ (0, π]

# Edges of ω = (0, l) × (−π/2, −π/2 + θ): (k of the edge x^k = const, outward sign, applied
# normal traction). ∂ω_f = {0, l} × (−π/2, −π/2 + θ) is represented by x¹ = l: on x¹ = 0 the normal
# component is the same and the shear component changes sign, so the residuals are equivalent.
EDGES = {
    "T0": (1, -1, tau0),  # ∂ω_T0 = [0, l] × {−π/2}
    "Tmax": (1, 1, tau_max),  # ∂ω_Tmax = [0, l] × {−π/2 + θ}
    "free": (0, 1, 0),  # ∂ω_f
}
# the equations hold pointwise and do not depend on θ; only the domain and the edge terms of
# compatibility (5) do (and those not for the rotation w = ∂₂, whose w² = 1 on both edges)
EDGE_X2 = {"T0": -sp.pi / 2, "Tmax": -sp.pi / 2 + arc}
ROTATION = (sp.Integer(0), sp.Integer(1))  # w^α of the rotation about the axis
# the residual keys: the tangential equations (2), and per edge (normal − τ, shear)
EQUATION_NAMES = {"interior": ("tangential_1", "tangential_2"),
                  **{edge: ("normal", "shear") for edge in EDGES}}


def slip_size(speed2, regularised=False):
    """|u| = (u_α u^α)^{1/2}, or, regularised (Eqs. 6–7), ε where |u| < ε: written
    (max(u_α u^α, ε²))^{1/2}, whose generated code, unlike a Piecewise's, evaluates no branch
    singular at u = 0 (its derivative is a Heaviside factor, not a select over |u|^{-3})."""
    if regularised:
        return sp.sqrt(sp.Max(speed2, eps**2))
    return sp.sqrt(speed2)


def friction_law(u, speed2, f3, regularised=False):
    """f^β = −ν_F u^β (u_α u^α)^{-1/2} f³ (Eq. 8), or its regularisation (Eqs. 6–7)."""
    return tuple(-nu_F * ui * f3 / slip_size(speed2, regularised) for ui in u)


class Membrane:
    """The derivation of Section 2.2 on the surface of revolution with profile ``phi``."""

    def __init__(self, phi=PHI):
        self.phi = phi
        self.surface = revolution_surface(phi)
        self.psi = (sp.sqrt(1 + phi.diff(x1) ** 2), phi)
        if self.surface.metric != sp.diag(self.psi[0] ** 2, self.psi[1] ** 2):
            raise ValueError("metric is not diag(ψ₁², ψ₂²)")

    def grad(self, w=U) -> sp.Matrix:
        """∇_α w^β, entry [α, β]."""
        return self.surface.covariant_derivative(w)

    def strain(self, w=U) -> sp.Matrix:
        """ε_αβ(w) = ½(a_αγ ∇_β w^γ + a_βγ ∇_α w^γ)."""
        return self.strain_from_grad(self.grad(w))

    def strain_from_grad(self, D) -> sp.Matrix:
        """½(a_αγ D[β, γ] + a_βγ D[α, γ]) of a gradient D[α, β] = ∇_α w^β."""
        a_ = self.surface.metric
        return sp.Matrix(
            2,
            2,
            lambda i, j: sum(a_[i, k] * D[j, k] + a_[j, k] * D[i, k] for k in range(2)) / 2,
        )

    @cached_property
    def divergence_u(self):
        """∇_α u^α."""
        return self.grad().trace()

    @cached_property
    def stress(self) -> sp.Matrix:
        """τ^αβ = Λ a^αβ a^γδ ε_γδ + 2μ a^αγ a^βδ ε_γδ (plane stress)."""
        return self.stress_from_grad(self.grad())

    def stress_from_grad(self, D) -> sp.Matrix:
        """τ^αβ of the strain `strain_from_grad` (D) of a gradient D[α, β]."""
        ai, e = self.surface.metric_inv, self.strain_from_grad(D)
        tr = sum(ai[i, j] * e[i, j] for i in range(2) for j in range(2))
        mixed = ai * e * ai
        return sp.Matrix(2, 2, lambda i, j: Lambda * ai[i, j] * tr + 2 * mu * mixed[i, j])

    @cached_property
    def div_stress(self) -> tuple:
        """∇_α τ^αβ."""
        return self.surface.divergence(self.stress)

    @cached_property
    def laplacian(self) -> tuple:
        """Δu^β = ∇_α ∇^α u^β (rough Laplacian)."""
        ai, D = self.surface.metric_inv, self.grad()
        return self.surface.divergence(ai * D)

    def d_up(self, f) -> tuple:
        """∂^β f = a^βγ ∂_γ f."""
        return self.surface.raise_index([f.diff(x) for x in (x1, x2)])

    @cached_property
    def J(self) -> tuple:
        """Gravity (0, 0, −g)_E = g J in the basis (σ₁, σ₂, N)."""
        return self.surface.components((0, 0, -1))

    @cached_property
    def v(self) -> tuple:
        """Velocity v^α = (0, V/ψ₂)."""
        return (0, V / self.psi[1])

    def _quadratic(self, M, w):
        return sum(M[i, j] * w[i] * w[j] for i in range(2) for j in range(2))

    @cached_property
    def acceleration(self) -> tuple:
        """Γ^β_αγ v^α v^γ (tangential part of Eq. 2's right-hand side, ÷ ϱ)."""
        G = self.surface.christoffel
        return tuple(simp(self._quadratic(sp.Matrix(G[b]), self.v)) for b in range(2))

    @cached_property
    def normal_acceleration(self):
        """b_αγ v^α v^γ (Eq. 3's right-hand side, ÷ ϱ)."""
        return simp(self._quadratic(self.surface.second_form, self.v))

    @cached_property
    def normal_stress(self):
        """b_αγ τ^αγ."""
        b_ = self.surface.second_form
        return sum(b_[i, j] * self.stress[i, j] for i in range(2) for j in range(2))

    @cached_property
    def f3(self):
        """Normal reaction from Eq. (3): f³ = ϱ b_αγ v^α v^γ − b_αγ τ^αγ − ϱ g J³."""
        return rho * self.normal_acceleration - self.normal_stress - rho * g * self.J[2]

    @cached_property
    def speed2(self):
        """u_α u^α."""
        return sum(lo * up for lo, up in zip(self.surface.lower(U), U, strict=True))

    def tangential(self, f, elastic=None) -> tuple:
        """Eq. (2), steady: ∇_α τ^αβ + f^β + ϱ g J^β − ϱ Γ^β_αγ v^α v^γ (``elastic``: a
        reading of ∇_α τ^αβ, `derivations.readings`; default the derived one)."""
        elastic = self.div_stress if elastic is None else elastic
        return tuple(
            elastic[b] + f[b] + rho * g * self.J[b] - rho * self.acceleration[b]
            for b in range(2)
        )

    def edge_traction(self, k, sign) -> tuple:
        """(normal, shear) physical components of t^β = n_α τ^αβ on the edge x^k = const with
        outward unit conormal n_α = sign ψ_k δ_αk; shear along the unit tangent σ_j/ψ_j."""
        j = 1 - k
        t_k = sign * self.psi[k] * self.stress[k, k]
        t_j = sign * self.psi[k] * self.stress[k, j]
        return (sign * self.psi[k] * t_k, self.psi[j] * t_j)

    @cached_property
    def boundaries(self) -> dict:
        """n_α τ^αβ = τ₀^β (Eq. 4) as (normal − τ, shear) on ∂ω_T0, ∂ω_Tmax, ∂ω_f; τ₀ is the
        outward normal traction τ₀ (resp. τ_max, 0) of the physical (unit-vector) frame."""
        out = {}
        for name, (k, sign, tau) in EDGES.items():
            normal, shear = self.edge_traction(k, sign)
            out[name] = (normal - tau, shear)
        return out

    def is_killing(self, w) -> bool:
        """ε(w) = 0."""
        return all(simp(e) == 0 for e in self.strain(w))

    def compatibility(self, w, f) -> dict:
        """Integrands of Eq. (5) for a Killing field w^α, shear force f^β (area element ψ₁ψ₂):
        ``edge`` over x¹ ∈ (0, l) (τ₀^β w_β ds on ∂ω_Tmax and ∂ω_T0; ∂ω_f is traction-free),
        ``body`` (f^β + ϱ g J^β − ϱ Γ^β_αγ v^α v^γ) w_β over ω."""
        psi1, psi2 = self.psi
        w2 = {name: sp.sympify(w[1]).subs(x2, val) for name, val in EDGE_X2.items()}
        edge = tau_max * psi1 * psi2 * w2["Tmax"] - tau0 * psi1 * psi2 * w2["T0"]
        w_low = self.surface.lower(w)
        force = [f[b] + rho * g * self.J[b] - rho * self.acceleration[b] for b in range(2)]
        body = sum(fb * wb for fb, wb in zip(force, w_low, strict=True)) * psi1 * psi2
        return {"edge": edge, "body": body}


class Printed:
    """Section 2.3 as printed, transcribed (``Γ^2_22 u^2`` in ∇₂u² and the ``Γ^2_21 u^1`` of
    the normal equation and boundary rows read literally; Γ²₂₂ = 0 and Γ¹₂₂ = −ψ₁⁻²ψ₂²Γ²₂₁ as
    implied by F_[I] and the printed ∇₂u¹; Δ is read as ∇_α(a^αγ ∇_γ u^β) built from the printed
    ∇_γ u^β, ∂^β = a^βγ ∂_γ)."""

    def __init__(self, phi=PHI):
        self.phi = phi
        dphi = phi.diff(x1)
        psi1, psi2 = sp.sqrt(1 + dphi**2), phi
        self.psi = (psi1, psi2)
        self.G111 = psi1.diff(x1) / psi1
        self.G221 = psi2.diff(x1) / psi2
        self.G222 = sp.Integer(0)
        self.G122 = -(psi1**-2) * psi2**2 * self.G221
        self.b11 = phi.diff(x1, 2) / (psi1 * (1 + dphi**2))  # F_[II]^1_1
        self.b22 = -1 / (psi2 * sp.sqrt(1 + dphi**2))  # F_[II]^2_2
        self.J = (-dphi * psi1**-2 * sp.cos(x2), sp.sin(x2) / phi, -sp.cos(x2) / psi1)
        d1, d2 = (lambda e: e.diff(x1)), (lambda e: e.diff(x2))
        self.grad = sp.Matrix(
            [
                [d1(u1) + self.G111 * u1, d1(u2) + self.G221 * u2],
                [d2(u1) - psi1**-2 * psi2**2 * self.G221 * u2, d2(u2) + self.G222 * u2],
            ]
        )
        self.e11 = d1(u1) + self.G111 * u1  # the normal equation's and boundaries' groups
        self.e22 = d2(u2) + self.G221 * u1
        self.membrane = membrane(phi)

    @cached_property
    def tangential_elastic(self) -> tuple:
        """(Λ + μ) ∂^β(∇_α u^α) + μ Δu^β."""
        surf = self.membrane.surface
        lap = surf.divergence(surf.metric_inv * self.grad)
        d_div = self.membrane.d_up(self.grad.trace())
        return tuple((Lambda + mu) * d_div[b] + mu * lap[b] for b in range(2))

    @cached_property
    def rhs(self) -> tuple:
        """−ϱ ψ₁⁻² Γ²₂₁ V² and 0."""
        return (-rho * self.psi[0] ** -2 * self.G221 * V**2, sp.Integer(0))

    def tangential(self, f, elastic=None) -> tuple:
        """(Λ + μ)∂^β(∇_αu^α) + μΔu^β + ϱgJ^β + f^β − (right-hand side) (``elastic``: another
        reading of the first two terms)."""
        elastic = self.tangential_elastic if elastic is None else elastic
        return tuple(elastic[b] + rho * g * self.J[b] + f[b] - self.rhs[b] for b in range(2))

    @cached_property
    def normal_stress(self):
        """((Λ+2μ)e₁₁ + Λe₂₂) F^1_1 + (Λe₁₁ + (Λ+2μ)e₂₂) F^2_2."""
        L2 = Lambda + 2 * mu
        return (L2 * self.e11 + Lambda * self.e22) * self.b11 + (
            Lambda * self.e11 + L2 * self.e22
        ) * self.b22

    @cached_property
    def f3(self):
        """f³ from the printed normal equation."""
        return rho * self.b22 * V**2 - self.normal_stress - rho * g * self.J[2]

    @cached_property
    def shear(self):
        """(ψ₁)² ∂₂u¹ + (ψ₂)² ∂₁u² (printed zero-Robin on ∂ω)."""
        return self.psi[0] ** 2 * u1.diff(x2) + self.psi[1] ** 2 * u2.diff(x1)

    @cached_property
    def boundaries(self) -> dict:
        """Printed rows, as residuals (normal, shear)."""
        L2 = Lambda + 2 * mu
        along_x2 = Lambda * self.e11 + L2 * self.e22
        return {
            "T0": (along_x2 - tau0, self.shear),
            "Tmax": (along_x2 - tau_max, self.shear),
            "free": (L2 * self.e11 + Lambda * self.e22, self.shear),
        }

    def integral_relation(self) -> dict:
        """Eq. (10): (τmax − τ0)∫ψ₁ψ₂dx¹ + ϱ∫(gJ^αψ_α + ψ₁⁻¹Γ²₂₁V²)ψ₁ψ₂ − √2ν_F∫f³ψ₁ψ₂ = 0."""
        psi1, psi2 = self.psi
        area = psi1 * psi2
        return {
            "edge": (tau_max - tau0) * area,
            "body": rho
            * (g * (self.J[0] * psi1 + self.J[1] * psi2) + self.G221 * V**2 / psi1)
            * area,
            "friction": sp.sqrt(2) * self.f3 * area,
        }


@cache
def membrane(phi=PHI) -> Membrane:
    """Cached `Membrane` for the profile ``phi``."""
    return Membrane(phi)


@cache
def printed(phi=PHI) -> Printed:
    """Cached `Printed` for the profile ``phi``."""
    return Printed(phi)


def killing_fields_cylinder():
    """For c = 0 (ψ₁ = 1, ψ₂ = r₀) ε(w) = 0 also has the axial translation (1, 0) and the
    in-surface rotation (−r₀x², x¹/r₀): the kernel is three-dimensional."""
    return [ROTATION, (sp.Integer(1), sp.Integer(0)), (-r0 * x2, x1 / r0)]


def _concrete(expr):
    """Substitute the paper's φ = r₀ − 16c(x¹/l − ½)⁴ for the undefined φ(x¹)."""
    return sp.sympify(expr).subs(PHI, paper_profile()).doit()


def _derived_integrand(m: Membrane, regularised):
    """Eq. (5) with w = ROTATION and f^β w_β = −ν_F f³ u^β w_β/|u| (Eq. 8)."""
    comp = m.compatibility(ROTATION, (0, 0))
    along = sum(ub * wb for ub, wb in zip(U, m.surface.lower(ROTATION), strict=True))
    friction = m.f3 * along / slip_size(m.speed2, regularised) * m.psi[0] * m.psi[1]
    return {"edge": comp["edge"], "body": comp["body"], "friction": friction}


def _check(name, value, allowed):
    if value not in allowed:
        raise ValueError(f"{name} must be one of {allowed}, not {value!r}")


# the global balance that fixes ν_F: Eq. (5) with the rotation w = ∂₂ as derived, or the
# printed relation (10) with its √2
CLOSURES = ("derived_balance", "eq10_sqrt2")


def integral_relation(closure: str = "derived_balance", regularised: bool = False) -> dict:
    """Integrands of the global balance that fixes ν_F (``closure``: Eq. 5 with the rotation
    w = ∂₂ as derived, or Eq. 10 as printed), paper's φ: ∫₀ˡ edge dx¹ + ∬_ω body dx¹dx² −
    ν_F ∬_ω friction dx¹dx² = 0, so ν_F = (∫edge + ∬body)/∬friction."""
    _check("closure", closure, CLOSURES)
    if closure == "eq10_sqrt2":
        out = printed().integral_relation()
    else:
        out = _derived_integrand(membrane(), regularised)
    return {k: _concrete(v) for k, v in out.items()}


def closure_extras(regularised: bool = False) -> dict:
    """The integrands of every closure, keyed ``<closure>_<edge|body|friction>``."""
    return {f"{closure}_{k}": v for closure in CLOSURES
            for k, v in integral_relation(closure, regularised).items()}  # fmt: skip


def strain_extras(m: Membrane) -> dict:
    """``strain_<α><β>`` = ε^α_β, the mixed strain: its eigenvalues are the principal strains
    (for the small-strain check of `model.membrane.admissibility`)."""
    mixed = m.surface.metric_inv * m.strain()
    return {f"strain_{a + 1}{b + 1}": mixed[a, b] for a in range(2) for b in range(2)}


@cache
def membrane_equations(variant: str = "derived", regularised: bool = False) -> EquationSet:
    """The Section 2.3 membrane as an `EquationSet` (paper's φ substituted).

    interior (``tangential_1``, ``tangential_2``): the two tangential equations (2), f^β
    eliminated by the friction law (8) (or its regularisation (6)–(7)) and f³ by the normal
    equation (3). boundaries ``T0``, ``Tmax``, ``free``: (``<edge>_normal``,
    ``<edge>_shear``) = (normal − τ, shear) physical components of n_α τ^αβ − τ₀^β (printed:
    the rows of Section 2.3). extras: ``f3``, ``f1``, ``f2`` (friction force f^β), the mixed
    strain ``strain_<α><β>`` = ε^α_β (for the small-strain check) and the ν_F-balance
    integrands of every closure (`closure_extras`: ``derived_balance_edge``, …,
    ``eq10_sqrt2_friction``; the solver integrates those of its ``closure``).
    """
    _check("variant", variant, ("derived", "printed"))
    m = membrane()
    source = m if variant == "derived" else printed()
    f = friction_law(U, m.speed2, source.f3, regularised)
    interior = source.tangential(f)
    boundaries = source.boundaries
    extras = {"f3": source.f3, "f1": f[0], "f2": f[1], **strain_extras(m),
              **closure_extras(regularised)}
    params = [Lambda, mu, rho, g, V, nu_F, c, r0, ell, tau0, tau_max]
    if regularised:
        params.append(eps)
    return EquationSet(
        name=f"membrane_{variant}" + ("_regularised" if regularised else ""),
        coords=(x1, x2),
        unknowns=U,
        params=tuple(params),
        interior=tuple(_concrete(e) for e in interior),
        boundaries={k: tuple(_concrete(e) for e in v) for k, v in boundaries.items()},
        extras={k: _concrete(v) for k, v in extras.items()},
        names=EQUATION_NAMES,
    )
