"""The correction chart (results/chart/): ν_F / μ_capstan of the Section 2 membrane model over
the tension ratio R = τ_max/τ₀, the weight parameter β = ϱ g r₀/τ₀ and the curvature c, for
each arc of contact θ of ``chart.arcs_deg``, where μ_capstan = ln(R)/θ is the capstan
equation (1) read with that arc. An experimenter who measured R on a body of curvature c with
a fabric of weight β reads off how far the capstan μ is from the membrane's ν_F (`interpolate`).

In the paper's non-dimensional variables a scene of the chart is τ₀ = r₀ = 1, τ_max = R,
ϱ = β/g (`chart_scene`); E, ν, V, l and g are ``membrane.scene``'s, the numerics
``membrane.numerics``'s with ``chart.numerics`` (by default no refinement beyond the grid
sequence: its Richardson error, which the stated error includes, measured at a third of the
interpolation error or less, at a third of the cost). Each node is solved from scratch by
`model.membrane.grid_sequence.nu_F_estimate` (the belt equation at c = 0, the 2-D solver with its
Richardson error elsewhere), so a chart cut into chunks (``chunk_size`` nodes, one workflow
job each) merges into exactly the table computed in one piece. A node ends as a result or as
the model error it raised (column ``status``: InadmissibleScene, ConvergenceError,
ResolutionError); its value columns are text, a number or ``none``, as in the stress tables
(`model.core.stress`): never NaN.

The chart's stated error (results/chart/interpolation_error.csv, `interpolation_error`) is
measured: ν_F interpolated at the ``holdouts`` (points off the nodes) against direct solves
there, its largest difference times ``safety_factor`` (the holdouts sample the chart, they
do not bound it), plus the largest solve error of the chart's nodes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache, cached_property

import numpy as np
import pandas as pd
from scipy.interpolate import BarycentricInterpolator

from model.core.errors import InadmissibleScene, ParameterError
from model.core.results import read_results_table
from model.core.stress import NONE, attempt, message, number
from model.membrane.belt import capstan_nu_F
from model.membrane.grid_sequence import Plan, grid_text, nu_F_estimate, plan_from
from model.membrane.job_layout import chunk_count, level, nodes
from model.membrane.scene import Scene
from model.membrane.stress import with_numerics

AXES = ("ratio", "beta", "c")  # R = tau_max/tau0, beta = rho g r0/tau0, c
POINTS = 4  # nodes per axis of the local interpolation (cubic where the axis has four)
VALUE_COLUMNS = ("nu_F", "nu_F_error", "correction", "correction_error")
COLUMNS = ("node", "arc_deg", *AXES, "mu_capstan", "status", "method", *VALUE_COLUMNS, "grids",
           "message")  # fmt: skip
ERROR_COLUMNS = ("arc_deg", "holdouts", "compared", "max_abs_error", "median_abs_error",
                 "max_relative_error", "median_relative_error", "max_abs_error_nu_F",
                 "max_solve_error_nu_F", "safety_factor", "stated_error_nu_F")  # fmt: skip


def chart_scene(R: float, beta: float, c: float, arc: float, cfg: dict) -> Scene:
    """The membrane scene of chart point (R, β, c) for the arc ``arc`` (radians): τ₀ = r₀ = 1,
    τ_max = R, ϱ = β/g, the rest from ``membrane.scene`` (Section 2.3); checked."""
    s = cfg["membrane"]["scene"]
    if not s["g"] > 0:
        raise ParameterError(f"membrane.scene.g = {s['g']} must be positive for the chart "
                             "(rho = beta/g)")  # fmt: skip
    return Scene(tau0=1.0, r0=1.0, tau_max=float(R), rho=float(beta) / s["g"], g=s["g"],
                 c=float(c), arc=float(arc), E=s["E"], nu=s["nu"], V=s["V"],
                 l=s["l"]).check()  # fmt: skip


def chart_plan(cfg: dict) -> Plan:
    """The numerics of the chart's solves: ``membrane.numerics`` with ``chart.numerics``."""
    return plan_from(with_numerics(cfg, cfg["chart"]["numerics"]))


def _arc_deg(cfg: dict, arc_deg: float) -> float:
    if float(arc_deg) not in [float(a) for a in cfg["chart"]["arcs_deg"]]:
        raise ParameterError(f"arc {arc_deg:g} is not in chart.arcs_deg = "
                             f"{cfg['chart']['arcs_deg']}")  # fmt: skip
    return float(arc_deg)


@cache
def _solve(scene: Scene, plan):
    """(outcome, result or error) of one node (each solved once per process)."""
    return attempt(f"chart node {scene}", nu_F_estimate, scene, plan)


