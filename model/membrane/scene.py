"""Section 2.3: the parameters of one membrane scene (`Scene`) and of its discretisation and
solver (`Numerics`), each checked before any solve."""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass

from model.core import resources
from model.core.errors import ParameterError
from model.core.fd import ACCURACIES, SPECTRAL, min_nodes
from model.core.validation import require_finite, require_in_open_interval, require_positive
from model.generated import elastic_moduli

GAUGES = ("t0_max", "t0_mean", "t0_centre", "t0_corner")
FRICTIONS = ("law8", "kinetic")
# readings of the tangential operator (derivations/readings.py), each generated with kinetic
# friction; law (8) for the derivation and the printed forms only
VARIANTS = ("derived", "printed", "no_curvature", "hodge", "componentwise_lb",
            "componentwise_lb_lower", "typo_only")
LAW8_VARIANTS = ("derived", "printed")
CLOSURES = ("derived_balance", "eq10_sqrt2")  # compatibility (5) with w = ∂₂, or (10)'s √2
BALANCES = ("equations", "none")
MAX_DENSE_UNKNOWNS = 8000  # collocation: the dense Jacobian of this many unknowns is 512 MB


@dataclass(frozen=True)
class Scene:
    """Physical parameters of one run (Section 2.3; the paper's defaults). ``arc`` is the arc
    of contact θ: the membrane covers x² ∈ (−π/2, −π/2 + θ), leaving the hanging side
    vertically; the paper's θ = π/2 puts the pulled end x² = 0 horizontal."""

    tau_max: float = 1.5
    tau0: float = 1.0
    c: float = 0.0
    l: float = 1.0  # noqa: E741 (the paper's name)
    r0: float = 1.0
    g: float = 9.81
    E: float = 1.0e3
    nu: float = 0.25
    V: float = 0.01
    rho: float = 0.01
    arc: float = math.pi / 2

    def check(self) -> Scene:
        """Raise ParameterError for values outside the model's range, before any solve."""
        require_positive("tau0", self.tau0)
        require_finite("tau_max", self.tau_max)
        if not self.tau_max > self.tau0:
            raise ParameterError(f"tau_max = {self.tau_max} must exceed tau0 = {self.tau0}")
        require_positive("l", self.l)
        require_positive("r0", self.r0)
        require_finite("c", self.c)
        if not self.c < self.r0:
            raise ParameterError(f"c = {self.c} must be below r0 = {self.r0} (phi > 0)")
        require_positive("E", self.E)
        require_in_open_interval("nu (Poisson's ratio)", self.nu, -1.0, 0.5)
        if require_finite("rho", self.rho) < 0:
            raise ParameterError(f"rho = {self.rho} must be non-negative")
        require_finite("g", self.g)
        require_finite("V", self.V)
        if not 0.0 < require_finite("arc", self.arc) <= math.pi:
            raise ParameterError(f"arc = {self.arc} (arc of contact, radians) must be in "
                                 "(0, pi]")
        return self

    @property
    def end(self) -> float:
        """x² = −π/2 + θ of the pulled edge ∂ω_Tmax (0.0 exactly for θ = π/2)."""
        return -math.pi / 2 + self.arc

    @property
    def lame(self) -> tuple[float, float]:
        """(Λ, μ), the plane-stress moduli (`derivations.elasticity`): Λ = νE/(1 − ν²),
        μ = E/(2(1 + ν)) (Section 2.3)."""
        return elastic_moduli.plane_stress(self.E, self.nu)


