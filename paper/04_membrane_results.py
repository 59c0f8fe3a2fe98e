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
# A membrane under traction $\tau_0$ on $x^2 = -\pi/2$ and $\tau_{\max}$ on $x^2 = 0$ is
# dragged at constant speed $V$ over $\sigma = (x^1, \varphi\sin x^2, \varphi\cos x^2)$,
# $\varphi = r_0 - 16c\,(x^1/l - \tfrac12)^4$. The unknowns are the residual displacement
# $(u^1, u^2)$ and $\nu_F$. The equations (`derivations/membrane.py`, generated into
# `model/generated/membrane_*.py`) are the tangential balances (2) with $f^3$ from the normal
# balance (3), a friction law, the traction and zero-shear rows of Section 2.3, and the global
# balance (compatibility (5) with the rotation about the axis) that fixes $\nu_F$. The solver
# (`model/membrane/solver.py`) is Newton's method on the bordered Jacobian (Chebyshev
# collocation by default, `model/membrane/grid.py`; finite differences of order 2 or 4
# selectable; half width with symmetry rows); see its docstring.
#
# **Choices (the defaults in `config/config.yaml`).**
#
# * Equations *as derived* (the derivation governs; *printed*, the component forms and (10)
#   with its $\sqrt 2$, is the variant `results/variants/printed/`).
# * Friction **against the sliding velocity** (the kinetic reading,
#   $f^\beta = -\nu_F f^3 v^\beta/|v|$, $v = (0, V/\psi_2)$), not the paper's law (8)
#   $f^\beta = -\nu_F f^3 u^\beta/|u|$ (variant `results/variants/law8/`). The argument, with
#   the measurements below: (i) a membrane *dragged at constant speed* slides everywhere
#   along $v$, and Coulomb's kinetic friction opposes the sliding velocity; the residual
#   displacement $u$ is the elastic deformation, not the slip. (ii) Law (8) makes $\nu_F$
#   depend on the rigid rotation of the pure-traction problem ($u^2 \to u^2 + a$ changes the
#   direction $u/|u|$ but not the physics): over the offsets of the gauge study below $\nu_F$
#   moves by {glue:text}`gauge_spread_law8`, so law (8) needs a gauge the paper does not give
#   beyond "$u^2|_{\partial\omega_{T_0}} \le 0$"; the kinetic reading moves by
#   {glue:text}`gauge_spread_kinetic`, round-off. (iii) $u/|u|$ is discontinuous where
#   $u = 0$ (the gauge), which limits law (8) to first or second order with non-monotone grid
#   sequences (error estimates up to {{ errors_law8 }} across Figures 4–7); the kinetic
#   reading is smooth, and Chebyshev collocation converges fast on it (error estimates up to
#   {{ errors_default }}). (iv) At $c = 0$ the kinetic reading *is* the belt equation,
#   exactly (tested). The paper's {{ baseline_nu_F_paper_value }} is what the kinetic reading
#   gives ({{ baseline_nu_F }}); law (8) gives {{ baseline_nu_F_law8 }} with the tightest
#   gauge. That agreement is a consequence, not the reason.
# * Gauge: $u^2 = 0$ at the corners of $\partial\omega_{T_0}$ (for law (8) the tightest
#   rotation with the paper's $u^2|_{\partial\omega_{T_0}} \le 0$; immaterial for the kinetic
#   reading).
# * Scheme and grids: Chebyshev collocation on $(n_1, n_2)$ = {{ config_membrane_grids }}, one
#   further refinement where the error estimate (the larger of the last two differences)
#   exceeds {{ config_target_error }} or the sequence does not contract; $c = 0$ scenes by the
#   belt equation. Law (8) keeps second-order differences (its variant's grids).
#
# This notebook reads `results/*.csv` (and `results/variants/*/`) when the workflow has made
# them; otherwise it computes only the small cases below and says what is missing.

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
import warnings
from dataclasses import replace
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import pandas as pd
from myst_nb import glue

from docs.notebook import config_source, glue_figure, workflow_config
from model.membrane.belt import belt_nu_F, capstan_nu_F
from model.membrane.grid_sequence import Plan, nu_F_on_grids
from model.membrane.scene import Numerics, Scene
from model.membrane.solver import solve

warnings.filterwarnings("ignore", category=RuntimeWarning)
config = workflow_config()
print(f"configuration: {config_source()}")
RESULTS = Path("results")


