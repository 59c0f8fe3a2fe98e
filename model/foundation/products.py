"""Figures 8–10 of Section 3.3 from the config block ``foundation``: scenes, the paper's
surface sums, their L² counterparts, converging measures, and the per-scene fields.

Surface quantities on r = a over the contact region ω̄ (the captions: "in the contact
region"), at the grid nodes of ω̄:

- total displacement  (Σ_{Δx¹,Δx²} u_i u^i)^{1/2}  and  ‖u‖_{L²(ω)} = (∫_ω u_i u^i dω)^{1/2},
- total shear         |Σ T³_α T^α_3|^{1/2}        and  (∫_ω T³_α T^α_3 dω)^{1/2},
- total normal stress |Σ (T³_3)²|^{1/2}           and  (∫_ω (T³_3)² dω)^{1/2},
- total stress        |Σ T³_i T^i_3|^{1/2}        and  (∫_ω T³_i T^i_3 dω)^{1/2},

dω = a dx dθ, trapezoidal rule. Figure 10's total stress is the shear part and the normal part
together, T³_i T^i_3 = T³_α T^α_3 + (T³_3)² (g_33 = 1), so each of its measures squared is
the sum of theirs squared (`surface_parts`). The sums grow with the number of nodes; the L²
norms are the grid-independent quantities. Converging measures beside them: the same norms
over ω less a band of ``band_fraction`` of each side's extent along ∂ω (``*_l2_band``), the
resultant shear force |∫_ω (T³₁ e_x + a⁻¹T³₂ e_θ) dω| (``shear_resultant``) and the normal
resultant |∫_ω T³_3 dω| (``normal_resultant``; T³_3 < 0 at every node of ω̄ in every scene of
Figures 8–10: the shell presses on the foundation).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from model.core.errors import InadmissibleScene, ResolutionError
from model.core.files import writable, write_npz
from model.core.progress import Progress
from model.foundation.balance import imbalance, resultants
from model.foundation.contact import Solution, solve_scene
from model.foundation.job_layout import SCANNED, STUDY_SCENE
from model.foundation.scene import Numerics, Scene

log = logging.getLogger(__name__)


def base_scene(cfg: dict) -> Scene:
    """The Scene of ``cfg["foundation"]["scene"]`` (validated: ParameterError if bad)."""
    return Scene.from_config(cfg["foundation"]["scene"])


def numerics(cfg: dict, figure: str | None = None, **overrides) -> Numerics:
    """``foundation.numerics``, updated by the figure's own ``numerics`` entry if it has one
    (a figure whose scenes need a finer grid), then by ``overrides`` (a grid of the grid
    study)."""
    section = dict(cfg["foundation"]["numerics"])
    if figure is not None:
        section.update(cfg["foundation"][figure].get("numerics", {}))
    return Numerics.from_config(section, **overrides)


def scenes(cfg: dict, figure: str) -> list[tuple[float, Scene]]:
    """(scanned value, Scene) of Figure 8 (Ē), 9 or 10 (a₀); every scene validated before
    any solve."""
    base = base_scene(cfg)
    key = SCANNED[figure]
    return [(float(v), replace(base, **{key: float(v)})) for v in cfg["foundation"][figure][key]]


def surface_parts(sol: Solution) -> dict[str, np.ndarray]:
    """The squared surface quantities on ω̄ (module docstring): u_i u^i, the shear part
    T³_α T^α_3, the normal part (T³_3)² and the total T³_i T^i_3 = shear + normal."""
    return {"displacement": sol.displacement_squared, "shear": sol.shear_squared,
            "normal": sol.traction[2] ** 2, "stress": sol.stress_squared}  # fmt: skip


def measures(sol: Solution) -> dict[str, float]:
    """Every number a figure table reports for one solved scene."""
    parts = surface_parts(sol)
    return {
        **{f"total_{k}": sol.total(v) for k, v in parts.items()},
        **{f"{k}_l2": sol.l2(v) for k, v in parts.items()},
        **{f"{k}_l2_band": sol.l2(v, band=True) for k, v in parts.items()},
        "shear_resultant": float(np.linalg.norm(resultants(sol)["shear"])),
        "normal_resultant": float(abs(sol.weights @ sol.traction[2])),
        "limiting_fraction": sol.limiting_fraction,
        "newton_iterations": sol.newton_iterations,
        "active_set_updates": sol.active_set_iterations,
        "residual": sol.residual,
        "cycle_nodes": sol.cycle_nodes,
        "multiplier_violation": sol.multiplier_violation,
        "force_imbalance": imbalance(sol),
        "n_x": sol.shape[0],
        "n_theta": sol.shape[1],
        "n_r": sol.shape[2],
    }


def save_fields(sol: Solution, path: Path) -> None:
    """The fields on ω̄ (r = a) of one scene as .npz (atomically), for the notebook, with the
    load y the shell passes to the foundation and the `SAVED_MEASURES` (the forensic study
    reads Figure 9's solves from them: `model.foundation.forensics`)."""
    s = sol.scene
    m = measures(sol)
    write_npz(
        path,
        x=sol.x, theta=sol.theta, u=sol.u, traction=sol.traction,
        shear=np.sqrt(np.abs(sol.shear_squared)), stress=np.sqrt(np.abs(sol.stress_squared)),
        displacement=np.sqrt(np.abs(sol.displacement_squared)), indicator=sol.indicator,
        limiting=sol.limiting, multiplier=sol.multiplier, shape=np.array(sol.shape),
        E_bar=s.E_bar, a0=s.a0, nu_F=s.nu_F, load=sol.load,
        **{k: m[k] for k in SAVED_MEASURES},
    )  # fmt: skip


def fields_file(cfg: dict, figure: str, value: float) -> Path | None:
    """The .npz of one scene of ``figure`` in ``foundation.fields_dir`` (None if unset)."""
    fields_dir = cfg["foundation"]["fields_dir"]
    if not fields_dir:
        return None
    first = COLUMNS[figure][0]
    return Path(fields_dir.format(figure=figure)) / f"{figure}_{first}_{value:g}.npz"


NORMAL = ["total_normal", "normal_l2", "normal_l2_band", "normal_resultant"]
SHEAR = ["total_shear", "shear_l2", "shear_l2_band"]
# (the scanned column, the measures); the normal part and, for Figure 10, the shear part come
# after the diagnostics, where they were added (the earlier columns keep their places)
COLUMNS = {
    "figure8": ("E_foundation", ["total_displacement", "total_shear", "displacement_l2",
                                 "shear_l2", "displacement_l2_band", "shear_l2_band",
                                 "shear_resultant"], NORMAL),
    "figure9": ("a0", ["total_displacement", "total_shear", "displacement_l2", "shear_l2",
                       "displacement_l2_band", "shear_l2_band", "shear_resultant"], NORMAL),
    "figure10": ("a0", ["total_stress", "stress_l2", "stress_l2_band", "shear_resultant"],
                 SHEAR + NORMAL),
}  # fmt: skip
# the measures whose change under refinement the grid study reports (the grid error)
STUDIED = [f"{p}{k}{s}" for k in ("displacement", "shear", "normal", "stress")
           for p, s in (("total_", ""), ("", "_l2"), ("", "_l2_band"))] + [
           "shear_resultant", "normal_resultant"]  # fmt: skip
# what a scene's fields file keeps of its measures (the forensic study's figure-grid readings)
SAVED_MEASURES = (*STUDIED, "limiting_fraction", "cycle_nodes", "multiplier_violation")
DIAGNOSTICS = ["limiting_fraction", "newton_iterations", "active_set_updates", "residual",
               "cycle_nodes", "multiplier_violation", "force_imbalance", "n_x", "n_theta",
               "n_r"]  # fmt: skip


def check(sol: Solution, numerics: Numerics, where: str) -> Solution:
    """``sol`` if admissible: the friction condition (11) holds, g ≤ tol max|u| at every node
    of ω̄ (InadmissibleScene otherwise), and the force balance closes to ``balance_rtol``
    (`model.foundation.balance`; ResolutionError otherwise, the grid does not resolve it)."""
    g_max = float(sol.indicator.max())
    tol = numerics.friction_rtol * float(np.abs(sol.u).max())
    if g_max > tol:
        raise InadmissibleScene(f"{where}: the friction condition (11) fails, max g = "
                                f"{g_max:.3g} > {tol:.3g}")  # fmt: skip
    value = imbalance(sol)
    if value > numerics.balance_rtol:
        raise ResolutionError(
            f"{where}: the shell's edge forces and the traction it passes to the foundation "
            f"(plus the limiting zone's share) differ by {value:.3g} of the edge forces, more "
            f"than foundation.numerics.balance_rtol = {numerics.balance_rtol}: the grid "
            f"{sol.shape} does not resolve the scene"
        )
    return sol


def figure_table(cfg: dict, figure: str) -> pd.DataFrame:
    """One row per scene of ``figure``: the scanned value, the figure's measures, and how they
    were obtained (limiting fraction, iterations, residual, grid)."""
    num = numerics(cfg, figure)
    todo = scenes(cfg, figure)  # all parameters validated before the first solve
    fields_dir = cfg["foundation"]["fields_dir"]
    if fields_dir:  # a folder to write in, checked before the solves
        writable(Path(fields_dir.format(figure=figure)) / "check.npz", "foundation.fields_dir")
    solved = []
    progress = Progress(figure, len(todo), log)
    for v, sc in todo:
        scanned = f"{SCANNED[figure]} = {v:g}"
        solved.append((v, check(solve_scene(sc, num), num, f"{figure}, {scanned}")))
        progress.done(f"{scanned}, grid {'x'.join(map(str, solved[-1][1].shape))}")
    first, cols, added = COLUMNS[figure]
    rows = [{first: v, **{k: measures(sol)[k] for k in cols + DIAGNOSTICS + added}}
            for v, sol in solved]  # fmt: skip
    if fields_dir:  # only after every scene has converged; "{figure}" names the figure
        for v, sol in solved:
            save_fields(sol, fields_file(cfg, figure, v))
    return pd.DataFrame(rows)


def figure8(cfg: dict) -> pd.DataFrame:
    """Figure 8: total surface displacement and shear against Ē (a₀ = 1/4)."""
    return figure_table(cfg, "figure8")


def figure9(cfg: dict) -> pd.DataFrame:
    """Figure 9: total surface displacement and shear against a₀ (Ē = 10)."""
    return figure_table(cfg, "figure9")


def figure10(cfg: dict) -> pd.DataFrame:
    """Figure 10: total surface stress against a₀ (Ē = 10)."""
    return figure_table(cfg, "figure10")


def study_grid(entry) -> dict:
    """The numerics overrides of one grid of ``foundation.grid_study``: [n_x_contact,
    n_theta_contact], or a mapping of `Numerics` fields."""
    if not isinstance(entry, dict):
        n_x, n_theta = entry
        return {"n_x_contact": n_x, "n_theta_contact": n_theta}
    return dict(entry)


def study_scene(cfg: dict, figure: str) -> tuple[float, Scene]:
    """(scanned value, Scene) of the grid study's scene of ``figure``
    (`model.foundation.job_layout.STUDY_SCENE`)."""
    return scenes(cfg, figure)[STUDY_SCENE[figure]]


def grid_study(cfg: dict) -> pd.DataFrame:
    """One scene of each figure on the grid sequences ``foundation.grid_study[figure]``
    (name -> [grid, ...] (`study_grid`), each refining through the figure grid), with that
    figure's numerics; per sequence the relative change of each measure to the next finer
    grid, ``h`` the refined parameter (the x-spacing for "x", the smallest x-spacing, next to
    x = ±ℓ, for "x_edge", the r-spacing for "r", the clustered θ-grid's width for "width",
    else the mean θ-spacing on ω), the x-grading ``stretch_x``, and the wall time of each
    solve (``solve_s``; from cold caches unless the scene and grid, or the foundation and grid,
    were solved before in this process: the mode responses of a foundation are computed once,
    `model.foundation.job_layout`). Every solve is checked as a stress-suite result is
    (`check`): the friction condition must hold (InadmissibleScene otherwise), and
    ``balance_resolved`` says whether the force balance closes to ``balance_rtol`` (a coarse
    grid of a sequence may not: measured, Figure 8's Ē = 100 on θ-grid 30, w = 4e-5, by
    1.4 %)."""
    rows = []
    for figure, sequences in cfg["foundation"]["grid_study"].items():
        value, scene = study_scene(cfg, figure)
        for name, grids in sequences.items():
            for entry in grids:
                num = numerics(cfg, figure, **study_grid(entry))
                start = time.perf_counter()
                sol = solve_scene(scene, num)
                seconds = time.perf_counter() - start
                try:
                    check(sol, num, f"grid study {figure} {name} {entry}")
                    resolved = True
                except ResolutionError:  # a coarse grid of a sequence: reported, not refused
                    resolved = False
                width = math.nan if num.theta_width is None else num.theta_width
                h = {"x": 2 * scene.ell / num.n_x_contact,
                     "x_edge": float(np.diff(np.unique(sol.x)).min()),
                     "r": (scene.a - scene.a0) / (sol.shape[2] - 1),
                     "width": width}.get(name, math.pi / 2 / num.n_theta_contact)  # fmt: skip
                rows.append({"figure": figure, "value": value, "sequence": name,
                             "n_x_contact": num.n_x_contact,
                             "n_theta_contact": num.n_theta_contact, "theta_width": width,
                             "stretch_x": num.foundation_stretch[0],
                             "h": h, "solve_s": seconds, "balance_resolved": resolved,
                             **measures(sol)})  # fmt: skip
    table = pd.DataFrame(rows)
    for col in STUDIED:
        nxt = table.groupby(["figure", "sequence"])[col].shift(-1)
        table[f"{col}_change"] = (nxt - table[col]).abs() / nxt.abs()
    return table
