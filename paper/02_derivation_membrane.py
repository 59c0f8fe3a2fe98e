# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Sections 2.2–2.3 — The belt-friction membrane, derived in SymPy
#
# A membrane moves at constant speed $V$ over a static rigid surface $\sigma(x^1, x^2)$. The
# paper's governing equations are the tangential and normal momentum balances (2), (3),
#
# $$\nabla_\alpha \tau^{\alpha\beta} + f^\beta + \varrho g J^\beta
#   = \varrho\,\Gamma^\beta_{\alpha\gamma} v^\alpha v^\gamma, \qquad
#   b_{\alpha\gamma}\tau^{\alpha\gamma} + f^3 + \varrho g J^3 = \varrho\, b_{\alpha\gamma}
#   v^\alpha v^\gamma,$$
#
# (steady: $\partial_{tt}u = 0$, $\partial_t u = v$), the traction conditions (4)
# $n_\alpha\tau^{\alpha\beta} = \tau_0^\beta$, Coulomb's slip law (8)
# $f^\beta = -\nu_F u^\beta (u_\alpha u^\alpha)^{-1/2} f^3$, and the compatibility condition (5)
# of the pure-traction problem, which fixes $\nu_F$. Section 2.3 specialises to the surface
# of revolution $\sigma = (x^1, \varphi\sin x^2, \varphi\cos x^2)$,
# $\varphi = r_0 - 16c(x^1/l - \tfrac12)^4$, and prints the components. Here every
# component is derived (`derivations/surface.py`, `derivations/membrane.py`) and set beside
# the printed one (`Printed`, transcribed literally); `tests/test_membrane_derivation.py`
# holds each comparison and `paper/errata.md` records the disagreements. The derivation is
# done for an undefined profile $\varphi(x^1)$, so agreement holds for every $\varphi$.

# %% tags=["remove-cell"]
# The notebook reads config/, data/ and results/ by paths from the repository root: it runs
# there wherever it is opened (paper/ in Jupyter, the root in the workflow).
import os
import sys
from pathlib import Path

ROOT = next(p for p in (Path.cwd(), *Path.cwd().parents) if (p / "Snakefile").is_file())
os.chdir(ROOT)
sys.path.insert(0, str(ROOT))

# %% tags=["hide-input"]
import time

import numpy as np
import sympy as sp
from IPython.display import Math, display

from derivations import belt
from derivations import membrane as M
from derivations.membrane import Lambda, V, mu, rho, u1, u2
from derivations.surface import c, ell, paper_profile, r0, simp, x1, x2

start = time.perf_counter()
equation_sets = {v: M.membrane_equations(v) for v in ("derived", "printed")}
print(f"cold build of both equation sets: {time.perf_counter() - start:.2f} s")
m, pr = M.membrane(), M.printed()
surf = m.surface
psi1, psi2 = m.psi


def show(label, expr):
    display(Math(label + " = " + sp.latex(expr)))


def compare(label, derived, printed_):
    """Derived, printed, and their difference (printed − derived)."""
    diff = simp(sp.expand(printed_ - derived))
    display(
        Math(
            rf"{label}:\quad \text{{derived}}\ {sp.latex(derived)},\quad"
            rf"\text{{printed}} - \text{{derived}} = {sp.latex(diff)}"
        )
    )
    return diff


# %% [markdown]
# ## The surface
#
# $N = \sigma_1\times\sigma_2/|\sigma_1\times\sigma_2|$ is the *outward* normal; the first
# fundamental form is $\mathrm{diag}(\psi_1^2, \psi_2^2)$ with
# $\psi_1 = (1 + \varphi'^2)^{1/2}$, $\psi_2 = \varphi$, as printed.

# %%
show(r"N", surf.normal.T)
show(r"a_{\alpha\beta}", surf.metric)
show(r"b_{\alpha\beta}", surf.second_form)
show(r"K", surf.gaussian_curvature)
show(r"H = \tfrac12 b^\alpha_\alpha", surf.mean_curvature)

