"""Section 3.3, Figures 9–10 and conclusion (iv): readings of the paper's surface measures and
set-up that could make stress and shear rise with the foundation's thickness a − a₀ (config
``forensics.foundation``), each over Figure 9's a₀ sweep.

Readings (`READINGS`), each giving the grid sums (Σ ·)^{1/2} of the figures:

- ``omega``: over the nodes of ω̄ on r = a, as the figures (the figure grid);
- ``whole_surface``: the displacement summed over every node of r = a, x ∈ [−L, L],
  θ ∈ [−π, π) (`surface_displacement`, synthesised from the same solution). The shear and
  stress vanish on r = a off ω̄ (those rows of the foundation are its traction-free condition),
  so their whole-surface sums are the ω̄ sums;
- ``covariant_squares``: the stress and shear read as Σ (T³_i)², without the metric of r = a,
  against T³_iT^i_3 = (T³₁)² + a⁻²(T³₂)² + (T³₃)² (T^i_3 = g^ij T³_j); they differ by a² in the
  θ-term;
- ``limiting_printed``: the printed limiting-equilibrium rows (``limiting_variant: printed``);
- ``uniform_<n_x>x<n_θ>``: the uniform second-order grid of ``uniform_grids`` (θ uniform with
  finite differences, x and r uniform, N_r from the x-spacing), at each size;
- ``study_<sequence>_<value>``: each grid of the grid study's sequences for Figures 9–10
  (``foundation.grid_study``; `study_grids`) other than the figure grid, named by its sequence
  and the value of the parameter it refines (``study_theta_120``: n_θ = 120), on the two ends
  of the sweep (`study_ends`: the sign of a trend, at a fraction of the cost). These are the
  grid study's own scenes for Figures 9 and 10 (`model.foundation.job_layout.STUDY_SCENE`), so
  their solves are read from its table (``forensics.foundation.grid_study_table``: the grid
  study job's, checked against ``foundation.grid_study``; `grid_study_solves`) where it is
  given, else solved here: the same numbers either way.

Is a trend with thickness a property of the model or of the grid? The grid readings (the
figure grid ``omega``, the grid study's grids, the uniform grids) report every measure of the
figure tables (`GRID_MEASURES`: the grid sums, the L² norms over ω and over ω less the edge
band of the displacement, shear, normal and total stress, the shear and normal resultants).
The sign of a trend is that of the change from the thinnest to the thickest foundation; a
measure's trend is *robust* when it has the same sign on every grid.

`foundation_table` gives the values per a₀, `foundation_summary` each reading's trend with
thickness against the paper's ("increases"). Figure 9's solves on the figure grid are read
from the fields the Figures 9–10 job wrote (``foundation.fields_dir``: the load y, the
traction, the measures; `model.foundation.products.save_fields`) where they are there, else
solved here: the same numbers either way.
"""

from __future__ import annotations

import functools
import json
from types import SimpleNamespace

import numpy as np
import pandas as pd

from model.core import resources
from model.core.errors import ParameterError
from model.core.parallel import run_all
from model.core.results import read_results_table
from model.core.theta_grid import theta_grid
from model.foundation.contact import solve_scene
from model.foundation.contact_grid import ContactGrid
from model.foundation.grid import numerics_shape
from model.foundation.products import (
    SAVED_MEASURES,
    STUDIED,
    fields_file,
    measures,
    numerics,
    scenes,
    study_grid,
    study_scene,
)
from model.foundation.reduction import load_sources
from model.foundation.responses import mirrored, mode_responses
from model.foundation.scene import Numerics

MEASURES = ("total_displacement", "total_shear", "total_stress")
GRID_MEASURES = tuple(STUDIED)  # every measure of the figure tables, on each grid reading
PAPER_TREND = "increases"  # (iii), (iv), Figure 10: each grows with the thickness
SWEEP_FIGURES = ("figure9", "figure10")  # the a₀ sweep's figures (the same scenes)
# the numerics entry a grid study sequence refines: its grids' names (else their position)
REFINED = {"theta": "n_theta_contact", "x": "n_x_contact", "r": "n_r",
           "x_edge": "n_x_contact", "width": "theta_width"}  # fmt: skip


