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
# # Section 3 — The shell-membrane on an elastic foundation with static friction (Figures 8–10)
#
# **3.1. The displacement-based friction law.** Kikuchi and Oden's static Coulomb law cannot
# be imposed on a free contact boundary in its stress form, so the paper replaces it by
# Hypothesis 1, eq. (11):
#
# $$u^3 \le -\frac{1}{2\nu_F}(u_\alpha u^\alpha)^{1/2},$$
#
# with $g = 2\nu_F u^3 + (u_\alpha u^\alpha)^{1/2} < 0$ *bonded* and $g = 0$ *limiting
# equilibrium*. The constraint is convex in $\mathbf u$, and so is the energy subject to it.
#
# **3.2–3.3. The model.** A linear elastic foundation on $x \in (-L, L)$, $\theta \in (-\pi,\pi)$
# periodic, $r \in (a_0, a)$, clamped on $r = a_0$ and $x = \pm L$, traction-free on $r = a$ off
# the contact region $\omega = (-\ell,\ell)\times(-\pi/2, 0)$. On $\omega$ a shell-membrane of
# thickness $h$ shares the foundation's displacement and is loaded by its traction; its edges
# carry $\tau_0$ ($\theta = -\pi/2$) and $\tau_{\max}$ ($\theta = 0$) and are free at $x = \pm\ell$.
# Where $g < 0$ the bonded shell equations hold; where $g = 0$ the limiting-equilibrium
# equations, which are the Euler–Lagrange equations of the energy with the constraint active
# (the derivation in `derivations/shell.py`; the generated residuals in `model/generated/`).
#
# **How this reproduction solves it** (`model/foundation/`: the scene and numerics in
# `scene.py`, the grid in `grid.py`, the modes in `modes.py` and `mode_responses.py`, the
# foundation's response on $\omega$ in `responses.py`, the reduced shell rows in
# `reduction.py`, the friction iteration in `contact.py`):
#
# * the foundation's $x$ and $r$ by second-order finite differences on a grid graded
#   geometrically toward the edges $x = \pm\ell$ ({{ config_stretch_x }} : 1) and toward
#   $r = a$ ({{ config_stretch_r }} : 1), where the shell's edges make the surface tractions
#   singular; $\theta$ on a periodic grid clustered at the edges $\theta = -\pi/2, 0$ of
#   $\omega$ down to spacings of about {{ config_theta_width }}, with a spectral
#   $\theta$-derivative (`model/core/theta_grid.py`; a uniform $\theta$-grid with finite
#   differences is the alternative, `theta_width: null`); the shell
#   lives on every foundation node of $\bar\omega$, its tangential derivatives taken on its
#   own grid of $\bar\omega$ (one-sided at $\partial\omega$);
# * the foundation's coefficients do not depend on $\theta$, so the eigenvectors of the
#   $\theta$-derivative (Fourier modes on the uniform grid) split it into independent $(x,r)$
#   problems, one real sparse LU per mode; the foundation's response on $\omega$ (a
#   Neumann-to-Dirichlet map) is computed from $3n_{x,\omega}$ loads (high modes solved only
#   in the top layers they reach, checked a posteriori), synthesised on $\bar\omega$ from
#   the modes, and reused by every iteration — the reduced problem gives the monolithic
#   sparse solution to round-off on both $\theta$-grids (`tests/test_contact.py`);
# * work shared rather than repeated: the responses are computed for $\bar E = 1$ once per
#   foundation and grid, and shared by every scene that differs only in $\bar E$ or in the
#   shell's parameters; loads symmetric under $x \to -x$ are solved, kept and synthesised on
#   $x \le 0$ only, the rest mirrored; each mode solve's fill-reducing order is chosen once per
#   sparsity pattern and kept for the other scenes on the same grid; the same mode solve keeps
#   the rows of all of $r = a$ that the forensic whole-surface reading needs (the README's
#   "What each scene skips" measures each);
# * the friction free boundary by a semismooth Newton (primal–dual active-set) iteration: a
#   node is limiting while its multiplier $\lambda = h\,\mathrm{Norm}/(2\nu_F) \ge 0$, bonded
#   while $g \le 0$; it stops when the map is unchanged after a converged Newton step (the
#   discrete KKT conditions); a scene that is bonded after the first solve stops there.