# %% [markdown]
# The printed second-fundamental-form entries (garbled to $F_{[11]}^1$, $F_{[11]}^2$) are the
# mixed components $b^1{}_1$, $b^2{}_2$; the Christoffel symbols are as printed ($\Gamma^2_{22}
# = 0$ and $\Gamma^1_{22} = -\psi_1^{-2}\psi_2^2\Gamma^2_{21}$ are implied by the printed
# $\nabla_2 u^1$). $K = -\varphi''/(\varphi\psi_1^4)$: zero for $c = 0$, positive (barrel) for
# $c > 0$, negative (saddle) for $c < 0$. With the outward $N$, $H < 0$ on the cylinder.

# %%
G = surf.christoffel
compare(r"b^1{}_1", surf.second_form_mixed[0, 0], pr.b11)
compare(r"b^2{}_2", surf.second_form_mixed[1, 1], pr.b22)
compare(r"\Gamma^1_{11}", G[0][0][0], pr.G111)
compare(r"\Gamma^2_{21}", G[1][1][0], pr.G221)
compare(r"\Gamma^2_{22}", G[1][1][1], pr.G222)
_ = compare(r"\Gamma^1_{22}", G[0][1][1], pr.G122)

# %% [markdown]
# ## Covariant derivatives, strain and stress
#
# $\nabla_\alpha u^\beta = \partial_\alpha u^\beta + \Gamma^\beta_{\alpha\gamma}u^\gamma$. Three
# of the four printed components agree; the printed $\nabla_2 u^2 = \partial_2 u^2 +
# \Gamma^2_{22}u^2$ lacks $\Gamma^2_{21}u^1$ (erratum). The printed normal equation and
# boundary rows do use $\partial_2 u^2 + \Gamma^2_{21}u^1$, i.e. the correct $\nabla_2 u^2$.

# %%
D = m.grad()
for i, j in [(0, 0), (0, 1), (1, 0), (1, 1)]:
    _ = compare(rf"\nabla_{i + 1} u^{j + 1}", D[i, j], pr.grad[i, j])

# %% [markdown]
# Strain $\varepsilon_{\alpha\beta} = \tfrac12(a_{\alpha\gamma}\nabla_\beta u^\gamma +
# a_{\beta\gamma}\nabla_\alpha u^\gamma)$ and plane stress $\tau^{\alpha\beta} =
# \Lambda a^{\alpha\beta}a^{\gamma\delta}\varepsilon_{\gamma\delta} + 2\mu a^{\alpha\gamma}
# a^{\beta\delta}\varepsilon_{\gamma\delta}$, $\Lambda = 2\lambda\mu/(\lambda + 2\mu)$:

# %%
show(r"\varepsilon_{12}", sp.factor(simp(m.strain()[0, 1])))
show(r"\psi_1^2\tau^{11}", sp.collect(simp(psi1**2 * m.stress[0, 0]), Lambda))
show(r"\psi_2^2\tau^{22}", sp.collect(simp(psi2**2 * m.stress[1, 1]), Lambda))

# %% [markdown]
# ## Divergence of the stress: the curvature term
#
# $\nabla_\alpha\tau^{\alpha\beta} = \Lambda\nabla^\beta(\nabla_\alpha u^\alpha) +
# \mu(\nabla_\alpha\nabla^\alpha u^\beta + \nabla_\alpha\nabla^\beta u^\alpha)$ and, on a
# surface, $\nabla_\alpha\nabla^\beta u^\alpha = \nabla^\beta\nabla_\alpha u^\alpha +
# K u^\beta$ (the Ricci tensor of a surface is $K a_{\alpha\beta}$), so
#
# $$\nabla_\alpha\tau^{\alpha\beta} = (\Lambda + \mu)\partial^\beta(\nabla_\alpha u^\alpha)
#   + \mu\Delta u^\beta + \mu K u^\beta .$$
#
# The paper prints the first two terms only. Below: the derived divergence minus the printed
# form (with correct $\nabla$), which is $\mu K u^\beta$, and then the printed operator built
# literally (with the printed $\nabla_2 u^2$) minus the derived divergence.

