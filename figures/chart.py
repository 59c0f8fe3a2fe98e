"""The correction chart (results/chart/): ν_F / μ_capstan against the tension ratio R, one
curve per weight parameter β (interpolated, `model.membrane.chart.interpolate`, with its stated
error as a band; the nodes as markers), one panel per curvature c and arc of contact θ.

    python -m figures.chart results/chart/interpolation_error.csv results/chart/arc90.csv \
        [results/chart/arcNN.csv ...] --out results/chart/chart.png results/chart/chart.pdf
"""

import sys

import matplotlib.pyplot as plt
import numpy as np

from figures.common import check_targets, drawn, save
from model.core.command_line import Parser
from model.core.errors import ModelError, ParameterError
from model.membrane.chart import Chart, interpolate, read, read_errors

SAMPLES = 60  # points per curve


def curve(chart: Chart, beta: float, c: float, ratios: np.ndarray):
    """(correction, error) at ``ratios``; NaN where the chart refuses a point (drawn as a gap)."""
    out = []
    for R in ratios:
        try:
            out.append(interpolate(chart, R, beta, c))
        except ModelError:
            out.append((np.nan, np.nan))
    return np.array(out).T


def draw(charts: list[Chart]):
    c_values = sorted({float(c) for ch in charts for c in ch.nodes["c"]})
    fig, axes = plt.subplots(len(charts), len(c_values), squeeze=False, sharex=True, sharey=True,
                             figsize=(3.4 * len(c_values), 3.0 * len(charts) + 0.8),
                             layout="constrained")  # fmt: skip
    for row, ch in zip(axes, charts, strict=True):
        nodes = ch.nodes.astype({"ratio": float, "beta": float, "c": float})
        arc = float(nodes["arc_deg"].iloc[0])
        ratios = np.geomspace(nodes["ratio"].min(), nodes["ratio"].max(), SAMPLES)
        for ax, c in zip(row, c_values, strict=True):
            for i, beta in enumerate(sorted(nodes["beta"].unique())):
                value, error = curve(ch, beta, c, ratios)
                ax.plot(ratios, value, "-", color=f"C{i}", label=rf"$\beta = {beta:g}$")
                ax.fill_between(ratios, value - error, value + error, color=f"C{i}", alpha=0.2,
                                lw=0)
                done = nodes[(nodes["beta"] == beta) & (nodes["c"] == c)
                             & (nodes["status"] == "result")]  # fmt: skip
                ax.plot(done["ratio"], done["correction"].astype(float), "o", ms=3.5,
                        color=f"C{i}")
            ax.axhline(1.0, color="0.4", lw=0.8, ls=":")
            ax.set_title(rf"$\theta = {arc:g}°$, $c = {c:g}$", fontsize="medium")
    for ax in axes[-1]:
        ax.set_xlabel(r"tension ratio $R = \tau_{\max}/\tau_0$")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"$\nu_F\,/\,\mu_{\rm capstan}$")
    axes[0, -1].legend(loc="lower right")
    fig.suptitle(r"Correction to the capstan $\mu = \ln(R)/\theta$ (membrane model, "
                 r"$\beta = \varrho g r_0/\tau_0$); bands: the stated interpolation error",
                 fontsize="medium")  # fmt: skip
    return fig


def main(argv: list[str] | None = None) -> int:
    parser = Parser(usage=__doc__)
    parser.add_argument("error", help="results/chart/interpolation_error.csv")
    parser.add_argument("charts", nargs="+", help="results/chart/arc<deg>.csv, one per arc")
    parser.add_argument("--out", nargs="+", required=True, help="PNG, PDF, ... to write")
    return parser.checked(draw_and_save, parser.parse_args(argv))


def draw_and_save(args) -> int:
    check_targets(args.out)
    error = read_errors(args.error, "ERROR.csv")
    tables = [read(path, "CHART.csv") for path in args.charts]
    try:
        stated = error.set_index("arc_deg")["stated_error_nu_F"]
        charts = [Chart(t, float(stated[float(t["arc_deg"].iloc[0])])) for t in tables]
    except KeyError as err:
        raise ParameterError(f"ERROR.csv or CHART.csv: no column or arc {err}") from None
    save(drawn(draw, charts), *args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
