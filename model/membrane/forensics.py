"""Section 2.3, Figures 6 and 7: which reading of the tangential operator, with which balance,
gives the paper's curvature curves (config ``forensics.membrane``).

Each reading of ∇_ατ^αβ (`model.membrane.scene.VARIANTS`, derived in `derivations/readings.py`)
is solved with kinetic friction and each closure (``derived_balance``: compatibility (5) with
the rotation; ``eq10_sqrt2``: relation (10) as printed) over Figure 7's scenes (τ_max × c,
which hold Figure 6's), on the grid sequence of ``forensics.membrane.numerics`` (with the
overrides ``closure_numerics`` of its closure) and the Richardson error of
`model.membrane.grid_sequence.nu_F_on_grids`. On the cylinder every reading is
the derived operator, so the c = 0 scenes (and the ϱ → 0 limit) are solved once per closure
with the derived one. Besides ν_F each row carries the slack λ of the finest grid: the
uniform tangential force the discrete equations need to meet the closure (→ 0 under refinement
when the closure is the one the reading's own equations imply).

The paper is reproduced when all four hold (``forensics.membrane.paper``; `criteria`):
1. ν_F(τ_max = 1.5, c = 0) within ``tolerance`` of ``baseline_nu_F`` (interval ν ± error);
2. the same at ϱ = 0 against ``rho0_nu_F``;
3. at every τ_max, ν_F over Figure 6's c has an interior minimum in ``minimum_c``: every c
   whose ν_F is within the errors of the least value lies in that range, and not at an end
   of the scan;
4. at every τ_max, ν_F at each c < 0 exceeds ν_F(0), and grows at each step to a smaller c,
   by more than the errors.

Gauge: a reading that does not annihilate the rigid rotation u² → u² + a makes ν_F depend on
the gauge; ``gauge_spread`` is the largest change of ν_F when u² on ∂ω_T0 is shifted by each of
``gauge.offsets`` (scenes ``gauge``, one grid).
"""

from __future__ import annotations

import functools
import json
from dataclasses import replace

import numpy as np
import pandas as pd

from model.core.parallel import run_all
from model.membrane.grid_sequence import Estimate, nu_F_estimate, plan_from, scene_from
from model.membrane.solver import solve

COLUMNS = ["candidate", "closure", "tau_max", "c", "nu_F", "nu_F_error", "observed_order",
           "asymptotic", "slack", "method", "grids"]  # fmt: skip


OWN = "own_compatibility"  # no balance row: ν_F from the reading's own discrete compatibility


def _plan(cfg: dict, reading: str, closure: str):
    """The membrane plan with the forensic numerics, the reading and the closure (`OWN`:
    ``balance: none``)."""
    m, f = cfg["membrane"], cfg["forensics"]["membrane"]
    numerics = {**m["numerics"], **f["numerics"], **f["closure_numerics"].get(closure, {}),
                "variant": reading}
    if closure == OWN:
        numerics["balance"] = "none"
    else:
        numerics["closure"] = closure
    return plan_from({**cfg, "membrane": {**m, "numerics": numerics}})


def combinations(cfg: dict) -> list[tuple[str, str]]:
    """(reading, closure) of the study: every reading with every closure, and the readings of
    ``own_compatibility`` (those that annihilate the rotation) with `OWN`."""
    f = cfg["forensics"]["membrane"]
    return ([(r, cl) for r in f["readings"] for cl in f["closures"]]
            + [(r, OWN) for r in f["own_compatibility"]])  # fmt: skip


def _closures(cfg: dict) -> list[str]:
    f = cfg["forensics"]["membrane"]
    return list(f["closures"]) + ([OWN] if f["own_compatibility"] else [])


def _row(reading, closure, scene, r: Estimate) -> dict:
    slack = r.solutions[-1].slack if r.method == "2d" else 0.0
    grids = " -> ".join(f"{a}x{b}" for a, b in r.grids) or "none"
    return {"candidate": reading, "closure": closure, "tau_max": scene.tau_max, "c": scene.c,
            "nu_F": r.value, "nu_F_error": r.error, "observed_order": r.observed_order,
            "asymptotic": r.asymptotic, "slack": slack, "method": r.method,
            "grids": grids}  # fmt: skip


