"""Section 2.3 products: Figures 4–7, the quoted values and the sensitivity study, from the
`membrane` block of the configuration (internal: the tables of `model.core.products`), each
ν_F by `model.membrane.grid_sequence` (the belt equation at c = 0, the 2-D solver on the grid
sequence elsewhere); the ``method`` column says which answered each row
(`model.membrane.grid_sequence.METHODS`), ``variant``, ``friction`` and ``grids`` how.

Scenes of a scan are solved in order, the coarsest grid's Newton iteration seeded by the
previous scene's solution (continuation in τ_max, ϱ, c); a scene met twice in a scan is solved
once. Figures 6 and 7 are one scan (`curvature_scan`: Figure 7's scenes, which hold Figure
6's, then any of Figure 6's that Figure 7 lacks) whose rows each figure selects, so a value
of either does not depend on which was computed first, nor on whether both were; the workflow
computes them in one job, and the scan is computed once per configuration in a process.
"""

from __future__ import annotations

import json
import logging
from dataclasses import replace
from functools import lru_cache

import pandas as pd

from model.core.progress import Progress
from model.membrane.belt import XTOL, capstan_nu_F
from model.membrane.grid_sequence import (
    Estimate,
    Plan,
    belt_estimate,
    grid_text,
    nu_F_by_belt,
    nu_F_estimate,
    nu_F_on_grids,
    plan_from,
    scene_from,
)
from model.membrane.job_layout import variant_config

log = logging.getLogger(__name__)


def _scan(cfg, rows, what: str) -> pd.DataFrame:
    """One row per (extra columns, scene changes) of ``rows``, solved in order (continuation);
    a scene met again reuses its first estimate. Progress logged as ``what``."""
    plan = plan_from(cfg)
    out, seeds, solved = [], (), {}
    progress = Progress(what, len(rows), log)
    for extra, changes in rows:
        scene = scene_from(cfg, **changes)
        if scene not in solved:
            solved[scene] = nu_F_estimate(scene, plan, seeds)
        r = solved[scene]
        progress.done(", ".join(f"{k} = {v:g}" for k, v in changes.items()))
        seeds = r.solutions
        out.append({**extra, "nu_F": r.value, "nu_F_error": r.error,
                    "observed_order": r.observed_order, "asymptotic": r.asymptotic,
                    "max_strain": r.max_strain, **_how(plan, r)})
    return pd.DataFrame(out)


def _how(plan: Plan, r: Estimate) -> dict:
    """The columns saying how a ν_F was obtained: method, equations, friction, grids."""
    return {"method": r.method, "variant": plan.numerics.variant,
            "friction": plan.numerics.friction, "grids": grid_text(r.grids) or "none"}


def figure4(cfg: dict) -> pd.DataFrame:
    """Figure 4: ν_F against τ_max (c = 0), with the capstan (1) and belt-equation values."""
    taus = cfg["membrane"]["figure4"]["tau_max"]
    table = _scan(cfg, [({"tau_max": t}, {"tau_max": t}) for t in taus], "figure4")
    table["nu_F_capstan"] = [capstan_nu_F(t, s.tau0, s.arc)
                             for t, s in ((t, scene_from(cfg, tau_max=t)) for t in taus)]
    table["nu_F_belt"] = [nu_F_by_belt(scene_from(cfg, tau_max=t)) for t in taus]
    return table


def figure5(cfg: dict) -> pd.DataFrame:
    """Figure 5: ν_F against ϱ for three τ_max (c = 0), with the belt-equation values."""
    f = cfg["membrane"]["figure5"]
    pairs = [(t, r) for t in f["tau_max"] for r in f["rho"]]
    table = _scan(cfg, [({"tau_max": t, "rho": r}, {"tau_max": t, "rho": r}) for t, r in pairs],
                  "figure5")
    table["nu_F_belt"] = [nu_F_by_belt(scene_from(cfg, tau_max=t, rho=r)) for t, r in pairs]
    return table


def _curvature_scenes(cfg: dict, figure: str) -> list[tuple[float, float]]:
    """(τ_max, c) of Figure 6 or 7, in the order of the table: τ_max, then c = k/40."""
    f = cfg["membrane"][figure]
    return [(t, k / 40) for t in f["tau_max"] for k in f["c_over_40"]]


@lru_cache(maxsize=2)
def _curvature_table(membrane_json: str) -> pd.DataFrame:
    cfg = {"membrane": json.loads(membrane_json)}
    scenes = dict.fromkeys(_curvature_scenes(cfg, "figure7") + _curvature_scenes(cfg, "figure6"))
    return _scan(cfg, [({"tau_max": t, "c": c}, {"tau_max": t, "c": c}) for t, c in scenes],
                 "figures 6, 7")


