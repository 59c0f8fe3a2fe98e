"""Work against precision (Sections 2.3 and 3.3): run time of a solve against its error, one
panel per scene (columns) and measure (rows), one curve per method in one colour throughout,
from results/work_precision/*.csv (benchmarks/work_precision.py). The configured operating
point is starred; points whose error the reference does not resolve (below 3× its error
estimate, the dotted line) are hollow; a grid that is itself the reference (error 0) is not
drawn. One legend for the figure, below the panels.

    python -m figures.work_precision DATA.csv OUT.png OUT.pdf
"""

import re
import sys

import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter

from figures.common import SYMBOLS, plt, run

MEASURES = {"displacement_l2": r"$\|u\|_{L^2(\omega)}$", "shear_resultant": "resultant shear"}
METHODS = {"p2": "2nd-order differences", "p4": "4th-order differences",
           "p4_graded": "4th-order, graded nodes", "spectral": "collocation",
           "clustered": r"clustered $\theta$-grid (spectral)",
           "uniform": r"uniform $\theta$-grid (2nd order)"}  # fmt: skip
SUFFIXES = {"richardson": "Richardson of 3 grids", "sequence": "sequence of 3 grids"}
PLAIN = FuncFormatter(lambda v, _: f"{v:g}")  # 0.5, 1, 2 on a log axis, not 2×10⁰


def minor_labels(digits: str) -> FuncFormatter:
    """Minor tick labels of a log axis at the leading digits ``digits`` only (2, 5: or 2, 3, 5
    on an axis of less than a decade and a half)."""
    return FuncFormatter(lambda v, _: f"{v:g}" if f"{v:e}"[0] in digits else "")


def scene_title(scene: str) -> str:
    """A scene label of the CSV, 'figure8 (E_bar = 100)' or 'law8 (tau_max = 1.5, c = 0)', as
    'Figure 8: $\\bar E = 100$' or 'law (8): $\\tau_{\\max} = 1.5$, $c = 0$'."""
    name, _, params = scene.partition(" (")
    name = re.sub(r"^figure(\d+)$", r"Figure \1", name).replace("law8", "law (8)")
    pairs = [f"${SYMBOLS.get(k, k)} = {v}$" for k, v in re.findall(r"(\w+) = ([^,)]+)", params)]
    return f"{name}: {', '.join(pairs)}" if pairs else name


def method_label(method: str) -> str:
    """'p4+richardson' as '4th-order differences, Richardson of 3 grids' (config names kept
    where `METHODS` has none)."""
    base, _, combined = method.partition("+")
    label = METHODS.get(base, base)
    return f"{label}, {SUFFIXES.get(combined, combined)}" if combined else label


def figure_number(scene: str) -> float:
    """The figure a scene label names ('figure10 (...)': 10), for panels in paper order; others
    keep their order (inf, a stable sort)."""
    m = re.match(r"figure(\d+)", scene)
    return int(m[1]) if m else float("inf")


def draw(data: pd.DataFrame):
    scenes = sorted(dict.fromkeys(data["scene"]), key=figure_number)
    measures = list(dict.fromkeys(data["measure"])) if "measure" in data else [None]
    colors = {m: f"C{i}" for i, m in enumerate(dict.fromkeys(data["method"]))}
    fig, axes = plt.subplots(len(measures), len(scenes), figsize=(4.6 * len(scenes),
                             3.6 * len(measures) + 0.9), layout="constrained",
                             squeeze=False)  # fmt: skip
    for row, measure in zip(axes, measures, strict=True):
        for ax, scene in zip(row, scenes, strict=True):
            part = data[data["scene"] == scene]
            if measure is not None:
                part = part[part["measure"] == measure]
            for method, rows in part.groupby("method", sort=False):
                rows = rows[rows["error"] > 0].sort_values("seconds")  # 0: the reference
                color, ok = colors[method], rows["resolved"].astype(bool)
                ax.loglog(rows["seconds"], rows["error"], "-", color=color, lw=1, alpha=0.6)
                ax.loglog(rows["seconds"][ok], rows["error"][ok], "o", color=color, ms=5)
                ax.loglog(rows["seconds"][~ok], rows["error"][~ok], "o", mfc="none",
                          color=color, ms=5)  # fmt: skip
                star = rows[rows["operating_point"].astype(bool)]
                ax.loglog(star["seconds"], star["error"], "*", color="k", ms=14, zorder=5)
            ax.axhline(float(np.median(part["reference_error"])), color="0.4", ls=":", lw=1)
            ax.xaxis.set_major_formatter(PLAIN)
            lo, hi = ax.get_xlim()
            ax.xaxis.set_minor_formatter(minor_labels("235" if hi / lo < 30 else "25"))
            ax.set_title(scene_title(scene), fontsize="medium")
            ax.set_xlabel("run time of a solve [s]")
        what = r"$\nu_F$" if measure is None else MEASURES.get(measure, measure)
        row[0].set_ylabel(f"error of {what}" + ("" if measure is None else " (relative)"))
    handles = [Line2D([], [], color=c, marker="o", label=method_label(m))
               for m, c in colors.items()]  # fmt: skip
    handles += [Line2D([], [], color="k", marker="*", ms=12, ls="none", label="configured"),
                Line2D([], [], color="0.4", marker="o", mfc="none", ls="none",
                       label="not resolved by the reference"),
                Line2D([], [], color="0.4", ls=":", label="reference error")]  # fmt: skip
    fig.legend(handles=handles, loc="outside lower center", ncols=min(len(handles), 4),
               fontsize="small")  # fmt: skip
    first = data.iloc[0]
    fig.suptitle(f"Work against precision ({first['platform']}, {first['cpus']} CPUs, BLAS "
                 f"threads {first['blas_threads']}; medians of repeated solves)",
                 fontsize="medium")  # fmt: skip
    return fig


if __name__ == "__main__":
    sys.exit(run(draw))
