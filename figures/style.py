"""Shared matplotlib settings for every figure: Agg backend, readable fonts, PNG + PDF output."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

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
