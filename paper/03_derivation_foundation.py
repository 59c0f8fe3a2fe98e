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
# # Sections 3.2–3.3 — The shell-membrane on an elastic foundation, derived in SymPy
#
# A thin shell-membrane of thickness $h$ lies on the outer surface $r = a$ of an elastic
# foundation, the annular cylinder $\bar X(x, \theta, r) = (x, r\sin\theta, r\cos\theta)$,
# $(x^1, x^2, x^3) = (x, \theta, r)$. Section 3.2 states the foundation's equilibrium
# $\bar\nabla_i T^i_j = 0$ with $T^{ij} = A^{ijkl}E_{kl}$, the shell's membrane stress
# $\tau^{\alpha\beta} = B^{\alpha\beta\gamma\delta}\epsilon_{\gamma\delta}$, and the shell
# equations for the *bonded* case $2\nu_F u^3 + (u_\alpha u^\alpha)^{1/2} < 0$ and the
# *limiting-equilibrium* case $= 0$ (Hypothesis 1); Section 3.3 prints their components.
# Here every component is derived (`derivations/space.py`, `derivations/foundation.py`,
# `derivations/shell.py`) and set beside the printed one; `tests/test_foundation_derivation.py`
# and `tests/test_shell_derivation.py` hold each comparison, and `paper/errata.md` records the
# disagreements. We work in the membrane limit $h^2\rho\cdot\rho \ll \epsilon\cdot\epsilon$ of
# Section 3.3 (the $\eta$ terms dropped).
#
# Readings: $\partial^j = g^{jk}\partial_k$ and $\partial^\alpha = a^{\alpha\beta}\partial_\beta$
# (raised index); $\bar\Delta u^j$ and $\Delta u^\beta$ are the vector (rough) Laplacians
# $g^{ik}\bar\nabla_i\bar\nabla_k u^j$ and $a^{\alpha\gamma}\nabla_\alpha\nabla_\gamma u^\beta$.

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

import sympy as sp
from IPython.display import Math, display

start = time.perf_counter()
from derivations import elasticity, shell
from derivations import foundation as fnd
from derivations.foundation import SPACE, U, lam_bar, mu_bar, u1, u2, u3, x1, x2, x3
from derivations.shell import SURFACE, UT, Lambda, a, h, mu, nu_F

sets = {"foundation": fnd.foundation_equations()}
for case in ("bonded", "limiting"):
    for variant in ("derived", "printed"):
        sets[f"shell_{case}_{variant}"] = shell.shell_equations(case, variant)
print(f"cold import and build of all five equation sets: {time.perf_counter() - start:.2f} s")
r = x3
d1, d2, d3 = (lambda f: f.diff(x1)), (lambda f: f.diff(x2)), (lambda f: f.diff(x3))


NAMES = {lam_bar: r"\bar\lambda", mu_bar: r"\bar\mu", x1: "x", x2: r"\theta", x3: "r"}


def tex(expr):
    """LaTeX with the paper's symbols and the arguments (x, theta, r) of u_i dropped."""
    return sp.latex(expr, symbol_names=NAMES).replace(r"{\left(x,\theta,r \right)}", "")


def show(label, expr):
    display(Math(label + " = " + tex(expr)))


def compare(label, derived, printed):
    """Derived, and printed − derived."""
    diff = sp.simplify(sp.expand(printed - derived))
    display(
        Math(
            rf"{label}:\quad \text{{derived}}\ {tex(derived)},\quad"
            rf"\text{{printed}} - \text{{derived}} = {tex(diff)}"
        )
    )
    return diff


# %% [markdown]
# ## The foundation: metric, Christoffel symbols, covariant derivatives
#
# $g_i = \partial_i\bar X$, $g_{ij} = g_i\cdot g_j$; the Christoffel symbols of the second kind
# from the metric. The paper prints $g = \mathrm{diag}(1, r^2, 1)$: agreed. The only nonzero
# symbols are $\Gamma^2_{23} = \Gamma^2_{32} = r^{-1}$ and $\Gamma^3_{22} = -r$.