def table(name, variant=None):
    path = RESULTS / ("variants/" + variant if variant else "") / f"{name}.csv"
    if not path.exists():
        print(f"({path} not found: run `snakemake --cores 2 {path}`)")
        return None
    return pd.read_csv(path)


scene = Scene(**config["membrane"]["scene"])

# %% [markdown]
# (belt)=
# ## The belt equation ($c = 0$) and the capstan value
#
# For $c = 0$ a strip on the cylinder obeys
#
# $$\frac{dT}{d\theta} = \nu_F\,(T + \varrho g r_0\cos\theta - \varrho V^2) -
#   \varrho g r_0\sin\theta, \qquad T(-\pi/2) = \tau_0,\quad T(0) = \tau_{\max}$$
#
# (`derivations/belt.py`, from the balance of an element).

# %%
belt = belt_nu_F(scene.tau_max, scene.tau0, scene.r0, scene.rho, scene.g, scene.V)
print(f"capstan (1): {capstan_nu_F(scene.tau_max):.6f}")
print(f"belt equation, rho = {scene.rho:g}: {belt:.6f}")
print(f"belt equation, rho = 0: {belt_nu_F(scene.tau_max, rho=0.0, V=scene.V):.6f}")

# %% [markdown]
# ## Gauge dependence: law (8) against the kinetic reading (computed here)
#
# $u^2$ on $\partial\omega_{T_0}$ is fixed (its mean) to an offset $a$; the rigid rotation
# should not matter.

# %% tags=["hide-input"]
rows = []
for a in (-1e-4, 0.0, 1e-4, 1e-3):
    for friction in ("law8", "kinetic"):
        num = Numerics(n1=17, n2=25, friction=friction, gauge="t0_mean", gauge_offset=a)
        rows.append({"offset a": a, "friction": friction, "nu_F": solve(scene, num).nu_F})
gauge = pd.DataFrame(rows).pivot(index="offset a", columns="friction", values="nu_F")
print(gauge.to_string(float_format=lambda v: f"{v:.6f}"))
spread = gauge.max() - gauge.min()
print(f"spread: law8 {spread['law8']:.4f}, kinetic {spread['kinetic']:.1e}")
glue("gauge_spread_law8", f"{spread['law8']:.4f}", display=False)
glue("gauge_spread_kinetic", f"{spread['kinetic']:.1e}", display=False)

# %% [markdown]
# ## Newton's residual history (plain Newton) and $\varepsilon$-independence of law (8)

# %%
for friction in ("kinetic", "law8"):
    sol = solve(scene, Numerics(n1=33, n2=49, friction=friction, reuse_factorisation=False))
    print(f"{friction:8s}", ", ".join(f"{r:.1e}" for r in sol.history))
for eps in (1e-5, 1e-6, 1e-8):
    nu_F = solve(scene, Numerics(friction="law8", eps=eps)).nu_F
    print(f"law8, eps = {eps:g}: nu_F = {nu_F:.12f}")

# %% [markdown]
# ## Convergence (computed here, small grids): a barrel scene and the baseline
#
# The kinetic reading on a barrel scene ($x^1$ refined with $x^2$, the default's aspect), and
# the $c = 0$ baseline against the belt equation; law (8) at the baseline for comparison.

# %%
for label, sc, num, grids in (
    ("kinetic, c = 0.1", replace(scene, tau_max=2.0, c=0.1), Numerics(),
     ((33, 7), (65, 13), (129, 25))),
    ("kinetic, c = 0", scene, Numerics(), ((17, 25), (33, 49), (65, 97))),
    ("law (8), c = 0", scene, Numerics(friction="law8"), ((9, 13), (17, 25), (33, 49))),
):
    r = nu_F_on_grids(sc, Plan(num, grids, False, 0.0, 0, 0.1, 0.05))
    print(f"{label:18s}", " ".join(f"{v:.7f}" for v in r.grid_values),
          f"| error {r.error:.1e}, order {r.observed_order:.2f}, asymptotic {r.asymptotic}")
print(f"belt: {belt:.7f}")

# %% [markdown]
# (values)=
# ## Values (`results/values.csv`, rewritten as `results/values.json`)
#
# Every number Section 2.3 quotes: name, value, error estimate, the method that gave it
# (`2d`: the 2-D solver on the grid sequence `grids`; `belt`, `capstan`: closed forms;
# `printed`: the paper's value) and a note.