def surface_displacement(sol, num: Numerics) -> np.ndarray:
    """u^i at every node of r = a, shape (3, N_x, N_θ): the foundation's response to the load
    y the shell passes to it, u(j) = Σ_m w_m Re(V[j, m] Σ_σ S_m[·, σ] (V⁻¹y_σ)_m)/Ē (as
    `model.foundation.responses.synthesise`, at every x- and θ-node of r = a, from the
    responses the solve used: `Responses.surface`)."""
    scene = sol.scene
    shape = numerics_shape(scene, num)
    n_x, n_theta, _ = shape
    theta = theta_grid(n_theta, num.theta_width)
    grid = ContactGrid(scene, shape, num.foundation_stretch, theta)
    sources = load_sources(grid.ix.size, num.x_symmetric)
    R = mode_responses(scene, shape, num.foundation_stretch, num.theta_width, sources)
    comp, ix = np.meshgrid(np.arange(3), np.arange(n_x), indexing="ij")
    ix, sign = mirrored(ix, comp, n_x, R.half)
    S = R.surface[:, comp, ix] * sign[None, :, :, None]  # (m, 3, N_x, σ)
    S = S.reshape(S.shape[0], 3 * n_x, len(sources))
    modes = theta.modes()
    y = sol.load.reshape(len(sources), grid.jt.size)  # y[σ, q]
    amplitude = np.einsum("mrs,ms->mr", S, modes.V_inv[:, grid.jt] @ y.T)
    u = ((modes.V * modes.weights) @ amplitude).real / scene.E_bar  # (N_θ, 3 N_x)
    return u.T.reshape(3, n_x, n_theta)


def _sum(values) -> float:
    return float(np.sqrt(abs(np.sum(values))))


def figure_solve(cfg: dict, a0: float, scene, num: Numerics):
    """Figure 9's solve of ``scene`` on the figure grid: what the readings use of it (scene,
    shape, load, traction and `SAVED_MEASURES`), from its fields file if there is one (the
    Figures 9–10 job's), else solved."""
    path = fields_file(cfg, "figure9", a0)
    if path is not None and path.is_file():
        with np.load(path) as f:
            return SimpleNamespace(scene=scene, shape=tuple(int(n) for n in f["shape"]),
                                   load=f["load"], traction=f["traction"],
                                   **{k: f[k].item() for k in SAVED_MEASURES})  # fmt: skip
    sol = solve_scene(scene, num)
    m = measures(sol)
    return SimpleNamespace(scene=scene, shape=sol.shape, load=sol.load, traction=sol.traction,
                           **{k: m[k] for k in SAVED_MEASURES})  # fmt: skip


def _figure_grid_readings(sol, num: Numerics) -> dict:
    """{reading: {measure: value}} of ``omega``, ``whole_surface``, ``covariant_squares`` of a
    `figure_solve`."""
    a = sol.scene.a
    m = vars(sol)
    u = surface_displacement(sol, num)
    t1, t2, t3 = sol.traction
    return {
        "omega": {k: m[k] for k in GRID_MEASURES},
        "whole_surface": {"total_displacement": _sum(u[0] ** 2 + (a * u[1]) ** 2 + u[2] ** 2)},
        "covariant_squares": {"total_shear": _sum(t1**2 + t2**2),
                              "total_stress": _sum(t1**2 + t2**2 + t3**2)},  # fmt: skip
    }


def _rows(reading: str, a0: float, values: dict, sol) -> list[dict]:
    n_x, n_theta, n_r = sol.shape
    how = {"limiting_fraction": sol.limiting_fraction, "cycle_nodes": sol.cycle_nodes,
           "multiplier_violation": sol.multiplier_violation, "grid": f"{n_x}x{n_theta}x{n_r}"}
    return [{"reading": reading, "a0": a0, "measure": k, "value": v, **how}
            for k, v in values.items()]  # fmt: skip