def _scan_task(cfg_json: str, reading: str, closure: str, tau_max: float, cs: tuple) -> list:
    """Rows of one reading, closure and τ_max over the curvatures ``cs`` (continuation in c)."""
    cfg = json.loads(cfg_json)
    plan = _plan(cfg, reading, closure)
    rows, seeds = [], ()
    for c in cs:
        scene = scene_from(cfg, tau_max=tau_max, c=c)
        r = nu_F_estimate(scene, plan, seeds)
        seeds = r.solutions
        rows.append(_row(reading, closure, scene, r))
    return rows


def _gauge_task(cfg_json: str, reading: str, closure: str) -> float:
    """max |ν_F(offset) − ν_F(0)| over the gauge scenes and offsets, on the gauge grid."""
    cfg = json.loads(cfg_json)
    g = cfg["forensics"]["membrane"]["gauge"]
    base = replace(_plan(cfg, reading, closure).numerics, n1=g["grid"][0], n2=g["grid"][1])
    spread = 0.0
    for k in g["c_over_40"]:
        scene = scene_from(cfg, tau_max=g["tau_max"], c=k / 40)
        ref = solve(scene, base)
        for offset in g["offsets"]:
            shifted = solve(scene, replace(base, gauge_offset=base.gauge_offset + offset), ref)
            spread = max(spread, abs(shifted.nu_F - ref.nu_F))
    return spread


@functools.lru_cache(maxsize=4)
def _study(cfg_json: str) -> tuple[pd.DataFrame, dict]:
    """(scan table, {(reading, closure): gauge spread}); the ϱ = 0 rows have tau_max = 1.5 and
    c = 0 under the candidate ``rho0``."""
    cfg = json.loads(cfg_json)
    f = cfg["forensics"]["membrane"]
    fig7 = cfg["membrane"]["figure7"]
    cs = tuple(k / 40 for k in fig7["c_over_40"] if k != 0)
    pairs, closures = combinations(cfg), _closures(cfg)
    tasks = [(cfg_json, r, cl, t, cs) for r, cl in pairs for t in fig7["tau_max"]]
    tasks += [(cfg_json, "derived", cl, t, (0.0,)) for cl in closures for t in fig7["tau_max"]]
    rho0 = {**cfg, "membrane": {**cfg["membrane"],
                                "scene": {**cfg["membrane"]["scene"], "rho": 0.0}}}  # fmt: skip
    rho0_json = json.dumps(rho0, sort_keys=True)
    tasks += [(rho0_json, "derived", cl, f["paper"]["tau_max"], (0.0,)) for cl in closures]
    gauge = [(cfg_json, r, cl) for r, cl in pairs]
    results = run_all(_scan_task, tasks)
    spreads = run_all(_gauge_task, gauge)
    n_rho0 = len(closures)
    scan = [row for rows in results[:-n_rho0] for row in rows]
    rho0_rows = [{**row, "candidate": "rho0"} for rows in results[-n_rho0:] for row in rows]
    table = pd.DataFrame(scan + rho0_rows, columns=COLUMNS)
    return table, {(r, cl): s for (_, r, cl), s in zip(gauge, spreads, strict=True)}


def _config_json(cfg: dict) -> str:
    return json.dumps({k: cfg[k] for k in ("membrane", "forensics")}, sort_keys=True)


def _curves(table: pd.DataFrame, pairs) -> pd.DataFrame:
    """The scan rows of every (reading, closure) of ``pairs``, with the c = 0 rows of the
    derived reading under that closure (the same operator on the cylinder)."""
    zero = table[(table["c"] == 0) & (table["candidate"] == "derived")]
    parts = [table[table["c"] != 0]]
    parts += [zero[zero["closure"] == cl].assign(candidate=r) for r, cl in pairs]
    return pd.concat(parts)


def membrane_table(cfg: dict) -> pd.DataFrame:
    """results/forensics/membrane.csv: ν_F over Figure 7's scenes for every reading and closure
    (c = 0 rows: the derived operator, shared), in the order of the configuration."""
    table, _ = _study(_config_json(cfg))
    curves = _curves(table, combinations(cfg))
    key = [order(cfg, p) for p in zip(curves["candidate"], curves["closure"], strict=True)]
    return curves.assign(_key=key).sort_values(["_key", "tau_max", "c"], kind="stable").drop(
        columns="_key").reset_index(drop=True)


def order(cfg: dict, pair) -> tuple[int, int]:
    """Sort key of a (reading, closure): the order of the configuration."""
    readings = cfg["forensics"]["membrane"]["readings"]
    return readings.index(pair[0]), _closures(cfg).index(pair[1])


def _separated(a, a_err, b, b_err) -> bool:
    """a − b exceeds the sum of their error estimates."""
    return bool(a - b > a_err + b_err)