# %%
values = table("values")
if values is not None:
    print(values[["name", "value", "error", "method", "grids"]].to_string(index=False))

# %% [markdown]
# (figures-4-7)=
# ## Figures 4–7 and the sensitivity study (default: derived, kinetic)

# %% tags=["hide-input"]
from figures import figure4, figure5, figure6, figure7, sensitivity

data = {name: table(name) for name in ("figure4", "figure5", "figure6", "figure7",
                                        "sensitivity")}
for name, module in (("figure4", figure4), ("figure5", figure5), ("figure6", figure6),
                     ("figure7", figure7), ("sensitivity", sensitivity)):
    if data[name] is not None:
        glue_figure(name, module.draw(data[name], config["membrane"]["scene"]))
        print(f"{name}: largest nu_F_error {data[name]['nu_F_error'].max():.1e}, rows not in "
              f"the asymptotic range: {int((~data[name]['asymptotic']).sum())}")

# %% [markdown]
# ```{glue:figure} figure4
# **Figure 4.** {{ claim_below_capstan_says }}. Reproduced: {{ claim_below_capstan_value }}.
# Verdict: **{{ claim_below_capstan_verdict }}**.
# ```
#
# ```{glue:figure} figure5
# **Figure 5.** {{ claim_capstan_limit_says }}. Reproduced: {{ claim_capstan_limit_value }}.
# Verdict: **{{ claim_capstan_limit_verdict }}**.
# ```
#
# ```{glue:figure} figure6
# **Figure 6.** {{ claim_minimum_says }}. Reproduced: {{ claim_minimum_value }}.
# Verdict: **{{ claim_minimum_verdict }}**.
# ```
#
# ```{glue:figure} figure7
# **Figure 7.** {{ claim_saddles_says }}. Reproduced: {{ claim_saddles_value }}.
# Verdict: **{{ claim_saddles_verdict }}**.
# ```
#
# ```{glue:figure} sensitivity
# **Sensitivity (Section 2.3, not a figure of the paper).** {{ claim_insignificant_says }}.
# Reproduced: {{ claim_insignificant_value }}. Verdict: **{{ claim_insignificant_verdict }}**.
# ```

# %% [markdown]
# (variants)=
# ## Where law (8) and the printed variant differ from the default (Figures 4–7)

# %%
for name in ("figure4", "figure5", "figure6", "figure7", "sensitivity"):
    base, law8, printed = table(name), table(name, "law8"), table(name, "printed")
    if base is None or law8 is None or printed is None:
        continue
    d = law8["nu_F"] - base["nu_F"]
    ratio = printed["nu_F"] / base["nu_F"]
    print(f"{name:12s} law8 - kinetic: {d.min():+.4f} .. {d.max():+.4f} "
          f"(law8 errors up to {law8['nu_F_error'].max():.1e}); printed/derived: "
          f"{ratio.min():.3f} .. {ratio.max():.3f} (1/sqrt2 = 0.707)")

# %% [markdown]
# (claims-2-3)=
# ## The paper's claims, one by one
#
# Judged on the tables above when the site is built (the front page has them all):
#
# 1. {{ claim_baseline_says }}: **{{ claim_baseline_verdict }}** — {{ claim_baseline_value }}.
#    Law (8) moves with the gauge (above).
# 2. {{ claim_below_capstan_says }}: **{{ claim_below_capstan_verdict }}** —
#    {{ claim_below_capstan_value }}: the membrane's weight and $\varrho V^2$.
# 3. {{ claim_capstan_limit_says }}: **{{ claim_capstan_limit_verdict }}** —
#    {{ claim_capstan_limit_value }}. Law (8) stays above the capstan value at $\varrho = 0$
#    (the lateral tilt of $u/|u|$ from the Poisson contraction).
# 4. {{ claim_insignificant_says }}: **{{ claim_insignificant_verdict }}** —
#    {{ claim_insignificant_value }}.
# 5. {{ claim_minimum_says }}: **{{ claim_minimum_verdict }}** — {{ claim_minimum_value }}.
# 6. {{ claim_saddles_says }}: **{{ claim_saddles_verdict }}** — {{ claim_saddles_value }}.
# 7. {{ claim_no_maximum_says }}: **{{ claim_no_maximum_verdict }}** —
#    {{ claim_no_maximum_value }} (values.csv rows extension_*; the paper's value of c lies
#    inside Figure 7's range, so it is read as the next decade).
#
# The minimum near $c = 1/8$ and the higher saddles are what the printed operator gives when
# $\Delta u^\beta$ is read as the scalar Laplace–Beltrami operator of each component (next
# section).

