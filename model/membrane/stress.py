"""Section 2.3 stress suite (results/stress/membrane.csv): every scene parameter swept to its
extremes, one at a time from ``membrane.scene``, on every path of ``stress.membrane.paths``
(the belt equation at c = 0, the 2-D solver at c = 0, the 2-D solver at c ≠ 0); the capstan
limit ϱ = V = 0 at each τ_max; the grid sequences (2-D paths, exactly the grids given); and c
itself on the 2-D solver. Every scene is solved from scratch (no continuation), by
`model.membrane.grid_sequence.nu_F_estimate`, and ends as `model.core.stress` says. The consistency
checks of a result (column ``checks``):

- ``belt``: a 2-D ν_F at c = 0 agrees with the belt equation within its error estimate
  (|ν_F − ν_belt| ≤ error + the belt's root tolerance), and the belt equation admits the scene;
- ``capstan``: at c = 0 and ϱ = 0 (V enters only through ϱV²) ν_F is ln(τ_max/τ₀)/(π/2)
  within its error estimate;
- ``monotone_tau_max``: ν_F increases with τ_max along the τ_max and capstan sweeps of a path.
"""

from __future__ import annotations

from dataclasses import replace

import pandas as pd

from model.core.stress import NONE, add_check, attempt, message, number, verdict
from model.membrane.belt import XTOL, capstan_nu_F
from model.membrane.grid_sequence import (
    grid_text,
    nu_F_by_belt,
    nu_F_estimate,
    plan_from,
    scene_from,
)

SCENE_COLUMNS = ("tau_max", "c", "rho", "E", "nu", "V")
MONOTONE_SWEEPS = ("tau_max", "capstan")
RESULT_COLUMNS = ("method", "nu_F", "nu_F_error", "asymptotic", "max_strain", "grids",
                  "nu_F_belt", "nu_F_capstan")  # fmt: skip
COLUMNS = ("sweep", "path", "value", *SCENE_COLUMNS, "outcome", *RESULT_COLUMNS, "checks",
           "message")  # fmt: skip


def with_numerics(cfg: dict, overrides: dict) -> dict:
    """The configuration with ``membrane.numerics`` updated by ``overrides``."""
    m = cfg["membrane"]
    return {**cfg, "membrane": {**m, "numerics": {**m["numerics"], **overrides}}}


def sequence_text(sequence: dict) -> str:
    """A grid sequence of ``stress.membrane.grids`` as the ``value`` column: its scheme (and
    grading) and its grids, e.g. "spectral 33x17 -> 41x21 -> 49x25"."""
    grading = sequence.get("grading")
    scheme = str(sequence["accuracy"]) + (f" graded {grading[0]:g},{grading[1]:g}"
                                          if grading else "")  # fmt: skip
    return f"{scheme} {grid_text(sequence['grids'])}"


def scenes(cfg: dict):
    """(sweep, path, value as text, scene overrides, numerics overrides) of every scene; paths
    and sweeps in the sorted order of their names (a job's configuration file sorts its
    keys, and the table must not depend on it)."""
    s = cfg["stress"]["membrane"]
    for path, p in sorted(s["paths"].items()):
        on_path = {"belt_at_c0": p["belt_at_c0"]}
        for parameter, values in sorted(s["sweeps"].items()):
            for v in values:
                yield parameter, path, number(v), {"c": p["c"], parameter: v}, on_path
        for t in s["capstan_tau_max"]:
            yield "capstan", path, number(t), {"c": p["c"], "tau_max": t, "rho": 0.0,
                                               "V": 0.0}, on_path  # fmt: skip
        if not p["belt_at_c0"]:  # the belt path has no grid
            for sequence in s["grids"]:
                yield "grids", path, sequence_text(sequence), {"c": p["c"]}, {
                    **on_path, **sequence, "max_refinements": 0}  # fmt: skip
    for c in s["c"]:
        yield "c", "2d", number(c), {"c": c}, {"belt_at_c0": False}


def _solve(cfg, where, scene_over, numerics_over, cache):
    """(outcome, result or error, scene, plan) of one scene; each (scene, plan) solved once
    (the paper's scene recurs in every sweep)."""
    built = attempt(where, lambda: (scene_from(cfg, **scene_over),
                                    plan_from(with_numerics(cfg, numerics_over))))  # fmt: skip
    if built[0] != "result":
        return (*built, None, None)
    scene, plan = built[1]
    if (scene, plan) not in cache:
        outcome, got = attempt(where, nu_F_estimate, scene, plan)
        cache[scene, plan] = (outcome, replace(got, solutions=()) if outcome == "result"
                              else got)  # fmt: skip
    return (*cache[scene, plan], scene, plan)