# %%
show(r"g_{ij}", SPACE.metric)
show(
    r"\{\Gamma^k_{ij} \ne 0\}",
    sp.Matrix(
        [
            [k + 1, i + 1, j + 1, SPACE.christoffel[k][i][j]]
            for k in range(3)
            for i in range(3)
            for j in range(3)
            if SPACE.christoffel[k][i][j] != 0
        ]
    ),
)

# %% [markdown]
# $\bar\nabla_i u^j = \partial_i u^j + \Gamma^j_{ik}u^k$ against the nine printed components
# (row $i$, column $j$); all nine agree, including $\bar\nabla_2 u^2 = \partial_2 u^2 +
# r^{-1}u^3$ and $\bar\nabla_3 u^2 = \partial_3 u^2 + r^{-1}u^2$.

# %%
printed_grad = sp.Matrix(
    [
        [d1(u1), d1(u2), d1(u3)],
        [d2(u1), d2(u2) + u3 / r, d2(u3) - r * u2],
        [d3(u1), d3(u2) + u2 / r, d3(u3)],
    ]
)
show(r"\bar\nabla_i u^j", fnd.grad())
show(r"\text{printed} - \text{derived}", sp.simplify(printed_grad - fnd.grad()))

# %% [markdown]
# ## Navier–Lamé equations
#
# $E_{ij} = \tfrac12(g_{ik}\bar\nabla_j u^k + g_{jk}\bar\nabla_i u^k)$, $T^{ij} =
# A^{ijkl}E_{kl}$ with $A^{ijkl} = \bar\lambda g^{ij}g^{kl} + \bar\mu(g^{ik}g^{jl} +
# g^{il}g^{jk})$, $T^i_j = T^{ik}g_{kj}$. The equilibrium equations $\bar\nabla_i T^i_j = 0$
# raised with $g^{jk}$ are exactly the printed $(\bar\lambda + \bar\mu)\partial^j(\bar\nabla_i
# u^i) + \bar\mu\bar\Delta u^j = 0$, as contravariant components $j$. Reading $\partial^j$ as
# $\partial_j$, or $\bar\Delta u^j$ as the scalar Laplace–Beltrami operator of each component,
# does not give them (the $\theta$ and $r$ rows gain or lose the connection terms
# $-\bar\mu(2r^{-3}\partial_2u^3 + 2r^{-1}\partial_3u^2)$ and $\bar\mu(2r^{-1}\partial_2u^2 +
# r^{-2}u^3)$).

# %%
div_u = SPACE.divergence(U)
lap = SPACE.vector_laplacian(U)
grad_div = SPACE.raise_gradient(div_u)
for j, eq in enumerate(fnd.navier_lame()):
    printed_eq = (lam_bar + mu_bar) * grad_div[j] + mu_bar * lap[j]
    _ = compare(rf"g^{{{j + 1}k}}\bar\nabla_i T^i_k", eq, printed_eq)

# %% [markdown]
# ## Foundation boundary conditions
#
# $u = 0$ on $\partial\Omega_0$ (the inner surface $r = a_0$ and the ends $x = \pm L$), and
# $\bar n_i T^i_j = 0$ on $\partial\Omega_f$ (the outer surface $r = a$ off $\omega$), with the
# unit outward normal $\bar n_i = (0, 0, 1)$. The traction is $T^3_j$; the printed zero-Robin
# rows are $T^3_1/\bar\mu$, $T^3_2/\bar\mu$ and $T^3_3$: agreed.

# %%
t = fnd.traction()
printed_rows = [
    d3(u1) + d1(u3),
    r**2 * d3(u2) + d2(u3),
    lam_bar * (d1(u1) + d2(u2) + u3 / r) + (lam_bar + 2 * mu_bar) * d3(u3),
]
_ = compare(r"T^3_1/\bar\mu", sp.expand(t[0] / mu_bar), printed_rows[0])
_ = compare(r"T^3_2/\bar\mu", sp.expand(t[1] / mu_bar), printed_rows[1])
_ = compare(r"T^3_3", t[2], printed_rows[2])