# %%
K = surf.gaussian_curvature
d_div = m.d_up(m.divergence_u)
for b in range(2):
    without_K = (Lambda + mu) * d_div[b] + mu * m.laplacian[b]
    show(
        rf"\nabla_\alpha\tau^{{\alpha{b + 1}}} - (\text{{printed form}})",
        sp.factor(simp(sp.expand(m.div_stress[b] - without_K))),
    )
for b in range(2):
    show(
        rf"(\text{{printed, literal}})^{b + 1} - \nabla_\alpha\tau^{{\alpha{b + 1}}}",
        sp.collect(
            simp(sp.expand(pr.tangential_elastic[b] - m.div_stress[b])),
            [u1, u2, u1.diff(x1), u1.diff(x2)],
            sp.factor,
        ),
    )

# %% [markdown]
# All of these vanish for $c = 0$ ($\Gamma^2_{21} = K = 0$), i.e. at the paper's baseline and
# in Figures 4–5; they matter for Figures 6–7.
#
# ## Gravity, velocity and the normal reaction
#
# Gravity $(0, 0, -g)_E = gJ$ in the basis $(\sigma_1, \sigma_2, N)$, the velocity
# $v = (0, V/\psi_2)$, and the accelerations $\Gamma^\beta_{\alpha\gamma}v^\alpha v^\gamma$,
# $b_{\alpha\gamma}v^\alpha v^\gamma$ all agree with the print (the printed right-hand side
# $-\varrho\psi_1^{-2}\Gamma^2_{21}V^2$ is $\varrho\Gamma^1_{\alpha\gamma}v^\alpha v^\gamma$).

# %%
for i in range(3):
    compare(rf"J^{i + 1}", m.J[i], pr.J[i])
compare(
    r"\varrho\Gamma^\beta_{\alpha\gamma}v^\alpha v^\gamma",
    sp.Matrix(m.acceleration).T * rho,
    sp.Matrix(pr.rhs).T,
)
compare(r"b_{\alpha\gamma}v^\alpha v^\gamma", m.normal_acceleration, pr.b22 * V**2)
_ = compare(r"f^3", m.f3, pr.f3)

# %% [markdown]
# So the printed normal equation is Eq. (3) exactly, reading its "$\Gamma^2_{21}u^1$" with
# $u^1$. The friction force is (8) with this $f^3$; `membrane_equations` eliminates $f^\beta$
# and $f^3$ from the tangential equations (or uses the regularisation (6)–(7), $|u| \to
# \varepsilon$ where $|u| < \varepsilon$).
#
# ## Boundary conditions
#
# On the edge $x^k = $ const with outward unit conormal $n_\alpha = \pm\psi_k\delta_{\alpha k}$,
# the traction $t^\beta = n_\alpha\tau^{\alpha\beta}$ has the physical normal component
# $\psi_k^2\tau^{kk}$ and shear $\pm\psi_1\psi_2\tau^{12}$. With $\tau_0^\beta$ contravariant,
# $n_\alpha\tau^{\alpha 2} = \tau_0^2$ on $\partial\omega_{T_{\max}}$ means
# $\psi_2\tau^{22} = \tau_{\max}/\psi_2$, i.e. the printed row
# $\Lambda\nabla_1u^1 + (\Lambda + 2\mu)\nabla_2u^2 = \tau_{\max}$; the shear is
# $\mu(\psi_1^2\partial_2u^1 + \psi_2^2\partial_1u^2)/(\psi_1\psi_2)$ (the Christoffel terms
# cancel), the printed zero-Robin row up to the factor.

# %%
for name in ("T0", "Tmax", "free"):
    normal, shear = m.boundaries[name]
    p_normal, p_shear = pr.boundaries[name]
    compare(rf"\text{{{name}: normal}}", normal, p_normal)
    show(rf"\text{{{name}: shear / printed zero-Robin}}", simp(shear / p_shear))