@dataclass(frozen=True)
class Numerics:
    """Discretisation and solver choices of one grid (config `membrane.numerics`). Its
    defaults are not the configured numerics (they are a second-order 17 × 25 grid, without
    an error estimate): a ν_F takes a `model.membrane.grid_sequence.Plan`, by default the
    configured one (`model.membrane.configured_numerics`)."""

    n1: int = 17  # nodes across x¹ ∈ (0, l) (full width; the half grid has (n1 + 1)/2)
    n2: int = 25  # nodes along x² ∈ (−π/2, −π/2 + arc)
    accuracy: int | str = 2  # of the finite differences and the quadrature: 2, 4 or spectral
    grading: tuple = (0.0, 0.0)  # s of `model.core.fd.sine_map` in x¹, x² (0: uniform;
    # finite differences only)
    variant: str = "derived"
    closure: str = "derived_balance"
    friction: str = "kinetic"
    gauge: str = "t0_corner"
    gauge_offset: float = 0.0
    eps: float = 1e-6
    balance: str = "equations"
    symmetric: bool = True
    newton_tol: float = 1e-11  # on |Δν_F| and on max|ΔU| / max|U|
    max_iter: int = 30
    reuse_factorisation: bool = True  # chord steps with the stored LU while they contract

    def __post_init__(self):
        object.__setattr__(self, "grading", tuple(self.grading))  # a list from the config

    def check(self) -> Numerics:
        for name, value, allowed in (
            ("variant", self.variant, VARIANTS),
            ("closure", self.closure, CLOSURES),
            ("friction", self.friction, FRICTIONS),
            ("gauge", self.gauge, GAUGES),
            ("balance", self.balance, BALANCES),
        ):
            if value not in allowed:
                raise ParameterError(f"{name} = {value!r} not one of {allowed}")
        if self.friction == "law8" and self.variant not in LAW8_VARIANTS:
            raise ParameterError(f"friction law8 is generated for the variants {LAW8_VARIANTS} "
                                 f"only, not {self.variant!r} (use friction: kinetic)")
        if self.accuracy not in ACCURACIES:
            raise ParameterError(f"accuracy = {self.accuracy} not one of {ACCURACIES}")
        least = min_nodes(self.accuracy) + 1  # the stencils plus a boundary row
        if int(self.n1) < least or int(self.n2) < least:
            raise ParameterError(
                f"grid {self.n1} x {self.n2} too coarse for accuracy-{self.accuracy} stencils "
                f"with boundary rows (need at least {least} x {least})"
            )
        if self.symmetric and int(self.n1) % 2 == 0:
            raise ParameterError(f"n1 = {self.n1} must be odd to put a node on x1 = l/2")
        if self.symmetric and (int(self.n1) + 1) // 2 < least - 1:
            raise ParameterError(
                f"n1 = {self.n1}: the half grid has {(int(self.n1) + 1) // 2} nodes across; "
                f"accuracy-{self.accuracy} one-sided stencils need at least {least - 1}"
            )
        if len(self.grading) != 2 or not all(
                0.0 <= require_finite("grading", s) < 1.0 for s in self.grading):
            raise ParameterError(f"grading = {list(self.grading)} must be two numbers in [0, 1)")
        unknowns = 2 * ((int(self.n1) + 1) // 2 if self.symmetric else int(self.n1)) * int(self.n2)
        if self.accuracy == SPECTRAL and unknowns > MAX_DENSE_UNKNOWNS:
            raise ParameterError(
                f"grid {self.n1} x {self.n2}: collocation would factor a dense {unknowns}^2 "
                f"Jacobian (at most {MAX_DENSE_UNKNOWNS} unknowns); use fewer nodes or "
                "finite differences (accuracy 2 or 4)")
        resources.require_membrane(self)  # the memory of a solve on this grid
        require_positive("eps", self.eps)
        require_positive("newton_tol", self.newton_tol)
        return self


_MODULES = {}


def equations_module(variant: str, friction: str = "law8"):
    """The generated module: ``membrane_<variant>_regularised`` (law (8) with (6)–(7)) or the
    kinetic reading ``membrane_<variant>_kinetic``."""
    key = (variant, friction)
    if key not in _MODULES:
        suffix = "regularised" if friction == "law8" else "kinetic"
        _MODULES[key] = importlib.import_module(f"model.generated.membrane_{variant}_{suffix}")
    return _MODULES[key]
