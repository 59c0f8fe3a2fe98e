"""Figure 9 (Section 3.3): the surface displacement and shear on r = a over the contact region
against the foundation's thickness a − a₀ (its inner radius a₀ varied), from
results/figure9.csv. Panels and grid errors as in Figure 8.

    python -m figures.figure9 results/figure9.csv results/figure9.png results/figure9.pdf \
        --config results/config/JOB.json --table grid_study=results/foundation_grid_study.csv
"""

import sys

import pandas as pd

from figures.common import draw_measures, figure_errors, parameters, run


def thickness_label(scene: dict) -> str:
    return rf"foundation thickness $a - a_0$ ($a = {scene['a']:g}$; $a_0$ varied)"


def draw(data: pd.DataFrame, scene: dict, grid_study: pd.DataFrame | None = None):
    return draw_measures(
        data, scene["a"] - data["a0"], thickness_label(scene), ["displacement", "shear"],
        f"Figure 9: varying foundation thickness ({parameters(scene, 'E_bar', 'nu_F', 'E')})",
        *figure_errors(grid_study, "figure9"),
    )  # fmt: skip


if __name__ == "__main__":
    sys.exit(run(draw, section="foundation"))