# %% [markdown]
# ## Killing fields and the compatibility condition
#
# The pure-traction problem is solvable only if the loads balance on every $w$ with
# $\varepsilon(w) = 0$ (Eq. 5). A Killing field preserves $K$, so $w^\alpha\partial_\alpha K
# = w^1\partial_1 K = 0$; for $c \neq 0$, $\partial_1 K \not\equiv 0$ forces $w^1 = 0$, and then
# $\varepsilon(0, w^2) = 0$ forces $w^2$ constant: the rotation $w = \partial_2$ is the only
# one. For $c = 0$ (flat cylinder, $\psi_1 = 1$, $\psi_2 = r_0$) there are three.

# %%
W = sp.Function("W")(x1, x2)
show(r"\partial_1 K", sp.factor(simp(K.diff(x1))))
show(r"\varepsilon(0, W)", m.strain((0, W)).applyfunc(simp))
print("rotation (0, 1) Killing for every phi:", m.is_killing(M.ROTATION))
cyl = M.membrane(paper_profile().subs(c, 0))
print(
    "c = 0 Killing fields",
    M.killing_fields_cylinder(),
    ":",
    [cyl.is_killing(w) for w in M.killing_fields_cylinder()],
)

# %% [markdown]
# With $w = \partial_2$ ($w_\alpha = (0, \psi_2^2)$), the traction $\tau_{\max}$ on
# $x^2 = 0$, $\tau_0$ on $x^2 = -\pi/2$ (both outward, physical) and free edges
# $x^1 \in \{0, l\}$, Eq. (5) with (8) becomes
#
# $$(\tau_{\max} - \tau_0)\int_0^l\psi_1\psi_2\,dx^1 + \varrho g\int_\omega J^2\psi_2^2\,
#   \psi_1\psi_2 - \nu_F\int_\omega f^3\,\frac{u^\beta w_\beta}{|u|}\,\psi_1\psi_2 = 0,$$
#
# with no velocity term ($\Gamma^2_{\alpha\gamma}v^\alpha v^\gamma = 0$). The printed (10)
# has body $\varrho(gJ^\alpha\psi_\alpha + \psi_1^{-1}\Gamma^2_{21}V^2)\psi_1\psi_2$ and
# $\sqrt2\nu_F f^3\psi_1\psi_2$: that is (5) with $w_\alpha = (\psi_1, \psi_2)$, of norm
# $\sqrt 2$, and $u$ assumed parallel to $w$; this $w$ is a Killing field only for $c = 0$.

# %%
ir_d = M._derived_integrand(m, False)
ir_p = pr.integral_relation()
for key in ("edge", "body"):
    show(rf"\text{{derived {key}}}", simp(ir_d[key]))
    show(rf"\text{{printed {key}}}", simp(ir_p[key]))
show(r"\text{derived friction} / f^3", simp(ir_d["friction"] / m.f3))
show(r"\text{printed friction} / f^3", simp(ir_p["friction"] / pr.f3))
w10 = (1 / psi1, 1 / psi2)
show(
    r"\text{(5) with } w_\alpha = (\psi_1, \psi_2)\text{: body} - \text{printed body}",
    simp(sp.expand(m.compatibility(w10, (0, 0))["body"] - ir_p["body"])),
)
print("w_alpha = (psi1, psi2) Killing for general phi:", m.is_killing(w10))

# %% [markdown]
# ## What the √2 does at the baseline
#
# For $c = 0$, $r_0 = 1$ edge and body terms agree, and with $u \parallel \sigma_2$ the
# derived friction integrand is $f^3$ against the printed $\sqrt2 f^3$. The $c = 0$ belt
# reduction (`derivations/belt.py`: $dT/d\theta = \nu_F(T + \varrho g r_0\cos\theta -
# \varrho V^2) - \varrho g r_0 \sin\theta$) gives the $\nu_F$ of the derived balance; the
# printed one would be $1/\sqrt2$ of it.

