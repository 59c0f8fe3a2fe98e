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
# # Section 2.1 — The capstan equation and the experimental data (Table 1, Figure 3)
#
# Jayawardana, Ovenden & Cottenden (2017) start from the capstan equation, eq. (1),
#
# $$T_{\max} = T_0 \exp(\mu_F \theta),$$
#
# the relation between the tensions at the two ends of a string wound over a rough rigid
# cylinder through the arc of contact $\theta$. In the tensometer experiments a mass $m$
# hangs from one end of a fabric strip ($T_0 = m g$) and the tensometer records the force
# $F = T_{\max}$ needed to drag the strip over an arm phantom. Eq. (1) says the tension ratio
# $\delta\tau = T_{\max}/T_0$ is the same for every applied mass. Table 1 (from Karavokiros
# 2007) gives five repeats for each of four applied masses, on a Neoprene-covered cylinder with
# $\theta = 127\pi/360$.
#
# This notebook recomputes everything from the raw repeats in `data/table1_raw.csv`, with
# the workflow's configuration (section `experiment`; `config/config.yaml` when run on its
# own); the workflow writes the same numbers to `results/table1.csv` and
# `results/figure3.csv`.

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
import math

import numpy as np

from docs.notebook import config_source, glue_figure, workflow_config
from figures.figure3 import draw
from model.experiment.table1 import figure3_data, load_raw_table, table1

config = workflow_config()
print(f"configuration: {config_source()}")
theta = math.radians(config["experiment"]["contact_angle_deg"])
print(f"theta = {theta:.6f} rad = 127 pi/360: {math.isclose(theta, 127 * math.pi / 360)}")
load_raw_table(config["experiment"]["raw_data"])

# %% [markdown]
# (table1)=
# ## Table 1 recomputed
#
# The mean of the five repeats, its sample standard deviation, the tension ratio of every
# repeat and of the mean, and the coefficient of friction $\mu = \ln(\delta\tau)/\theta$
# that eq. (1) gives for the mean. `mean_agrees_with_printed` compares the recomputed mean
# with the printed one at the printed precision.

# %%
t1 = table1(config)
t1[["applied_mass_g", "mean_g", "std_g", "printed_mean_g", "mean_agrees_with_printed",
    "tension_ratio", "mu_capstan"]]

# %% [markdown]
# The printed mean for the lightest mass is {{ table1_m10_printed }} g, but the five readings
# printed beside it average to {{ table1_m10_mean }} g: either one reading or the mean was
# misprinted (recorded in `paper/errata.md`). The mean for the heaviest mass, printed
# {{ table1_m70_printed }} g, is {{ table1_m70_mean }} g, which agrees at the printed
# precision. Everything below uses the recomputed means.

# %%
disagree = t1.loc[~t1["mean_agrees_with_printed"]]
for _, row in disagree.iterrows():
    ratio_printed = row["printed_mean_g"] / row["applied_mass_g"]
    print(
        f"m = {row['applied_mass_g']:g} g: printed mean {row['printed_mean_g']:g} g gives "
        f"ratio {ratio_printed:.4f}, mu = {math.log(ratio_printed) / theta:.4f}; recomputed "
        f"{row['mean_g']:g} g gives ratio {row['tension_ratio']:.4f}, "
        f"mu = {row['mu_capstan']:.4f}"
    )

# %% [markdown]
# (figure3)=
# ## Figure 3: tension ratio against applied mass
#
# Every repeat, the mean per applied mass, and the constant ratio eq. (1) predicts for a
# single coefficient of friction $\bar\mu$ fitted to all twenty repeats (least squares in
# $\ln\delta\tau$). The right panel shows the coefficient of friction each reading implies.

# %% tags=["remove-input"]
f3 = figure3_data(config)
glue_figure("figure3", draw(f3))

# %% [markdown]
# ```{glue:figure} figure3
# **Figure 3.** {{ claim_figure3_says }} (Section 2.1). Reproduced: {{ claim_figure3_value }}.
# Verdict: **{{ claim_figure3_verdict }}**.
# ```

# %% [markdown]
# (figure3-rise)=
# ## Is the rise with applied mass more than scatter?
#
# The paper reads Figure 3 as "as the applied mass increases, the tension ratio increases
# also". A straight-line fit of the twenty per-repeat ratios against $m$ gives the slope and
# its standard error (ordinary least squares):

