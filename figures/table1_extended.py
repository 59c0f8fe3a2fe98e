"""Table 1 under the belt equation with the fabric's weight (Section 2.1 read through Section 2),
from results/table1_extended.csv.

Left: the coefficient of friction against applied mass, by the capstan equation (1) and by the
belt equation for each assumed areal density at the largest assumed radius (the largest
weight). Right: the relative change ν_F/μ − 1 of every row against the weight parameter
β = ϱ_A g r_0 w/T_0, by applied mass.

    python -m figures.table1_extended results/table1_extended.csv OUT.png OUT.pdf
"""

import sys

import pandas as pd

from figures.common import plt, run


def draw(data: pd.DataFrame):
    """The two-panel figure as a matplotlib Figure."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    radius = data["radius_m"].max()
    capstan = data.groupby("applied_mass_g", as_index=False).first()
    left.errorbar(capstan["applied_mass_g"], capstan["mu_capstan"], yerr=capstan["mu_capstan_se"],
                  fmt="s-", color="k", capsize=3, label=r"capstan eq. (1), $\mu$")
    densities = sorted(data["density_gsm"].unique())
    colours = plt.cm.viridis([i / max(len(densities) - 1, 1) for i in range(len(densities))])
    for gsm, colour in zip(densities, colours, strict=True):
        part = data[(data["density_gsm"] == gsm) & (data["radius_m"] == radius)]
        left.plot(part["applied_mass_g"], part["nu_F_belt"], "o--", ms=4, color=colour,
                  label=rf"belt, $\varrho_A$ = {gsm:g} g/m²")
    left.set_xlabel("applied mass $m$ (g)")
    left.set_ylabel("coefficient of friction")
    width = data["width_m"].iloc[0]
    left.set_title(f"Table 1, radius {radius * 100:g} cm, width {width * 1e3:g} mm")
    left.legend(loc="lower right", fontsize=8)
    for i, (mass, part) in enumerate(data.groupby("applied_mass_g")):
        right.plot(part["beta"], 100 * part["relative_change"], "o", ms=4, color=f"C{i}",
                   label=f"m = {mass:g} g")
    right.set_xlabel(r"weight parameter $\beta = \varrho_A g r_0 w / T_0$")
    right.set_ylabel(r"$\nu_F/\mu - 1$ (%)")
    right.set_title("Change from the capstan value, every density and radius")
    right.legend(loc="lower left")
    return fig


if __name__ == "__main__":
    sys.exit(run(draw))