def study_grids(cfg: dict) -> dict[str, dict]:
    """{reading: numerics overrides} of the grid study's grids for Figures 9–10 other than the
    figure grid, each once (module docstring: ``study_<sequence>_<value>``)."""
    figure_grid, seen, grids = numerics(cfg, "figure9"), set(), {}
    for figure in SWEEP_FIGURES:
        for sequence, entries in cfg["foundation"]["grid_study"].get(figure, {}).items():
            for entry in entries:
                over = study_grid(entry)
                num = numerics(cfg, "figure9", **over)
                if num == figure_grid or num in seen:
                    continue
                seen.add(num)
                refined = REFINED.get(sequence)
                value = over[refined] if refined in over else entries.index(entry)
                grids[f"study_{sequence}_{value:g}"] = over
    return grids


def study_ends(cfg: dict) -> list:
    """(a₀, Scene) of the first and the last a₀ of Figure 9's sweep (the paper's: the thickest
    and the thinnest foundation), solved on each grid of `study_grids`."""
    sweep = scenes(cfg, "figure9")
    return sweep[:1] + sweep[-1:] if len(sweep) > 1 else sweep


GRID_STUDY_TABLE = "forensics.foundation.grid_study_table"


def grid_study_solves(cfg: dict) -> dict:
    """{(Scene, Numerics): what the readings use of that solve (shape, diagnostics and
    `GRID_MEASURES`)} of the grid study's rows for Figures 9 and 10 in the table at
    ``forensics.foundation.grid_study_table`` ({} when it is null). Each row must be the grid of
    ``foundation.grid_study`` in its place in its sequence, on the figure's study scene
    (ParameterError naming the key and the row otherwise: a table of another
    configuration)."""
    path = cfg["forensics"]["foundation"].get("grid_study_table")
    if not path:
        return {}
    table = read_results_table(path, "foundation_grid_study", flag=GRID_STUDY_TABLE,
                               columns=("figure", "sequence", "value", "n_x_contact",
                                        "n_theta_contact", "theta_width", "stretch_x",
                                        "n_x", "n_theta", "n_r", *SAVED_MEASURES))  # fmt: skip
    solves = {}
    for figure in SWEEP_FIGURES:
        studied = cfg["foundation"]["grid_study"].get(figure, {})
        value, scene = study_scene(cfg, figure)
        rows = table[table["figure"] == figure]
        if set(rows["sequence"]) != set(studied):
            raise ParameterError(f"{GRID_STUDY_TABLE}: the sequences of {figure} are not those "
                                 f"of foundation.grid_study.{figure} (a table of another "
                                 "configuration)")  # fmt: skip
        for name, entries in studied.items():
            part = rows[rows["sequence"] == name]
            if len(part) != len(entries):
                raise ParameterError(f"{GRID_STUDY_TABLE}: {len(part)} rows of {figure}'s "
                                     f"{name} sequence, against {len(entries)} grids in "
                                     f"foundation.grid_study.{figure}.{name}")  # fmt: skip
            for entry, (i, row) in zip(entries, part.iterrows(), strict=True):
                num = numerics(cfg, figure, **study_grid(entry))
                shape = numerics_shape(scene, num)
                width = np.nan if num.theta_width is None else num.theta_width
                if ((row["value"], row["n_x_contact"], row["n_theta_contact"],
                     row["stretch_x"]) != (value, num.n_x_contact, num.n_theta_contact,
                                           num.foundation_stretch[0])
                        or not np.array_equal(row["theta_width"], width, equal_nan=True)
                        or tuple(int(row[k]) for k in ("n_x", "n_theta", "n_r")) != shape):
                    raise ParameterError(f"{GRID_STUDY_TABLE}: row {i} is not the {name} grid "
                                         f"{entry} of foundation.grid_study.{figure} on the "
                                         f"study scene {value:g} (a table of another "
                                         "configuration)")  # fmt: skip
                solves[(scene, num)] = SimpleNamespace(
                    shape=shape, **{k: float(row[k]) for k in SAVED_MEASURES
                                    if k != "cycle_nodes"}, cycle_nodes=int(row["cycle_nodes"]))
    return solves