def known_limits(scene, r, where) -> tuple[dict, list, list]:
    """(the belt and capstan values compared with, checks passed, checks failed) of the
    result ``r`` of ``scene`` (module docstring)."""
    values, passed, failed = {"nu_F_belt": NONE, "nu_F_capstan": NONE}, [], []
    if scene.c == 0 and r.method == "2d":
        outcome, belt = attempt(where, nu_F_by_belt, scene)
        if outcome != "result":
            failed.append(f"belt: the belt equation refuses the scene ({message(belt)}) but "
                          f"the 2-D solver gives nu_F = {r.value:.6g}")
        else:
            values["nu_F_belt"] = number(belt)
            _compare("belt", r.value, belt, r.error + XTOL, passed, failed)
    if scene.c == 0 and scene.rho == 0:
        cap = capstan_nu_F(scene.tau_max, scene.tau0, scene.arc)
        values["nu_F_capstan"] = number(cap)
        _compare("capstan", r.value, cap, r.error, passed, failed)
    return values, passed, failed


def _compare(name, nu_F, reference, tolerance, passed, failed) -> None:
    gap = abs(nu_F - reference)
    if gap <= tolerance:
        passed.append(name)
    else:
        failed.append(f"{name}: |nu_F - {reference:.10g}| = {gap:.3g} > {tolerance:.3g}")


def _row(cfg, sweep, path, value, scene_over, numerics_over, cache) -> dict:
    where = f"{sweep} = {value} on {path}"
    params = {**cfg["membrane"]["scene"], **scene_over}
    row = {"sweep": sweep, "path": path, "value": value,
           **{k: float(params[k]) for k in SCENE_COLUMNS}}  # fmt: skip
    outcome, got, scene, plan = _solve(cfg, where, scene_over, numerics_over, cache)
    if outcome != "result":
        return {**row, **dict.fromkeys(RESULT_COLUMNS, NONE),
                **verdict(outcome, message(got))}
    limits, passed, failed = known_limits(scene, got, where)
    note = NONE
    if got.max_strain > plan.max_strain:
        note = (f"max strain {got.max_strain:.3g} exceeds membrane.numerics.max_strain = "
                f"{plan.max_strain:g}: outside small-strain elasticity")
    return {**row, "method": got.method, "nu_F": number(got.value),
            "nu_F_error": number(got.error), "asymptotic": str(got.asymptotic),
            "max_strain": number(got.max_strain), "grids": grid_text(got.grids) or NONE,
            **limits, **verdict(outcome, note, passed, failed)}  # fmt: skip


def check_monotone(table: pd.DataFrame) -> None:
    """``monotone_tau_max`` on the results of each path's τ_max and capstan sweeps: ν_F must
    increase from each result to the next in τ_max (`add_check`)."""
    for (_, sweep), group in table.groupby(["path", "sweep"], sort=False):
        done = group[group["outcome"] == "result"].sort_values("tau_max")
        if sweep not in MONOTONE_SWEEPS or len(done) < 2:
            continue
        nu, tau = done["nu_F"].astype(float).to_numpy(), done["tau_max"].to_numpy()
        for k, index in enumerate(done.index):
            bad = [j for j in (k - 1, k + 1) if 0 <= j < len(nu) and (nu[j] - nu[k]) * (j - k) <= 0]
            add_check(table, index, "monotone_tau_max", (
                f"monotone_tau_max: nu_F = {nu[k]:.6g} at tau_max = {tau[k]:g} but "
                f"{nu[bad[0]]:.6g} at {tau[bad[0]]:g}") if bad else None)  # fmt: skip


def membrane(cfg: dict) -> pd.DataFrame:
    """results/stress/membrane.csv: one row per scene (`scenes`): the sweep, the path, the
    swept value, the scene, the outcome and, for a result, ν_F with its error estimate, how it
    was obtained, the known limits compared with, and the checks it passed (module
    docstring); value columns are text (`model.core.stress`)."""
    cache: dict = {}
    table = pd.DataFrame([_row(cfg, *scene, cache) for scene in scenes(cfg)], columns=COLUMNS)
    check_monotone(table)
    return table
