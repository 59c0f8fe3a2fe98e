"""Section 3: the shell-membrane on the elastic foundation with the displacement-based static
friction condition of Hypothesis 1, solved on the contact region ω only (the reduced problem of
`model.foundation.reduction`).

Friction: a semismooth Newton (primal–dual active-set) iteration. At a node of the limiting
set 𝒜 the limiting rows hold; elsewhere the bonded rows. With the multiplier
λ = h Norm(u)/(2ν_F) of the constraint (the Euler–Lagrange equations of the energy with the
constraint g ≤ 0: Tan^β = λ u^β/(h s), Norm = 2ν_F λ/h), a node leaves 𝒜 when λ < 0 and joins
it when g > 0; 𝒜 is updated before every Newton step. Stopping rule: 𝒜 is unchanged by the
update after a Newton step with ‖δy‖ ≤ rtol ‖y‖, so that at exit g ≤ tol off 𝒜, g = 0 to
Newton tolerance on 𝒜 and λ ≥ −tol on 𝒜: the discrete KKT conditions. A scene whose bonded
solution has g ≤ tol everywhere stops after that one linear solve.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from model.core.errors import ConvergenceError
from model.foundation.reduction import ReducedProblem
from model.foundation.scene import Numerics, Scene


@dataclass
class Solution:
    """Fields on ω̄ (r = a; node order of `ContactGrid.omega`) and how they were obtained."""

    scene: Scene
    shape: tuple
    x: np.ndarray
    theta: np.ndarray
    u: np.ndarray  # (3, n) contravariant u^i at r = a
    traction: np.ndarray  # (3, n) T³_j (covariant j), the foundation traction on r = a
    shear_squared: np.ndarray  # T³_α T^α_3
    stress_squared: np.ndarray  # T³_i T^i_3
    displacement_squared: np.ndarray  # u_i u^i
    indicator: np.ndarray  # g = 2 ν_F u³ + (u_α u^α)^{1/2}
    limiting: np.ndarray  # bool: node in limiting equilibrium
    multiplier: np.ndarray  # λ on the limiting nodes, 0 elsewhere
    weights: np.ndarray
    band_weights: np.ndarray
    newton_iterations: int  # linear solves (the bonded one included)
    active_set_iterations: int  # updates of the limiting map
    residual: float  # ‖R_S‖ at exit relative to ‖R_S(0)‖ (the edge loads)
    cycle_nodes: int  # nodes of a two-cycle frozen as limiting (0: none)
    multiplier_violation: float  # max(0, −min λ on the limiting set)/max|λ|
    bonded_rows: np.ndarray  # (3, n) Tan¹, Tan², Norm at every node (0 where bonded)
    load: np.ndarray  # y, the load the shell passes to the foundation (ReducedProblem basis)
    history: list = field(default_factory=list)

    @property
    def limiting_fraction(self) -> float:
        """Fraction of the area of ω at limiting equilibrium (quadrature weights)."""
        return float(self.weights[self.limiting].sum() / self.weights.sum())

    def total(self, values) -> float:
        """The paper's grid sum (Σ_{Δx¹,Δx²} values)^{1/2} over ω̄."""
        return float(np.sqrt(abs(values.sum())))

    def l2(self, values, band: bool = False) -> float:
        """(∫_ω values dω)^{1/2} by the trapezoidal rule (over ω less its edge band)."""
        w = self.band_weights if band else self.weights
        return float(np.sqrt(abs(w @ values)))


