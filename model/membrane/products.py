"""Section 2.3 products: Figures 4–7, the quoted values and the sensitivity study, from the
`membrane` block of the configuration.

Each 2-D ν_F comes from the grid sequence ``numerics.grids`` (finite differences: spacing
halved in both directions; Chebyshev collocation: more nodes in both), extended by further
refinements (at most ``numerics.max_refinements``, `next_grid`) while the error estimate
exceeds ``numerics.target_error``, or the last three grids are not in the asymptotic range
and their last difference exceeds a tenth of the target; the reported value is the finest
grid's, with the estimate of `model.membrane.estimates` (finite differences: |ν_h − ν_2h| /
(2^p − 1), p the order observed on the last three grids but at most the scheme's;
collocation: the larger of the last two differences), and at least the Newton tolerance
``numerics.newton_tol`` each grid's ν_F is converged to.
Scenes of a scan are solved in order: the coarsest grid's Newton iteration is seeded by the
previous scene's solution (continuation in τ_max, ϱ, c), every finer grid's by the coarser
grid's solution (interpolated; measured to need fewer iterations than the neighbour scene).
A process solves each (scene, numerics) once (`remembered`): the workflow computes Figures 7
and 6 in one job, and Figure 6's scenes are Figure 7's.

With the kinetic friction reading, the derived variant and balance and ``numerics.belt_at_c0``,
a scene with c = 0 is answered by the belt equation (`model.membrane.belt`): the 2-D problem
on the cylinder reduces to it exactly (f³ and the friction depend on τ^22 only), and the 2-D
solver agrees with it to its discretisation error (tests/test_membrane_solver.py). The
``method`` column says which answered each row (`METHODS`); ``variant``, ``friction`` and
``grids`` how.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import pandas as pd

from model.core.errors import ConvergenceError, ParameterError, ResolutionError
from model.membrane.admissibility import admit_2d, admit_belt, warn_strain
from model.membrane.belt import XTOL, belt_nu_F, capstan_nu_F
from model.membrane.estimates import (
    check_sequence,
    error_order,
    in_asymptotic_range,
    next_grid,
    richardson,
)
from model.membrane.scene import Numerics, Scene
from model.membrane.solver import solve

NUMERICS_ONLY = ("grids", "belt_at_c0", "target_error", "max_refinements", "max_relative_error",
                 "max_strain")
# the ``method`` column: the 2-D solver on a grid sequence, the c = 0 belt equation, the
# capstan equation (1), or a value printed in the paper
METHODS = ("2d", "belt", "capstan", "printed")
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class GridResult:
    """ν_F on a grid sequence: the finest value, its error estimate and the observed order."""

    nu_F: float
    nu_F_error: float
    order: float
    values: tuple  # ν_F per grid
    grids: tuple  # (n1, n2) per grid
    asymptotic: bool = True
    method: str = "2d"
    max_strain: float = 0.0  # the largest principal strain (`model.membrane.admissibility`)
    solutions: tuple = ()


@dataclass(frozen=True)
class Plan:
    """The numerics of a product: solver settings, grid sequence, refinement and belt use."""

    numerics: Numerics
    grids: tuple
    belt_at_c0: bool
    target_error: float
    max_refinements: int
    max_relative_error: float  # refuse a ν_F whose error estimate exceeds this fraction of it
    max_strain: float  # warn above this strain

    def uses_belt(self, scene: Scene) -> bool:
        return (self.belt_at_c0 and scene.c == 0 and self.numerics.friction == "kinetic"
                and self.numerics.variant == "derived"
                and self.numerics.closure == "derived_balance")


def scene_from(cfg: dict, **overrides) -> Scene:
    return Scene(**{**cfg["membrane"]["scene"], **overrides}).check()


def plan_from(cfg: dict, **overrides) -> Plan:
    """The Plan of ``membrane.numerics`` (validated by config/schema.yaml), with the grid
    sequence checked (`check_sequence`) and every grid valid for the solver."""
    num = dict(cfg["membrane"]["numerics"])
    extra = {k: num.pop(k) for k in NUMERICS_ONLY}
    grids = tuple(tuple(int(n) for n in g) for g in extra["grids"])
    num.update(overrides)
    check_sequence(grids, num.get("accuracy", 2))
    numerics = Numerics(n1=grids[0][0], n2=grids[0][1], **num).check()
    for g in grids:
        replace(numerics, n1=g[0], n2=g[1]).check()
    return Plan(numerics, grids, bool(extra["belt_at_c0"]), float(extra["target_error"]),
                int(extra["max_refinements"]), float(extra["max_relative_error"]),
                float(extra["max_strain"]))  # fmt: skip


def where(scene: Scene) -> str:
    """The scene, for messages."""
    return (f"scene tau_max = {scene.tau_max:g}, c = {scene.c:g}, rho = {scene.rho:g}, "
            f"E = {scene.E:g}, nu = {scene.nu:g}, V = {scene.V:g}")  # fmt: skip


def grid_text(grids) -> str:
    return " -> ".join(f"{a}x{b}" for a, b in grids)


def nu_F_on_grids(scene: Scene, plan: Plan, seeds=()) -> GridResult:
    """Solve on every grid of the plan (coarse to fine, refining further while the error
    estimate is above the target or the sequence is not asymptotic); ``seeds``: a previous
    scene's solutions (the first seeds the coarsest grid's Newton iteration)."""
    grids = list(plan.grids)
    accuracy = plan.numerics.accuracy
    sols, values = [], []
    i = 0
    while i < len(grids):
        num = replace(plan.numerics, n1=grids[i][0], n2=grids[i][1])
        seed = sols[-1] if sols else (seeds[0] if seeds else None)
        try:
            sols.append(solve(scene, num, initial=seed))
        except ConvergenceError as err:  # say which scene and grid stopped it
            located = ConvergenceError(f"{where(scene)}, grid {num.n1}x{num.n2}: {err}")
            located.history = err.history
            raise located from None
        values.append(sols[-1].nu_F)
        i += 1
        if i == len(grids) and len(grids) < len(plan.grids) + plan.max_refinements:
            err, _ = richardson(values, accuracy, grids, error_order(plan.numerics))
            settled = in_asymptotic_range(values, accuracy, plan.numerics.newton_tol)
            unsettled = not settled and abs(values[-1] - values[-2]) > plan.target_error / 10
            if err > plan.target_error or unsettled:
                grids.append(next_grid(grids, accuracy))
    err, p = richardson(values, accuracy, grids, error_order(plan.numerics))
    err = max(err, plan.numerics.newton_tol)  # no finer than each grid's Newton tolerance
    asym = in_asymptotic_range(values, accuracy, plan.numerics.newton_tol)
    text = where(scene)
    if err > plan.max_relative_error * abs(values[-1]):
        raise ResolutionError(
            f"{text}: the grid sequence {grid_text(grids)} does not resolve nu_F: values "
            f"{', '.join(f'{v:.6g}' for v in values)}, error estimate {err:.3g} > "
            f"membrane.numerics.max_relative_error x |nu_F| = {plan.max_relative_error} x "
            f"{abs(values[-1]):.6g}"
        )
    strain = admit_2d(sols[-1], text)
    warn_strain(strain, plan.max_strain, text)
    log.info("%s: nu_F = %.8f ± %.1e on %s", text, values[-1], err, grid_text(grids))
    return GridResult(values[-1], err, p, tuple(values), tuple(grids), asym, "2d", strain,
                      tuple(sols))  # fmt: skip


def belt_result(scene: Scene, plan: Plan, seeds=()) -> GridResult:
    """ν_F of a c = 0 scene by the belt equation, checked (`admit_belt`)."""
    text = where(scene)
    nu_F = belt_of(scene)
    strain = admit_belt(scene, nu_F, text)
    warn_strain(strain, plan.max_strain, text)
    log.info("%s: nu_F = %.8f by the belt equation", text, nu_F)
    return GridResult(nu_F, XTOL, 0.0, (), (), True, "belt", strain, seeds)


def answer(scene: Scene, plan: Plan, seeds=()) -> GridResult:
    """ν_F of one scene: the belt equation where `Plan.uses_belt`, else `nu_F_on_grids`."""
    if plan.uses_belt(scene):
        return belt_result(scene, plan, seeds)
    return nu_F_on_grids(scene, plan, seeds)


_ANSWERED: dict = {}  # (scene, plan) -> GridResult of this process's scans (`remembered`)


def remembered(scene: Scene, plan: Plan, seeds=()) -> GridResult:
    """`answer`, solved once per process for each (scene, plan): Figure 6's scenes are Figure
    7's, and one job computing both (``python -m model run figure7 figure6``) solves them
    once. A scene met again keeps the first scan's value (its Newton seeds were that scan's;
    a separate run differs by the Newton tolerance)."""
    if (scene, plan) not in _ANSWERED:
        _ANSWERED[scene, plan] = answer(scene, plan, seeds)
    return _ANSWERED[scene, plan]


def _scan(cfg, rows) -> pd.DataFrame:
    plan = plan_from(cfg)
    out, seeds = [], ()
    for extra, scene_kw in rows:
        r = remembered(scene_from(cfg, **scene_kw), plan, seeds)
        seeds = r.solutions
        out.append({**extra, "nu_F": r.nu_F, "nu_F_error": r.nu_F_error,
                    "observed_order": r.order, "asymptotic": r.asymptotic,
                    "max_strain": r.max_strain, **_how(plan, r)})
    return pd.DataFrame(out)


def _how(plan: Plan, r: GridResult) -> dict:
    """The columns saying how a ν_F was obtained: method, equations, friction, grids."""
    return {"method": r.method, "variant": plan.numerics.variant,
            "friction": plan.numerics.friction, "grids": grid_text(r.grids) or "none"}


def belt_of(scene: Scene) -> float:
    return belt_nu_F(scene.tau_max, scene.tau0, scene.r0, scene.rho, scene.g, scene.V,
                     scene.arc)


def figure4(cfg: dict) -> pd.DataFrame:
    """Figure 4: ν_F against τ_max (c = 0), with the capstan (1) and belt-equation values."""
    taus = cfg["membrane"]["figure4"]["tau_max"]
    table = _scan(cfg, [({"tau_max": t}, {"tau_max": t}) for t in taus])
    table["nu_F_capstan"] = [capstan_nu_F(t, s.tau0, s.arc)
                             for t, s in ((t, scene_from(cfg, tau_max=t)) for t in taus)]
    table["nu_F_belt"] = [belt_of(scene_from(cfg, tau_max=t)) for t in taus]
    return table


def figure5(cfg: dict) -> pd.DataFrame:
    """Figure 5: ν_F against ϱ for three τ_max (c = 0), with the belt-equation values."""
    f = cfg["membrane"]["figure5"]
    pairs = [(t, r) for t in f["tau_max"] for r in f["rho"]]
    table = _scan(cfg, [({"tau_max": t, "rho": r}, {"tau_max": t, "rho": r}) for t, r in pairs])
    table["nu_F_belt"] = [belt_of(scene_from(cfg, tau_max=t, rho=r)) for t, r in pairs]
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


def variant_config(cfg: dict, variant: str) -> dict:
    """The configuration with ``membrane.variants[variant]`` merged into the numerics (the
    workflow's results/variants/<variant>/ products use exactly this)."""
    m = cfg["membrane"]
    if variant not in m.get("variants", {}):
        raise ParameterError(f"membrane.variants has no {variant!r}: {sorted(m['variants'])}")
    numerics = {**m["numerics"], **m["variants"][variant]}
    return {**cfg, "membrane": {**m, "numerics": numerics}}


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

    def add_result(name, r: GridResult, note=""):
        add(name, r.nu_F, r.nu_F_error, r.method, grid_text(r.grids) or "none", note)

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
    add("baseline_nu_F_belt", belt_result(scene, plan).nu_F, XTOL, "belt",
        note=f"c = 0 belt equation (derivations/belt.py), Brent root-find to {XTOL:g}")
    add("baseline_nu_F_capstan", capstan_nu_F(scene.tau_max, scene.tau0, scene.arc), 0.0, "capstan",
        note="capstan (1): ln(tau_max/tau0)/(pi/2); the paper gives 0.258")
    add("baseline_nu_F_paper", 0.195, 0.0005, "printed", "160x250", "as printed in Section 2.3")
    ext = m["extension"]
    seeds = ()
    for k in ext["c_over_40"]:
        r = answer(scene_from(cfg, tau_max=ext["tau_max"], c=k / 40), plan, seeds)
        seeds = r.solutions
        add_result(f"extension_nu_F_tau{ext['tau_max']:g}_c{k}/40", r,
                   "Figure 7 extended to c < -4/40 (the text: 'not shown')")
    return pd.DataFrame(rows)
