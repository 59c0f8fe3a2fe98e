"""Figure 5 (Section 2.3): ν_F against the mass density ϱ for τ_max ∈ {1.5, 1.75, 2} (c = 0),
from results/figure5.csv, with the belt-equation curves. `draw_by_tau` is shared with
Figures 6 and 7.

    python -m figures.figure5 results/figure5.csv results/figure5.png results/figure5.pdf
"""

import sys

import pandas as pd

from figures.style import plt, run


def method(data: pd.DataFrame) -> str:
    """How the ν_F column was obtained, from the ``how`` column: the equations and friction
    reading of the 2-D rows, and whether c = 0 rows are the belt equation."""
    how = data["how"].astype(str) if "how" in data else pd.Series(dtype=str)
    belt = how.str.startswith("belt")
    parts = []
    if (~belt).any():
        words = how[~belt].iloc[0].split(", ")
        parts.append("2-D model, " + ", ".join(words[1:3]))
    if belt.any():
        parts.append(r"$c = 0$: belt equation")
    return "; ".join(parts) or "2-D model"


def draw_by_tau(data: pd.DataFrame, x: str, xlabel: str, title: str, belt: bool = False):
    """ν_F (with error bars) against column ``x``, one curve per τ_max."""
    fig, ax = plt.subplots(figsize=(6, 4.2), layout="constrained")
    for i, (tau, part) in enumerate(data.groupby("tau_max")):
        ax.errorbar(part[x], part["nu_F"], yerr=part["nu_F_error"], fmt="o-", ms=4, capsize=2,
                    color=f"C{i}", label=rf"$\tau_{{\max}} = {tau:g}$")
        if belt:
            ax.plot(part[x], part["nu_F_belt"], ":", color=f"C{i}", lw=2,
                    label=rf"belt equation, $\tau_{{\max}} = {tau:g}$")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(r"coefficient of friction $\nu_F$")
    ax.set_title(f"{title}\n{method(data)}", fontsize="medium")
    ax.legend(loc="best", ncol=2 if belt else 1)
    return fig


def draw(data: pd.DataFrame):
    return draw_by_tau(data, "rho", r"mass density $\varrho$",
                       r"Figure 5: $c = 0$, $E = 10^3$, $\nu = 1/4$, $V = 0.01$", belt=True)


if __name__ == "__main__":
    sys.exit(run(draw))
