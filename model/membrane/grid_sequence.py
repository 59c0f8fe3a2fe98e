"""Section 2.3: ν_F of one membrane scene with its error estimate, from a sequence of grids
(`nu_F_on_grids`) or, at c = 0, the belt equation (`nu_F_estimate`); the public entry point
is `model.membrane.nu_F`, with the configured numerics by default.

Each 2-D ν_F comes from the grid sequence ``Plan.grids`` (finite differences: spacing halved
in both directions; Chebyshev collocation: more nodes in both), extended by further
refinements (at most ``max_refinements``, `model.membrane.estimates.next_grid`) while the
error estimate exceeds ``target_error``, or the last three grids are not in the asymptotic
range and their last difference exceeds a tenth of the target. The reported value is the
finest grid's, with the estimate of `model.membrane.estimates` (finite differences:
|ν_h − ν_2h| / (2^p − 1), p the order observed on the last three grids but at most the
scheme's; collocation: the larger of the last two differences), and at least the Newton
tolerance each grid's ν_F is converged to. The coarsest grid's Newton iteration starts from
``seeds`` (a previous scene's solutions: continuation along a scan), every finer grid's from
the coarser grid's solution (interpolated; measured to need fewer iterations than the
neighbour scene).

With the kinetic friction reading, the derived variant and balance and ``belt_at_c0``, a
scene with c = 0 is answered by the belt equation (`model.membrane.belt`): the 2-D problem on
the cylinder reduces to it exactly (f³ and the friction depend on τ^22 only), and the 2-D
solver agrees with it to its discretisation error (tests/test_membrane_solver.py).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, fields, replace

from model.core.config import load
from model.core.errors import ConvergenceError, ParameterError, ResolutionError
from model.membrane.admissibility import admit_2d, admit_belt, warn_strain
from model.membrane.belt import XTOL, belt_nu_F
from model.membrane.estimates import (
    check_sequence,
    error_order,
    in_asymptotic_range,
    next_grid,
    richardson,
)
from model.membrane.scene import Numerics, Scene
from model.membrane.solver import solve

# the ``method`` of an Estimate (and the column of the products): the 2-D solver on a grid
# sequence, the c = 0 belt equation, the capstan equation (1), or a value printed in the paper
METHODS = ("2d", "belt", "capstan", "printed")
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Estimate:
    """ν_F of one scene and how it was obtained: ``value`` (the finest grid's, or the belt
    equation's), its ``error`` estimate, the ``observed_order`` of the last three grids
    (0 outside the asymptotic range; 0 for the belt equation), the ``grids`` (n1, n2) solved
    with ``grid_values`` (ν_F per grid), whether they are in the ``asymptotic`` range, the
    ``method`` (`METHODS`), the largest principal strain (`model.membrane.admissibility`)
    and the finest grid's ``solutions`` (seeds for the next scene of a scan)."""

    value: float
    error: float
    observed_order: float
    grid_values: tuple
    grids: tuple
    asymptotic: bool = True
    method: str = "2d"
    max_strain: float = 0.0
    solutions: tuple = ()

    def __str__(self) -> str:
        how = ("the belt equation (c = 0)" if self.method == "belt" else
               f"grids {grid_text(self.grids)}, observed order {self.observed_order:.2f}")
        return f"nu_F = {self.value:.7f} ± {self.error:.1e} ({how})"


@dataclass(frozen=True)
class Plan:
    """The numerics of a ν_F (config ``membrane.numerics``): the solver settings of every grid
    (``numerics``: the first grid's size, the scheme, the equations), the grid sequence,
    whether a c = 0 scene takes the belt equation, the refinement (``target_error``,
    ``max_refinements``), the largest error accepted as a fraction of ν_F
    (``max_relative_error``: ResolutionError above it) and the strain warned above."""

    numerics: Numerics
    grids: tuple
    belt_at_c0: bool
    target_error: float
    max_refinements: int
    max_relative_error: float
    max_strain: float

    def uses_belt(self, scene: Scene) -> bool:
        return (self.belt_at_c0 and scene.c == 0 and self.numerics.friction == "kinetic"
                and self.numerics.variant == "derived"
                and self.numerics.closure == "derived_balance")


PLAN_ENTRIES = tuple(f.name for f in fields(Plan) if f.name != "numerics")
GRID_ENTRIES = ("n1", "n2")  # set by the grid sequence, not an entry of membrane.numerics


def scene_from(cfg: dict, **changes) -> Scene:
    """The Scene of ``membrane.scene`` with ``changes``, checked."""
    return Scene(**{**cfg["membrane"]["scene"], **changes}).check()


def plan_from(cfg: dict, **changes) -> Plan:
    """The Plan of ``membrane.numerics`` (validated by config/schema.yaml) with ``changes``
    (entries of it: a `Numerics` field or a `Plan` one), the grid sequence checked
    (`check_sequence`) and every grid valid for the solver."""
    entries = {**cfg["membrane"]["numerics"], **changes}
    known = {f.name for f in fields(Numerics)} - set(GRID_ENTRIES)
    unknown = sorted(set(entries) - known - set(PLAN_ENTRIES))
    if unknown:
        raise ParameterError(f"membrane.numerics has no {', '.join(unknown)} (entries: "
                             f"{', '.join(sorted(known | set(PLAN_ENTRIES)))})")  # fmt: skip
    plan = {k: entries.pop(k) for k in PLAN_ENTRIES}
    grids = tuple(tuple(int(n) for n in g) for g in plan["grids"])
    check_sequence(grids, entries.get("accuracy", 2))
    numerics = Numerics(n1=grids[0][0], n2=grids[0][1], **entries).check()
    for g in grids:
        replace(numerics, n1=g[0], n2=g[1]).check()
    return Plan(numerics, grids, bool(plan["belt_at_c0"]), float(plan["target_error"]),
                int(plan["max_refinements"]), float(plan["max_relative_error"]),
                float(plan["max_strain"]))  # fmt: skip


def scene_text(scene: Scene) -> str:
    """The scene, for messages."""
    return (f"scene tau_max = {scene.tau_max:g}, c = {scene.c:g}, rho = {scene.rho:g}, "
            f"E = {scene.E:g}, nu = {scene.nu:g}, V = {scene.V:g}")  # fmt: skip


def grid_text(grids) -> str:
    """A grid sequence as "33x17 -> 41x21 -> 49x25" ("" for none)."""
    return " -> ".join(f"{a}x{b}" for a, b in grids)


def nu_F_on_grids(scene: Scene, plan: Plan, seeds=()) -> Estimate:
    """ν_F by the 2-D solver on every grid of the plan (coarse to fine, refining further
    while the error estimate is above the target or the sequence is not asymptotic);
    ``seeds``: a previous scene's solutions (the first seeds the coarsest grid's Newton
    iteration). ResolutionError if the error estimate exceeds ``max_relative_error`` |ν_F|,
    ConvergenceError (naming the scene and grid) if a Newton iteration does not converge."""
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
            located = ConvergenceError(f"{scene_text(scene)}, grid {num.n1}x{num.n2}: {err}")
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
    text = scene_text(scene)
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
    return Estimate(values[-1], err, p, tuple(values), tuple(grids), asym, "2d", strain,
                    tuple(sols))  # fmt: skip


def nu_F_by_belt(scene: Scene) -> float:
    """ν_F of the c = 0 belt equation for the scene's τ_max, τ₀, r₀, ϱ, g, V and arc."""
    return belt_nu_F(scene.tau_max, scene.tau0, scene.r0, scene.rho, scene.g, scene.V,
                     scene.arc)


def belt_estimate(scene: Scene, plan: Plan, seeds=()) -> Estimate:
    """ν_F of a c = 0 scene by the belt equation, checked (`admit_belt`); ``seeds`` are passed
    on to the next scene of a scan."""
    text = scene_text(scene)
    nu_F = nu_F_by_belt(scene)
    strain = admit_belt(scene, nu_F, text)
    warn_strain(strain, plan.max_strain, text)
    log.info("%s: nu_F = %.8f by the belt equation", text, nu_F)
    return Estimate(nu_F, XTOL, 0.0, (), (), True, "belt", strain, seeds)


def nu_F_estimate(scene: Scene, plan: Plan, seeds=()) -> Estimate:
    """ν_F of one scene: the belt equation where `Plan.uses_belt`, else `nu_F_on_grids`."""
    if plan.uses_belt(scene):
        return belt_estimate(scene, plan, seeds)
    return nu_F_on_grids(scene, plan, seeds)


def configured_numerics(**changes) -> Plan:
    """The numerics of the project's configuration (``membrane.numerics`` of the configuration
    the package ships: Chebyshev collocation on its grid sequence), with ``changes`` by keyword:
    any entry of ``membrane.numerics``, e.g. ``accuracy=2, grids=[[17, 25], [33, 49], [65,
    97]]``."""
    return plan_from(load(), **changes)


def nu_F(scene: Scene, numerics: Plan | None = None) -> Estimate:
    """ν_F of ``scene`` (Section 2.3) with its error estimate and how it was obtained, by the
    ``numerics`` (a `Plan`; None: `configured_numerics()`, the numerics the project reports
    its values with). A scene the model does not admit raises InadmissibleScene, one the grid
    sequence does not resolve ResolutionError."""
    if numerics is None:
        numerics = configured_numerics()
    if not isinstance(numerics, Plan):
        raise TypeError(f"numerics must be a Plan (model.membrane.configured_numerics(...)), "
                        f"not {type(numerics).__name__}: one grid has no error estimate")
    return nu_F_estimate(scene.check(), numerics)
