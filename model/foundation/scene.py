"""Section 3.3: the parameters of one experiment of the shell on the elastic foundation
(`Scene`) and of its discretisation and solver (`Numerics`), each checked before any solve."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

from model.core.errors import ParameterError
from model.core.validation import require_in_open_interval, require_positive
from model.generated import elastic_moduli

LIMITING_VARIANTS = ("derived", "printed")


@dataclass(frozen=True)
class Scene:
    """Physical parameters of one Section 3.3 experiment (names as in the paper; by default
    the paper's, those of ``foundation.scene``: tests/test_api.py holds them equal)."""

    E_bar: float = 10.0  # Young's modulus of the foundation, Ē
    nu_bar: float = 0.0  # Poisson's ratio of the foundation, ν̄
    a0: float = 0.25  # inner radius of the foundation
    a: float = 1.0  # outer radius (the shell's radius)
    L: float = 0.5  # half-length of the foundation in x
    ell: float = 0.25  # half-length of the contact region in x, ℓ
    h: float = 0.001  # shell thickness
    E: float = 1000.0  # Young's modulus of the shell
    nu: float = 0.25  # Poisson's ratio of the shell
    nu_F: float = 1.0  # coefficient of friction
    tau0: float = 1.0  # edge traction on θ = −π/2
    tau_max: float = 2.0  # edge traction on θ = 0

    def __post_init__(self):
        require_positive("E_bar", self.E_bar)
        require_in_open_interval("nu_bar", self.nu_bar, -1.0, 0.5)
        require_positive("a0", self.a0)
        require_positive("a", self.a)
        if not self.a0 < self.a:
            raise ParameterError(f"a0 = {self.a0} must be smaller than a = {self.a}")
        require_positive("ell", self.ell)
        require_positive("L", self.L)
        if not self.ell < self.L:
            raise ParameterError(f"ell = {self.ell} must be smaller than L = {self.L}")
        require_positive("h", self.h)
        require_positive("E", self.E)
        require_in_open_interval("nu", self.nu, -1.0, 0.5)
        require_positive("nu_F", self.nu_F)
        require_positive("tau0", self.tau0)
        if not self.tau_max >= self.tau0:
            raise ParameterError(f"tau_max = {self.tau_max} must be at least tau0 = {self.tau0}")

    @classmethod
    def from_config(cls, section: dict) -> Scene:
        """The Scene of a ``foundation.scene`` mapping (every field, nothing else)."""
        return cls(**_fields_of(cls, section, "foundation.scene"))

    def params(self) -> dict[str, float]:
        """Values of every parameter symbol the generated modules use (Section 3.2, the moduli
        of `derivations.elasticity`): the foundation's λ̄, μ̄, the shell's plane-stress Λ, μ."""
        lam_bar, mu_bar = elastic_moduli.lame(self.E_bar, self.nu_bar)
        Lambda, mu = elastic_moduli.plane_stress(self.E, self.nu)
        return {
            "lam_bar": lam_bar, "mu_bar": mu_bar, "Lambda": Lambda, "mu": mu,
            "a0": self.a0, "a": self.a, "L": self.L, "ell": self.ell, "h": self.h,
            "nu_F": self.nu_F, "tau0": self.tau0, "tau_max": self.tau_max,
        }  # fmt: skip


@dataclass(frozen=True)
class Numerics:
    """The grid and solver settings of ``foundation.numerics`` (paper/errata.md, Section 3.3).

    Grid: ``n_x_contact`` intervals across [−ℓ, ℓ] and ``n_theta_contact`` across
    [−π/2, 0]; the θ-grid clustered at the θ-edges of ω with ``theta_width``
    (`model.core.theta_grid`; None: uniform with finite differences); ``n_r`` r-nodes (None:
    an r-spacing close to the x-spacing); x and r graded geometrically toward the edges
    ±ℓ and r = a with largest/smallest spacing ``foundation_stretch``.
    Solver: ``x_symmetric`` solves for x → −x symmetric loads only; ``limiting_variant`` the
    limiting-equilibrium rows (derived | printed); the semismooth Newton stops at a step
    ``|δy|/|y| ≤ newton_rtol`` within ``newton_max_iterations``; ``friction_rtol`` the
    tolerance of the friction condition and of the multiplier's sign; a two-cycle of nodes at
    the limit is accepted if their λ ≥ −``cycle_multiplier_rtol`` max|λ|; a Newton matrix of
    at least ``mixed_precision_n`` rows is solved by a float32 LU refined in float64
    (`model.core.refined_lu`; None: the float64 LU throughout). Measures:
    ``band_fraction`` of each side's extent left out of ω for the converging norms.
    Admissibility: a grid whose force balance (`model.foundation.balance`) fails by more than
    ``balance_rtol`` of the edge forces is refused.
    """

    n_x_contact: int
    n_theta_contact: int
    theta_width: float | None
    n_r: int | None
    foundation_stretch: tuple[float, float]
    x_symmetric: bool
    limiting_variant: str
    newton_rtol: float
    newton_max_iterations: int
    friction_rtol: float
    cycle_multiplier_rtol: float
    mixed_precision_n: int | None
    band_fraction: float
    balance_rtol: float

    def __post_init__(self):
        set_ = object.__setattr__
        set_(self, "foundation_stretch", tuple(float(v) for v in self.foundation_stretch))
        if self.limiting_variant not in LIMITING_VARIANTS:
            raise ParameterError(f"foundation.numerics.limiting_variant = "
                                 f"{self.limiting_variant!r} not one of {LIMITING_VARIANTS}")
        if self.n_r is not None and int(self.n_r) < 4:
            raise ParameterError(f"foundation.numerics.n_r = {self.n_r}: the shell rows read "
                                 "the top four r-layers, so n_r >= 4")
        if self.mixed_precision_n is not None:
            require_positive("foundation.numerics.mixed_precision_n", self.mixed_precision_n)
        if self.theta_width is not None:
            require_in_open_interval("foundation.numerics.theta_width", self.theta_width, 0, 1)

    @classmethod
    def from_config(cls, section: dict, **overrides) -> Numerics:
        """The Numerics of a ``foundation.numerics`` mapping (every field, nothing else),
        with ``overrides`` (e.g. a grid of the grid study)."""
        return cls(**{**_fields_of(cls, section, "foundation.numerics"), **overrides})

    def but(self, **changes) -> Numerics:
        """These numerics with ``changes``."""
        return replace(self, **changes)


def _fields_of(cls, section: dict, where: str) -> dict:
    names = [f.name for f in fields(cls)]
    missing = [n for n in names if n not in section]
    unknown = sorted(set(section) - set(names))
    if missing or unknown:
        raise ParameterError(f"{where}: " + "; ".join(
            ([f"missing {', '.join(missing)}"] if missing else [])
            + ([f"unknown {', '.join(unknown)}"] if unknown else [])))  # fmt: skip
    return {n: section[n] for n in names}