class ContactSolver(ReducedProblem):
    """The friction iteration on the reduced problem of one scene and grid (module docstring)."""

    def solve(self, start: Solution | None = None) -> Solution:
        """Bonded solve (or, with ``start``, a Newton step from that solution's load and
        limiting map: a warm start, which can end at another discrete KKT point, so the
        products do not use it; paper/errata.md, Section 3.3), then a semismooth Newton
        (primal–dual active-set) iteration if the friction condition fails anywhere (see
        module docstring): each step updates the limiting map from (g, λ) and takes one
        Newton step on it; it stops when the map is unchanged after a step that met the
        Newton tolerance (a step on a map without limiting nodes is linear and exact).

        Two-cycles: nodes at the limit (g ≈ 0 and λ ≈ 0) can flip sides at every step, the
        discrete complementarity being degenerate there. Then the map is frozen with those
        nodes limiting (the friction condition holds: g = 0 there), Newton converges on it,
        and the solve is accepted only if their multipliers are ≥ −``cycle_multiplier_rtol``
        max λ (reported as ``multiplier_violation``); otherwise it raises."""
        num = self.numerics
        tol, rtol, max_it = num.friction_rtol, num.newton_rtol, num.newton_max_iterations
        if start is None:
            limiting, y0 = np.zeros(self.n, dtype=bool), np.zeros(self.rows_kept.size)
        else:
            limiting, y0 = start.limiting.copy(), start.load
        y, step = self.newton_step(y0, limiting)
        history = [{"limiting": 0, "step": step}]
        maps = [limiting]
        converged = step <= rtol or not limiting.any()  # the bonded step is linear: exact
        changes, frozen = 0, 0
        where = (f"(E_bar = {self.scene.E_bar}, a0 = {self.scene.a0}, nu_F = "
                 f"{self.scene.nu_F}, grid {self.shape})")  # fmt: skip
        while True:
            U_loc, u, g, lam = self.state(y, limiting)
            g_tol = tol * max(float(np.abs(u).max()), 1e-300)
            lam_tol = tol * max(float(np.abs(lam).max()), 1e-300)
            if frozen:
                if converged:
                    break
                new = limiting
            else:
                new = self.mirror((limiting & (lam >= -lam_tol)) | (~limiting & (g > g_tol)))
                if converged and np.array_equal(new, limiting):
                    break
                if len(maps) >= 2 and np.array_equal(new, maps[-2]):
                    frozen = int((new != limiting).sum())
                    new = new | limiting
            if len(history) >= max_it:
                R, _ = self.residual(y, limiting, jacobian=False)
                raise ConvergenceError(
                    f"friction iteration not converged in {max_it} Newton steps {where}: "
                    f"{int(new.sum())} limiting nodes, {int((new != limiting).sum())} changing, "
                    f"last relative step {step:.3g} (tolerance {rtol}), residual "
                    f"{np.linalg.norm(R) / self.load_norm:.3g} of the edge loads, max g "
                    f"{g.max():.3g}"
                )
            changes += int(not np.array_equal(new, limiting))
            limiting = new
            maps.append(limiting)
            y, step = self.newton_step(y, limiting)
            converged = step <= rtol or not limiting.any()
            history.append({"limiting": int(limiting.sum()), "step": step})
        lam_max = max(float(np.abs(lam).max()), 1e-300)
        violation = float(max(0.0, -lam[limiting].min(initial=0.0)) / lam_max)
        if frozen and (violation > num.cycle_multiplier_rtol or g[~limiting].max(
            initial=-1.0) > g_tol):  # fmt: skip
            raise ConvergenceError(
                f"friction iteration cycles on {frozen} nodes {where}; with them limiting the "
                f"multiplier reaches {-violation:.3g} max λ (tolerance "
                f"{num.cycle_multiplier_rtol}), max g off the map {g[~limiting].max():.3g}"
            )
        R, _ = self.residual(y, limiting, jacobian=False)
        res = float(np.linalg.norm(R) / self.load_norm)
        fop = self.fop
        shear = self.surface_values(fop, "extra_shear_squared", U_loc)
        stress = self.surface_values(fop, "extra_stress_squared", U_loc)
        traction = np.stack([self.surface_values(fop, k, U_loc)
                             for k in fop.module.BOUNDARIES["outer_free"]])
        bonded = np.stack([self.surface_values(self.ops["bonded"], k, U_loc)
                           for k in self.ops["bonded"].module.INTERIOR])
        slip = g - 2 * self.scene.nu_F * u[2]  # (u_α u^α)^{1/2} from the indicator
        X, T = np.meshgrid(*self.grid.omega.axes, indexing="ij")
        return Solution(
            scene=self.scene, shape=self.shape, x=X.ravel(), theta=T.ravel(), u=u,
            traction=traction, shear_squared=shear, stress_squared=stress,
            displacement_squared=slip**2 + u[2] ** 2, indicator=g, limiting=limiting,
            multiplier=lam, weights=self.grid.weights(self.scene),
            band_weights=self.grid.weights(self.scene, num.band_fraction),
            newton_iterations=len(history), active_set_iterations=changes, residual=res,
            cycle_nodes=frozen, multiplier_violation=violation, bonded_rows=bonded, load=y,
            history=history,
        )  # fmt: skip


@functools.lru_cache(maxsize=64)
def solve_scene(scene: Scene, numerics: Numerics) -> Solution:
    """Solve one scene (cached per process: the figures share scenes)."""
    return ContactSolver(scene, numerics).solve()
