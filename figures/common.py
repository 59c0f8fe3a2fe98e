"""What every figure shares: matplotlib settings (Agg backend, readable fonts, PNG + PDF
output, PDFs without a creation date so that a rerun writes the same bytes), the command line
``python -m figures.NAME IN.csv OUT... [--config JOB.json]``, titles from the scene of the
job's configuration, and the drawing functions of the figures of one kind (ν_F curves per τ_max
for Section 2.3; one panel per measure of a surface quantity for Section 3.3)."""

import inspect
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.backend_bases import FigureCanvasBase  # noqa: E402

from model.core import config as configuration  # noqa: E402
from model.core.columns import table_at  # noqa: E402
from model.core.command_line import Parser  # noqa: E402
from model.core.errors import ParameterError  # noqa: E402
from model.core.files import save_figures, writable  # noqa: E402
from model.core.grid_error import grid_errors  # noqa: E402
from model.core.inputs import read_json_object  # noqa: E402
from model.core.results import read_results_table  # noqa: E402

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


# no date in a PDF (matplotlib writes the time of saving otherwise); PNGs carry none
METADATA = {".pdf": {"CreationDate": None}}


def save(fig, *paths: str | Path) -> None:
    """Save ``fig`` to every path (format from the suffix), atomically and together
    (`model.core.files.save_figures`), and close it."""
    try:
        save_figures(fig, paths, bbox_inches="tight", metadata_by_suffix=METADATA)
    finally:
        plt.close(fig)


# the results table each figure module draws (`model.core.columns`), where it
# is not the module's own name (the two work-precision tables declare the same columns)
TABLES = {"forensics_membrane": "forensics/membrane",
          "work_precision": "work_precision/membrane"}  # fmt: skip


def table_of(draw) -> str:
    """The results table the figure module of ``draw`` reads (`TABLES`); the module's name
    from its spec, as ``python -m figures.NAME`` runs it as __main__."""
    module = sys.modules[draw.__module__]
    spec = getattr(module, "__spec__", None)
    name = spec.name.rpartition(".")[2] if spec else Path(module.__file__).stem
    return TABLES.get(name, name)


def run(draw, argv: list[str] | None = None, section: str | None = None) -> int:
    """Command line of a figure module: draw the CSV into every output path; a ``draw`` with a
    ``scene`` parameter is given the scene of a configuration (``--config``: the data job's,
    results/config/<job>.json, or a whole one such as config/config.yaml, whose ``section``
    holds the scene) too, and one with further keyword parameters the tables given as
    ``--table NAME=CSV`` (a .json file: its object). Bad input: exit 2, one line naming it."""
    parser = Parser(usage="python -m figures.NAME DATA.csv OUT.png [OUT.pdf ...]"
                          " [--config JOB.json | config/config.yaml] [--table NAME=CSV ...]")
    parser.set_defaults(section=section)
    parser.add_argument("source")
    parser.add_argument("targets", nargs="+")
    parser.add_argument("--config", help="the data job's configuration (its scene: the title)")
    parser.add_argument("--table", action="append", default=[], metavar="NAME=CSV",
                        help="a further table the figure reads (the draw's keyword NAME)")
    args = parser.parse_args(argv)
    return parser.checked(draw_and_save, draw, args)


def draw_and_save(draw, args) -> int:
    check_targets(args.targets)
    data = read_results_table(args.source, table_of(draw), flag="DATA.csv")
    parameters = inspect.signature(draw).parameters
    tables = {}
    for entry in args.table:
        name, _, path = entry.partition("=")
        if name not in parameters or name in ("data", "scene") or not path:
            raise ParameterError(f"--table = {entry!r}: this figure reads no table {name!r}")
        tables[name] = (read_json_object(path, f"--table {name}") if path.endswith(".json")
                        else read_results_table(path, table_at(path),
                                                flag=f"--table {name}"))  # fmt: skip
    if "scene" not in parameters:
        if args.config:
            raise ParameterError(f"--config = {args.config!r}: this figure takes no scene")
        fig = drawn(draw, data, **tables)
    else:
        if not args.config:
            raise ParameterError("--config: this figure's title needs the data job's "
                                 "configuration (results/config/<job>.json)")  # fmt: skip
        fig = drawn(draw, data, read_scene(args.config, args.section), **tables)
    save(fig, *args.targets)
    return 0