# %% [markdown]
# ## Which computation gives Figures 6 and 7 (`results/forensics/`)
#
# The derivation does not give Figure 6's minimum near c = 1/8 nor Figure 7's higher ν_F for
# saddles. Which computation that a careful author could have written from the printed text
# does? Every reading of the printed (Λ+μ)∂^β(∇_αu^α) + μΔu^β that we found plausible is a
# switch in the derivation (`derivations/readings.py`), generated and solved like the derived
# model (kinetic friction). In words (`figures/reading_names.py`; the code name in brackets):
# ∇_ατ^αβ read as derived, with the curvature term +μKu^β (`derived`); Δu^β read as the
# rough Laplacian without it, the printed form (`no_curvature`); Δ read as minus the
# Hodge–de Rham Laplacian, −μKu^β (`hodge`); **Δu^β read as the Laplace–Beltrami operator of
# each component** u^β as if it were a scalar, with no connection terms on the vector
# (`componentwise_lb`), and the same with ∂_β for ∂^β (`componentwise_lb_lower`); ∇₂u² read
# as printed, τ without Γ²₂₁u¹ (`typo_only`); and the component forms read as printed
# (`printed`).
# Each is solved with the derived balance and with relation (10)'s √2; the readings that
# annihilate the rotation also without a balance row (their own compatibility). Figure 7's
# scenes each, by collocation as the figures, on the grids of `forensics.membrane.numerics`
# (refined once where the error estimate exceeds its target or the sequence does not
# contract; second-order differences took twice the time, for larger errors that their
# estimates understated in places: paper/errata.md); the cylinder's scenes
# once (every reading is the derived operator on the cylinder, tests/test_readings.py). The
# four criteria of "reproduces the paper" are in `model/membrane/forensics.py`; each is decided
# with the error estimates.
#
# The slack λ is the uniform tangential force the discrete equations need to meet the closure:
# it vanishes under refinement when the closure is the one the reading's equations imply
# (derived, derived balance) and stays finite otherwise. The gauge spread is the change of
# ν_F when u² on ∂ω_T0 is shifted by the offsets of `forensics.membrane.gauge` (a rigid
# rotation): zero to round-off for the
# readings that annihilate the rotation, not for the others.

# %% tags=["hide-input"]
from figures import forensics_membrane

forensic_summary = table("forensics/membrane_summary")
forensic = table("forensics/membrane")
if forensic_summary is not None:
    at_min = [c for c in forensic_summary.columns if c.startswith("c_at_min_tau_")]
    show = ["candidate", "closure", "baseline_nu_F", "rho0_nu_F", *at_min, "minimum_near_1_8",
            "saddles_higher", "reproduces_paper", "gauge_spread", "max_abs_slack",
            "max_nu_F_error"]
    print(forensic_summary[show].to_string(index=False, float_format=lambda v: f"{v:.4g}"))
if forensic is not None:  # the paper's criteria from the forensic job's configuration
    job = {"forensics": config["forensics"]} if "forensics" in config else None
    glue_figure("forensics_membrane", forensics_membrane.draw(forensic, forensic_summary, job))
    tau = forensic["tau_max"].min()  # nu_F against c at the smallest tau_max, per reading
    curves = forensic[forensic["tau_max"] == tau].pivot_table(
        index="c", columns=["candidate", "closure"], values="nu_F")
    print(f"nu_F at tau_max = {tau:g} (errors <= {forensic['nu_F_error'].max():.1e}):")
    print(curves.to_string(float_format=lambda v: f"{v:.5f}"))

# %% [markdown]
# ```{glue:figure} forensics_membrane
# **Figures 6–7 under each reading of the tangential operator**, one panel per closure and
# τ_max, each reading a curve named in words; thick: the readings that reproduce the paper
# (all four criteria). On the panels, the paper's criteria: its baseline ν_F at c = 0 (star),
# the band of Figure 6's minimum "around c = 1/8" (green), and the cylinder's ν_F (dotted)
# that the saddles (c < 0, shaded) should exceed.
# ```
#
# **Finding** (paper/errata.md, "Figures 6–7: which reading of the tangential operator gives
# them", with the numbers). Only Δu^β read as the Laplace–Beltrami operator of each component
# meets all four criteria (with ∂^β raised or not), with the derived balance or its own
# compatibility: it puts the minimum near c = 1/8 for every τ_max and gives saddles ν_F well
# above the cylinder's (the table above). The front page's rows for Figures 6 and 7 say so:
# {{ claim_minimum_verdict }}; {{ claim_saddles_verdict }}. With (10)'s √2 no reading
# reproduces (its baseline fails). The componentwise operator drops the connection terms of
# the vector Laplacian: it is not the divergence of a stress, and its slack against the
# derived balance stays finite. The paper's curvature
# conclusions are therefore a property of that reading, not of the derived model, whose ν_F
# is largest on the cylinder.