def minimum(curve: pd.DataFrame, c_range) -> tuple[float, bool]:
    """(c of the least ν_F, whether ν_F has an interior minimum in ``c_range``): every c whose
    ν_F is within the errors of the least value (the minimum's place, as far as the errors
    tell) lies in ``c_range`` and inside the scan, so that both ends of the scan are above it
    beyond the errors; ``curve`` sorted by c."""
    nu, err, c = (curve[k].to_numpy(float) for k in ("nu_F", "nu_F_error", "c"))
    i = int(np.argmin(nu))
    near = np.flatnonzero(nu - nu[i] <= err + err[i])
    inside = near.min() > 0 and near.max() < len(nu) - 1
    in_range = c_range[0] <= c[near].min() and c[near].max() <= c_range[1]
    return float(c[i]), bool(inside and in_range)


def saddles_higher(curve: pd.DataFrame) -> bool:
    """ν_F at every c < 0 above ν_F(0), and growing at each step to a smaller c, beyond the
    errors; ``curve`` sorted by c and holding c = 0."""
    nu, err, c = (curve[k].to_numpy(float) for k in ("nu_F", "nu_F_error", "c"))
    zero = int(np.flatnonzero(c == 0)[0])
    above = all(_separated(nu[j], err[j], nu[zero], err[zero]) for j in range(zero))
    growing = all(_separated(nu[j], err[j], nu[j + 1], err[j + 1]) for j in range(zero))
    return bool(above and growing)


def within(value, error, target, tolerance) -> bool:
    """[value − error, value + error] inside [target − tolerance, target + tolerance]."""
    return bool(abs(value - target) + error <= tolerance)


def criteria(curves: pd.DataFrame, baseline: pd.Series, rho0: pd.Series, cfg: dict) -> dict:
    """The four criteria (module docstring) for one reading and closure."""
    paper = cfg["forensics"]["membrane"]["paper"]
    fig6 = {k / 40 for k in cfg["membrane"]["figure6"]["c_over_40"]}
    out = {"baseline_nu_F": baseline["nu_F"], "baseline_nu_F_error": baseline["nu_F_error"],
           "rho0_nu_F": rho0["nu_F"], "rho0_nu_F_error": rho0["nu_F_error"]}  # fmt: skip
    minima, higher = [], []
    for tau, curve in curves.groupby("tau_max"):
        c_min, ok = minimum(curve[curve["c"].isin(fig6)], paper["minimum_c"])
        out[f"c_at_min_tau_{tau:g}".replace(".", "_")] = c_min
        minima.append(ok)
        higher.append(saddles_higher(curve))
    out["baseline_agrees"] = within(baseline["nu_F"], baseline["nu_F_error"],
                                    paper["baseline_nu_F"], paper["tolerance"])  # fmt: skip
    out["rho0_agrees"] = within(rho0["nu_F"], rho0["nu_F_error"], paper["rho0_nu_F"],
                                paper["tolerance"])  # fmt: skip
    out["minimum_near_1_8"] = all(minima)
    out["saddles_higher"] = all(higher)
    out["reproduces_paper"] = (out["baseline_agrees"] and out["rho0_agrees"]
                               and out["minimum_near_1_8"] and out["saddles_higher"])
    return out


def membrane_summary(cfg: dict) -> pd.DataFrame:
    """results/forensics/membrane_summary.csv: per reading and closure the four criteria, the
    c of the least ν_F per τ_max, the gauge spread and the largest |slack| of the scan."""
    table, spreads = _study(_config_json(cfg))
    f = cfg["forensics"]["membrane"]
    curves = membrane_table(cfg)
    rows = []
    for reading, closure in sorted(combinations(cfg), key=lambda p: order(cfg, p)):
        mine = curves[(curves["candidate"] == reading) & (curves["closure"] == closure)]
        base = mine[(mine["tau_max"] == f["paper"]["tau_max"]) & (mine["c"] == 0)].iloc[0]
        rho0 = table[(table["candidate"] == "rho0") & (table["closure"] == closure)].iloc[0]
        rows.append({"candidate": reading, "closure": closure,
                     **criteria(mine, base, rho0, cfg),
                     "gauge_spread": spreads[(reading, closure)],
                     "max_abs_slack": float(mine["slack"].abs().max()),
                     "max_nu_F_error": float(mine["nu_F_error"].max())})  # fmt: skip
    return pd.DataFrame(rows)
