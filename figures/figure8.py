"""Figure 8 (Section 3.3): total surface displacement and total surface shear on r = a over the
contact region against the foundation's Young's modulus Ē, from results/figure8.csv.

Each panel: the paper's grid sum (left axis), and on the right axis the grid-independent L²
norm over ω and the norm over ω less its edge band (the converging measure).

    python -m figures.figure8 results/figure8.csv results/figure8.png results/figure8.pdf
"""

import sys

import pandas as pd

from figures.style import plt, run

QUANTITIES = {
    "displacement": (r"$|\mathbf{u}|_{r=a}$", "displacement"),
    "shear": (r"$|\sum T^3_\alpha T^\alpha_3|^{1/2}_{r=a}$", "shear"),
    "stress": (r"$|\sum T^3_i T^i_3|^{1/2}_{r=a}$", "stress"),
}


def panel(ax, data: pd.DataFrame, x: str, quantity: str):
    """Grid sum (left axis) and L² norms (right axis) of ``quantity`` against column ``x``."""
    symbol, word = QUANTITIES[quantity]
    ax.plot(data[x], data[f"total_{quantity}"], "o-", color="C0", label=f"grid sum {symbol}")
    ax.set_ylabel(f"total surface {word} (grid sum)", color="C0")
    right = ax.twinx()
    right.grid(False)
    right.plot(data[x], data[f"{quantity}_l2"], "s--", color="C3", label=r"$L^2(\omega)$ norm")
    right.plot(data[x], data[f"{quantity}_l2_band"], "^:", color="C2",
               label=r"$L^2$ over $\omega$ less edge band")  # fmt: skip
    right.set_ylabel(r"$L^2$ norm", color="C3")
    lines = ax.get_lines() + right.get_lines()
    right.legend(lines, [line.get_label() for line in lines], loc="upper center",
                 bbox_to_anchor=(0.5, -0.17), ncol=2, fontsize=8)  # fmt: skip
    grid = (
        f"grid {int(data['n_x'].iloc[0])}×{int(data['n_theta'].iloc[0])}×{int(data['n_r'].max())}"
    )
    ax.set_title(f"Total surface {word} ({grid})")


def draw_pair(data: pd.DataFrame, x: str, xlabel: str, title: str):
    """Displacement and shear panels side by side."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained")
    for ax, quantity in zip(axes, ("displacement", "shear"), strict=True):
        panel(ax, data, x, quantity)
        ax.set_xlabel(xlabel)
    fig.suptitle(title)
    return fig


def draw(data: pd.DataFrame):
    return draw_pair(
        data, "E_foundation", r"Young's modulus of the foundation $\bar E$",
        r"Figure 8: varying $\bar E$ ($a_0 = 1/4$, $\nu_F = 1$, $E = 10^3$)",
    )  # fmt: skip


if __name__ == "__main__":
    sys.exit(run(draw))