# %% [markdown]
# ## The shell-membrane on $r = a$
#
# $\sigma(x, \theta) = (x, a\sin\theta, a\cos\theta)$; $N = \sigma_1\times\sigma_2/
# |\sigma_1\times\sigma_2| = (0, \sin\theta, \cos\theta)$ points *out of* the foundation and
# equals $g_3$ at $r = a$ (and $\sigma_\alpha = g_\alpha$), so the shell's displacement
# $u^\alpha\sigma_\alpha + u^3N$ is the trace of the foundation's. $F_{[I]} = \mathrm{diag}(1,
# a^2)$ as printed; the Christoffel symbols vanish, so $\nabla_\alpha u^\beta = \partial_\alpha
# u^\beta$ as printed; $b_{\alpha\beta} = N\cdot\partial_{\alpha\beta}\sigma = \mathrm{diag}(0,
# -a)$. The membrane strain $\epsilon_{\alpha\beta} = \tfrac12(\nabla_\alpha u_\beta +
# \nabla_\beta u_\alpha) - b_{\alpha\beta}u^3$ (the paper's $-F_{[II]\alpha\beta}u^3$) then has
# $\epsilon^2{}_2 = \partial_2u^2 + u^3/a$: an outward $u^3$ stretches the hoop. (With the
# inward normal, $b$ and $u^3$ would both change sign.) Plane stress $\Lambda = 2\lambda\mu/
# (\lambda + 2\mu) = E\nu/(1 - \nu^2)$.

# %%
show(r"N", SURFACE.normal.T)
show(r"a_{\alpha\beta}", SURFACE.metric)
show(r"b_{\alpha\beta}", SURFACE.second_form)
show(r"\nabla_\alpha u^\beta", SURFACE.covariant_derivative(UT))
show(r"\epsilon^\alpha{}_\beta", sp.expand(SURFACE.metric_inv * shell.membrane_strain()))
show(r"\tau^\alpha{}_\beta", sp.expand(shell.membrane_stress() * SURFACE.metric))
show(r"(\Lambda, \mu)", sp.Tuple(*elasticity.plane_stress_moduli()))

# %% [markdown]
# ## Bonded case
#
# Varying Section 3.2's energy (the foundation's boundary work on $\omega$ is $T^3_j\,\delta
# u^j$ with the outward $\bar n$) gives on $\omega$
#
# $$\mathrm{Tan}^\beta = \nabla_\alpha\tau^{\alpha\beta} - h^{-1}t^\beta = 0,\qquad
#   \mathrm{Norm} = b_{\alpha\beta}\tau^{\alpha\beta} - h^{-1}T^3_3 = 0,$$
#
# $t^\beta = a^{\beta\gamma}T^3_\gamma$ (the paper's $\mathrm{Tr}(T^\beta_3)$ in Section 3.3,
# $\mathrm{Tr}(T^3_\beta)$ lowered in Section 3.2). The traction is written in the
# foundation's jets at $r = a$, including $\partial_3 = \partial_r$ derivatives. The printed
# three equations agree; the third is $-a\,\mathrm{Norm}$.

# %%
D, P = shell.bonded_derived(), shell.bonded_printed()
_ = compare(r"\mathrm{Tan}^1", D[0], P[0])
_ = compare(r"\mathrm{Tan}^2", D[1], P[1])
_ = compare(r"-a\,\mathrm{Norm}", sp.expand(-a * D[2]), P[2])

# %% [markdown]
# ## Limiting-equilibrium case
#
# With $\bar u = (u^1, u^2, -(2\nu_F)^{-1}s)$, $s = (u_\alpha u^\alpha)^{1/2} = (u^1u^1 +
# a^2u^2u^2)^{1/2}$ and $\partial_3\bar u = \partial_3 u$ (Section 3.2), the general printed form
# is $\nu_F\mathrm{Tan}_\beta(\bar u) - \tfrac12(u_\beta/s)\mathrm{Norm}(\bar u) = 0$: the
# Euler–Lagrange equation of the energy constrained to $2\nu_Fu^3 + s = 0$ ($\delta u^3 =
# -u_\beta\delta u^\beta/(2\nu_F s)$). The derived rows below are its contravariant components;
# the third row of the set is the constraint. In them $u^3$ enters only through $\partial_3u^3$.

