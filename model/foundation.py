"""The elastic foundation of Section 3.3 on its grid, and its fast solve by modes in θ.

Foundation: linear elasticity ∇̄_i T^i_j(u) = 0 (Section 3.2) in (x¹, x², x³) = (x, θ, r),
x ∈ [−L, L], θ ∈ [−π, π) periodic, r ∈ [a₀, a]; u = 0 on r = a₀ and on x = ±L
(∂Ω₀, zero-Dirichlet); on r = a the rows are the traction n̄_i T^i_j(u) (the paper's three
"zero-Robin" rows), set to zero off the contact region (∂Ω_f) and to a load on it.
The residuals are the generated module ``model.generated.foundation`` (from
``derivations.foundation.foundation_equations()``).

Structure used by the fast solver: the coefficients depend on r only, and on the periodic θ
grid every finite-difference θ-derivative is circulant. The operator A₀ with traction rows on
the whole of r = a is therefore block-circulant in θ: for the mode φ_k(θ_j) = e^{2πi k j/N_θ},
A₀(v ⊗ φ_k) = (A_k v) ⊗ φ_k with A_k = Σ_o M_o e^{2πi k o/N_θ}, o ∈ {−1, 0, 1} the θ-offsets of
the stencil. A discrete Fourier transform in θ decouples A₀ U = f into N_θ/2 + 1 independent
(x, r) problems (real data: the other modes are complex conjugates); the solution equals the
monolithic sparse solve of the same discrete system to round-off (tested).
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from model.fd import Grid
from model.operator import DiscreteOperator, System
from model.validation import ParameterError, require_in_open_interval, require_positive

X, THETA, R = 0, 1, 2  # coordinate directions of the grid (x¹, x², x³) = (x, θ, r)


@dataclass(frozen=True)
class Scene:
    """Physical parameters of one Section 3.3 experiment (names as in the paper)."""

    E_bar: float  # Young's modulus of the foundation, Ē
    nu_bar: float  # Poisson's ratio of the foundation, ν̄
    a0: float  # inner radius of the foundation
    a: float  # outer radius (the shell's radius)
    L: float  # half-length of the foundation in x
    ell: float  # half-length of the contact region in x, ℓ
    h: float  # shell thickness
    E: float  # Young's modulus of the shell
    nu: float  # Poisson's ratio of the shell
    nu_F: float  # coefficient of friction
    tau0: float  # edge traction on θ = −π/2
    tau_max: float  # edge traction on θ = 0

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

    def params(self) -> dict[str, float]:
        """Values of every parameter symbol the generated modules may use (Section 3.2:
        λ̄ = ν̄Ē/(1 − ν̄ − 2ν̄²), μ̄ = Ē/(2(1 + ν̄)), the same for the shell, and the shell's
        plane-stress modulus Λ = 2λμ/(λ + 2μ))."""
        lam_bar = self.nu_bar * self.E_bar / (1 - self.nu_bar - 2 * self.nu_bar**2)
        mu_bar = self.E_bar / (2 * (1 + self.nu_bar))
        lam = self.nu * self.E / (1 - self.nu - 2 * self.nu**2)
        mu = self.E / (2 * (1 + self.nu))
        return {
            "E_bar": self.E_bar, "nu_bar": self.nu_bar, "lam_bar": lam_bar, "mu_bar": mu_bar,
            "E": self.E, "nu": self.nu, "lam": lam, "mu": mu,
            "Lambda": 2 * lam * mu / (lam + 2 * mu),
            "a0": self.a0, "a": self.a, "L": self.L, "l": self.ell, "ell": self.ell, "h": self.h,
            "nu_F": self.nu_F, "tau0": self.tau0, "tau_max": self.tau_max,
        }  # fmt: skip


def grid_shape(scene: Scene, n_x_contact: int, n_theta_contact: int) -> tuple[int, int, int]:
    """(N_x, N_θ, N_r) with ``n_x_contact`` intervals across [−ℓ, ℓ] and ``n_theta_contact``
    across [−π/2, 0] (so that ±ℓ, −π/2 and 0 are nodes), and an r-spacing as close as possible
    to the x-spacing."""
    ratio = scene.L / scene.ell
    if abs(n_x_contact * ratio - round(n_x_contact * ratio)) > 1e-9:
        raise ParameterError(
            f"n_x_contact * L/ell = {n_x_contact * ratio} must be an integer (±ell on nodes)"
        )
    h_x = 2 * scene.ell / n_x_contact
    n_r = max(4, round((scene.a - scene.a0) / h_x) + 1)
    return round(n_x_contact * ratio) + 1, 4 * int(n_theta_contact), n_r


def foundation_module():
    """The generated foundation residuals (``model.generated.foundation``)."""
    return importlib.import_module("model.generated.foundation")


def module_params(module, scene: Scene) -> dict[str, float]:
    """The values of ``module.PARAMS`` for ``scene``."""
    values = scene.params()
    missing = sorted(set(module.PARAMS) - set(values))
    if missing:
        raise ValueError(f"{module.NAME} uses parameters {missing} that Scene does not define")
    return {p: values[p] for p in module.PARAMS}


def foundation_grid(scene: Scene, shape: tuple[int, int, int], theta_span=None) -> Grid:
    """Grid over [−L, L] × [−π, π) × [a₀, a] (θ periodic). ``theta_span`` (a number of
    θ-spacings) gives instead a periodic slab of that many nodes with the same spacing."""
    n_x, n_theta, n_r = shape
    d_theta = 2 * math.pi / n_theta
    lower = (-scene.L, -math.pi, scene.a0)
    upper = (scene.L, math.pi, scene.a)
    n_t = n_theta
    if theta_span is not None:
        upper = (scene.L, -math.pi + theta_span * d_theta, scene.a)
        n_t = theta_span
    return Grid(lower, upper, (n_x, n_t, n_r), periodic=(False, True, False))


def node_sets(grid: Grid) -> dict[str, np.ndarray]:
    """Flat node indices: ``dirichlet`` (r = a₀ or x = ±L), ``outer`` (r = a, x interior),
    ``interior`` (the rest)."""
    dirichlet = np.union1d(
        grid.where(x3="min"), np.union1d(grid.where(x1="min"), grid.where(x1="max"))
    )
    outer = grid.where(x3="max", x1="interior")
    interior = np.setdiff1d(np.arange(grid.size), np.union1d(dirichlet, outer))
    return {"dirichlet": dirichlet, "outer": outer, "interior": interior}


def foundation_system(grid: Grid, scene: Scene) -> System:
    """A₀: Navier–Lamé rows inside, u = 0 on ∂Ω₀, traction rows on all of r = a (x interior)."""
    module = foundation_module()
    op = DiscreteOperator(module, grid, module_params(module, scene))
    sets = node_sets(grid)
    blocks = [(sets["interior"], k) for k in module.INTERIOR]
    blocks += [(sets["dirichlet"], k) for k in module.BOUNDARIES["dirichlet"]]
    blocks += [(sets["outer"], k) for k in module.BOUNDARIES["outer_free"]]
    return System(op, blocks)


def linear_matrix(system: System) -> sps.csr_matrix:
    """The Jacobian of a linear system (at U = 0)."""
    return system.J(np.zeros(system.op.size))


class ModeSolver:
    """Solve A₀ U = f by a DFT in θ: one sparse LU per mode k = 0 … N_θ/2 of the (x, r)
    matrix A_k = Σ_o M_o e^{2πi k o/N_θ}, the blocks M_o read off A₀ assembled on a periodic
    slab of 5 θ-nodes with the same spacing (coefficients do not depend on θ).

    θ → −θ maps u² to −u², so every coupling of u² with u¹, u³ is odd in θ-differences:
    with D = diag(1, i, 1) over the components, D⁻¹ A_k D is real (checked), and each mode
    costs one real LU. Modes are factored one at a time and not kept (memory).
    """

    SLAB = 5

    def __init__(self, scene: Scene, shape: tuple[int, int, int]):
        self.scene = scene
        self.shape = tuple(shape)
        n_x, n_theta, n_r = shape
        slab = foundation_grid(scene, shape, theta_span=self.SLAB)
        J = linear_matrix(foundation_system(slab, scene)).tocoo()
        ns = slab.size
        comp_r, node_r = np.divmod(J.row, ns)
        ix_r, j_r, ir_r = np.unravel_index(node_r, slab.shape)
        comp_c, node_c = np.divmod(J.col, ns)
        ix_c, j_c, ir_c = np.unravel_index(node_c, slab.shape)
        offset = (j_c - j_r + self.SLAB // 2) % self.SLAB - self.SLAB // 2
        if np.abs(offset).max() > 1:
            raise ValueError("foundation stencil reaches beyond θ-offset ±1")
        self.n2 = n2 = 3 * n_x * n_r
        row2 = (comp_r * n_x + ix_r) * n_r + ir_r
        col2 = (comp_c * n_x + ix_c) * n_r + ir_c
        self.blocks = {}
        for o in (-1, 0, 1):
            sel = (j_r == 0) & (offset == o)
            self.blocks[o] = sps.csr_matrix((J.data[sel], (row2[sel], col2[sel])), shape=(n2, n2))
        self._check_theta_invariance(J, row2, col2, offset, j_r)
        # D = diag(1, i, 1): the scaling that makes every mode matrix real
        self.D = np.repeat(np.array([1, 1j, 1]), n_x * n_r)
        for k in (1, n_theta // 3):
            A = self.mode_matrix(k)
            if abs(A.imag).max() > 1e-13 * abs(A).max():
                raise ValueError(
                    f"D⁻¹ A_k D is not real (k = {k}); the foundation is not symmetric under θ → −θ"
                )

    def _check_theta_invariance(self, J, row2, col2, offset, j_r):
        n2 = self.n2
        for j in range(1, self.SLAB):
            for o in (-1, 0, 1):
                sel = (j_r == j) & (offset == o)
                other = sps.csr_matrix((J.data[sel], (row2[sel], col2[sel])), shape=(n2, n2))
                diff = abs(other - self.blocks[o]).max() if other.nnz else 0.0
                scale = abs(self.blocks[o]).max() if self.blocks[o].nnz else 1.0
                if diff > 1e-12 * scale:
                    raise ValueError(
                        f"foundation rows depend on θ (slab index {j}, offset {o}: {diff:.3g}); "
                        "the DFT solve needs θ-independent coefficients"
                    )

    def mode_matrix(self, k: int) -> sps.csc_matrix:
        """D⁻¹ A_k D with A_k = Σ_o M_o e^{2πi k o/N_θ} (complex dtype, real values)."""
        n_theta = self.shape[1]
        A = sum(self.blocks[o] * np.exp(2j * np.pi * k * o / n_theta) for o in (-1, 0, 1))
        return sps.csc_matrix(sps.diags(1 / self.D) @ A @ sps.diags(self.D))

    def fold(self):
        """(P, R) of the x → −x symmetric subspace: U = P U_h with U(c, −x, r) = p_c U(c, x, r),
        p = (−1, 1, 1) (u¹ odd), U_h the values at x ≤ 0 without u¹ at x = 0 (zero); R keeps the
        rows at x ≤ 0 without the u¹-equation at x = 0 (odd: met by every symmetric field)."""
        n_x, _, n_r = self.shape
        if n_x % 2 == 0:
            raise ValueError("the symmetric fold needs x = 0 to be a node")
        c, ix, ir = np.unravel_index(np.arange(self.n2), (3, n_x, n_r))
        center = n_x // 2
        keep = (ix < center) | ((ix == center) & (c != 0))
        half = np.flatnonzero(keep)
        pos = np.full(self.n2, -1)
        pos[half] = np.arange(half.size)
        mirror = np.ravel_multi_index((c, n_x - 1 - ix, ir), (3, n_x, n_r))
        sign = np.where(c == 0, -1.0, 1.0)
        src = np.where(ix <= center, np.arange(self.n2), mirror)
        ok = pos[src] >= 0
        P = sps.csr_matrix(
            (np.where(ix <= center, 1.0, sign)[ok], (np.flatnonzero(ok), pos[src][ok])),
            shape=(self.n2, half.size),
        )
        R = sps.csr_matrix((np.ones(half.size), (np.arange(half.size), half)), (half.size, self.n2))
        return P, R, mirror, sign

    def solve_hat(self, f_hat, rows=None) -> np.ndarray:
        """Per mode k = 0 … N_θ/2: A_k⁻¹ f_hat[k] (f_hat of shape (K, n2, m), or (n2, m) for the
        same right-hand side in every mode), restricted to ``rows`` of the (component, x, r)
        ordering. A right-hand side symmetric under x → −x (u¹ odd) is solved on x ≤ 0 only
        (`fold`): grid, stencils and coefficients are mirror-symmetric, so the solution is the
        same."""
        n_theta = self.shape[1]
        K = n_theta // 2 + 1
        rows = np.arange(self.n2) if rows is None else np.asarray(rows)
        f_hat = np.asarray(f_hat)
        f_hat = np.broadcast_to(f_hat, (K, *f_hat.shape)) if f_hat.ndim == 2 else f_hat
        P, R, mirror, sign = self.fold()
        if np.array_equal(f_hat[:, mirror] * sign[:, None], f_hat):
            expand = sps.diags(self.D[rows]) @ P[rows]
        else:
            P = R = sps.identity(self.n2, format="csr")
            expand = sps.diags(self.D[rows]) @ P[rows]
        m = f_hat.shape[2]
        out = np.empty((K, rows.size, m), dtype=complex)
        for k in range(K):
            A = self.mode_matrix(k)
            A = sps.csc_matrix((np.ascontiguousarray(A.data.real), A.indices, A.indptr), A.shape)
            rhs = R @ (f_hat[k] / self.D[:, None])
            x = spla.splu(sps.csc_matrix(R @ A @ P)).solve(
                np.ascontiguousarray(np.hstack([rhs.real, rhs.imag]))
            )
            out[k] = expand @ (x[:, :m] + 1j * x[:, m:])
        return out

    def solve(self, f: np.ndarray) -> np.ndarray:
        """U = A₀⁻¹ f for f stacked like the grid's unknowns (component-major, C-order nodes)."""
        n_x, n_theta, n_r = self.shape
        F = np.asarray(f, dtype=float).reshape(3, n_x, n_theta, n_r)
        F_hat = np.fft.rfft(F, axis=2)  # (3, n_x, K, n_r)
        F_hat = np.moveaxis(F_hat, 2, 0).reshape(n_theta // 2 + 1, self.n2, 1)
        U_hat = self.solve_hat(F_hat)[:, :, 0].reshape(-1, 3, n_x, n_r)
        U = np.fft.irfft(np.moveaxis(U_hat, 0, 2), n=n_theta, axis=2)
        return U.reshape(-1)
