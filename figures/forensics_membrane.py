"""Figures 6–7 (Section 2.3) with every reading of the tangential operator: ν_F against c, one
panel per closure (rows) and τ_max (columns), every reading a curve named in words
(`figures.reading_names`), from results/forensics/membrane.csv. The readings that reproduce
the paper (all four criteria, results/forensics/membrane_summary.csv) are drawn thick with
markers where they do; the paper's criteria are on the panels (from the forensic job's
configuration, ``forensics.membrane.paper``): its baseline ν_F at c = 0 (τ_max of the
baseline), the band where Figure 6's minimum lies ("around c = 1/8"), and the cylinder's ν_F
that saddles (c < 0) exceed. The derived balance and the reading's own compatibility give
comparable ν_F, so they share the y-scale of a column; relation (10)'s √2 has its own.

    python -m figures.forensics_membrane results/forensics/membrane.csv OUT.png OUT.pdf \
        --table summary=results/forensics/membrane_summary.csv \
        --table job=results/config/forensics/membrane.json
"""

import sys

import pandas as pd

from figures.common import plt, run
from figures.reading_names import closure_name, read_as

# colours: the Laplace–Beltrami readings (which reproduce the paper) saturated, the others muted
COLOURS = {"derived": "0.1", "no_curvature": "#7f9fbf", "hodge": "#9fbf7f",
           "componentwise_lb": "C3", "componentwise_lb_lower": "C1", "typo_only": "#b89fcf",
           "printed": "#c8a87a"}  # fmt: skip
COMPARABLE = ("derived_balance", "own_compatibility")  # closures sharing a column's y-scale


def reproducing(summary: pd.DataFrame | None) -> set[tuple[str, str]]:
    """(reading, closure) pairs that reproduce the paper (all four criteria)."""
    if summary is None:
        return set()
    good = summary[summary["reproduces_paper"].astype(bool)]
    return set(zip(good["candidate"], good["closure"], strict=True))


def criteria(ax, paper: dict | None, tau: float, cylinder: float) -> None:
    """The paper's criteria on one panel: the minimum's band, the cylinder's ν_F (saddles lie
    above it), the baseline ν_F at the baseline's τ_max."""
    ax.axhline(cylinder, color="0.5", lw=0.8, ls=":")
    ax.axvline(0.0, color="k", lw=0.5)
    ax.axvspan(ax.get_xlim()[0], 0.0, color="0.5", alpha=0.07, lw=0)
    if paper is None:
        return
    low, high = paper["minimum_c"]
    ax.axvspan(low, high, color="C2", alpha=0.12, lw=0)
    if tau == paper["tau_max"]:
        ax.plot([0.0], [paper["baseline_nu_F"]], "*", color="k", ms=11, zorder=5)


def draw(data: pd.DataFrame, summary: pd.DataFrame | None = None, job: dict | None = None):
    paper = job["forensics"]["membrane"]["paper"] if job else None
    good = reproducing(summary)
    readings = list(dict.fromkeys(data["candidate"]))
    closures = list(dict.fromkeys(data["closure"]))
    taus = sorted(data["tau_max"].unique())
    fig, axes = plt.subplots(len(closures), len(taus), figsize=(4.6 * len(taus),
                             3.3 * len(closures) + 1.6), sharex=True, squeeze=False,
                             layout="constrained")  # fmt: skip
    for j in range(len(taus)):  # comparable closures share a column's y-scale
        shared = [axes[i, j] for i, cl in enumerate(closures) if cl in COMPARABLE]
        for ax in shared[1:]:
            ax.sharey(shared[0])
    for i, closure in enumerate(closures):
        for j, tau in enumerate(taus):
            ax = axes[i, j]
            here = data[(data["closure"] == closure) & (data["tau_max"] == tau)]
            for reading in readings:
                curve = here[here["candidate"] == reading].sort_values("c")
                if not len(curve):
                    continue
                thick = (reading, closure) in good
                ax.plot(curve["c"], curve["nu_F"], "o-" if thick else "-",
                        color=COLOURS.get(reading, "0.4"), lw=2.6 if thick else 1.1, ms=3.5,
                        zorder=4 if thick else 2)  # fmt: skip
            cylinder = here.loc[here["c"] == 0.0, "nu_F"].iloc[0]
            ax.set_xlim(data["c"].min() - 0.01, data["c"].max() + 0.01)
            criteria(ax, paper, tau, cylinder)
            ax.set_title(rf"$\tau_{{\max}} = {tau:g}$, {closure_name(closure)}",
                         fontsize="medium")  # fmt: skip
        axes[i, 0].set_ylabel(r"coefficient of friction $\nu_F$")
    for ax in axes[-1]:
        ax.set_xlabel(r"curvature parameter $c$ ($c < 0$: saddles)")
    handles = [plt.Line2D([], [], color=COLOURS.get(r, "0.4"),
                          lw=2.6 if any(r == g for g, _ in good) else 1.1,
                          marker="o" if any(r == g for g, _ in good) else None,
                          label=read_as(r, tex=True) + (" — reproduces the paper"
                                              if any(r == g for g, _ in good) else ""))
               for r in readings]  # fmt: skip
    if paper is not None:
        handles += [
            plt.Line2D([], [], marker="*", color="k", ls="none", ms=11,
                       label=rf"paper: $\nu_F = {paper['baseline_nu_F']:g}$ at $c = 0$, "
                             rf"$\tau_{{\max}} = {paper['tau_max']:g}$"),
            plt.Rectangle((0, 0), 1, 1, color="C2", alpha=0.25,
                          label="paper: the minimum of Figure 6, “around c = 1/8”"),
            plt.Line2D([], [], color="0.5", ls=":", label="paper: saddles (shaded, c < 0) "
                       "higher than the cylinder (c = 0)"),
        ]  # fmt: skip
    fig.legend(handles=handles, loc="outside lower center", ncol=2, fontsize="small")
    fig.suptitle(r"Figures 6–7 ($\varrho = 0.01$, kinetic friction) under each reading of the "
                 r"printed $\nabla_\alpha\tau^{\alpha\beta}$ (errors ≤ "
                 f"{data['nu_F_error'].max():.0e}; thick: reproduces the paper, all four "
                 "criteria)")  # fmt: skip
    return fig


if __name__ == "__main__":
    sys.exit(run(draw))
