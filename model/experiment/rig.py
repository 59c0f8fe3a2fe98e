"""Section 2.1: one capstan-rig measurement in SI units, checked, and its non-dimensional form.

The tensometer rig (Figure 1): a strip of width w and areal density ϱ_A hangs from a mass m
(T_0 = m g_n) over a cylinder of radius r_0 through the arc θ and is dragged at speed V; each
repeat records T_max. Table 1 records forces in gram-force (1 gf = g_n · 10⁻³ N, g_n the standard
gravity), which also weighs the fabric.

Non-dimensional form (the paper's, Section 2.3: τ_0 = 1, r_0 = 1): tension per unit width
τ = T/w scaled by τ_0 = T_0/w, so τ_max = T_max/T_0; lengths by r_0, so l = w/r_0 and c → c/r_0;
the weight parameter β = ϱ_A g r_0/τ_0 = ϱ_A g r_0 w/T_0 (ϱ g r_0 of the belt equation, so a
scene of gravity g_s has ϱ = β/g_s); the inertia term ϱV²/τ_0 = ϱ_A V² w/T_0 = β Fr², with the
Froude number Fr = V/√(g r_0), is kept by the scene speed Fr √g_s.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from model.core.errors import ParameterError
from model.core.validation import require_finite

G_N = 9.80665  # standard gravity (m/s²): gram-force, and the weight of the fabric
LENGTH_UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}
WORDS = {"width": "strip width w", "r0": "cylinder radius r0"}
NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"  # 5, -20, 2.5e-3, .5, 1E-9
LENGTH = re.compile(rf"\s*(?P<value>{NUMBER})\s*(?P<unit>m|cm|mm)?\s*")


def length(name: str, text) -> float:
    """A length in metres from ``text``: a number (an exponent allowed: 1e-9, 2.5e-3m) in m,
    or with a unit suffix m, cm or mm."""
    match = LENGTH.fullmatch(str(text))
    if match is None:
        raise ParameterError(f"{name} = {text!r}: a length is a number (e.g. 3, -2.5e-3) with "
                             f"an optional unit {', '.join(LENGTH_UNITS)} (default m)")  # fmt: skip
    return require_finite(name, match["value"]) * LENGTH_UNITS[match["unit"] or "m"]


def assumed_units(lengths: dict[str, str]) -> list[str]:
    """How each length of ``lengths`` (option -> text) given without a unit was read, e.g.
    "--radius 5 read as 5 m" (a zero needs no unit): for a refused answer to say."""
    out = []
    for name, text in lengths.items():
        match = LENGTH.fullmatch(str(text))
        if match and not match["unit"] and float(match["value"]) != 0:
            out.append(f"{name} {match['value']} read as {match['value']} m")
    return out


def gram_force(grams: float) -> float:
    """Newtons of ``grams`` gram-force."""
    return grams * G_N * 1e-3


@dataclass(frozen=True)
class Measurement:
    """One rig measurement in SI: T_0 and the T_max repeats (N), arc θ (rad), strip width w (m),
    areal density ϱ_A (kg/m²), cylinder radius r_0 (m), lateral curvature c (m, of the profile
    φ = r_0 − 16c(x¹/w − ½)⁴), pulling speed V (m/s)."""

    t0: float
    tmax: tuple[float, ...]
    arc: float
    width: float
    density: float
    r0: float
    c: float = 0.0
    V: float = 0.0

    def check(self) -> Measurement:
        """ParameterError naming the first parameter outside its range."""
        if not require_finite("T0", self.t0) > 0:
            raise ParameterError(f"T0 = {self.t0} N: the hanging mass must be positive")
        if not self.tmax:
            raise ParameterError("T_max: at least one reading is needed")
        for k, t in enumerate(self.tmax, start=1):
            if not require_finite(f"T_max reading {k}", t) > self.t0:
                raise ParameterError(f"T_max reading {k} = {t:.6g} N does not exceed T0 = "
                                     f"{self.t0:.6g} N: friction raises the tension")
        if not 0 < require_finite("arc", self.arc) <= math.pi:
            raise ParameterError(f"arc = {math.degrees(self.arc):g} deg ({self.arc:.6g} rad) is "
                                 "outside (0, 180] deg")
        for name in ("width", "r0"):
            if not require_finite(name, getattr(self, name)) > 0:
                raise ParameterError(f"{WORDS[name]} = {getattr(self, name)} m must be positive")
        if require_finite("density", self.density) < 0:
            raise ParameterError(f"density = {self.density * 1e3:g} g/m^2 must be non-negative")
        if not require_finite("curvature c", self.c) < self.r0:
            raise ParameterError(f"curvature c = {self.c} m must be below r0 = {self.r0} m "
                                 "(the profile phi = r0 - c at the strip's edges must be > 0)")
        if require_finite("speed V", self.V) < 0:
            raise ParameterError(f"speed V = {self.V} m/s must be non-negative (a speed)")
        return self

    @property
    def ratio(self) -> np.ndarray:
        """τ_max = T_max/T_0 of every reading."""
        return np.asarray(self.tmax, dtype=float) / self.t0

    @property
    def beta(self) -> float:
        """β = ϱ_A g_n r_0 w/T_0, the fabric's weight parameter."""
        return self.density * G_N * self.r0 * self.width / self.t0

    @property
    def froude(self) -> float:
        """Fr = V/√(g_n r_0): ϱ_A V² w/T_0 = β Fr²."""
        return self.V / math.sqrt(G_N * self.r0)

    def scene_parameters(self, k: int, g: float) -> dict:
        """membrane Scene parameters of reading ``k`` (0-based) for a scene of gravity ``g``:
        τ_0 = 1, r_0 = 1, l = w/r_0, c/r_0, ϱ = β/g, V = Fr √g, the arc."""
        return {"tau0": 1.0, "tau_max": float(self.ratio[k]), "r0": 1.0,
                "l": self.width / self.r0, "c": self.c / self.r0, "g": g, "rho": self.beta / g,
                "V": self.froude * math.sqrt(g), "arc": self.arc}  # fmt: skip
