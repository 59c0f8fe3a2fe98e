"""Section 3.3: the foundation operator A₀ decoupled by modes in θ.

Foundation: linear elasticity ∇̄_i T^i_j(u) = 0 (Section 3.2) in (x¹, x², x³) = (x, θ, r),
x ∈ [−L, L], θ ∈ [−π, π) periodic, r ∈ [a₀, a]; u = 0 on r = a₀ and on x = ±L
(∂Ω₀, zero-Dirichlet); on r = a the rows are the traction n̄_i T^i_j(u) (the paper's three
"zero-Robin" rows), set to zero off the contact region (∂Ω_f) and to a load on it
(`model.foundation.assembly`).

The coefficients depend on r only, so A₀ assembled on a periodic slab of 5 θ-nodes of spacing
h gives every row: A₀ = Σ_o M_o ⊗ S_o over the θ-offsets o ∈ {−1, 0, 1} of the stencil
(S_o the θ-shift), with (x, r) blocks M_o. Read as u_{j±1} = u_j ± h∂_θu + (h²/2)∂²_θu, it is
A₀ = (M₀ + M₁ + M₋₁) ⊗ I + (h²/2)(M₁ + M₋₁) ⊗ D₂ + h(M₁ − M₋₁) ⊗ D₁ for any θ-grid with
derivatives D₁, D₂ (`model.core.theta_grid`; on the uniform grid of spacing h this is the same
matrix). In a mode of the θ-grid (D₁ → iσ, D₂ → −τ) it is the (x, r) matrix
M₀ + c(M₁ + M₋₁) + is(M₁ − M₋₁), (c, s) = (1 − h²τ/2, hσ) (`ThetaModes.stencil`).

θ → −θ maps u² to −u², so every coupling of u² with u¹, u³ is odd in θ-differences: with
D = diag(1, i, 1) over the components, every mode matrix is D(B₀ + c B_c + s B_s)D⁻¹ with real
B₀ = D⁻¹M₀D, B_c = D⁻¹(M₁ + M₋₁)D, B_s = D⁻¹ i(M₁ − M₋₁)D (checked; `real_blocks`), so a mode
costs one real LU (`model.foundation.mode_responses`). The grid, stencils and coefficients
are mirror-symmetric in x, so a load symmetric under x → −x (u¹ odd) is solved on x ≤ 0 only
(`fold`).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from model.foundation.assembly import foundation_system, linear_matrix
from model.foundation.grid import foundation_grid
from model.foundation.scene import Scene


class ModeSolver:
    """The (x, r) blocks of A₀ for one scene and grid shape (N_x, N_θ, N_r), the real mode
    blocks and the x-fold (module docstring); ``stretch`` grades x and r
    (`model.foundation.grid.foundation_grid`)."""

    SLAB = 5

    def __init__(self, scene: Scene, shape: tuple[int, int, int], stretch=(1.0, 1.0)):
        self.scene = scene
        self.shape = tuple(shape)
        n_x, n_theta, n_r = shape
        slab = foundation_grid(scene, shape, theta_span=self.SLAB, stretch=stretch)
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
        self._real_blocks = None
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
        """D⁻¹ A_k D with A_k = Σ_o M_o e^{2πi k o/N_θ}, Fourier mode k of the uniform grid
        (complex dtype, real values)."""
        n_theta = self.shape[1]
        A = sum(self.blocks[o] * np.exp(2j * np.pi * k * o / n_theta) for o in (-1, 0, 1))
        return sps.csc_matrix(sps.diags(1 / self.D) @ A @ sps.diags(self.D))

    def real_blocks(self) -> tuple[sps.csr_matrix, sps.csr_matrix, sps.csr_matrix]:
        """(B₀, B_c, B_s), real, with D⁻¹A_kD = B₀ + cos φ_k B_c + sin φ_k B_s, φ_k = 2πk/N_θ:
        B₀ = D⁻¹M₀D, B_c = D⁻¹(M₁ + M₋₁)D, B_s = D⁻¹ i(M₁ − M₋₁)D. Each is real (θ → −θ
        symmetry; checked), so every mode matrix is one real combination on a fixed pattern."""
        if self._real_blocks is None:
            d, d_inv = sps.diags(self.D), sps.diags(1 / self.D)
            M = self.blocks
            out = []
            for name, B in (("B0", M[0]), ("Bc", M[1] + M[-1]), ("Bs", 1j * (M[1] - M[-1]))):
                C = sps.csr_matrix(d_inv @ B @ d)
                if C.nnz and abs(C.data.imag).max() > 1e-13 * abs(C.data).max():
                    raise ValueError(f"{name} is not real: the foundation is not symmetric "
                                     "under θ → −θ")  # fmt: skip
                out.append(sps.csr_matrix(C.real))
            self._real_blocks = tuple(out)
        return self._real_blocks

    def symmetric(self, rhs: np.ndarray) -> bool:
        """Whether every column of ``rhs`` (real, (n2, m)) is symmetric under x → −x (u¹
        odd), so that its response is (`fold`)."""
        if self.shape[0] % 2 == 0:
            return False
        _, _, mirror, sign = self.fold()
        return bool(np.array_equal(rhs[mirror] * sign[:, None], rhs))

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