def node_row(cfg: dict, arc_deg: float, index: int) -> dict:
    """The chart row of node ``index`` for the arc ``arc_deg`` (degrees)."""
    R, beta, c = nodes(cfg)[index]
    arc = math.radians(arc_deg)
    scene, plan = chart_scene(R, beta, c, arc, cfg), chart_plan(cfg)
    mu = mu_capstan(R, arc_deg)
    row = {"node": index, "arc_deg": arc_deg, "ratio": R, "beta": beta, "c": c,
           "mu_capstan": mu}  # fmt: skip
    outcome, got = _solve(scene, plan)
    if outcome in ("traceback", "ParameterError"):  # a bug or bad input: not a chart row
        raise got
    if outcome != "result":
        return {**row, "status": outcome, "method": NONE,
                **dict.fromkeys(VALUE_COLUMNS, NONE), "grids": NONE, "message": message(got)}
    return {**row, "status": "result", "method": got.method, "nu_F": number(got.value),
            "nu_F_error": number(got.error), "correction": number(got.value / mu),
            "correction_error": number(got.error / mu),
            "grids": grid_text(got.grids) or NONE, "message": NONE}  # fmt: skip


def chunk(cfg: dict, arc_deg: float, index: int) -> pd.DataFrame:
    """Chunk ``index`` of the arc's chart: nodes index·k … (index + 1)·k − 1, k = chunk_size."""
    arc_deg = _arc_deg(cfg, arc_deg)
    if not 0 <= index < chunk_count(cfg):
        raise ParameterError(f"chunk {index} of arc {arc_deg:g}: the chart has "
                             f"{chunk_count(cfg)} chunks (0 ... {chunk_count(cfg) - 1})")
    k = level(cfg)["chunk_size"]
    rows = range(index * k, min((index + 1) * k, len(nodes(cfg))))
    return pd.DataFrame([node_row(cfg, arc_deg, i) for i in rows], columns=COLUMNS)


def merge(cfg: dict, arc_deg: float, chunks: list[pd.DataFrame]) -> pd.DataFrame:
    """The arc's chart from its chunks: every node exactly once (ParameterError otherwise),
    in node order."""
    arc_deg = _arc_deg(cfg, arc_deg)
    table = pd.concat(chunks, ignore_index=True)
    seen = table["node"].astype(int).tolist()
    expected = list(range(len(nodes(cfg))))
    if sorted(seen) != expected or not np.allclose(table["arc_deg"].astype(float), arc_deg):
        missing = sorted(set(expected) - set(seen))
        twice = sorted({n for n in seen if seen.count(n) > 1})
        raise ParameterError(f"chunks of arc {arc_deg:g} do not cover the chart once: nodes "
                             f"missing {missing}, repeated {twice}")  # fmt: skip
    return table.sort_values("node", ignore_index=True)[list(COLUMNS)]


STATUSES = ("result", "InadmissibleScene", "ConvergenceError", "ResolutionError")
CONSISTENT = 1e-12  # relative: a column recomputed from the others, written with repr


def read(path, flag: str | None = None) -> pd.DataFrame:
    """A chart or chunk CSV as written (``none`` stays a word), through the checked reader
    (`model.core.results.read_results_table`, its columns as ``chart/nodes`` declares them) and
    checked as a chart (`check_nodes`): ParameterError naming the file, row and column."""
    table = read_results_table(path, "chart/nodes", flag=flag, columns=COLUMNS)
    check_nodes(table, f"{flag} = {str(path)!r}" if flag else str(path))
    return table


def check_nodes(table: pd.DataFrame, where: str) -> None:
    """ParameterError naming the first row of the chart ``table`` that is not what `node_row`
    writes: a status of `STATUSES`; a result with every value column a number, a non-negative
    error, μ_capstan = ln(R)/θ, correction = ν_F/μ_capstan and its error ν_F's error over
    μ_capstan (so a value edited alone is caught); an error row with no value."""
    for i, row in enumerate(table.itertuples(index=False), start=1):
        at = f"{where}: row {i} (node {row.node})"
        if row.status not in STATUSES:
            raise ParameterError(f"{at}, column 'status': {row.status!r} is not one of "
                                 f"{', '.join(STATUSES)}")  # fmt: skip
        if not float(row.ratio) > 1:
            raise ParameterError(f"{at}, column 'ratio': {row.ratio!r} is not above 1")
        values = {c: getattr(row, c) for c in VALUE_COLUMNS}
        if row.status != "result":
            given = [c for c, v in values.items() if v != NONE]
            if given:
                raise ParameterError(f"{at}, column {given[0]!r}: a value in a row whose "
                                     f"status is {row.status}")  # fmt: skip
            continue
        missing = [c for c, v in values.items() if v == NONE]
        if missing:
            raise ParameterError(f"{at}, column {missing[0]!r}: none in a result row")
        nu_F, error, correction, correction_error = (float(values[c]) for c in VALUE_COLUMNS)
        mu = mu_capstan(float(row.ratio), float(row.arc_deg))
        expected = {"mu_capstan": (float(row.mu_capstan), mu),
                    "correction": (correction, nu_F / mu),
                    "correction_error": (correction_error, error / mu)}  # fmt: skip
        if error < 0:
            raise ParameterError(f"{at}, column 'nu_F_error': {error!r} is negative")
        for column, (got, want) in expected.items():
            if not math.isclose(got, want, rel_tol=CONSISTENT, abs_tol=1e-300):
                raise ParameterError(f"{at}, column {column!r}: {got!r}, but the row's other "
                                     f"columns give {want!r}: the chart was edited or "
                                     "corrupted")  # fmt: skip


