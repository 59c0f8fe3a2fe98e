"""Sensitivity study (Section 2.3): ν_F at the baseline with Poisson's ratio ν, Young's
modulus E or the speed V varied one at a time, from results/sensitivity.csv.

    python -m figures.sensitivity results/sensitivity.csv results/sensitivity.png OUT.pdf \
        --config results/config/JOB.json
"""

import sys

import pandas as pd
from matplotlib.ticker import NullFormatter

from figures.common import method, parameters, plt, run

LABELS = {"nu": r"Poisson's ratio $\nu$", "E": r"Young's modulus $E$", "V": r"speed $V$"}


def draw(data: pd.DataFrame, scene: dict):
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), layout="constrained", sharey=True)
    for ax, (name, label) in zip(axes, LABELS.items(), strict=True):
        part = data[data["parameter"] == name]
        ax.errorbar(part["value"], part["nu_F"], yerr=part["nu_F_error"], fmt="o-", ms=4,
                    capsize=2, label=r"$\nu_F$ (bar: Richardson error)")
        ax.set_xlabel(label)
        if name == "E":  # log axis labelled at the scanned values only (no minor labels)
            ax.set_xscale("log")
            ax.set_xticks(part["value"], [f"{v:g}" for v in part["value"]])
            ax.xaxis.set_minor_formatter(NullFormatter())
        ax.legend(loc="best")
    axes[0].set_ylabel(r"coefficient of friction $\nu_F$")
    fig.suptitle(f"Sensitivity at the baseline ({parameters(scene, 'tau_max', 'c', 'rho')}): "
                 + method(data))
    return fig


if __name__ == "__main__":
    sys.exit(run(draw, section="membrane"))
