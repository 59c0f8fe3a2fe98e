"""Section 2.3: what the membrane model admits, checked on every answer before it is written.

- Friction opposes sliding: ν_F > 0. Where the weight and the inertia alone carry the strip
  from τ₀ to τ_max, no friction is needed (ν_F ≤ 0): the capstan experiment measures nothing.
- The membrane presses on the surface: the normal reaction f³ (eq. (3)) is positive at every
  node; where it is not, the membrane lifts off and the contact model does not apply.
- Small strain: the model is linear elasticity; the largest principal strain |ε| (the
  eigenvalues of the mixed strain ε^α_β) is reported, with a warning above
  ``membrane.numerics.max_strain``.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from model.core.errors import InadmissibleScene
from model.generated import belt
from model.membrane.scene import Scene
from model.membrane.solver import Solution

log = logging.getLogger(__name__)
BELT_NODES = 721  # the samples of the belt's closed forms on [−π/2, −π/2 + θ] (θ/720 apart)


def check_friction(nu_F: float, where: str) -> None:
    """InadmissibleScene unless ν_F > 0."""
    if not nu_F > 0:
        raise InadmissibleScene(
            f"{where}: nu_F = {nu_F:.6g} <= 0, friction would have to drive the sliding: the "
            "weight and the inertia alone carry the tension from tau0 to tau_max"
        )


def check_contact(f3: np.ndarray, where: str) -> None:
    """InadmissibleScene unless the normal reaction is positive everywhere."""
    if not f3.min() > 0:
        raise InadmissibleScene(
            f"{where}: the normal reaction f3 reaches {f3.min():.3g} <= 0 at "
            f"{int((f3 <= 0).sum())} of {f3.size} nodes: the membrane lifts off the surface"
        )


def principal_strain(sol: Solution) -> float:
    """max over the nodes of the largest |eigenvalue| of ε^α_β (real: ε is symmetric)."""
    e11, e12, e21, e22 = (sol.extra(f"strain_{k}") for k in ("11", "12", "21", "22"))
    half_trace = (e11 + e22) / 2
    radius = np.sqrt(np.maximum(half_trace**2 - (e11 * e22 - e12 * e21), 0.0))
    return float((np.abs(half_trace) + radius).max())


def admit_2d(sol: Solution, where: str) -> float:
    """Check a converged 2-D solution (the finest grid's); returns its largest strain."""
    check_friction(sol.nu_F, where)
    check_contact(sol.extra("f3"), where)
    return principal_strain(sol)


def admit_belt(scene: Scene, nu_F: float, where: str) -> float:
    """Check a belt-equation answer (c = 0); returns the strip's largest strain
    T/(Λ + 2μ), the 1-D Hooke law of the reduction in `derivations.belt`."""
    check_friction(nu_F, where)
    theta = np.linspace(-math.pi / 2, scene.end, BELT_NODES)
    args = (nu_F, scene.tau0, scene.r0, scene.rho, scene.g, scene.V)
    check_contact(belt.normal_reaction(theta, *args), where)
    Lam, mu = scene.lame
    return float(np.abs(belt.tension(theta, *args)).max() / (Lam + 2 * mu))


def warn_strain(strain: float, limit: float, where: str) -> None:
    if strain > limit:
        log.warning("%s: max strain %.3g exceeds membrane.numerics.max_strain = %g: outside "
                    "small-strain elasticity", where, strain, limit)  # fmt: skip