# %% [markdown]
# ## Work against precision: finite differences and Chebyshev collocation
#
# `results/work_precision/membrane.csv` (`benchmarks/work_precision.py`, `snakemake --cores 2
# benchmarks`): per scene (a barrel, a saddle, law (8) on the cylinder) and method, the
# run time of a single-threaded solve (the median of repeated solves, from the default
# initial guess) against the error of ν_F, the reference being the finest value of a
# collocation sequence (for law (8) the finest of second-order differences, whose sequence
# is not monotone; stated in the table, with its own error estimate). The methods: second-
# and fourth-order differences on uniform grids (`accuracy: 2, 4`, the generated stencils of
# `derivations/stencils.py`), fourth order on nodes clustered toward the edges
# (`p4_graded`: the corners where a traction edge meets a free edge limit the uniform
# grids' order), and Chebyshev collocation (`spectral`, the default). Collocation reaches
# errors about a thousand times smaller than second-order differences at the same cost (the
# figure below; the design decisions, "Chebyshev collocation", give the measurements that
# chose it); law (8), singular where $u = 0$, gains from none of them and keeps second order.

# %% tags=["hide-input"]
wp = RESULTS / "work_precision" / "membrane.csv"  # a `snakemake --cores 2 benchmarks` run's
if not wp.exists():  # else the committed one's (benchmarks/results/: machine and BLAS kernels)
    wp = Path("benchmarks") / "results" / "work_precision" / "membrane.csv"
if wp.exists():
    from figures.work_precision import draw as draw_wp

    work = pd.read_csv(wp)
    glue_figure("work_precision_membrane", draw_wp(work))
    print(work[["scene", "method", "grid", "seconds", "error", "resolved",
                "operating_point"]].to_string(index=False))  # fmt: skip
else:
    print(f"({wp} not found: run `snakemake --cores 2 benchmarks`)")

# %% [markdown]
# ```{glue:figure} work_precision_membrane
# **Work against precision (membrane).** Run time of a solve against its error, one curve per
# method; the configured operating point starred, hollow points below the reference's error.
# ```

# %% [markdown]
# ## Stability stress suite (`results/stress/membrane.csv`)
#
# Every scene parameter swept alone to its extremes from the baseline (the values are those
# of `stress.membrane` in the configuration: $\tau_{\max}$ from just above $\tau_0$, $\varrho$
# from zero to a hundred times the paper's, $V$ past the speed where $f^3$ vanishes at the
# hanging end, $E$ over six decades, $\nu$ over its admissible range, the capstan limit
# $\varrho = V = 0$, grid sequences from the coarsest allowed to four times the paper's
# nodes), on three paths: the belt equation at $c = 0$, the 2-D solver at $c = 0$ and at
# $c = 1/40$; and $c$ over saddles and barrels up to the degenerate $c \to 1$ on the 2-D
# solver. Each scene ends in a result that passed its checks (the 2-D $\nu_F$ at $c = 0$
# within its error of the belt equation, the capstan value at $\varrho = 0$, $\nu_F$
# increasing with $\tau_{\max}$) or a named error saying
# what was reached (`model/membrane/stress.py`). Shown when present.

# %%
stress = table("stress/membrane")
if stress is not None:
    print(pd.crosstab([stress["sweep"], stress["path"]], stress["outcome"]).to_string(), "\n")
    refused = stress[stress["outcome"] != "result"]
    for row in refused.itertuples():
        print(f"{row.sweep} = {row.value} on {row.path}: {row.outcome}: {row.message[:160]}")