def _task(cfg_json: str, family: str) -> list[dict]:
    """Rows (reading, a0, measure, value, diagnostics) of one family of readings: ``figure``
    (omega, whole_surface, covariant_squares and limiting_printed: the figure grid, whose
    foundation responses the printed rows share), a uniform grid or a grid of the grid
    study."""
    cfg = json.loads(cfg_json)
    rows = []
    if family == "figure":
        num = numerics(cfg, "figure9")
        printed = num.but(limiting_variant="printed")
        for a0, scene in scenes(cfg, "figure9"):
            sol = figure_solve(cfg, a0, scene, num)
            for reading, values in _figure_grid_readings(sol, num).items():
                rows += _rows(reading, a0, values, sol)
            sol = solve_scene(scene, printed)
            rows += _rows("limiting_printed", a0, {k: measures(sol)[k] for k in MEASURES}, sol)
        return rows
    num, sweep, _ = family_grid(cfg, family)
    for a0, scene in sweep:
        sol = solve_scene(scene, num)
        rows += _rows(family, a0, {k: measures(sol)[k] for k in GRID_MEASURES}, sol)
    return rows


def read_rows(cfg: dict, family: str, solves: dict) -> list[dict] | None:
    """The rows of a grid-study family read from ``solves`` (`grid_study_solves`), or None when
    one of its scenes is not there (the family is solved)."""
    if not family.startswith("study_"):
        return None
    num, sweep, _ = family_grid(cfg, family)
    if any((scene, num) not in solves for _, scene in sweep):
        return None
    return [row for a0, scene in sweep
            for row in _rows(family, a0, {k: getattr(solves[(scene, num)], k)
                                          for k in GRID_MEASURES}, solves[(scene, num)])]


def read_families(cfg: dict) -> dict[str, list[dict] | None]:
    """{family of `families`: its rows read from the grid study's table (`read_rows`), or None
    where it is solved}."""
    solves = grid_study_solves(cfg)
    return {f: read_rows(cfg, f, solves) for f in families(cfg)}


def family_grid(cfg: dict, family: str) -> tuple:
    """(numerics, the a₀ sweep solved on them, the configuration key that sets the grid) of a
    task family of `families`."""
    if family == "figure":
        return numerics(cfg, "figure9"), scenes(cfg, "figure9"), "foundation.numerics"
    if family.startswith("study_"):
        return (numerics(cfg, "figure9", **study_grids(cfg)[family]), study_ends(cfg),
                "foundation.grid_study")  # fmt: skip
    n_x, n_theta = (int(v) for v in family.removeprefix("uniform_").split("x"))
    num = numerics(cfg, "figure9", n_x_contact=n_x, n_theta_contact=n_theta, n_r=None,
                   theta_width=None, foundation_stretch=(1.0, 1.0))  # fmt: skip
    return num, scenes(cfg, "figure9"), "forensics.foundation.uniform_grids"


def require_memory(cfg: dict, todo: list[str] | None = None) -> None:
    """Every grid the study solves (``todo``, else those of `families` that
    `grid_study_solves` does not hold) estimated before any is solved
    (`model.core.resources`): one that does not fit is refused, naming its family and the key
    that sets it."""
    if todo is None:
        todo = [f for f, rows in read_families(cfg).items() if rows is None]
    for family in todo:
        num, sweep, key = family_grid(cfg, family)
        for _, scene in sweep:
            shape = numerics_shape(scene, num)
            resources.require(f"{key}: the {family} grid {' x '.join(map(str, shape))}",
                              resources.foundation_bytes(shape, num.n_x_contact,
                                                         num.n_theta_contact, num.x_symmetric),
                              f"use fewer nodes ({key})")  # fmt: skip


def families(cfg: dict) -> list[str]:
    """The task families, the costliest first: the figure grid's readings, the grid study's
    grids (by their node count, most first), each uniform grid (finest first)."""
    grids = sorted(cfg["forensics"]["foundation"]["uniform_grids"], key=lambda g: -g[0] * g[1])
    study = sorted(study_grids(cfg).items(), key=lambda item: -nodes(cfg, item[1]))
    return (["figure"] + [name for name, _ in study]
            + [f"uniform_{n_x}x{n_t}" for n_x, n_t in grids])  # fmt: skip


def nodes(cfg: dict, overrides: dict) -> int:
    """The node count of the a₀ sweep's first scene on the figure numerics with ``overrides``."""
    num = numerics(cfg, "figure9", **overrides)
    return int(np.prod(numerics_shape(scenes(cfg, "figure9")[0][1], num)))


