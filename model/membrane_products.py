"""Section 2.3 products: Figures 4–7, the quoted values and the sensitivity study, from the
`membrane` block of the configuration. Every ν_F is the value on the finest grid of the
sequence ``numerics.grids`` (each solve seeded by the previous grid's solution), with the
Richardson error estimate |ν_h − ν_2h| / (2^p − 1), p the order observed on the last three
grids (clipped to [0.5, 4]; p = 2 assumed when only two grids are given; when the differences
change sign, the largest difference, with order reported as 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from model.belt import belt_nu_F, capstan_nu_F
from model.membrane import Numerics, Scene, solve
from model.validation import ParameterError

P_MIN, P_MAX = 0.5, 4.0


@dataclass(frozen=True)
class GridResult:
    """ν_F on a grid sequence: the finest value, its error estimate and the observed order."""

    nu_F: float
    nu_F_error: float
    order: float
    values: tuple  # ν_F per grid
    grids: tuple  # (n1, n2) per grid


def scene_from(cfg: dict, **overrides) -> Scene:
    return Scene(**{**cfg["membrane"]["scene"], **overrides}).check()


def numerics_from(cfg: dict, **overrides) -> tuple[Numerics, list]:
    num = dict(cfg["membrane"]["numerics"])
    grids = [tuple(int(n) for n in g) for g in num.pop("grids")]
    if len(grids) < 2:
        raise ParameterError("membrane.numerics.grids needs at least two grids for an error")
    num.update(overrides)
    numerics = Numerics(n1=grids[0][0], n2=grids[0][1], **num).check()
    for g in grids:
        replace(numerics, n1=g[0], n2=g[1]).check()
    return numerics, grids


def richardson(values) -> tuple[float, float]:
    """(error of the last value, observed order) from values on grids of halving spacing.
    When the last two differences change sign (not in the asymptotic range) the error is
    the largest difference and the order is reported as 0."""
    d = np.diff(np.asarray(values, dtype=float))
    if len(d) >= 2 and d[-1] * d[-2] < 0:
        return float(np.max(np.abs(d))), 0.0
    if len(d) >= 2 and d[-1] != 0 and d[-2] != 0:
        p = math.log2(abs(d[-2] / d[-1]))
        p = min(max(p, P_MIN), P_MAX)
    else:
        p = 2.0
    return abs(d[-1]) / (2**p - 1), p


def nu_F_on_grids(scene: Scene, numerics: Numerics, grids) -> GridResult:
    """Solve on every grid of the sequence (coarse to fine), return ν_F with its error."""
    previous, values = None, []
    for n1, n2 in grids:
        previous = solve(scene, replace(numerics, n1=n1, n2=n2), initial=previous)
        values.append(previous.nu_F)
    err, p = richardson(values)
    return GridResult(values[-1], err, p, tuple(values), tuple(grids))


def _scan(cfg, rows) -> pd.DataFrame:
    numerics, grids = numerics_from(cfg)
    out = []
    for extra, scene_kw in rows:
        r = nu_F_on_grids(scene_from(cfg, **scene_kw), numerics, grids)
        out.append({**extra, "nu_F": r.nu_F, "nu_F_error": r.nu_F_error,
                    "observed_order": r.order})
    return pd.DataFrame(out)


def _belt(scene: Scene) -> float:
    return belt_nu_F(scene.tau_max, scene.tau0, scene.r0, scene.rho, scene.g, scene.V)


def figure4(cfg: dict) -> pd.DataFrame:
    """Figure 4: ν_F against τ_max (c = 0), with the capstan (1) and belt-equation values."""
    taus = cfg["membrane"]["figure4"]["tau_max"]
    table = _scan(cfg, [({"tau_max": t}, {"tau_max": t}) for t in taus])
    table["nu_F_capstan"] = [capstan_nu_F(t, cfg["membrane"]["scene"]["tau0"]) for t in taus]
    table["nu_F_belt"] = [_belt(scene_from(cfg, tau_max=t)) for t in taus]
    return table


def figure5(cfg: dict) -> pd.DataFrame:
    """Figure 5: ν_F against ϱ for three τ_max (c = 0), with the belt-equation values."""
    f = cfg["membrane"]["figure5"]
    pairs = [(t, r) for t in f["tau_max"] for r in f["rho"]]
    table = _scan(cfg, [({"tau_max": t, "rho": r}, {"tau_max": t, "rho": r}) for t, r in pairs])
    table["nu_F_belt"] = [_belt(scene_from(cfg, tau_max=t, rho=r)) for t, r in pairs]
    return table


def _curvature_scan(cfg, name) -> pd.DataFrame:
    f = cfg["membrane"][name]
    pairs = [(t, k / 40) for t in f["tau_max"] for k in f["c_over_40"]]
    return _scan(cfg, [({"tau_max": t, "c": c}, {"tau_max": t, "c": c}) for t, c in pairs])


def figure6(cfg: dict) -> pd.DataFrame:
    """Figure 6: ν_F against c ∈ {0, …, 9/40} (barrel shapes, K ≥ 0) for three τ_max."""
    return _curvature_scan(cfg, "figure6")


def figure7(cfg: dict) -> pd.DataFrame:
    """Figure 7: ν_F against c ∈ {−4/40, …, 9/40} (saddle and barrel shapes)."""
    return _curvature_scan(cfg, "figure7")


def sensitivity(cfg: dict) -> pd.DataFrame:
    """ν_F at the baseline with one of ν, E, V varied (Section 2.3's sentence on them)."""
    s = cfg["membrane"]["sensitivity"]
    rows = [({"parameter": k, "value": float(v)}, {k: v}) for k in ("nu", "E", "V") for v in s[k]]
    return _scan(cfg, rows)


def values(cfg: dict) -> pd.DataFrame:
    """Every number Section 2.3 quotes, reproduced: name, value, error, grid, how obtained."""
    scene = scene_from(cfg)
    numerics, grids = numerics_from(cfg)
    base = nu_F_on_grids(scene, numerics, grids)
    grid_txt = " -> ".join(f"{a}x{b}" for a, b in grids)
    p1, p2 = (int(n) for n in cfg["membrane"]["paper_grid"])
    n1 = p1 + 1 if numerics.symmetric and p1 % 2 == 0 else p1
    paper = nu_F_on_grids(scene, numerics, [((n1 + 1) // 2, (p2 + 1) // 2), (n1, p2)])
    kinetic = nu_F_on_grids(scene, replace(numerics, friction="kinetic"), grids)
    rows = [
        ("baseline_nu_F", base.nu_F, base.nu_F_error, grid_txt,
         f"2-D solver, Richardson error, observed order {base.order:.2f}"),
        ("baseline_nu_F_paper_grid", paper.nu_F, paper.nu_F_error, f"{n1}x{p2}",
         f"2-D solver on the paper's {p1}x{p2} grid ({n1} for a node on x1 = l/2); error from "
         f"the {(n1 + 1) // 2}x{(p2 + 1) // 2} grid with order 2 assumed"),
        ("baseline_nu_F_kinetic", kinetic.nu_F, kinetic.nu_F_error, grid_txt,
         f"kinetic friction reading, observed order {kinetic.order:.2f}"),
        ("baseline_nu_F_belt", _belt(scene), 0.0, "closed form",
         "c = 0 belt equation, Brent root-find to 1e-14"),
        ("baseline_nu_F_capstan", capstan_nu_F(scene.tau_max, scene.tau0), 0.0, "closed form",
         "capstan (1): ln(tau_max/tau0)/(pi/2); the paper gives 0.258"),
        ("baseline_nu_F_paper", 0.195, 0.0005, "160x250", "as printed in Section 2.3"),
    ]
    return pd.DataFrame(rows, columns=["name", "value", "error", "grid", "how"])