def read_errors(path, flag: str | None = None) -> pd.DataFrame:
    """results/chart/interpolation_error.csv through the checked reader, every stated error
    non-negative and equal to safety_factor × max_abs_error_nu_F + max_solve_error_nu_F (as
    `interpolation_error` writes it): ParameterError naming the file, row and column."""
    table = read_results_table(path, "chart/interpolation_error", flag=flag,
                               columns=ERROR_COLUMNS)  # fmt: skip
    where = f"{flag} = {str(path)!r}" if flag else str(path)
    for i, row in enumerate(table.itertuples(index=False), start=1):
        stated = row.safety_factor * row.max_abs_error_nu_F + row.max_solve_error_nu_F
        negative = [c for c in ERROR_COLUMNS[3:] if getattr(row, c) < 0]
        if negative:
            raise ParameterError(f"{where}: row {i}, column {negative[0]!r}: "
                                 f"{getattr(row, negative[0])!r} is negative")  # fmt: skip
        if not math.isclose(row.stated_error_nu_F, stated, rel_tol=CONSISTENT):
            raise ParameterError(f"{where}: row {i}, column 'stated_error_nu_F': "
                                 f"{row.stated_error_nu_F!r}, but safety_factor × "
                                 f"max_abs_error_nu_F + max_solve_error_nu_F = {stated!r}")
    return table


def arc_chart(cfg: dict, arc_deg: float) -> pd.DataFrame:
    """The arc's chart in one piece (what `merge` of its chunks must equal)."""
    return merge(cfg, arc_deg, [chunk(cfg, arc_deg, i) for i in range(chunk_count(cfg))])


def chart(cfg: dict) -> pd.DataFrame:
    """Every arc's chart, one after the other (results/chart/arc<deg>.csv stacked)."""
    return pd.concat([arc_chart(cfg, a) for a in cfg["chart"]["arcs_deg"]], ignore_index=True)


@dataclass(frozen=True)
class Chart:
    """One arc's chart (its rows of results/chart/arc<deg>.csv) and the stated error of ν_F
    interpolated on it (``stated_error_nu_F`` of results/chart/interpolation_error.csv)."""

    nodes: pd.DataFrame
    stated_error_nu_F: float

    @cached_property
    def grid(self) -> tuple[list[np.ndarray], np.ndarray, np.ndarray]:
        """(the axes, ν_F on the nodes (NaN where none: in memory only), each node's status)."""
        table = self.nodes.astype({a: float for a in AXES})
        axes = [np.unique(table[a].to_numpy()) for a in AXES]
        values = np.full([len(x) for x in axes], np.nan)
        status = np.full(values.shape, "", dtype=object)
        for row in table.itertuples():
            at = tuple(int(np.searchsorted(x, getattr(row, a)))
                       for x, a in zip(axes, AXES, strict=True))  # fmt: skip
            status[at] = row.status
            if row.status == "result":
                values[at] = float(row.nu_F)
        return axes, values, status

    @property
    def arc_deg(self) -> float:
        return float(self.nodes["arc_deg"].iloc[0])