def grid_kind(reading: str) -> str:
    """What a reading varies: ``figure grid`` (omega), ``grid study``, ``uniform grid``, or
    ``reading`` (of the measures or the equations, on the figure grid)."""
    if reading == "omega":
        return "figure grid"
    if reading.startswith("study_"):
        return "grid study"
    return "uniform grid" if reading.startswith("uniform_") else "reading"


@functools.lru_cache(maxsize=4)
def _study(cfg_json: str) -> pd.DataFrame:
    """Every row, the costliest tasks run first, the rows in the order of the configuration."""
    cfg = json.loads(cfg_json)
    results = read_families(cfg)
    todo = [f for f, rows in results.items() if rows is None]
    require_memory(cfg, todo)
    results.update(zip(todo, run_all(_task, [(cfg_json, f) for f in todo]), strict=True))
    shown = ["figure", *study_grids(cfg), *(f for f in results if f.startswith("uniform_"))]
    return pd.DataFrame([row for family in shown for row in results[family]])


def _config_json(cfg: dict) -> str:
    return json.dumps({k: cfg[k] for k in ("foundation", "forensics")}, sort_keys=True)


def foundation_table(cfg: dict) -> pd.DataFrame:
    """results/forensics/foundation.csv: per reading, a₀ and measure the grid sum, with the
    limiting fraction, the two-cycle diagnostics and the grid of that solve."""
    return _study(_config_json(cfg)).copy()


def trend_with_thickness(a0, values) -> str:
    """'increases' / 'decreases' when ``values`` grow / fall strictly as a₀ decreases (the
    thickness a − a₀ grows), else 'not monotone'."""
    order = np.argsort(-np.asarray(a0, float))
    d = np.diff(np.asarray(values, float)[order])
    if (d > 0).all():
        return "increases"
    if (d < 0).all():
        return "decreases"
    return "not monotone"


def foundation_summary(cfg: dict) -> pd.DataFrame:
    """results/forensics/foundation_summary.csv: per reading and measure the values at the
    thickest and thinnest foundation, the relative change, the trend with thickness, whether
    it is the paper's, and the largest relative difference from the ``omega`` reading; then
    what the reading varies (`grid_kind`), the sign of the change from the thinnest to the
    thickest foundation (``sign``: +1 rises with thickness, −1 falls) and, for the grid
    readings, whether the measure's sign is the same nonzero one on every grid (``robust``;
    False for the other readings)."""
    table = _study(_config_json(cfg))
    omega = table[table["reading"] == "omega"].set_index(["a0", "measure"])["value"]
    rows = []
    for (reading, measure), part in table.groupby(["reading", "measure"], sort=False):
        part = part.sort_values("a0")
        thick, thin = part.iloc[0], part.iloc[-1]
        trend = trend_with_thickness(part["a0"], part["value"])
        ref = omega.loc[list(zip(part["a0"], part["measure"], strict=True))].to_numpy()
        difference = float(np.max(np.abs(part["value"].to_numpy() / ref - 1)))
        rows.append({"reading": reading, "measure": measure, "grid": thick["grid"],
                     "a0_thick": thick["a0"], "value_thick": thick["value"],
                     "a0_thin": thin["a0"], "value_thin": thin["value"],
                     "change": thick["value"] / thin["value"] - 1, "trend": trend,
                     "paper_trend": PAPER_TREND, "agrees": trend == PAPER_TREND,
                     "max_difference_from_omega": difference,
                     "max_multiplier_violation": float(part["multiplier_violation"].max()),
                     "grid_kind": grid_kind(reading),
                     "sign": int(np.sign(thick["value"] - thin["value"]))})  # fmt: skip
    summary = pd.DataFrame(rows)
    summary["robust"] = robust(summary)
    return summary


def robust(summary: pd.DataFrame) -> pd.Series:
    """Per row of a summary: a grid reading's measure whose ``sign`` is the same nonzero one
    on every grid reading (False for the other readings)."""
    on_grids = summary["grid_kind"] != "reading"
    same = summary[on_grids].groupby("measure")["sign"].agg(
        lambda v: bool(v.nunique() == 1 and v.iloc[0] != 0))  # fmt: skip
    return on_grids & summary["measure"].map(same).fillna(False).astype(bool)
