"""Figure 5 (Section 2.3): ν_F against the mass density ϱ for τ_max ∈ {1.5, 1.75, 2} (c = 0),
from results/figure5.csv, with the belt-equation curves.

    python -m figures.figure5 results/figure5.csv results/figure5.png results/figure5.pdf \
        --config results/config/JOB.json
"""

import sys

import pandas as pd

from figures.common import draw_by_tau, parameters, run


def draw(data: pd.DataFrame, scene: dict):
    return draw_by_tau(data, "rho", r"mass density $\varrho$",
                       f"Figure 5: {parameters(scene, 'c', 'E', 'nu', 'V')}", belt=True)


if __name__ == "__main__":
    sys.exit(run(draw, section="membrane"))