# %% tags=["remove-cell"]
# The notebook reads config/, data/ and results/ by paths from the repository root: it runs
# there wherever it is opened (paper/ in Jupyter, the root in the workflow).
import os
import sys
from pathlib import Path

ROOT = next(p for p in (Path.cwd(), *Path.cwd().parents) if (p / "Snakefile").is_file())
os.chdir(ROOT)
sys.path.insert(0, str(ROOT))

# %% tags=["remove-input"]
from dataclasses import replace
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from docs.notebook import config_source, glue_figure, workflow_config
from figures.figure8 import draw as draw8
from figures.figure9 import draw as draw9
from figures.figure10 import draw as draw10
from model.foundation.balance import resultants
from model.foundation.contact import solve_scene
from model.foundation.products import figure_table, numerics, scenes

config = workflow_config()
print(f"configuration: {config_source()}")
RESULTS = Path("results")
print("scene:", config["foundation"]["scene"])
print("numerics:", config["foundation"]["numerics"])
# the notebook's own solves: on the figure grid (about 2 s a scene)
num = numerics(config)

# %% [markdown]
# ## The fields on the contact region
#
# One scene (Figure 8's first: $\bar E = 10$, $a_0 = 1/4$): displacement magnitude
# $(u_iu^i)^{1/2}$, surface shear $(T^3_\alpha T^\alpha_3)^{1/2}$, normal stress $T^3_3$ on
# $r = a$, and the bonded/limiting map. From `results/fields/` when the workflow has run,
# otherwise computed here on the figure grid (a few seconds).

# %% tags=["hide-input"]
field_file = RESULTS / "fields" / "figure8" / "figure8_E_foundation_10.npz"
if field_file.is_file():
    f = dict(np.load(field_file))
    source = f"{field_file} (grid {tuple(int(n) for n in f['shape'])})"
else:
    _, scene = scenes(config, "figure8")[0]
    sol = solve_scene(scene, num)
    f = dict(x=sol.x, theta=sol.theta, displacement=np.sqrt(sol.displacement_squared),
             shear=np.sqrt(np.abs(sol.shear_squared)), traction=sol.traction,
             limiting=sol.limiting, shape=np.array(sol.shape))  # fmt: skip
    source = f"computed here on grid {sol.shape}"