def _nu_F(chart: Chart, R: float, beta: float, c: float) -> float:
    """ν_F at (R, β, c) by Lagrange interpolation, axis by axis in (ln R, β, c), on the
    `POINTS` nodes around the point along each axis (cubic; fewer where an axis has fewer).
    ParameterError naming the coordinate outside the chart; InadmissibleScene if a node used
    has no value."""
    axes, values, status = chart.grid
    windows = []
    for name, x, q in zip(("ratio R", "beta", "c"), axes, (R, beta, c), strict=True):
        if not x[0] <= q <= x[-1]:
            raise ParameterError(f"{name} = {q:g} is outside the chart's range "
                                 f"[{x[0]:g}, {x[-1]:g}]")  # fmt: skip
        m = min(POINTS, len(x))
        lo = min(max(int(np.searchsorted(x, q)) - m // 2, 0), len(x) - m)
        windows.append(slice(lo, lo + m))
    used = status[tuple(windows)]
    if (used != "result").any():
        raise InadmissibleScene(
            f"the chart has no value at a node around R = {R:g}, beta = {beta:g}, c = {c:g}: "
            f"{sorted(set(used[used != 'result']))}")
    v = values[tuple(windows)]
    coords = [np.log(axes[0]), axes[1], axes[2]]
    for x, w, q in zip(coords, windows, (math.log(R), beta, c), strict=True):
        # rng fixed: SciPy computes the weights in a random order of the nodes, which moves
        # the last bits of ν_F from one run to the next
        v = BarycentricInterpolator(x[w], v, axis=0, rng=0)(q)
    return float(v)


def mu_capstan(R: float, arc_deg: float) -> float:
    """μ_capstan = ln(R)/θ, the capstan equation (1) with the arc θ = ``arc_deg``."""
    return capstan_nu_F(R, arc=math.radians(arc_deg))


def interpolate(table: Chart, R: float, beta: float, c: float) -> tuple[float, float]:
    """(ν_F/μ_capstan, its error bound) at (R, β, c), μ_capstan = ln(R)/θ: ν_F interpolated
    (`_nu_F`), the bound the chart's stated error of ν_F over μ_capstan."""
    mu = mu_capstan(R, table.arc_deg)
    return (_nu_F(table, R, beta, c) / mu, table.stated_error_nu_F / mu)


def _max_solve_error(nodes_table: pd.DataFrame) -> float:
    done = nodes_table[nodes_table["status"] == "result"]
    return float(done["nu_F_error"].astype(float).max()) if len(done) else 0.0


def interpolation_error(cfg: dict, charts: dict[float, pd.DataFrame]) -> pd.DataFrame:
    """results/chart/interpolation_error.csv: per arc, the correction interpolated at the
    holdouts against direct solves (absolute and relative: max and median), the largest
    difference in ν_F, the chart's largest solve error and the stated error of ν_F,
    ``safety_factor`` × the largest difference + the largest solve error. A holdout whose
    direct solve or interpolation is refused by the model is counted in ``holdouts`` only; one
    on a node or outside the chart is a ParameterError."""
    safety, holdouts, rows = cfg["chart"]["safety_factor"], level(cfg)["holdouts"], []
    plan, node_set = chart_plan(cfg), set(nodes(cfg))
    where = f"chart.{cfg['chart']['level']}.holdouts"
    for arc_deg in cfg["chart"]["arcs_deg"]:
        table = charts[arc_deg]
        on = Chart(table, 0.0)
        gaps, mus, directs = [], [], []
        for R, beta, c in holdouts:
            if (R, beta, c) in node_set:
                raise ParameterError(f"{where}: ({R:g}, {beta:g}, {c:g}) is a node of the "
                                     "chart; a holdout must lie off the nodes")  # fmt: skip
            outcome, direct = _solve(chart_scene(R, beta, c, math.radians(arc_deg), cfg), plan)
            if outcome in ("traceback", "ParameterError"):
                raise direct
            try:
                interpolated = _nu_F(on, R, beta, c)
            except InadmissibleScene:  # a node it needs was refused: not compared
                continue
            if outcome == "result":
                gaps.append(abs(interpolated - direct.value))
                mus.append(mu_capstan(R, arc_deg))
                directs.append(direct.value)
        if not gaps:
            raise ParameterError(f"{where}: none gives a value to compare at arc "
                                 f"{arc_deg:g}")  # fmt: skip
        gap, absolute = np.array(gaps), np.array(gaps) / np.array(mus)
        relative = gap / np.abs(directs)  # of the correction as of nu_F: the same mu divides
        solve_error = _max_solve_error(table)
        rows.append({"arc_deg": float(arc_deg), "holdouts": len(holdouts), "compared": len(gaps),
                     "max_abs_error": absolute.max(), "median_abs_error": np.median(absolute),
                     "max_relative_error": relative.max(),
                     "median_relative_error": np.median(relative),
                     "max_abs_error_nu_F": gap.max(), "max_solve_error_nu_F": solve_error,
                     "safety_factor": safety,
                     "stated_error_nu_F": safety * gap.max() + solve_error})  # fmt: skip
    return pd.DataFrame(rows, columns=ERROR_COLUMNS)


def chart_error(cfg: dict) -> pd.DataFrame:
    """`interpolation_error` on the charts computed in one piece (the workflow reads them
    from results/chart/arc<deg>.csv instead)."""
    return interpolation_error(cfg, {a: arc_chart(cfg, a) for a in cfg["chart"]["arcs_deg"]})