# %%
L, PL = shell.limiting_derived(), shell.limiting_printed()
show(r"L^1/\nu_F", sp.expand(L[0] / nu_F))

# %% [markdown]
# The printed Section 3.3 equations differ from $L^\beta/\nu_F$. With $Q$ the printed bracket
# $\Lambda\partial_1u^1 + (\Lambda+2\mu)\partial_2u^2 + (a/h)(\bar\lambda(\partial_1u^1 +
# \partial_2u^2) + (\bar\lambda + 2\bar\mu)\partial_3u^3)$, printed $-$ derived is
#
# $$\Big[\tfrac{\Lambda+2\mu}{4a^2\nu_F^2} - \tfrac{\Lambda+\mu}{4a\nu_F^2}
#   + \tfrac{\bar\lambda}{4ah\nu_F^2} - \tfrac{\bar\lambda+\bar\mu}{4h\nu_F^2}\Big]u^\beta
#   + (1 - a^{-1})\frac{u^\beta}{2\nu_F s}Q - h^{-1}\big(T^\beta_3(u) - T^\beta_3(\bar u)\big):$$
#
# the $u^\beta$ coefficients that come from $\bar u^3$ in $\tau^2{}_2$ and $T^3_3$ should be
# $-(\Lambda+2\mu)/(4a^2\nu_F^2)$ and $-\bar\lambda/(4ah\nu_F^2)$ (printed $-(\Lambda+\mu)/
# (4a\nu_F^2)$ and $-(\bar\lambda+\bar\mu)/(4h\nu_F^2)$), the bracket's prefactor is
# $1/(2a\nu_F)$, and the printed $\mathrm{Tr}(T^\beta_3(u))$ uses $u$ where Section 3.2 has
# $\bar u$ (equal where the constraint holds in a neighbourhood). Equivalently, the printed set
# is $\mathrm{Tan}^\beta(\bar u) + u^\beta/(2\nu_F s)$ times the printed third bonded row at
# $\bar u$ (the stated combination, with that row not divided by $a$), with $\Lambda+\mu$ for
# $\Lambda+2\mu$ and $\bar\lambda+\bar\mu$ for $\bar\lambda$ in the terms from $\bar u^3$.

# %%
s = shell.slip()
Q = (
    Lambda * d1(u1)
    + (Lambda + 2 * mu) * d2(u2)
    + a / h * (lam_bar * (d1(u1) + d2(u2)) + (lam_bar + 2 * mu_bar) * d3(u3))
)
coefficient = (
    (Lambda + 2 * mu) / (4 * a**2 * nu_F**2)
    - (Lambda + mu) / (4 * a * nu_F**2)
    + lam_bar / (4 * a * h * nu_F**2)
    - (lam_bar + mu_bar) / (4 * h * nu_F**2)
)
trace = shell.foundation_traction()
for b in range(2):
    found = coefficient * UT[b] + (1 - 1 / a) * UT[b] / (2 * nu_F * s) * Q
    found -= (trace[b] - shell.substitute_u3_bar(trace[b])) / h
    rest = sp.simplify(sp.expand(PL[b] - L[b] / nu_F - found))
    print(f"beta = {b + 1}: printed - derived/nu_F - (the expression above) = {rest}")