nx = len(np.unique(f["x"]))
shape2 = (nx, len(f["x"]) // nx)
X, T = f["x"].reshape(shape2), f["theta"].reshape(shape2)
panels = [("displacement $(u_iu^i)^{1/2}$", f["displacement"]),
          (r"shear $(T^3_\alpha T^\alpha_3)^{1/2}$", f["shear"]),
          ("normal stress $T^3_3$", f["traction"][2]),
          ("limiting equilibrium (1) / bonded (0)", f["limiting"].astype(float))]  # fmt: skip
fig, axes = plt.subplots(1, 4, figsize=(16, 3.6), layout="constrained")
for ax, (title, values) in zip(axes, panels, strict=True):
    m = ax.pcolormesh(X, T, values.reshape(shape2), shading="nearest")
    fig.colorbar(m, ax=ax)
    ax.set_title(title)
    ax.set_xlabel("$x$")
    ax.set_ylabel(r"$\theta$")
fig.suptitle(f"Fields on $r = a$ over $\\bar\\omega$ ({source})")
glue_figure("fields", fig)

# %% [markdown]
# ```{glue:figure} fields
# **The fields on the contact region** (not a figure of the paper): displacement magnitude,
# surface shear, normal stress and the bonded/limiting map of the first scene of Figure 8.
# ```

# %% [markdown]
# The shell slips (limiting equilibrium) along the loaded edges, mostly from the pulled edge
# $\theta = 0$ inwards, and stays bonded in a band across the middle. The shear and the normal
# stress concentrate along the edges of $\omega$: the membrane hands its edge load to the
# foundation there, which makes the surface stresses singular at $\partial\omega$.

# %% [markdown]
# (figures-8-10)=
# ## Figures 8, 9 and 10
#
# The paper's "total" quantities are sums over the grid nodes of $\bar\omega$ (they grow
# with the number of nodes); beside them the $L^2(\omega)$ norms with trapezoidal weights,
# the norms over $\omega$ less a band of {{ config_band_fraction }} of each side's extent
# along $\partial\omega$, and the resultant forces. Figure 10's total stress
# $T^3_iT^i_3$ is drawn beside its two parts, the shear part $T^3_\alpha T^\alpha_3$ and
# the normal part $(T^3_3)^2$, whose sum it is at every node (so every measure of the total
# squared is the sum of the parts' squared: `tests/test_surface_parts.py`). Each panel
# states the measure's grid error, the largest change from the figure grid to the next finer
# grid in any direction (the grid study, below), and draws it as error bars. From
# `results/figureN.csv` when present, otherwise computed here (every scene on the figure
# grid, about a minute).

# %% tags=["hide-input"]
tables = {}
for name in ("figure8", "figure9", "figure10"):
    path = RESULTS / f"{name}.csv"
    tables[name] = pd.read_csv(path) if path.is_file() else figure_table(config, name)
    nodes = tables[name][["n_x", "n_theta", "n_r"]].iloc[0].tolist()
    print(f"{name}: {'results' if path.is_file() else 'computed here'}, grid {nodes}")
study_file = RESULTS / "foundation_grid_study.csv"
grid_study = pd.read_csv(study_file) if study_file.is_file() else None  # the grid errors
for name, draw in (("figure8", draw8), ("figure9", draw9), ("figure10", draw10)):
    glue_figure(name, draw(tables[name], config["foundation"]["scene"], grid_study=grid_study))

# %% [markdown]
# ```{glue:figure} figure8
# **Figure 8.** {{ claim_conclusion_i_says }}: **{{ claim_conclusion_i_verdict }}**
# ({{ claim_conclusion_i_value }}). {{ claim_conclusion_ii_says }}:
# **{{ claim_conclusion_ii_verdict }}** ({{ claim_conclusion_ii_value }}).
# ```
#
# ```{glue:figure} figure9
# **Figure 9.** {{ claim_conclusion_iii_says }}: **{{ claim_conclusion_iii_verdict }}**
# ({{ claim_conclusion_iii_value }}). {{ claim_conclusion_iv_says }}:
# **{{ claim_conclusion_iv_verdict }}** ({{ claim_conclusion_iv_value }}).
# ```
#
# ```{glue:figure} figure10
# **Figure 10.** {{ claim_figure10_says }}: **{{ claim_figure10_verdict }}**
# ({{ claim_figure10_value }}). {{ claim_figure10_shear_says }}:
# **{{ claim_figure10_shear_verdict }}** ({{ claim_figure10_shear_value }}).
# {{ claim_normal_stresses_says }}: **{{ claim_normal_stresses_verdict }}**
# ({{ claim_normal_stresses_value }}).
# ```

# %%
cols = ["limiting_fraction", "newton_iterations", "active_set_updates", "residual"]
for name, first in (("figure8", "E_foundation"), ("figure9", "a0")):
    print(name)
    print(tables[name][[first, *cols]].to_string(index=False))

# %% [markdown]
# (conclusions)=
# ## The paper's conclusions (i)–(iv), trend by trend
#
# Measured on the tables above (monotone over the whole scan, or not):


# %%
def trend(values) -> str:
    d = np.diff(np.asarray(values, float))
    if (d > 0).all():
        return "increases"
    if (d < 0).all():
        return "decreases"
    return "is not monotone"


t8, t9, t10 = tables["figure8"], tables["figure9"], tables["figure10"]
# (claim, grid sum, L2 norm, the trend along the scan that the claim means)
claims = [
    ("(i) E_bar up: surface displacement decreases", t8["total_displacement"],
     t8["displacement_l2"], "decreases"),
    ("(ii) E_bar up: surface shear increases", t8["total_shear"], t8["shear_l2"], "increases"),
    ("(iii) thickness up (a0 down): displacement increases", t9["total_displacement"],
     t9["displacement_l2"], "decreases"),
    ("(iv) thickness up (a0 down): shear increases", t9["total_shear"], t9["shear_l2"],
     "decreases"),
    ("Fig. 10: thickness up (a0 down): total stress increases", t10["total_stress"],
     t10["stress_l2"], "decreases"),
    ("Fig. 10: thickness up (a0 down): shear part increases", t10["total_shear"],
     t10["shear_l2"], "decreases"),
    ("Fig. 10: thickness up (a0 down): normal part increases", t10["total_normal"],
     t10["normal_l2"], "decreases"),
]  # fmt: skip
for text, total, l2, expected in claims:
    got_total, got_l2 = trend(total), trend(l2)
    verdict = "reproduced" if got_total == expected and got_l2 == expected else "NOT reproduced"
    print(f"{text}: grid sum {got_total}, L2 norm {got_l2} along the scan -> {verdict}")
# the converging measures (the sums and L2 norms are dominated by the singular edges)
for name, t in (("(ii) E_bar scan", t8), ("(iv) a0 scan", t9)):
    print(f"{name}: shear resultant {trend(t['shear_resultant'])}, shear norm over omega "
          f"less the band {trend(t['shear_l2_band'])} along the scan")
print(f"Fig. 10 a0 scan: normal resultant {trend(t10['normal_resultant'])}, normal norm over "
      f"omega less the band {trend(t10['normal_l2_band'])} along the scan")

# %% [markdown]
# ## Equilibrium and the limiting zone
#
# For a bonded shell the edge forces $2\ell h(0,\tau_{\max},-\tau_0)$ must all pass to the
# foundation; in limiting equilibrium the limiting rows balance the shell against the
# constraint's reaction instead, and part of the load never reaches the foundation
# (`paper/errata.md`, "Section 3.3: foundation numerics"). Measured on the figure grid:

# %%
_, scene = scenes(config, "figure8")[0]
bonded = replace(scene, nu_F=1e4, tau_max=scene.tau0)
for label, sc in (("paper scene, nu_F = 1", scene), ("nu_F = 1e4, tau_max = tau0", bonded)):
    sol = solve_scene(sc, num)
    r = resultants(sol)
    imb = np.linalg.norm(r["foundation"] - r["edges"]) / np.linalg.norm(r["edges"])
    print(
        f"{label}: limiting fraction {sol.limiting_fraction:.3f}, foundation receives "
        f"{r['foundation']}, edges apply {r['edges']}, relative imbalance {imb:.3f}"
    )

# %% [markdown]
# (grid-refinement)=
# ## Grid refinement
#
# `benchmarks/foundation_grid_study.py` writes `results/foundation_grid_study.csv`: one scene
# of each figure (Figure 8's stiffest foundation; the thickest foundation of the a₀ sweep for
# Figure 9 and the thinnest for Figure 10, whose solves the forensic study below reads) on
# sequences through the figure grid, refined in θ (the clustering width shrinking with it),
# in x and in r, in the x-edge layer alone (x_edge: layers added toward x = ±ℓ at a fixed
# grading ratio), and for Figures 9 and 10 in the width alone. It gives the
# relative change to the next finer grid, the observed order of every three consecutive
# grids, the Richardson limit and each grid's error against it, and the time per solve
# (Figures 8 and 9's study scenes stand on the same foundation and are one job:
# Figure 9's solves reuse the foundation's responses computed for Figure 8's). Each
# solve is checked as a stress-suite result is: the friction condition strictly, the force
# balance in `balance_resolved` (a coarse grid of a sequence may not close it to
# `balance_rtol`; the rows that do not are listed below the tables). From the figure grid to
# the next finer one (largest over the three figures):
#
# - **‖u‖** changes by at most {{ grid_displacement_l2_theta }} (θ), {{ grid_displacement_l2_x }}
#   (x), {{ grid_displacement_l2_r }} (r), {{ grid_displacement_l2_x_edge }} (x_edge); the
#   width alone, at fixed N_θ, by {{ grid_displacement_l2_width }} (it also coarsens the
#   middle of ω). The θ and r errors and the x-edge error have opposite signs: the errata
#   (Section 3.3 numerics, finding (7)) compare the figure grid with a grid finer in all
#   directions at once.
# - **Shear.** The resultant shear force changes by at most {{ grid_shear_resultant }}. The
#   $L^2$ norm of the shear grows by up to {{ grid_shear_l2_theta }} per θ-refinement (the
#   $d^{-1/2}$ edge singularity is not square-integrable), and the paper's grid sums grow with
#   it. Over ω less the edge band the shear norm converges, changing by up to
#   {{ grid_shear_l2_band_theta }} per θ-refinement.
# - **Why the grid is clustered.** All four edges of ω and the surface r = a need geometric
#   grading, in θ too; a spectral θ-derivative on a clustered θ-grid keeps the mode-by-mode
#   solve (its eigenvectors replace the DFT). The errata record what the earlier uniform-θ
#   grid gave.

# %%
study = RESULTS / "foundation_grid_study.csv"
if study.is_file():
    g = pd.read_csv(study)
    for measure in ("displacement_l2", "shear_l2", "shear_l2_band", "shear_resultant"):
        show = ["figure", "value", "sequence", "n_x_contact", "n_theta_contact", "theta_width",
                "n_r", "solve_s", measure,
                f"{measure}_change", f"{measure}_order", f"{measure}_extrapolated",
                f"{measure}_error_estimate"]  # fmt: skip
        print(g[[c for c in show if c in g.columns]].to_string(index=False), "\n")
    open_balance = g[~g["balance_resolved"]]
    print("force balance not closed to balance_rtol:",
          open_balance[["figure", "sequence", "n_x_contact", "n_theta_contact", "n_r",
                        "force_imbalance"]].to_string(index=False) if len(open_balance) else "none")
else:
    print("results/foundation_grid_study.csv not present (run the workflow)")

# %% [markdown]
# ## Which reading gives the paper's trends with thickness (`results/forensics/`)
#
# By the paper's grid sums on the figure grid, the displacement rises with the thickness
# a − a₀ (iii), but the shear (iv) and the total stress (Figure 10) fall. Readings of the
# measures and of the set-up that could reverse this, each over Figure 9's a₀ sweep
# (`model/foundation/forensics.py`):
#
# * `omega`: the figures' sums over ω̄ on r = a (figure grid), the reference;
# * `whole_surface`: the displacement summed over all of r = a. The shear and stress are zero
#   on r = a off ω̄ (those rows of the foundation are its traction-free condition), so their
#   whole-surface sums are the ω̄ sums;
# * `covariant_squares`: Σ(T³_i)² instead of T³_iT^i_3 = (T³₁)² + a⁻²(T³₂)² + (T³₃)²; they
#   differ by the metric of r = a, which is the identity at the paper's a = 1;
# * `limiting_printed`: the printed limiting-equilibrium rows;
# * `uniform_<n_x>x<n_θ>`: a uniform second-order grid in x, θ and r (finite differences in
#   θ, N_r from the x-spacing), the paper's "modestly fine grid", at two sizes.

# %% tags=["hide-input"]
forensic = RESULTS / "forensics" / "foundation_summary.csv"
if forensic.is_file():
    summary = pd.read_csv(forensic)
    sums = ("total_displacement", "total_shear", "total_stress")
    readings = summary[~summary["reading"].str.startswith("study_") & summary["measure"].isin(sums)]
    print(readings.drop(columns=["grid_kind", "sign", "robust"]).to_string(
        index=False, float_format=lambda v: f"{v:.4g}"))  # fmt: skip
    values = pd.read_csv(RESULTS / "forensics" / "foundation.csv")
    values = values[~values["reading"].str.startswith("study_")]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4), layout="constrained")
    for ax, measure in zip(axes, sums, strict=True):
        for reading, part in values[values["measure"] == measure].groupby("reading", sort=False):
            part = part.sort_values("a0")
            ax.plot(part["a0"], part["value"] / part["value"].iloc[-1], "o-", ms=3,
                    label=f"{reading} ({part['grid'].iloc[0]})")  # fmt: skip
        ax.set_xlabel(r"inner radius $a_0$ (thickness $a - a_0$ falls to the right)")
        ax.set_ylabel(r"grid sum / its value at $a_0 = 3/4$")
        ax.set_title(measure.replace("_", " "))
    axes[0].legend(fontsize=7)
    glue_figure("forensics_foundation", fig)