# %% [markdown]
# ## A correction chart for experimenters: $\nu_F/\mu_{\text{capstan}}$ (`results/chart/`)
#
# The capstan equation (1) turns a measured tension ratio $R = \tau_{\max}/\tau_0$ over an arc
# of contact $\theta$ into $\mu_{\text{capstan}} = \ln(R)/\theta$. The chart
# (`model/membrane/chart.py`, `snakemake --cores 2 chart`) gives the membrane model's
# $\nu_F$ over that $\mu$ on a grid of $R$, of the weight parameter
# $\beta = \varrho g r_0/\tau_0$ and of the curvature $c$, for each arc of `chart.arcs_deg`
# (the paper's $\pi/2$ and the arm phantom's $127\pi/360$ of Table 1): the scene
# $\tau_0 = r_0 = 1$, $\tau_{\max} = R$, $\varrho = \beta/g$, with $E$, $\nu$, $V$ and $l$ of
# the baseline. At $c = 0$ the belt equation answers exactly (at $\beta = 0$ it is the
# capstan equation: the correction is 1); elsewhere the 2-D solver with its error estimate.
# Each node that the model refuses (the weight alone carrying the tension, a grid sequence
# that does not converge) is a row naming the error. Between the nodes
# `model.membrane.chart.interpolate` answers in milliseconds, with a stated error: the
# largest difference between interpolated and direct solves at holdout points off the nodes
# (`chart.<level>.holdouts`), times `chart.safety_factor` (the holdouts sample the chart, they
# do not bound it), plus the largest solve error of the nodes. Measured at the holdouts, the
# correction is off by at most {glue:text}`chart_max_abs_error` (relative
# {glue:text}`chart_max_relative_error`, median {glue:text}`chart_median_relative_error`),
# and the stated error of ν_F is {glue:text}`chart_stated_error` at most over the arcs.
# Over the chart the correction falls to {glue:text}`chart_min_correction` (the smallest $R$,
# the largest $\beta$: the weight carries part of the tension), while curvature moves it from
# the cylinder's by at most {glue:text}`chart_curvature_shift`.

# %% tags=["hide-input"]
error_table = RESULTS / "chart" / "interpolation_error.csv"
if error_table.exists():
    from figures.chart import draw as draw_chart
    from model.membrane.chart import Chart, interpolate, read

    errors = pd.read_csv(error_table)
    charts = [Chart(read(RESULTS / "chart" / f"arc{arc:g}.csv"), row.stated_error_nu_F)
              for arc, row in zip(errors["arc_deg"], errors.itertuples(), strict=True)]
    glue_figure("chart", draw_chart(charts))
    print(errors.to_string(index=False, float_format=lambda v: f"{v:.3g}"), "\n")
    for name in ("max_abs_error", "max_relative_error", "median_relative_error"):
        glue(f"chart_{name}", f"{errors[name].max():.2g}", display=False)
    glue("chart_stated_error", f"{errors['stated_error_nu_F'].max():.2g}", display=False)
    nodes = pd.concat([c.nodes for c in charts], ignore_index=True)
    done = nodes[nodes["status"] == "result"].astype({"correction": float})
    glue("chart_min_correction", f"{done['correction'].min():.2f}", display=False)
    cylinder = done[done["c"] == 0].set_index(["arc_deg", "ratio", "beta"])["correction"]
    shift = (done.set_index(["arc_deg", "ratio", "beta"])["correction"] - cylinder).abs()
    glue("chart_curvature_shift", f"{shift.max():.2g}", display=False)
    refused = nodes[nodes["status"] != "result"]
    print(f"nodes: {sum(len(c.nodes) for c in charts)}, refused: {len(refused)}")
    beta = scene.rho * scene.g * scene.r0 / scene.tau0  # the baseline's weight parameter
    for ch in charts:
        for c in sorted(ch.nodes["c"].astype(float).unique()):
            value, bound = interpolate(ch, scene.tau_max / scene.tau0, beta, c)
            print(f"theta = {ch.arc_deg:g} deg, R = {scene.tau_max / scene.tau0:g}, "
                  f"beta = {beta:.4g}, c = {c:g}: nu_F / mu_capstan = {value:.4f} ± {bound:.1g}")
else:
    print(f"({error_table} not found: run `snakemake --cores 2 chart`)")

# %% [markdown]
# ```{glue:figure} chart
# **Correction chart.** $\nu_F/\mu_{\text{capstan}}$ against the tension ratio $R$, one curve
# per weight parameter $\beta$ (interpolated, the band its stated error; the nodes as points),
# one panel per curvature $c$ and arc of contact $\theta$.
# ```
