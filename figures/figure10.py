"""Figure 10 (Section 3.3): the total surface stress T³_i T^i_3 on r = a over the contact
region against the foundation's thickness a − a₀, beside its two parts, the shear part
T³_α T^α_3 and the normal part (T³_3)², each in a column of its own (the paper: "not only
... higher shear stresses but increasingly higher normal stresses"), from
results/figure10.csv. One panel per measure, grid errors as in Figure 8.

    python -m figures.figure10 results/figure10.csv results/figure10.png results/figure10.pdf \
        --config results/config/JOB.json --table grid_study=results/foundation_grid_study.csv
"""

import sys

import pandas as pd

from figures.common import draw_measures, figure_errors, parameters, run
from figures.figure9 import thickness_label


def draw(data: pd.DataFrame, scene: dict, grid_study: pd.DataFrame | None = None):
    return draw_measures(
        data, scene["a"] - data["a0"], thickness_label(scene), ["stress", "shear", "normal"],
        f"Figure 10: varying foundation thickness ({parameters(scene, 'E_bar', 'nu_F', 'E')})",
        *figure_errors(grid_study, "figure10"),
    )  # fmt: skip


if __name__ == "__main__":
    sys.exit(run(draw, section="foundation"))