else:
    print(f"{forensic} not present (run `snakemake --cores 2 forensics`)")

# %% [markdown]
# ```{glue:figure} forensics_foundation
# **The grid sums of each reading over Figure 9's a₀ sweep**, each over its value at the
# thinnest foundation.
# ```
#
# **Finding** (paper/errata.md, "Figure 10 and conclusion (iv): which reading of the measures
# gives the paper's trends", with the numbers). The displacement rises with thickness in every
# reading (iii). Only the uniform grids give (iv): there the shear sum rises with thickness,
# while on the graded figure grid it falls; the uniform grid's sums grow when the grid is
# refined. Summing over all of r = a changes only the displacement (the traction vanishes off
# ω̄), Σ(T³_i)² equals T³_iT^i_3 where the metric of r = a is the identity (the paper's a), and
# the printed limiting rows move the sums a little with the same trends. No reading gives
# Figure 10's rising stress (the table above).

# %% [markdown]
# (robustness)=
# ## Is a trend the model's or the grid's?
#
# The grid sums and the $L^2$ norms of the shear and the total stress are dominated by the
# singular edges of ω, so their trend with thickness could depend on how the edges are
# discretised rather than on the model. The forensic study answers it grid by grid
# (`model/foundation/forensics.py`, `results/forensics/foundation_summary.csv`): every
# measure of Figures 9–10 (the grid sum, the $L^2$ norm, the banded $L^2$ norm and, for the
# shear and the normal part, the resultant force) on {{ robust_grids }} grids: the figure
# grid, every grid of the grid study's sequences through it (refined in θ, x, r, the x-edge
# layers and the θ-clustering width; the thickest and the thinnest foundation of the sweep
# on each) and the uniform grids of the paper's size (the whole sweep). The sign of a trend
# is that of its change from the thinnest to the thickest foundation; a trend is *robust*
# when its sign is the same on every grid.

