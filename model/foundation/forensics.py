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
  finite differences, x and r uniform, N_r from the x-spacing), at each size.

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

from model.core.parallel import run_all
from model.core.theta_grid import theta_grid
from model.foundation.contact import solve_scene
from model.foundation.contact_grid import ContactGrid
from model.foundation.grid import numerics_shape
from model.foundation.products import SAVED_MEASURES, fields_file, measures, numerics, scenes
from model.foundation.reduction import load_sources
from model.foundation.responses import mirrored, mode_responses
from model.foundation.scene import Numerics

MEASURES = ("total_displacement", "total_shear", "total_stress")
PAPER_TREND = "increases"  # (iii), (iv), Figure 10: each grows with the thickness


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
        "omega": {k: m[k] for k in MEASURES},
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


def _task(cfg_json: str, family: str) -> list[dict]:
    """Rows (reading, a0, measure, value, diagnostics) of one family of readings: ``figure``
    (omega, whole_surface, covariant_squares and limiting_printed: the figure grid, whose
    foundation responses the printed rows share) or a uniform grid."""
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
    n_x, n_theta = (int(v) for v in family.removeprefix("uniform_").split("x"))
    num = numerics(cfg, "figure9", n_x_contact=n_x, n_theta_contact=n_theta, n_r=None,
                   theta_width=None, foundation_stretch=(1.0, 1.0))  # fmt: skip
    for a0, scene in scenes(cfg, "figure9"):
        sol = solve_scene(scene, num)
        rows += _rows(family, a0, {k: measures(sol)[k] for k in MEASURES}, sol)
    return rows


def families(cfg: dict) -> list[str]:
    """The task families, the costliest first: the figure grid's readings, each uniform grid
    (finest first)."""
    grids = sorted(cfg["forensics"]["foundation"]["uniform_grids"], key=lambda g: -g[0] * g[1])
    return ["figure"] + [f"uniform_{n_x}x{n_t}" for n_x, n_t in grids]


@functools.lru_cache(maxsize=4)
def _study(cfg_json: str) -> pd.DataFrame:
    cfg = json.loads(cfg_json)
    results = run_all(_task, [(cfg_json, f) for f in families(cfg)])
    return pd.DataFrame([row for rows in results for row in rows])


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
    it is the paper's, and the largest relative difference from the ``omega`` reading."""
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
                     "max_multiplier_violation": float(part["multiplier_violation"].max())})
    return pd.DataFrame(rows)
