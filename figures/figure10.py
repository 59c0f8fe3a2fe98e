"""Figure 10 (Section 3.3): the total surface stress (shear and normal) on r = a over the
contact region against the foundation's thickness a − a₀, from results/figure10.csv. One
panel per measure, as in Figure 8.

    python -m figures.figure10 results/figure10.csv results/figure10.png results/figure10.pdf \
        --config results/config/JOB.json
"""

import sys

import pandas as pd

from figures.common import draw_measures, parameters, run
from figures.figure9 import thickness_label


def draw(data: pd.DataFrame, scene: dict):
    return draw_measures(
        data, scene["a"] - data["a0"], thickness_label(scene), ["stress"],
        f"Figure 10: varying foundation thickness ({parameters(scene, 'E_bar', 'nu_F', 'E')})",
    )  # fmt: skip


if __name__ == "__main__":
    sys.exit(run(draw, section="foundation"))