# %% tags=["hide-input"]
if forensic.is_file():
    grids = summary[summary["grid_kind"] != "reading"]
    signs = grids.pivot_table(index="measure", columns="reading", values="change",
                              sort=False)  # fmt: skip
    order = [m for m in ("total_displacement", "displacement_l2", "displacement_l2_band",
                         "total_shear", "shear_l2", "shear_l2_band", "shear_resultant",
                         "total_normal", "normal_l2", "normal_l2_band", "normal_resultant",
                         "total_stress", "stress_l2", "stress_l2_band") if m in signs.index]
    signs = signs.loc[order]
    fig, ax = plt.subplots(figsize=(1.0 + 0.62 * signs.shape[1], 0.9 + 0.42 * len(signs)),
                           layout="constrained")  # fmt: skip
    ax.imshow(np.sign(signs.to_numpy()), cmap="coolwarm", vmin=-1.6, vmax=1.6, aspect="auto")
    for (i, j), change in np.ndenumerate(signs.to_numpy()):
        ax.text(j, i, f"{100 * change:+.1f}", ha="center", va="center", fontsize=7)
    ax.set_xticks(range(signs.shape[1]), [c.replace("omega", "figure grid")
                                           for c in signs.columns], rotation=60, ha="right")
    robust = grids.groupby("measure")["robust"].all()
    ax.set_yticks(range(len(signs)), [f"{m}{'' if robust[m] else '  (sign varies)'}"
                                       for m in signs.index])  # fmt: skip
    ax.set_title("change with thickness (%, thinnest to thickest foundation): red rises, "
                 "blue falls", fontsize="medium")  # fmt: skip
    glue_figure("robustness", fig)
    print(grids.groupby("measure", sort=False).agg(
        rises=("sign", lambda v: int((v > 0).sum())), falls=("sign", lambda v: int((v < 0).sum())),
        robust=("robust", "all")).loc[order].to_string())  # fmt: skip