def curvature_scan(cfg: dict) -> pd.DataFrame:
    """ν_F over Figure 7's scenes, then Figure 6's that Figure 7 lacks, in one scan (a
    function of ``membrane.scene``, ``numerics``, ``figure6`` and ``figure7`` only, computed
    once per process for each; do not modify the table returned)."""
    m = cfg["membrane"]
    return _curvature_table(json.dumps({k: m[k] for k in ("scene", "numerics", "figure6",
                                                           "figure7")}, sort_keys=True))


def _curvature_figure(cfg: dict, figure: str) -> pd.DataFrame:
    table = curvature_scan(cfg)
    row = {scene: i for i, scene in enumerate(zip(table["tau_max"], table["c"], strict=True))}
    rows = [row[scene] for scene in _curvature_scenes(cfg, figure)]
    return table.iloc[rows].reset_index(drop=True)


def figure6(cfg: dict) -> pd.DataFrame:
    """Figure 6: ν_F against c ∈ {0, …, 9/40} (barrel shapes, K ≥ 0) for three τ_max (rows of
    `curvature_scan`)."""
    return _curvature_figure(cfg, "figure6")


def figure7(cfg: dict) -> pd.DataFrame:
    """Figure 7: ν_F against c ∈ {−4/40, …, 9/40} (saddle and barrel shapes; rows of
    `curvature_scan`)."""
    return _curvature_figure(cfg, "figure7")


def sensitivity(cfg: dict) -> pd.DataFrame:
    """ν_F at the baseline with one of ν, E, V varied (Section 2.3's sentence on them)."""
    s = cfg["membrane"]["sensitivity"]
    rows = [({"parameter": k, "value": float(v)}, {k: v}) for k in ("nu", "E", "V") for v in s[k]]
    return _scan(cfg, rows, "sensitivity")


def values(cfg: dict) -> pd.DataFrame:
    """Every number Section 2.3 quotes, reproduced: name, value, error, how obtained (method,
    grids, a note); and the c < −4/40 extension of Figure 7 the text mentions (at τ_max of
    ``extension``)."""
    m = cfg["membrane"]
    scene = scene_from(cfg)
    plan = plan_from(cfg)
    rows = []

    def add(name, value, error, method, grids="none", note=""):
        rows.append({"name": name, "value": value, "error": error, "method": method,
                     "grids": grids, "note": note})

    def add_result(name, r: Estimate, note=""):
        add(name, r.value, r.error, r.method, grid_text(r.grids) or "none", note)

    add_result("baseline_nu_F", nu_F_on_grids(scene, plan), "the configured grid sequence")
    p1, p2 = (int(n) for n in m["paper_grid"])
    n1 = p1 + 1 if plan.numerics.symmetric and p1 % 2 == 0 else p1
    paper_grids = ((n1 - 1) // 4 + 1, (p2 - 1) // 4 + 1), ((n1 - 1) // 2 + 1, (p2 - 1) // 2 + 1)
    paper = nu_F_on_grids(scene, replace(
        plan, numerics=replace(plan.numerics, accuracy=2, grading=(0.0, 0.0)),
        grids=paper_grids + ((n1, p2),), max_refinements=0))
    add_result("baseline_nu_F_paper_grid", paper,
               f"second-order differences on the paper's {p1}x{p2} grid ({n1} nodes across for "
               "one on x1 = l/2; coarser grids' spacing ratio ~2)")
    for variant in m.get("variants", {}):
        variant_plan = plan_from(variant_config(cfg, variant))
        add_result(f"baseline_nu_F_{variant}", nu_F_on_grids(scene, variant_plan),
                   f"{variant_plan.numerics.variant} equations, "
                   f"{variant_plan.numerics.friction} friction")
    add("baseline_nu_F_belt", belt_estimate(scene, plan).value, XTOL, "belt",
        note=f"c = 0 belt equation (derivations/belt.py), Brent root-find to {XTOL:g}")
    add("baseline_nu_F_capstan", capstan_nu_F(scene.tau_max, scene.tau0, scene.arc), 0.0, "capstan",
        note="capstan (1): ln(tau_max/tau0)/(pi/2); the paper gives 0.258")
    add("baseline_nu_F_paper", 0.195, 0.0005, "printed", "160x250", "as printed in Section 2.3")
    ext = m["extension"]
    seeds = ()
    for k in ext["c_over_40"]:
        r = nu_F_estimate(scene_from(cfg, tau_max=ext["tau_max"], c=k / 40), plan, seeds)
        seeds = r.solutions
        add_result(f"extension_nu_F_tau{ext['tau_max']:g}_c{k}/40", r,
                   "Figure 7 extended to c < -4/40 (the text: 'not shown')")
    return pd.DataFrame(rows)
