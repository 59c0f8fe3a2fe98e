"""Section 3.3: the grid error of each measure of Figures 8–10 at its figure's grid, read from
the grid study (results/foundation_grid_study.csv, `model.foundation.products.grid_study`).

The grid study solves one scene of each figure on sequences of grids, each refining one
direction (θ, x, r, the x-edge layers, the θ-clustering width) through the figure grid, and
gives each measure's relative change to the next finer grid (``<measure>_change``). The grid
error of a measure is the largest of these changes at the figure grid, over the directions:
the figure grid is the grid that every sequence of the figure passes through.
"""

from __future__ import annotations

import pandas as pd

GRID_COLUMNS = ["n_x_contact", "n_theta_contact", "theta_width", "n_r", "stretch_x"]


def at_figure_grid(study: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``study`` at each figure's grid, one per figure and sequence."""
    rows = []
    for _, part in study.groupby("figure", sort=False):
        grids = [set(map(tuple, seq[GRID_COLUMNS].to_numpy())) for _, seq in
                 part.groupby("sequence")]  # fmt: skip
        common = set.intersection(*grids)
        rows.append(part[[tuple(g) in common for g in part[GRID_COLUMNS].to_numpy()]])
    return pd.concat(rows)


def grid_errors(study: pd.DataFrame) -> pd.DataFrame:
    """Figure × measure: the grid error (relative) of every measure the study reports a change
    of; the columns are the measures' names (``shear_l2``, ...)."""
    changes = [c for c in study.columns if c.endswith("_change")]
    at = at_figure_grid(study)
    table = at.groupby("figure", sort=False)[changes].agg(lambda v: v.abs().max())
    return table.rename(columns=lambda c: c.removesuffix("_change"))


def grid_error(study: pd.DataFrame | None, figure: str, measure: str) -> float | None:
    """The grid error of ``measure`` in ``figure``, or None where the study (or the figure, or
    the measure) is absent."""
    if study is None:
        return None
    table = grid_errors(study)
    if figure not in table.index or measure not in table.columns:
        return None
    value = table.loc[figure, measure]
    return None if pd.isna(value) else float(value)
