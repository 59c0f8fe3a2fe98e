"""Figure 7 (Section 2.3): ν_F against the curvature parameter
c ∈ {−4/40, …, 9/40}
(saddle c < 0, barrel c > 0) for τ_max ∈ {1.5, 1.75, 2}, from results/figure7.csv.

    python -m figures.figure7 results/figure7.csv results/figure7.png results/figure7.pdf \
        --config results/config/JOB.json
"""

import sys

import pandas as pd

from figures.common import draw_by_tau, parameters, run


def draw(data: pd.DataFrame, scene: dict):
    xlabel = r"curvature parameter $c$ ($\varphi = r_0 - 16c(x^1/l - 1/2)^4$)"
    title = r"Figure 7: saddle ($c < 0$) and barrel ($c > 0$), "
    title += parameters(scene, "rho", "E", "nu", "V")
    return draw_by_tau(data, "c", xlabel, title)


if __name__ == "__main__":
    sys.exit(run(draw, section="membrane"))