# %%
repeats = f3[f3["kind"] == "repeat"]
(slope, intercept), cov = np.polyfit(repeats["applied_mass_g"], repeats["tension_ratio"], 1,
                                     cov=True)
stderr = math.sqrt(cov[0, 0])
print(f"slope = {slope * 1e3:.2f} +/- {stderr * 1e3:.2f} per kg "
      f"({slope / stderr:.1f} standard errors from zero)")
mu_bar = f3.loc[f3["kind"] == "capstan_fit", "mu_capstan"].iloc[0]
spread = t1["mu_capstan"].max() - t1["mu_capstan"].min()
print(f"fitted capstan coefficient mu_bar = {mu_bar:.4f}; the per-mass means span "
      f"{t1['mu_capstan'].min():.4f} .. {t1['mu_capstan'].max():.4f} ({spread:.4f})")

# %% [markdown]
# The slope, {{ figure3_slope }} per kg, is {{ figure3_sigmas }} standard errors from zero,
# so with these readings the rise is not within the repeat-to-repeat scatter; most of it comes
# from the step between the two lightest masses (the curve flattens above). Eq. (1), with one
# $\mu$ for all masses, does not describe these data: this is the observation that motivates
# the models of Sections 2–3.

# %% [markdown]
# (table1-extended)=
# ## Can the fabric's weight explain the rise? Table 1 under the belt equation
#
# Eq. (1) ignores the strip's weight. Section 2's belt equation keeps it: a strip of areal
# density $\varrho_A$ and width $w$ over a cylinder of radius $r_0$, from the hanging end
# ($x^2 = -\pi/2$, tension $T_0 = m g$; the strip leaves the hanging side vertically) through
# the arc $\theta$ to the pulled end,
#
# $$\frac{dT}{dx^2} = \nu_F\,(T + \varrho_A g r_0 w \cos x^2 - \varrho_A V^2 w)
#   - \varrho_A g r_0 w \sin x^2, \qquad T(-\tfrac{\pi}{2}) = T_0,\quad
#   T(-\tfrac{\pi}{2} + \theta) = T_{\max}.$$
#
# **Non-dimensional form** (the paper's, Section 2.3; `model/experiment/rig.py`): tension per
# unit width $\tau = T/w$ scaled by $\tau_0 = T_0/w$ (so $\tau_0 = 1$ and
# $\tau_{\max} = T_{\max}/T_0$), lengths by $r_0$ (so $r_0 = 1$, the width $l = w/r_0$, the
# curvature $c/r_0$), the weight parameter $\beta = \varrho_A g r_0 w/T_0$ (the $\varrho g r_0$
# of the belt equation; a membrane scene of gravity $g_s$ has $\varrho = \beta/g_s$) and the
# inertia $\varrho_A V^2 w/T_0 = \beta\,\mathrm{Fr}^2$, $\mathrm{Fr} = V/\sqrt{g r_0}$ (the
# scene's speed is $\mathrm{Fr}\sqrt{g_s}$). So a measurement enters through $T_{\max}/T_0$,
# $\beta$, $\mathrm{Fr}$, $w/r_0$, $c/r_0$ and $\theta$ only; at $\varrho_A = 0$ the belt
# equation is eq. (1). `python -m model infer` applies this to one measurement (README).
#
# The source gives neither the fabric's areal density nor the phantom's radius, so both are
# assumed and swept (config `experiment.extended`): the densities, radii, strip width and
# speed below. The strip width is assumed too ({glue:text}`ext_width`; the paper's strips for
# the forearm work are 30 mm wide, Section 1). Only the weight on the arc of contact is counted:
# the hanging part of the strip, of unknown length, would add its weight to $T_0$ and lower
# every coefficient further, most at the lightest mass.

# %% tags=["hide-input"]
from myst_nb import glue

from figures.table1_extended import draw as draw_extended
from model.experiment.extended import table1_extended

extended = config["experiment"]["extended"]
print(f"assumed: areal densities {extended['densities_gsm']} g/m^2, radii {extended['radii_m']} m, "
      f"width {extended['width_m']} m, speed {extended['speed_m_s']} m/s")
t1x = table1_extended(config)
glue_figure("table1_extended", draw_extended(t1x))
t1x.groupby("applied_mass_g")[["beta", "mu_capstan", "nu_F_belt", "relative_change"]].agg(
    ["min", "max"])

