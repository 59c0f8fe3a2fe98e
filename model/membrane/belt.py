"""The c = 0 belt equation (`derivations.belt`): ν_F of a strip on the cylinder r0 with weight and
speed over the arc of contact θ, from T(−π/2 + θ; ν_F) = τ_max, where T solves
dT/dx² = ν_F (T + ϱ g r0 cos x² − ϱ V²) − ϱ g r0 sin x², T(−π/2) = τ0. T is SymPy's closed form,
generated into ``model/generated/belt.py``; ν_F is found by a bracketing root-find (Brent) to
1e-14. The paper's Section 2.3 has θ = π/2 (``QUARTER``), Table 1's rig θ = 127π/360.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from model.core.errors import InadmissibleScene, ParameterError
from model.core.validation import require_finite, require_positive
from model.generated import belt

QUARTER = math.pi / 2  # the paper's arc of contact: the pulled end leaves horizontally
NU_F_MAX = 50.0  # upper end of the bracket searched for ν_F
XTOL = 1e-14


def check_arc(arc) -> float:
    """The arc of contact θ ∈ (0, π], else ParameterError."""
    x = require_finite("arc", arc)
    if not 0.0 < x <= math.pi:
        raise ParameterError(f"arc = {arc} (arc of contact, radians) must be in (0, pi]")
    return x


def end_angle(arc) -> float:
    """x² = −π/2 + θ, where the strip leaves the surface toward τ_max (0.0 exactly at π/2)."""
    return -QUARTER + arc


def check_belt(tau0, tau_max, r0, rho, g, V):
    """Validate the belt parameters (τ_max > τ0 > 0, r0 > 0, ϱ ≥ 0, g ≥ 0, V finite)."""
    tau0 = require_positive("tau0", tau0)
    tau_max = require_finite("tau_max", tau_max)
    if not tau_max > tau0:
        raise ParameterError(f"tau_max = {tau_max} must exceed tau0 = {tau0}")
    r0 = require_positive("r0", r0)
    for name, v in (("rho", rho), ("g", g)):
        if require_finite(name, v) < 0:
            raise ParameterError(f"{name} = {v} must be non-negative")
    return tau0, tau_max, r0, float(rho), float(g), require_finite("V", V)


def belt_nu_F(tau_max, tau0=1.0, r0=1.0, rho=0.0, g=9.81, V=0.0, arc=QUARTER) -> float:
    """ν_F with T(−π/2 + θ; ν_F) = τ_max for the belt equation over the arc θ = ``arc``
    (Brent's method on [0, NU_F_MAX])."""
    tau0, tau_max, r0, rho, g, V = check_belt(tau0, tau_max, r0, rho, g, V)
    end = end_angle(check_arc(arc))

    def f(nu):
        return float(belt.tension(end, nu, tau0, r0, rho, g, V)) - tau_max

    if f(0.0) >= 0:
        raise InadmissibleScene(
            f"tau_max = {tau_max} is reached without friction (with nu_F = 0 the pulled end's "
            f"tension is {f(0.0) + tau_max:.6g}): the weight alone carries it"
        )
    if f(NU_F_MAX) <= 0:
        theta = np.linspace(-QUARTER, end, 721)
        f_n = belt.normal_reaction(theta, 0.0, tau0, r0, rho, g, V).min()
        why = (f"the normal reaction reaches {f_n:.3g} < 0 (the strip lifts off)" if f_n < 0
               else "friction cannot raise the tension that far")  # fmt: skip
        raise InadmissibleScene(f"no nu_F in [0, {NU_F_MAX}] gives tau_max = {tau_max} at the "
                                f"pulled end: {why}")  # fmt: skip
    return brentq(f, 0.0, NU_F_MAX, xtol=XTOL, rtol=4 * np.finfo(float).eps)


def belt_tension(theta, nu_F, tau0=1.0, r0=1.0, rho=0.0, g=9.81, V=0.0):
    """T(θ) for a given ν_F (closed form)."""
    return belt.tension(np.asarray(theta, dtype=float), nu_F, tau0, r0, rho, g, V)


def capstan_nu_F(tau_max, tau0=1.0, arc=QUARTER) -> float:
    """ln(τ_max/τ0)/θ: the capstan value (1) for the arc of contact θ = ``arc``."""
    return math.log(tau_max / tau0) / check_arc(arc)
