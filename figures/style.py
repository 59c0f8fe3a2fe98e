"""Shared matplotlib settings for every figure: Agg backend, readable fonts, PNG + PDF output,
and the command line every figure module shares: ``python -m figures.NAME IN.csv OUT...``."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

plt.rcParams.update(
    {
        "font.size": 11,
        "axes.titlesize": 12,
        "axes.labelsize": 11,
        "legend.fontsize": 9,
        "figure.dpi": 100,
        "savefig.dpi": 200,
        "axes.grid": True,
        "grid.alpha": 0.3,
    }
)


def save(fig, *paths: str | Path) -> None:
    """Save ``fig`` to every path (format from the suffix) and close it."""
    for path in paths:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, bbox_inches="tight")
    plt.close(fig)


def run(draw, argv: list[str] | None = None) -> int:
    """Command line of a figure module: draw the CSV ``argv[0]`` into every later path."""
    source, *targets = sys.argv[1:] if argv is None else argv
    if not targets:
        raise SystemExit("usage: python -m figures.NAME DATA.csv OUT.png [OUT.pdf ...]")
    save(draw(pd.read_csv(source)), *targets)
    return 0
