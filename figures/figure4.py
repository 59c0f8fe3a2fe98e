"""Figure 4 (Section 2.3): ν_F against τ_max (c = 0) from results/figure4.csv, with the
capstan value (1) and the c = 0 belt equation (weight and centripetal term).

    python -m figures.figure4 results/figure4.csv results/figure4.png results/figure4.pdf \
        --config results/config/JOB.json
"""

import sys

import pandas as pd

from figures.common import method, parameters, plt, run


def draw(data: pd.DataFrame, scene: dict):
    fig, ax = plt.subplots(figsize=(6, 4.2), layout="constrained")
    ax.errorbar(data["tau_max"], data["nu_F"], yerr=data["nu_F_error"], fmt="o-", ms=4,
                capsize=2, label=rf"$\nu_F$: {method(data)}")
    ax.plot(data["tau_max"], data["nu_F_capstan"], "--", color="C3",
            label=r"capstan (1): $\ln(\tau_{\max}/\tau_0)/(\pi/2)$")
    ax.plot(data["tau_max"], data["nu_F_belt"], ":", color="k", lw=2,
            label=r"belt equation ($c = 0$, weight, $\varrho V^2$)")
    ax.set_xlabel(rf"applied tension $\tau_{{\max}}$ ({parameters(scene, 'tau0')})")
    ax.set_ylabel(r"coefficient of friction $\nu_F$")
    ax.set_title(f"Figure 4: {parameters(scene, 'c', 'E', 'nu', 'V', 'rho')}"
                 "\n(bars: Richardson error estimate)", fontsize="medium")
    ax.legend(loc="upper left")
    return fig


if __name__ == "__main__":
    sys.exit(run(draw, section="membrane"))