# %% [markdown]
# ```{glue:figure} robustness
# **The sign of every trend with thickness on every grid** (Figures 9–10's measures; columns:
# the figure grid, the grid study's grids, the uniform grids).
# ```
#
# **Which parts of Figures 9–10 are robust** (paper/errata.md, "Figure 10: which trends are
# the model's and which the grid's"). Rising with thickness on every one of the
# {{ robust_grids }} grids: {{ robust_rising }}. Falling on every grid: {{ robust_falling }}.
# The sign depends on the grid for {{ robust_none }}.
#
# So the trend of the paper's own measures of the shear and the total stress, the grid sum
# and the $L^2$ norm, is a property of the grid: they are dominated by the singular edges of
# ω, and how the edges are discretised decides their sign (on the figure grid the shear's
# grid sum changes by {{ robust_total_shear_figure }} over the sweep, against a grid error
# of {{ grid_total_shear }}). Everything else is a property of the model. The displacement
# rises (iii). The shear away from the edges and its resultant rise: a thicker foundation
# does take higher shear stresses (iv; Figure 10's first half), by
# {{ robust_shear_l2_band_figure }} (banded $L^2$ norm) and {{ robust_shear_resultant_figure }}
# (resultant) on the figure grid. The normal part falls, by every measure and on every grid
# ({{ robust_normal_l2_figure }} in its $L^2$ norm, {{ robust_normal_resultant_figure }} in
# its resultant on the figure grid): the paper's "increasingly higher normal stresses" is the
# opposite of what the model gives. The total stress away from the edges follows its normal
# part and falls ({{ robust_stress_l2_band_figure }}).

