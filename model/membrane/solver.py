"""Section 2.3: a membrane dragged over the rigid surface of revolution
σ = (x¹, φ sin x², φ cos x²), φ = r0 − 16c(x¹/l − ½)⁴, and its coefficient of friction ν_F.

Unknowns: the residual displacement (u¹, u²) on an n1 × n2 node grid over (0, l) × (−π/2, −π/2 + θ)
(or over (0, l/2) with the symmetry rows u¹ = 0, ∂₁u² = 0 on x¹ = l/2), ν_F, and a slack λ.
The scheme and its nodes: `model.membrane.grid` (finite differences of ``accuracy`` 2 or 4
on uniform or graded nodes, or Chebyshev collocation).
Rows (all from the generated module of `derivations.membrane` or `derivations.membrane_kinetic`,
see `model.membrane.scene.equations_module`):

- interior nodes: the two tangential equations (2) with f³ from (3) and the friction: the
  kinetic reading f^β = −ν_F f³ v^β/|v| against the sliding velocity v = (0, V/ψ₂) (default),
  or law (8) f^β = −ν_F f³ u^β/|u| regularised by (6)–(7) with ε; the x²-equation carries
  + λ (a uniform slack);
- x² = −π/2, −π/2 + θ (corners included): zero shear and the traction τ^2_2 = τ0, τ_max;
  x¹ = 0, l: zero shear and τ^1_1 = 0 (Section 2.3's boundary conditions);
- the gauge: the rigid rotation u² → u² + const is fixed by `gauge`: the corner value
  (default; for c ≥ 0 the corners carry the largest u² on ∂ω_T0, so this is the tightest
  rotation with the paper's u²|∂ω_T0 ≤ 0), the maximum (active set over the T0 nodes; can
  stall in the kink of law (8)), the mean or the centre value of u² on ∂ω_T0 equals
  `gauge_offset`;
- the global balance that fixes ν_F (``closure``: derived_balance, the moment about the
  axis, compatibility (5) with the rotation field; eq10_sqrt2, relation (10) as printed); λ
  absorbs the mismatch between the discrete equations and the quadrature of the balance
  (O(h²), λ → 0 under refinement, when the balance is the one the equations imply; a finite
  uniform force when it is not). ``balance="none"`` drops the row and λ: ν_F is then fixed
  by the discrete compatibility of the equations themselves.

The equations are those of ``variant``, a reading of the tangential operator
(`derivations.readings`; model.membrane.scene.VARIANTS), generated with either friction.

Newton's method on the bordered sparse Jacobian [[J, ∂F/∂ν_F, w], [G, 0, 0],
[∂B/∂U, ∂B/∂ν_F, 0]] (SciPy's sparse LU, kept for chord steps while they contract); it raises
`ConvergenceError` with the residual history when it stalls or diverges.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sps

from model.core.errors import ConvergenceError, ParameterError
from model.core.fd import SPECTRAL, Grid
from model.core.operator import DiscreteOperator
from model.core.quadrature import axis_weights, grid_weights
from model.membrane.grid import factorise, membrane_grid, symmetry_rows
from model.membrane.scene import Numerics, Scene, equations_module

CHORD_RATE = 0.1  # a stored factorisation is reused while max|F| falls at least this fast
ROUNDOFF_NU, ROUNDOFF_STEP = 1e-10, 1e-8  # steps |Δν_F| and max|ΔU|/max|U| below these that
# no longer halve max|F| are round-off (graded grids: measured 3.5e-11 and 1.4e-10 at a
# residual floor of 1e-10), so Newton stops there


@dataclass
class Solution:
    """A converged solve: ν_F, the fields on the grid, and how they were obtained."""

    nu_F: float
    grid: Grid
    U: np.ndarray
    slack: float
    history: list = field(default_factory=list)
    nu_history: list = field(default_factory=list)
    scene: Scene | None = None
    numerics: Numerics | None = None
    op: DiscreteOperator | None = None

    @property
    def u1(self):
        return self.U[: self.grid.size].reshape(self.grid.shape)

    @property
    def u2(self):
        return self.U[self.grid.size :].reshape(self.grid.shape)

    def extra(self, name: str) -> np.ndarray:
        """The generated extra ``extra_<name>`` (e.g. ``f3``, ``strain_12``) at every node."""
        nodes = np.arange(self.grid.size)
        return self.op.residual(f"extra_{name}", self.U, nodes, {"nu_F": self.nu_F})


class MembraneProblem:
    """The discrete bordered system for one scene on one grid (see module docstring)."""

    def __init__(self, scene: Scene, numerics: Numerics):
        self.scene = scene.check()
        self.num = numerics.check()
        if not self.num.symmetric and self.num.friction == "kinetic" and scene.c == 0:
            raise ParameterError(
                "full width, kinetic friction, c = 0: the axial translation u1 = const is a "
                "rigid motion no row fixes (law (8) fixes it weakly); use symmetric: true"
            )
        self.module = equations_module(self.num.variant, self.num.friction)
        upper1 = scene.l / 2 if self.num.symmetric else scene.l
        self.spectral = self.num.accuracy == SPECTRAL
        self.grid, self.jacobians = membrane_grid(scene, self.num)
        self._jet_key, self._jet_values = None, None
        Lam, mu = scene.lame
        params = {
            "Lambda": Lam, "mu": mu, "rho": scene.rho, "g": scene.g, "V": scene.V,
            "nu_F": 0.0, "eps": self.num.eps,
            "c": scene.c, "r0": scene.r0, "l": scene.l, "tau0": scene.tau0,
            "tau_max": scene.tau_max,
        }
        self.op = DiscreteOperator(self.module, self.grid, {k: params[k] for k in
                                                            self.module.PARAMS})
        g = self.grid
        inner2 = dict(x2="interior")
        # rows: (nodes, residual key); the boundary tuples are (normal - tau, shear)
        self.blocks = [(g.interior(), "tangential_1"), (g.interior(), "tangential_2")]
        for edge, side in (("T0", "min"), ("Tmax", "max")):
            nodes = g.where(x2=side)
            if self.num.symmetric:  # the shear row is implied by symmetry on x1 = l/2
                self.blocks.append((nodes[g.coords[0][nodes] < upper1 - 1e-12], f"{edge}_shear"))
            else:
                self.blocks.append((nodes, f"{edge}_shear"))
            self.blocks.append((nodes, f"{edge}_normal"))
        ends = ("min",) if self.num.symmetric else ("min", "max")
        for end in ends:
            nodes = g.where(x1=end, **inner2)
            self.blocks += [(nodes, "free_normal"), (nodes, "free_shear")]
        if self.num.symmetric:  # u1 = 0 on x1 = l/2 (corners included), d1 u2 = 0
            self.sym_u1, self.sym_d1u2 = g.where(x1="max"), g.where(x1="max", **inner2)
            self._sym_d1, self._sym_jacobian = symmetry_rows(g)
        self.weights = grid_weights(g.axes, self.num.accuracy, self.jacobians)
        self.edge_weights = axis_weights(g.axes[0], self.num.accuracy,  # along x1
                                         self.jacobians and self.jacobians[0])
        self.n_rows_pde = sum(len(n) for n, _ in self.blocks)
        if self.num.symmetric:
            self.n_rows_pde += len(self.sym_u1) + len(self.sym_d1u2)
        if self.n_rows_pde != self.op.size:
            raise AssertionError(f"{self.n_rows_pde} rows for {self.op.size} unknowns")
        self.use_balance = self.num.balance == "equations"
        self.gauge_row = self._gauge_row()
        slack = [np.zeros(len(n)) for n, _ in self.blocks]
        slack[1][:] = 1.0  # the tangential_2 rows
        self.slack_column = np.concatenate(slack + ([np.zeros(len(self.sym_u1) +
                                                              len(self.sym_d1u2))]
                                                    if self.num.symmetric else []))

    # -- the gauge ----------------------------------------------------------------------
    def _gauge_row(self, node=None) -> sps.csr_matrix:
        """The row of the gauge functional of u² (``node``: the T0 node of t0_max)."""
        g = self.grid
        edge = g.where(x2="min")
        row = np.zeros(self.op.size)
        if self.num.gauge == "t0_mean":
            w = self.weights[edge]
            row[g.size + edge] = w / w.sum()
        elif self.num.gauge == "t0_centre":
            centre = g.where(x2="min", x1="max" if self.num.symmetric else
                             (self.scene.l / 2, self.scene.l / 2))
            if len(centre) != 1:
                raise ParameterError("gauge t0_centre needs a node on x1 = l/2 (odd n1)")
            row[g.size + centre[0]] = 1.0
        elif self.num.gauge == "t0_max" and node is not None:
            row[g.size + node] = 1.0
        else:  # t0_corner, and the first guess of t0_max
            row[g.size + g.where(x2="min", x1="min")[0]] = 1.0
        return sps.csr_matrix(row[None, :])

    # -- residual and Jacobian ----------------------------------------------------------
    def _pde(self, U, nu_F, jacobian: bool, border: int = 0):
        """The PDE rows F at (U, ν_F), and with ``jacobian`` ∂F/∂U: CSR, or for collocation
        the dense (n + border)² matrix whose first n rows and columns hold it (n unknowns; the
        border zero, for the caller)."""
        p = {"nu_F": nu_F}
        jets = self._jets(U)
        F = [self.op.residual(k, U, n, p, jets) for n, k in self.blocks]
        if self.num.symmetric:
            F.append(U[self.sym_u1])
            F.append(self._sym_d1 @ U[self.grid.size :])
        F = np.concatenate(F)
        if not jacobian:
            return F
        if not self.spectral:
            J = [self.op.jacobian(k, U, n, p, jets) for n, k in self.blocks]
            if self.num.symmetric:
                J += self._sym_jacobian
            return F, sps.vstack(J, format="csr")
        size = self.op.size
        J, start = np.zeros((size + border, size + border)), 0
        for n, k in self.blocks:
            self.op.jacobian(k, U, n, p, jets, dense=True, out=J[start : start + len(n), :size])
            start += len(n)
        for rows in self._sym_jacobian if self.num.symmetric else ():
            J[start : start + len(rows), :size] = rows
            start += len(rows)
        return F, J

    def pde_nu_column(self, U, nu_F, F=None):
        """∂F/∂ν_F = F(U, ν_F + 1) − F(U, ν_F): exact, F is affine in ν_F (the friction term
        ν_F f^β); ``F``: the PDE rows at ν_F if already known."""
        base = self._pde(U, nu_F, False) if F is None else F
        return self._pde(U, nu_F + 1.0, False) - base

    def balance(self, U, nu_F) -> float:
        """B = ∫ edge dx¹ + ∬ body − ν_F ∬ friction (the grid's quadrature,
        `model.core.quadrature`, of the scheme's accuracy), the integrands of
        `derivations.membrane.integral_relation` for ``numerics.closure`` (derived_balance:
        compatibility (5) with the rotation w = ∂₂; eq10_sqrt2: relation (10) as printed);
        over the half width on the half grid."""
        g = self.grid
        body = self._extra(f"extra_{self.num.closure}_body", U)
        friction = self._extra(f"extra_{self.num.closure}_friction", U)
        edge = self._extra(f"extra_{self.num.closure}_edge", U)
        edge_nodes = g.where(x2="max")
        return float(self.edge_weights @ edge[edge_nodes]
                     + self.weights @ (body - nu_F * friction))

    def _extra(self, key, U):
        return self.op.residual(key, U, np.arange(self.grid.size), jets=self._jets(U))

    def _jets(self, U) -> dict:
        """The jets D_m u_k of U, computed once per field: every block, extra and Jacobian of
        one Newton iterate reads them (measured: a tenth of a collocation solve)."""
        key = U.tobytes()
        if key != self._jet_key:
            self._jet_key, self._jet_values = key, self.op.jets(U)
        return self._jet_values

    def balance_gradient(self, U, nu_F) -> tuple[np.ndarray, float]:
        """(∂B/∂U, ∂B/∂ν_F) = (−ν_F wᵀ ∂(friction)/∂U, −wᵀ friction), with the generated
        Jacobian of the friction integrand (Σ_m diag(∂f/∂jet_m) D_m)."""
        key = f"extra_{self.num.closure}_friction"
        nodes = np.arange(self.grid.size)
        grad = -nu_F * (self.op.jacobian(key, U, nodes, jets=self._jets(U), dense=self.spectral).T
                        @ self.weights)
        return grad, -float(self.weights @ self._extra(key, U))

    def full_residual(self, X) -> np.ndarray:
        U, nu_F, lam = self._split(X)
        F = self._pde(U, nu_F, False) + lam * self.slack_column
        rows = [F, [self.gauge_row @ U - self.num.gauge_offset]]
        if self.use_balance:
            rows.append([self.balance(U, nu_F)])
        return np.concatenate([np.ravel(r) for r in rows])

    def full_jacobian(self, X):
        """The bordered Jacobian at X (see the module docstring): CSC, or an ndarray for
        collocation."""
        U, nu_F, lam = self._split(X)
        n = self.op.size
        F_pde, J = self._pde(U, nu_F, True, border=2 if self.use_balance else 1)
        col = self.pde_nu_column(U, nu_F, F_pde)[:, None]
        if self.spectral:
            J[:n, n] = col[:, 0]
            J[n, :n] = self.gauge_row.toarray()[0]
            if self.use_balance:
                J[:n, n + 1] = self.slack_column
                J[n + 1, :n], J[n + 1, n] = self.balance_gradient(U, nu_F)
            return J
        if self.use_balance:
            bU, bnu = self.balance_gradient(U, nu_F)
            return sps.bmat(
                [
                    [J, col, self.slack_column[:, None]],
                    [self.gauge_row, None, None],
                    [bU[None, :], np.array([[bnu]]), None],
                ],
                format="csc",
            )
        return sps.bmat([[J, col], [self.gauge_row, None]], format="csc")

    def _split(self, X):
        n = self.op.size
        lam = X[n + 1] if self.use_balance else 0.0
        return X[:n], X[n], lam

    # -- initial guess and Newton -------------------------------------------------------
    def initial_guess(self, nu_F0: float) -> np.ndarray:
        """u¹ = 0 and u² growing linearly from the gauge value on ∂ω_T0 with the mean strain
        (τ0 + τ_max)/(2 Ē), Ē = Λ + 2μ; ν_F0 as given, λ = 0."""
        Lam, mu = self.scene.lame
        strain = (self.scene.tau0 + self.scene.tau_max) / (2 * (Lam + 2 * mu))
        x2 = self.grid.coords[1]
        u2 = self.num.gauge_offset + strain * (x2 + math.pi / 2) / self.scene.r0
        X = [np.zeros(self.grid.size), u2, [nu_F0]]
        if self.use_balance:
            X.append([0.0])
        return np.concatenate(X)

    def interpolate_from(self, other: Solution) -> np.ndarray:
        """Initial guess from a solution on another grid of the same domain (bilinear)."""
        from scipy.interpolate import RegularGridInterpolator

        pts = np.column_stack(self.grid.coords)
        parts = []
        for field_ in (other.u1, other.u2):
            f = RegularGridInterpolator(other.grid.axes, field_, bounds_error=False,
                                        fill_value=None)
            parts.append(f(pts))
        X = parts + [[other.nu_F]]
        if self.use_balance:
            X.append([other.slack])
        return np.concatenate(X)

    def solve(self, X0=None, nu_F0: float | None = None, max_active_set: int = 6) -> Solution:
        """Newton's method from X0 (default `initial_guess` at the capstan value). For the
        gauge t0_max, an active-set loop: fix u² at one T0 node, solve, move the gauge to the
        node where u² on T0 is largest, until it stays."""
        if X0 is None:
            capstan = math.log(self.scene.tau_max / self.scene.tau0) / self.scene.arc
            X0 = self.initial_guess(capstan if nu_F0 is None else nu_F0)
        X = np.array(X0, dtype=float)
        edge = self.grid.where(x2="min")
        for _ in range(max_active_set):
            sol = self._newton(X)
            if self.num.gauge != "t0_max":
                return sol
            node = edge[np.argmax(sol.U[self.grid.size + edge])]
            current = np.flatnonzero(self.gauge_row.toarray()[0])[0] - self.grid.size
            if node == current:
                return sol
            self.gauge_row = self._gauge_row(node)
            X = np.concatenate([sol.U, [sol.nu_F]] + ([[sol.slack]] if self.use_balance else []))
        raise ConvergenceError(f"gauge t0_max: active set not settled in {max_active_set} solves",
                          sol.history)

    def _damped(self, X, dX, norm, halvings=8):
        """(X + t dX, F there) with the first t = 1, 1/2, 1/4, ... that lowers max|F| (t = 1
        when none does: the full step is taken, and the divergence check decides)."""
        t, full = 1.0, None
        for _ in range(halvings):
            trial = X + t * dX
            F = self.full_residual(trial)
            full = F if full is None else full
            if np.all(np.isfinite(F)) and np.max(np.abs(F)) < norm:
                return trial, F
            t /= 2
        return X + dX, full

    def _newton(self, X) -> Solution:
        """Newton's method, converged when |Δν_F| and max|ΔU|/max|U| are below ``newton_tol``,
        or below `ROUNDOFF_NU`, `ROUNDOFF_STEP` with max|F| at its round-off floor; with
        ``numerics.reuse_factorisation`` the LU factors of the
        Jacobian are kept while each step lowers max|F| by at least ``CHORD_RATE`` (chord
        steps, one solve with the stored factors), and recomputed otherwise."""
        n = self.op.size
        history, nus = [], []
        lu = None
        F = self.full_residual(X)
        for _ in range(self.num.max_iter):
            history.append(float(np.max(np.abs(F))))
            nus.append(float(X[n]))
            if not np.all(np.isfinite(F)):
                raise ConvergenceError("non-finite residual", history)
            if len(history) > 3 and history[-1] > 1e6 * min(history):
                raise ConvergenceError("Newton diverged", history)
            fresh = (lu is None or not self.num.reuse_factorisation
                     or history[-1] > CHORD_RATE * history[-2])
            if fresh:
                lu = factorise(self.full_jacobian(X), self.spectral)
            dX = lu.solve(-F)
            if fresh:
                X, F = self._damped(X, dX, history[-1])
            else:
                X = X + dX
                F = self.full_residual(X)
            dU = np.max(np.abs(dX[:n])) / max(np.max(np.abs(X[:n])), 1e-300)
            stalled = np.max(np.abs(F)) > 0.5 * history[-1]  # the step no longer lowers |F|
            if (abs(dX[n]) < self.num.newton_tol and dU < self.num.newton_tol) or (
                    stalled and abs(dX[n]) < ROUNDOFF_NU and dU < ROUNDOFF_STEP):
                history.append(float(np.max(np.abs(F))))
                nus.append(float(X[n]))
                U, nu_F, lam = self._split(X)
                return Solution(float(nu_F), self.grid, U.copy(), float(lam), history, nus,
                                self.scene, self.num, self.op)
        raise ConvergenceError(
            f"Newton did not converge in {self.num.max_iter} iterations "
            f"(last |d nu_F| = {abs(dX[n]):.2e}, |dU|/|U| = {dU:.2e})",
            history,
        )


def solve(scene: Scene, numerics: Numerics, initial: Solution | None = None) -> Solution:
    """Solve one scene; ``initial`` (any grid) seeds Newton by interpolation (and, should
    that fail, Newton restarts from `MembraneProblem.initial_guess`)."""
    problem = MembraneProblem(scene, numerics)
    if initial is None:
        return problem.solve()
    try:
        return problem.solve(problem.interpolate_from(initial))
    except ConvergenceError:  # the interpolated guess can sit in a kink of law (8); start afresh
        return MembraneProblem(scene, numerics).solve()