def check_targets(paths: list[str]) -> None:
    """Every output path is writable, in a format matplotlib writes (refused before any
    drawing)."""
    formats = FigureCanvasBase.get_supported_filetypes()
    for path in paths:
        if Path(path).suffix.lower().lstrip(".") not in formats:
            raise ParameterError(f"OUT = {path!r}: no format for its suffix (one of "
                                 f"{', '.join(sorted(formats))})")  # fmt: skip
        writable(path, "OUT")


def read_scene(path: str, section: str | None = None) -> dict:
    """The scene of a data job's configuration (results/config/<job>.json: its one section
    with a scene), or of ``section`` of a YAML configuration (config/config.yaml)."""
    if Path(path).suffix.lower() in (".yaml", ".yml"):
        config = configuration.load(path)
    else:
        config = read_json_object(path, "--config")
    sections = [config[section]] if section in config else config.values()
    scenes = [s["scene"] for s in sections if isinstance(s, dict) and "scene" in s]
    if not scenes or not isinstance(scenes[0], dict):
        raise ParameterError(f"--config = {path!r}: no section with a scene")
    return scenes[0]


def drawn(draw, data: pd.DataFrame, *scene: dict, **tables: pd.DataFrame):
    """``draw(data, *scene, **tables)``; a column or scene parameter it lacks is refused by
    name."""
    try:
        return draw(data, *scene, **tables)
    except KeyError as err:
        raise ParameterError(f"no column or scene parameter {err}: the input is not this "
                       "figure's") from None


SYMBOLS = {
    "tau0": r"\tau_0", "tau_max": r"\tau_{\max}", "c": "c", "E": "E", "nu": r"\nu", "V": "V",
    "rho": r"\varrho", "a0": "a_0", "nu_F": r"\nu_F", "E_bar": r"\bar E", "h": "h",
}  # fmt: skip


def parameters(scene: dict, *keys: str) -> str:
    """The named scene parameters as ``$E = 1000$, $\\nu = 0.25$, ...`` for a title."""
    return ", ".join(f"${SYMBOLS[k]} = {scene[k]:g}$" for k in keys)


def method(data: pd.DataFrame) -> str:
    """How the ν_F column was obtained, from the ``method``, ``variant`` and ``friction``
    columns: the equations and friction reading of the 2-D rows, and whether c = 0 rows are
    the belt equation."""
    parts = []
    two_d = data[data["method"] == "2d"]
    if len(two_d):
        parts.append(f"2-D model, {two_d['variant'].iloc[0]}, "
                     f"{two_d['friction'].iloc[0]} friction")
    if (data["method"] == "belt").any():
        parts.append(r"$c = 0$: belt equation")
    return "; ".join(parts) or "2-D model"


def draw_by_tau(data: pd.DataFrame, x: str, xlabel: str, title: str, belt: bool = False):
    """ν_F (with error bars) against column ``x``, one curve per τ_max."""
    fig, ax = plt.subplots(figsize=(6, 4.2), layout="constrained")
    for i, (tau, part) in enumerate(data.groupby("tau_max")):
        ax.errorbar(part[x], part["nu_F"], yerr=part["nu_F_error"], fmt="o-", ms=4, capsize=2,
                    color=f"C{i}", label=rf"$\tau_{{\max}} = {tau:g}$")
        if belt:
            ax.plot(part[x], part["nu_F_belt"], ":", color=f"C{i}", lw=2,
                    label=rf"belt equation, $\tau_{{\max}} = {tau:g}$")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(r"coefficient of friction $\nu_F$")
    ax.set_title(f"{title}\n{method(data)}", fontsize="medium")
    n = data["tau_max"].nunique()
    fig.legend(loc="outside lower center", ncol=n)  # below the axes: it covers no curve
    return fig