# ## Work against precision: the clustered and the uniform θ-grid
#
# `results/work_precision/foundation.csv` (`benchmarks/work_precision.py`): one scene of each
# figure, the run time of a cold single-threaded solve (the median of repeated solves)
# against the relative error of ‖u‖_L²(ω) and of the shear resultant, the reference being the
# Richardson limit in θ of a refinement of the clustered grid (stated in the table with its
# own error, which bounds what is resolved; hollow points lie below it). On the figure grid's
# geometric grading in x and r the uniform θ-grid is far off: that grading resolves the
# edges only where θ is clustered too (the errata, Section 3.3, give the measurements).

# %% tags=["hide-input"]
wp = RESULTS / "work_precision" / "foundation.csv"  # a `snakemake --cores 2 benchmarks` run's
if not wp.is_file():  # else the committed one's (benchmarks/results/: machine and BLAS kernels)
    wp = Path("benchmarks") / "results" / "work_precision" / "foundation.csv"
if wp.is_file():
    from figures.work_precision import draw as draw_wp

    work = pd.read_csv(wp)
    glue_figure("work_precision_foundation", draw_wp(work))
    print(work[["scene", "measure", "method", "grid", "seconds", "error", "reference_error",
                "operating_point"]].to_string(index=False))  # fmt: skip
else:
    print(f"({wp} not present: run `snakemake --cores 2 benchmarks`)")

# %% [markdown]
# ```{glue:figure} work_precision_foundation
# **Work against precision (foundation).** Run time of a solve against its error, one curve per
# method; the configured operating point starred, hollow points below the reference's error.
# ```

# %% [markdown]
# ## Stability stress suite (`results/stress/foundation.csv`)
#
# Every scene parameter swept alone to its extremes from the paper's scene (config
# `stress.foundation`: Ē and ν_F over several decades, a₀ up to a nearly vanishing
# thickness, τ_max from τ₀, h over three decades), on the grid study's coarsest grid or,
# where its force balance fails, the figure grid; and the paper's scene on the coarsest grids
# the solver allows (the grid study checks its own solves: column `balance_resolved`).
# Each scene ends in a result
# (friction condition, force balance, and the Ē/h similarity of the equations where the
# sweeps hold a pair) or a named error saying what was reached (`model/foundation/stress.py`).
# Shown when present.

# %%
stress = RESULTS / "stress" / "foundation.csv"
if stress.is_file():
    s = pd.read_csv(stress)
    print(pd.crosstab(s["sweep"], s["outcome"]).to_string(), "\n")
    for row in s[s["outcome"] != "result"].itertuples():
        print(f"{row.sweep} = {row.value}: {row.outcome}: {row.message[:160]}")
else:
    print("results/stress/foundation.csv not present (run `snakemake --cores 2 stress`)")
