"""Figure 6 (Section 2.3): ν_F against the curvature parameter
c ∈ {0, …, 9/40}
(barrel shapes, K ≥ 0) for τ_max ∈ {1.5, 1.75, 2}, from results/figure6.csv.

    python -m figures.figure6 results/figure6.csv results/figure6.png results/figure6.pdf \
        --config results/config/JOB.json
"""

import sys

import pandas as pd

from figures.common import draw_by_tau, parameters, run


def draw(data: pd.DataFrame, scene: dict):
    xlabel = r"curvature parameter $c$ ($\varphi = r_0 - 16c(x^1/l - 1/2)^4$)"
    title = r"Figure 6: $c \geq 0$ (barrel, $K \geq 0$), "
    title += parameters(scene, "rho", "E", "nu", "V")
    return draw_by_tau(data, "c", xlabel, title)


if __name__ == "__main__":
    sys.exit(run(draw, section="membrane"))