QUANTITIES = {  # the symbol of a quantity on r = a, and its name in a column's title
    "displacement": (r"$(u_iu^i)^{1/2}$", "displacement"),
    "shear": (r"$(T^3_\alpha T^\alpha_3)^{1/2}$", "shear part"),
    "normal": (r"$|T^3_3|$", "normal part"),
    "stress": (r"$(T^3_iT^i_3)^{1/2}$", "total stress (shear and normal)"),
}
# the measures of a quantity, one panel each: column pattern, the panel's title, marker, colour
MEASURES = [
    ("total_{}", r"grid sum $|\sum\,\cdot\,|^{1/2}$ (the paper's)", "o-", "C0"),
    ("{}_l2", r"$L^2$ norm over $\omega$", "s--", "C3"),
    ("{}_l2_band", r"banded $L^2$ norm ($\omega$ less the edge band)", "^:", "C2"),
    ("{}_resultant", "resultant force", "d-.", "C4"),
]


def measures(data: pd.DataFrame, quantity: str) -> list[tuple[str, str, str, str]]:
    """(column, title, style, colour) of every measure of ``quantity`` present in ``data``."""
    found = []
    for pattern, title, style, colour in MEASURES:
        column = pattern.format(quantity)
        if column in data.columns:
            found.append((column, title, style, colour))
    return found


def grid_text(data: pd.DataFrame) -> str:
    n_x, n_theta, n_r = data["n_x"].iloc[0], data["n_theta"].iloc[0], data["n_r"].max()
    return f"grid {int(n_x)}×{int(n_theta)}×{int(n_r)}"


def error_text(error: float | None) -> str:
    """A panel's grid error (relative), as the panel states it."""
    return "grid error not measured" if error is None else f"grid error ±{100 * error:.2g} %"


def draw_measures(data: pd.DataFrame, x, xlabel: str, quantities: list[str], title: str,
                  errors: dict[str, float] | None = None, errors_from: str = ""):
    """One column of panels per quantity, one panel (its own axis) per measure, against ``x``
    (a column name or the values themselves); no empty panels (a column has as many as its
    quantity has measures). ``errors``: each measure's relative grid error
    (`model.core.grid_error`), drawn as error bars and stated in the panel;
    ``errors_from`` says where it was measured."""
    x = np.asarray(data[x] if isinstance(x, str) else x, float)
    errors = errors or {}
    columns = [measures(data, q) for q in quantities]
    for quantity, found in zip(quantities, columns, strict=True):
        if not found:  # refused by name (`drawn`)
            raise KeyError(MEASURES[0][0].format(quantity))
    rows = max(len(c) for c in columns)
    fig = plt.figure(figsize=(4.6 * len(quantities), 2.3 * rows + 1.2), layout="constrained")
    for subfig, quantity, found in zip(np.atleast_1d(fig.subfigures(1, len(quantities))),
                                       quantities, columns, strict=True):  # fmt: skip
        symbol, name = QUANTITIES[quantity]
        subfig.suptitle(f"{name} {symbol} on $r = a$", fontsize="large")
        axes = np.atleast_1d(subfig.subplots(len(found), 1, sharex=True))
        for ax, (column, panel, style, colour) in zip(axes, found, strict=True):
            error = errors.get(column)
            values = data[column].to_numpy(float)
            k = int(np.floor(np.log10(np.abs(values).max())))
            k = 0 if -2 <= k <= 2 else k  # the power of ten in the y-label, not above the axis
            bar = None if error is None else error * np.abs(values) / 10.0**k
            ax.errorbar(x, values / 10.0**k, yerr=bar, fmt=style, color=colour, ms=4,
                        capsize=2)  # fmt: skip
            ax.set_title(f"{panel}\n{error_text(error)}", fontsize="medium", loc="left")
            ax.set_ylabel(rf"$\times 10^{{{k}}}$" if k else "")
        axes[-1].set_xlabel(xlabel)
    note = f"; error bars: the grid error {errors_from}" if errors else ""
    fig.suptitle(f"{title}\n{grid_text(data)}{note}", fontsize="medium")
    return fig


def figure_errors(grid_study: pd.DataFrame | None, figure: str) -> tuple[dict, str]:
    """({measure: relative grid error}, where it was measured) of ``figure`` from the grid
    study's table (`model.core.grid_error`), or ({}, "") without one."""
    if grid_study is None or figure not in set(grid_study["figure"]):
        return {}, ""
    table = grid_errors(grid_study)
    value = grid_study.loc[grid_study["figure"] == figure, "value"].iloc[0]
    scan = r"$\bar E$" if figure == "figure8" else "$a_0$"
    return (table.loc[figure].dropna().to_dict(),
            f"(grid study, one scene: {scan} = {value:g})")
