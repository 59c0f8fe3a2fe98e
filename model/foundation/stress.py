"""Section 3.3 stress suite (results/stress/foundation.csv): every scene parameter of
``stress.foundation.sweeps`` swept to its extremes, one at a time from ``foundation.scene``,
and the paper's scene on the coarsest grids the solver allows (``stress.foundation.grids``).
Each scene ends as `model.core.stress` says. The grids of ``foundation.grid_study`` are not
solved again here (they were 80 % of this suite's time): the grid study checks every one of
its solves, the friction condition strictly and the force balance per row
(`model.foundation.products.grid_study`).

A parameter scene is solved on the numerics overrides of ``stress.foundation.refinement`` in
turn (the coarsest grid of the grid study first, then the figure grid): the next only when
the force balance refuses the grid (ResolutionError), and the row names the grid that
answered. A result has passed the checks of `model.foundation.products.check` (column
``checks``): the friction condition (11) at every node of ω̄ and the force balance within
``foundation.numerics.balance_rtol``; and, where the h and Ē sweeps hold a pair with the same
Ē/h, the similarity of the equations (``similarity``): the shell rows are h times the
membrane's, so dividing h by k and multiplying Ē by k leaves u unchanged and scales the
traction by 1/k (measured: equal to 2e-12 relative; checked to SIMILARITY_RTOL).
"""

from __future__ import annotations

import math
from dataclasses import replace

import pandas as pd

from model.core.stress import NONE, add_check, attempt, message, number, verdict
from model.foundation.contact import solve_scene
from model.foundation.grid import numerics_shape
from model.foundation.products import base_scene, check, measures, numerics

SCENE_COLUMNS = ("E_bar", "a0", "nu_F", "tau_max", "h")
VALUES = ("displacement_l2", "shear_resultant", "limiting_fraction", "force_imbalance",
          "newton_iterations")  # fmt: skip
CHECKS = ["friction_condition", "force_balance"]
COLUMNS = ("sweep", "value", *SCENE_COLUMNS, "outcome", "grid", *VALUES, "checks", "message")
SIMILARITY_RTOL = 1e-8  # Newton stops at a relative step of 1e-10; 100x for the round-off


def overrides_text(overrides: dict) -> str:
    return ", ".join(f"{k}={v}" for k, v in sorted(overrides.items())) or "foundation.numerics"


def scenes(cfg: dict):
    """(sweep, value as text, scene overrides, numerics overrides in turn) of every scene."""
    s = cfg["stress"]["foundation"]
    for parameter, values in sorted(s["sweeps"].items()):
        for v in values:
            yield parameter, number(v), {parameter: v}, s["refinement"]
    for over in s["grids"]:
        yield "grids", overrides_text(dict(over)), {}, [dict(over)]


def _solve(cfg, scene_over, numerics_over, where):
    scene = replace(base_scene(cfg), **scene_over)
    num = numerics(cfg, **numerics_over)
    shape = "x".join(map(str, numerics_shape(scene, num)))
    return shape, check(solve_scene(scene, num), num, where)


def _row(cfg, sweep, value, scene_over, refinement) -> dict:
    where = f"{sweep} = {value}"
    params = {**cfg["foundation"]["scene"], **scene_over}
    row = {"sweep": sweep, "value": value, **{k: float(params[k]) for k in SCENE_COLUMNS}}
    refused = []
    for k, numerics_over in enumerate(refinement):
        outcome, got = attempt(where, _solve, cfg, scene_over, numerics_over, where)
        if outcome != "ResolutionError" or k == len(refinement) - 1:
            break
        refused.append(message(got))
    if outcome != "result":
        return {**row, "grid": NONE, **dict.fromkeys(VALUES, NONE),
                **verdict(outcome, "; ".join([*refused, message(got)]))}
    shape, sol = got
    m = measures(sol)
    note = "; ".join(f"refined: {text}" for text in refused) or NONE
    return {**row, "grid": shape, **{k: number(m[k]) for k in VALUES},
            **verdict(outcome, note, CHECKS)}


def check_similarity(table: pd.DataFrame) -> None:
    """``similarity`` on each pair of results of the h and Ē sweeps with equal Ē/h (module
    docstring; `add_check`): the same displacement, the shear resultant in proportion to h."""
    done = table[table["outcome"] == "result"]
    for i, a in done[done["sweep"] == "h"].iterrows():
        for j, b in done[done["sweep"] == "E_bar"].iterrows():
            if a["h"] == b["h"] or not math.isclose(a["E_bar"] / a["h"], b["E_bar"] / b["h"],
                                                    rel_tol=1e-12):  # fmt: skip
                continue
            gaps = {"displacement_l2": float(a["displacement_l2"]) / float(b["displacement_l2"]),
                    "shear_resultant / h": float(a["shear_resultant"]) * b["h"]
                    / (float(b["shear_resultant"]) * a["h"])}  # fmt: skip
            bad = [f"{k} differs by {abs(r - 1):.3g}" for k, r in gaps.items()
                   if abs(r - 1) > SIMILARITY_RTOL]  # fmt: skip
            failure = (f"similarity: h = {a['h']:g} against E_bar = {b['E_bar']:g}: "
                       + ", ".join(bad)) if bad else None  # fmt: skip
            for index in (i, j):
                add_check(table, index, "similarity", failure)


def foundation(cfg: dict) -> pd.DataFrame:
    """results/stress/foundation.csv: one row per scene (`scenes`): the sweep, the swept value,
    the scene, the outcome, the grid that answered and, for a result, its measures and the
    checks it passed (value columns are text, `model.core.stress`)."""
    table = pd.DataFrame([_row(cfg, *scene) for scene in scenes(cfg)], columns=COLUMNS)
    check_similarity(table)
    return table