# %%
base = {
    belt.rho: sp.Rational(1, 100),
    belt.g: sp.Rational(981, 100),
    belt.V: sp.Rational(1, 100),
    belt.r0: 1,
    belt.tau0: 1,
    belt.tau_max: sp.Rational(3, 2),
}
end_residual = belt.end_tension(sp.pi / 2).subs(base) - base[belt.tau_max]
nu_derived = sp.nsolve(end_residual, belt.nu_F, 0.2)
print(
    f"baseline nu_F, derived balance (belt, closed-form T, sympy.nsolve; residual "
    f"{float(abs(end_residual.subs(belt.nu_F, nu_derived))):.1e}): {float(nu_derived):.4f}"
    " (paper: 0.195)"
)
print(f"with the printed sqrt(2): {float(nu_derived / sp.sqrt(2)):.4f}")
capstan_quarter = belt.capstan_limit(sp.pi / 2).subs(base)
print(f"capstan limit rho -> 0: {float(capstan_quarter):.4f} (paper: 0.258)")

# %% [markdown]
# (belt-arc)=
# ### Any arc of contact
#
# The paper's contact is $x^2 \in (-\pi/2, 0)$: the pulled end leaves horizontally. Raising
# the tensometer's grips, as the rig of Table 1 does ($\theta = 127\pi/360$), keeps the hanging
# side vertical and moves the pulled end to $x^2 = -\pi/2 + \theta$. The balances above hold
# pointwise, so only the end of the domain moves: $\nu_F$ solves
# $T(-\pi/2 + \theta; \nu_F) = \tau_{\max}$, and at $\varrho = 0$ it is the capstan value over
# $\theta$. The 2-D model's equations do not change either; its compatibility (5) with the
# rotation $w = \partial_2$ has $w^2 = 1$ on both edges, so its edge term is the same for every
# $\theta$ (`derivations/membrane.py`, `EDGE_X2`).

# %%
show(r"T(-\pi/2 + \theta)", belt.end_tension())
show(r"\nu_F\big|_{\varrho = 0}", belt.capstan_limit())

# %% [markdown]
# For $c \neq 0$ the edge and body terms of (10) and of the derived balance differ too; they
# do not depend on $u$, so their integrals (the numerator of $\nu_F$) can be compared
# directly ($\varrho = 1/100$, $\tau_{\max} = 3/2$; 40- and 80-point Gauss–Legendre rules per
# direction, the difference between the two is printed as the quadrature error).


# %%
relations = {v: M.integral_relation(c) for v, c in (("derived", "derived_balance"),
                                                     ("printed", "eq10_sqrt2"))}


def numerator(variant, vals, n):
    """∫₀ˡ edge dx¹ + ∬_ω body dx¹dx² of `integral_relation` with n × n Gauss–Legendre nodes."""
    ir = relations[variant]
    t, w = np.polynomial.legendre.leggauss(n)
    s1, w1 = (t + 1) / 2, w / 2  # x¹ ∈ (0, 1)
    s2, w2 = (t - 1) * np.pi / 4, w * np.pi / 4  # x² ∈ (−π/2, 0)
    edge = sp.lambdify(x1, ir["edge"].subs(vals))(s1)
    X1, X2 = np.meshgrid(s1, s2, indexing="ij")
    body = sp.lambdify((x1, x2), ir["body"].subs(vals))(X1, X2)
    return w1 @ edge + w1 @ body @ w2


for c_value in (sp.Rational(1, 8), sp.Rational(9, 40), sp.Rational(-1, 10)):
    vals = {rho: 0.01, M.g: 9.81, V: 0.01, M.tau0: 1, M.tau_max: 1.5, c: c_value, ell: 1, r0: 1}
    num = {v: numerator(v, vals, 80) for v in ("derived", "printed")}
    err = max(abs(numerator(v, vals, 40) - num[v]) for v in num)
    change = num["printed"] / num["derived"] - 1
    print(
        f"c = {c_value}: edge + body derived {num['derived']:.5f}, printed "
        f"{num['printed']:.5f} ({100 * change:+.2f} %; quadrature error {err:.0e})"
    )
print(f"notebook ran in {time.perf_counter() - start:.1f} s")
