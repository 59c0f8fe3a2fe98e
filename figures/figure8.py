"""Figure 8 (Section 3.3): the surface displacement and shear on r = a over the contact region
against the foundation's Young's modulus Ē, from results/figure8.csv.

One panel per measure, each on its own axis: the paper's grid sum, the L² norm over ω, the
norm over ω less its edge band (the converging measure) and, for the shear, the resultant
shear force; each with its grid error from the grid study (results/foundation_grid_study.csv)
as error bars and in words.

    python -m figures.figure8 results/figure8.csv results/figure8.png results/figure8.pdf \
        --config results/config/JOB.json --table grid_study=results/foundation_grid_study.csv
"""

import sys

import pandas as pd

from figures.common import draw_measures, figure_errors, parameters, run


def draw(data: pd.DataFrame, scene: dict, grid_study: pd.DataFrame | None = None):
    return draw_measures(
        data, "E_foundation", r"Young's modulus of the foundation $\bar E$",
        ["displacement", "shear"],
        rf"Figure 8: varying $\bar E$ ({parameters(scene, 'a0', 'nu_F', 'E', 'nu', 'h')})",
        *figure_errors(grid_study, "figure8"),
    )  # fmt: skip


if __name__ == "__main__":
    sys.exit(run(draw, section="foundation"))
