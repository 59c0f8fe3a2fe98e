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
# # Section 2.3 — the membrane on a rigid surface of revolution: ν_F, Figures 4–7
#
# A membrane under traction τ0 on x² = −π/2 and τ_max on x² = 0 slides at speed V over
# σ = (x¹, φ sin x², φ cos x²), φ = r0 − 16c(x¹/l − ½)⁴. The unknowns are the residual
# displacement (u¹, u²) and ν_F; the equations (`derivations/membrane.py`, generated into
# `model/generated/membrane_*_regularised.py`) are the tangential balances (2) with f³ from
# the normal balance (3) and friction law (8), regularised by (6)–(7) with ε, the traction and
# zero-shear boundary rows of Section 2.3, and the global moment balance (compatibility (5)
# with the rotation about the axis) that fixes ν_F. The solver (`model/membrane.py`) uses
# Newton's method on the bordered sparse Jacobian; see its docstring.
#
# **Choices.** Variant *derived* (the derivation governs; the printed variant and its (10)
# with √2 are an option). Friction law (8) (the paper's); the kinetic reading (friction
# against the velocity (0, V/ψ₂)) is the option `friction: kinetic`. Gauge: u² = 0 at the
# corners of ∂ω_T0 (the tightest rotation with the paper's u²|∂ω_T0 ≤ 0 for c ≥ 0).
#
# This notebook reads `results/*.csv` when the workflow has made them and otherwise computes
# the few small cases it shows.

# %%
import warnings
from pathlib import Path

import pandas as pd
import yaml

from model.belt import belt_nu_F, capstan_nu_F
from model.membrane import Numerics, Scene, solve

warnings.filterwarnings("ignore", category=RuntimeWarning)
with open("config/config.yaml") as f:
    config = yaml.safe_load(f)
RESULTS = Path("results")


def table(name):
    path = RESULTS / f"{name}.csv"
    return pd.read_csv(path) if path.exists() else None


# %% [markdown]
# ## The belt equation (c = 0) and the capstan value
#
# For c = 0 a strip on the cylinder obeys dT/dθ = ν_F (T + ϱ g r0 cos θ − ϱV²) − ϱ g r0 sin θ,
# T(−π/2) = τ0 (`derivations/belt.py`, from the balance of an element), with T(0) = τ_max.

# %%
scene = Scene(**config["membrane"]["scene"])
belt = belt_nu_F(scene.tau_max, scene.tau0, scene.r0, scene.rho, scene.g, scene.V)
print(f"capstan (1): {capstan_nu_F(scene.tau_max):.4f}   (paper: 0.258)")
print(f"belt equation, rho = 0.01: {belt:.5f}   (paper's 2-D value: 0.195)")

# %% [markdown]
# ## Gauge and friction law: the baseline on a grid sequence
#
# Newton's residual history on the 33×49 grid (quadratic convergence), and ν_F for law (8)
# with three gauges and for the kinetic reading.

# %%
rows = []
for n1, n2 in ((17, 25), (33, 49)):
    for label, num in (
        ("law (8), corner gauge", Numerics(n1=n1, n2=n2)),
        ("law (8), mean gauge", Numerics(n1=n1, n2=n2, gauge="t0_mean")),
        ("law (8), u2 + 1e-3 on T0", Numerics(n1=n1, n2=n2, gauge="t0_mean",
                                              gauge_offset=1e-3)),
        ("kinetic", Numerics(n1=n1, n2=n2, friction="kinetic")),
        ("printed equations and (10)", Numerics(n1=n1, n2=n2, variant="printed")),
    ):
        sol = solve(scene, num)
        rows.append({"grid": f"{n1}x{n2}", "case": label, "nu_F": sol.nu_F,
                     "slack": sol.slack, "newton_residuals": len(sol.history)})
        if label == "law (8), corner gauge" and n1 == 33:
            history = sol.history
gauges = pd.DataFrame(rows)
print(gauges.to_string(index=False))
print("Newton residual history:", ", ".join(f"{r:.1e}" for r in history))

# %% [markdown]
# ε-independence (regularisation (6)–(7)), baseline, 17×25:

# %%
for eps in (1e-5, 1e-6, 1e-8):
    print(eps, solve(scene, Numerics(n1=17, n2=25, eps=eps)).nu_F)

# %% [markdown]
# ## Values, Figures 4–7 and the sensitivity study (from the workflow)

# %%
for name in ("values", "figure4", "figure5", "figure6", "figure7", "sensitivity"):
    t = table(name)
    print(f"--- {name}:", "not computed yet (run the workflow)" if t is None else "")
    if t is not None:
        print(t.to_string(index=False))

# %% [markdown]
# ## The paper's claims, one by one (numbers above; see also paper/errata.md)
#
# 1. *ν_F = 0.195 at the baseline*: the belt equation gives 0.1953 and the kinetic reading of
#    the 2-D model converges to it; law (8) with the corner gauge gives ≈ 0.204 (u¹ from the
#    Poisson contraction tilts the friction direction near ∂ω_T0). Reproduced by the belt /
#    kinetic reading, not by law (8) with this gauge; the gauge moves ν_F by ±0.02.
# 2. *Consistently lower than capstan* (Figure 4): reproduced for every τ_max, by 0.05–0.06.
# 3. *ϱ → 0 recovers 0.258* (Figure 5): the kinetic reading and the belt equation give the
#    capstan value exactly at ϱ = 0; law (8) stays above it by the lateral-tilt effect.
# 4. *A minimum of ν_F near c = 1/8* (Figure 6): on the finest grid ν_F decreases
#    monotonically over c ∈ [0, 9/40] for all three τ_max; a minimum near c = 1/10 appears
#    only on the coarsest grid. Not reproduced; the errors (1e-3) are below the trend.
# 5. *Saddle shapes give higher ν_F* (Figure 7): on the finest grid ν_F is *lower* for
#    c < 0 than at c = 0 (τ_max = 1.5: 0.2037 at c = 0, 0.1976 at c = −4/40, error ≈ 5e-4).
#    Not reproduced.