# %% [markdown]
# What it amounts to at the paper's values (Section 3.3: $a = 1$, $h = 10^{-3}$, $\nu_F = 1$,
# $E = 10^3$, $\nu = 1/4$, $\bar\nu = 0$ so $\bar\lambda = 0$, $\bar\mu = \bar E/2$): the net
# difference is $(\mu/4 - \bar\mu/(4h))u^\beta/\nu_F^2$, the coefficient of $u^\beta$ is
# $-(\Lambda+2\mu)/4 = -\tfrac{800}{3}$ derived and $-(\Lambda+\mu)/4 - 125\bar E$ printed, an extra
# tangential spring comparable with the coupling $h^{-1}T^\beta_3 \approx 500\bar E\,
# \partial_3u^\beta$. Its effect on Figures 8–10 is measured by the Section 3 solver
# (`shell_equations("limiting", "printed")` against `"derived"`).

# %%
paper = {a: 1, h: sp.Rational(1, 1000), nu_F: 1, lam_bar: 0}
Lam0, mu0 = elasticity.plane_stress_moduli(1000, sp.Rational(1, 4))
for E_bar in (10, 100):
    values = {**paper, Lambda: Lam0, mu: mu0, mu_bar: sp.Rational(E_bar, 2)}
    derived_c = -((Lambda + 2 * mu) / (4 * a**2 * nu_F**2) + lam_bar / (4 * a * h * nu_F**2))
    printed_c = -((Lambda + mu) / (4 * a * nu_F**2) + (lam_bar + mu_bar) / (4 * h * nu_F**2))
    print(
        f"E_bar = {E_bar}: coefficient of u^beta derived {float(derived_c.subs(values)):.1f},"
        f" printed {float(printed_c.subs(values)):.1f}"
    )

# %% [markdown]
# ## Shell boundary conditions
#
# $n_\alpha\tau^\alpha{}_\beta = \tau_{0\beta}$ on $\partial\omega$ (Section 3.2, $\eta$ dropped),
# as (normal $-$ applied tension, shear) in the unit frame: on $\theta = -\pi/2$ the tension
# $\tau_0$, on $\theta = 0$ $\tau_{\max}$, on $x = \pm\ell$ zero. The printed normal rows and the
# zero-Robin row on $\partial\omega_f$ ($[\partial_2u^1 + a^2\partial_1u^2] = a\,\text{shear}/\mu$)
# agree. The print gives no shear row on $\partial\omega_{T_0}$, $\partial\omega_{T_{\max}}$;
# the derived set has it there too (as Section 2.3 prints it on all of $\partial\omega$). The
# bending conditions ($\tau_{03}$, $\partial_\beta u^3 = 0$) drop out in the membrane limit.

# %%
for name, rows in shell.boundaries().items():
    show(rf"\text{{{name}}}", sp.Tuple(*rows))

# %% [markdown]
# ## The equation sets
#
# What `derivations.generate` turns into `model/generated/<name>.py`: residuals in the
# foundation unknowns $u_i(x^1, x^2, x^3)$ (the shell's on $r = a$, with the explicit $r$
# replaced by $a$), boundary residuals, and extras (the friction indicator $2\nu_Fu^3 + s$;
# for the foundation $T^3_\alpha T^\alpha_3$ and $T^3_iT^i_3$ of Figures 8–10).

# %%
for name, es in sets.items():
    print(
        f"{name}: {len(es.interior)} interior rows; boundaries "
        f"{ {k: len(v) for k, v in es.boundaries.items()} }; extras {list(es.extras)}; "
        f"params {[p.name for p in es.params]}"
    )

# %% [markdown]
# ## Errata (Sections 3.2–3.3)
#
# See `paper/errata.md`. In short: the foundation (metric, the nine covariant derivatives, the
# Navier–Lamé equations read as contravariant components with the vector Laplacian, the
# boundary rows) and the bonded shell equations are as printed. The limiting-equilibrium
# equations of Section 3.3 do not follow from Section 3.2's (correct) general form: wrong
# coefficients of the $u^\beta$ terms ($\Lambda+\mu$ for $\Lambda+2\mu$, $\bar\lambda+\bar\mu$
# for $\bar\lambda$), a missing $a^{-1}$, and $T(u)$ for $T(\bar u)$. The shell's boundary
# conditions on $\theta = -\pi/2, 0$ lack the shear row.
