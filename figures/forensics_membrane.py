"""Figure 7 (Section 2.3) with every reading of the tangential operator: one panel per reading,
closure and τ_max ∈ {1.5, 2}, its ν_F against c (error bars) over the derived operator's with
the derived balance (grey), from results/forensics/membrane.csv.

    python -m figures.forensics_membrane results/forensics/membrane.csv OUT.png OUT.pdf
"""

import sys

import matplotlib.pyplot as plt
import pandas as pd

from figures.common import run

TAUS = (1.5, 2.0)
CLOSURES = {"derived_balance": "derived balance", "eq10_sqrt2": r"(10) with $\sqrt{2}$",
            "own_compatibility": "own compatibility"}  # fmt: skip


def draw(data: pd.DataFrame):
    readings = list(dict.fromkeys(data["candidate"]))
    rows = [(tau, closure) for tau in TAUS for closure in dict.fromkeys(data["closure"])]
    reference = data[(data["candidate"] == "derived") & (data["closure"] == "derived_balance")]
    fig, axes = plt.subplots(len(rows), len(readings), figsize=(2.9 * len(readings),
                             2.3 * len(rows)), sharex="col", squeeze=False,
                             layout="constrained")  # fmt: skip
    for line, (tau, closure) in zip(axes, rows, strict=True):
        ref = reference[reference["tau_max"] == tau]
        for ax, reading in zip(line, readings, strict=True):
            ax.plot(ref["c"], ref["nu_F"], "-", color="0.6", lw=2.5,
                    label="derived, derived balance")  # fmt: skip
            part = data[(data["candidate"] == reading) & (data["closure"] == closure)
                        & (data["tau_max"] == tau)]  # fmt: skip
            if len(part):
                ax.errorbar(part["c"], part["nu_F"], yerr=part["nu_F_error"], fmt="o-", ms=3,
                            capsize=2, color="C0" if tau == TAUS[0] else "C1",
                            label=f"{reading}, {CLOSURES.get(closure, closure)}")  # fmt: skip
            else:
                ax.text(0.5, 0.5, "not run", transform=ax.transAxes, ha="center")
            ax.axvline(0.0, color="k", lw=0.5)
            ax.set_title(f"{reading}\n{CLOSURES.get(closure, closure)}", fontsize="small")
        line[0].set_ylabel(rf"$\nu_F$, $\tau_{{\max}} = {tau:g}$")
    for ax in axes[-1]:
        ax.set_xlabel(r"$c$")
    axes[0][0].legend(fontsize=6, loc="lower left")
    fig.suptitle(r"Figure 7 ($\varrho = 0.01$, kinetic friction) with each reading of "
                 r"$\nabla_\alpha\tau^{\alpha\beta}$ and each closure (grey: derived, "
                 "derived balance)")  # fmt: skip
    return fig


if __name__ == "__main__":
    sys.exit(run(draw))