# %% [markdown]
# ```{glue:figure} table1_extended
# **Table 1 with the fabric's weight.** Left: the capstan $\mu$ (mean over the repeats, with
# its standard error) and the belt-equation $\nu_F$ for each assumed density at the largest
# assumed radius. Right: the relative change $\nu_F/\mu - 1$ of every row against $\beta$.
# ```

# %% tags=["hide-input"]
light, heavy = t1x["applied_mass_g"].min(), t1x["applied_mass_g"].max()
worst = t1x.loc[t1x["beta"].idxmax()]  # the lightest mass, heaviest fabric, largest radius


def rise(table, column):
    """The change of ``column`` from the lightest to the heaviest applied mass."""
    by_mass = table.set_index("applied_mass_g")[column]
    return by_mass[heavy] - by_mass[light]


same_rig = t1x[(t1x["density_gsm"] == worst["density_gsm"])
               & (t1x["radius_m"] == worst["radius_m"])]
rise_capstan, rise_belt = rise(same_rig, "mu_capstan"), rise(same_rig, "nu_F_belt")
heavy_rows = t1x[t1x["applied_mass_g"] == heavy]
shift_light = worst["mu_capstan"] - worst["nu_F_belt"]
# what the prose below says in words, checked on every rig swept: the weight lowers every
# coefficient, and the corrected one rises with the mass by at least as much
rigs = t1x.groupby(["density_gsm", "radius_m"])
assert (t1x.loc[t1x["density_gsm"] > 0, "relative_change"] < 0).all()
assert all(rise(r, "nu_F_belt") >= rise(r, "mu_capstan") for _, r in rigs)
for name, value in {
    "ext_beta_min": f"{t1x['beta'].min():.2g}", "ext_beta_max": f"{t1x['beta'].max():.2g}",
    "ext_change_min": f"{100 * t1x['relative_change'].abs().min():.2f} %",
    "ext_change_max": f"{100 * t1x['relative_change'].abs().max():.1f} %",
    "ext_change_heavy": f"{100 * heavy_rows['relative_change'].abs().max():.2f} %",
    "ext_light": f"{light:g} g", "ext_heavy": f"{heavy:g} g",
    "ext_width": f"{1e3 * extended['width_m']:g} mm",
    "ext_worst_rig": f"{worst['density_gsm']:g} g/m² on a {100 * worst['radius_m']:g} cm radius",
    "ext_shift_light": f"{shift_light:.3f}",
    "ext_shift_sigmas": f"{shift_light / worst['mu_capstan_se']:.1f}",
    "ext_rise_capstan": f"{rise_capstan:.3f}", "ext_rise_belt": f"{rise_belt:.3f}",
    "ext_rise_more": f"{100 * (rise_belt / rise_capstan - 1):.0f} %",
}.items():
    glue(name, value, display=False)
    print(f"{name}: {value}")

# %% [markdown]
# **How much of the rise of $\mu$ with applied mass can the fabric's weight explain? None.**
# Over the assumed rigs ($\beta$ from {glue:text}`ext_beta_min` to
# {glue:text}`ext_beta_max`) the weight lowers the coefficient the readings imply, and lowers
# it most at the lightest mass ($\beta \propto 1/m$): so the corrected coefficient rises with
# the applied mass more steeply than the capstan one, not less. With the heaviest fabric on
# the largest radius ({glue:text}`ext_worst_rig`), the capstan $\mu$ rises by
# {glue:text}`ext_rise_capstan` from {glue:text}`ext_light` to {glue:text}`ext_heavy` and the
# belt $\nu_F$ by {glue:text}`ext_rise_belt`, {glue:text}`ext_rise_more` more.
#
# **Is Table 1's capstan $\mu$ over- or under-estimated?** Overestimated, as Section 2.3 finds
# for any mass density: by {glue:text}`ext_change_min` to {glue:text}`ext_change_max` of
# $\mu$ over the assumed densities and radii, at most {glue:text}`ext_change_heavy` at
# {glue:text}`ext_heavy`. The largest shift, {glue:text}`ext_shift_light` at
# {glue:text}`ext_light`, is {glue:text}`ext_shift_sigmas` standard errors of that mass's
# mean over the repeats. These figures assume the areal densities and radii swept, the
# width {glue:text}`ext_width`, a strip leaving the hanging side vertically and the weight on
# the arc of contact only; the hanging strip's weight, left out, would raise the overestimate.
