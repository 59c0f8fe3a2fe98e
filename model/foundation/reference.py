"""Section 3.3 reference solvers, for the tests: the monolithic 3-D systems that the mode-by-mode
and reduced solves must reproduce to round-off. Dense in θ; small grids only."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from model.core.errors import ConvergenceError
from model.foundation.contact import ContactSolver
from model.foundation.modes import ModeSolver
from model.foundation.scene import Numerics, Scene


def theta_matrix(ms: ModeSolver, theta) -> sps.csr_matrix:
    """A₀ on the θ-grid ``theta``: (M₀ + M₁ + M₋₁) ⊗ I + (h²/2)(M₁ + M₋₁) ⊗ D₂ +
    h(M₁ − M₋₁) ⊗ D₁ (`model.foundation.modes`), in the grid's ordering (component, then the
    nodes (x, θ, r) in C order)."""
    n_x, n_theta, n_r = ms.shape
    if theta.size != n_theta:
        raise ValueError(f"{theta.size} θ-nodes for a solver of N_θ = {n_theta}")
    h = 2 * np.pi / n_theta
    M = ms.blocks
    A = (sps.kron(M[0] + M[1] + M[-1], sps.identity(n_theta))
         + sps.kron((h**2 / 2) * (M[1] + M[-1]), sps.csr_matrix(theta.second_derivative()))
         + sps.kron(h * (M[1] - M[-1]), sps.csr_matrix(theta.derivative())))  # fmt: skip
    c, i, j, k = np.unravel_index(np.arange(3 * n_x * n_theta * n_r), (3, n_x, n_theta, n_r))
    perm = ((c * n_x + i) * n_r + k) * n_theta + j  # grid index -> Kronecker index
    return sps.csr_matrix(A.tocsr()[perm][:, perm].real)


def layered_lu(A: sps.spmatrix, shape: tuple[int, int, int]):
    """The sparse direct solve F ↦ A⁻¹F of a 3-D system on the grid ``shape`` = (N_x, N_θ,
    N_r), in the grid's ordering: SuperLU's LU with the unknowns taken r-layer by r-layer, in
    that order (a band a few layers wide). Against SuperLU's COLAMD ordering of the same
    matrices (measured): 2.6-3.3x faster, with less fill, on the θ-grid systems of
    tests/test_foundation_solver.py (N = 12960, 13500); 1.2-1.3x on the Newton steps of
    `monolithic_solve` in tests/test_contact.py."""
    layers = np.moveaxis(np.arange(A.shape[0]).reshape(3, *shape), 3, 0).ravel()
    lu = spla.splu(sps.csc_matrix(A)[layers][:, layers].tocsc(), permc_spec="NATURAL")

    def solve(F):
        U = np.empty_like(F)
        U[layers] = lu.solve(F[layers])
        return U

    return solve


def untruncated_mode_solve(ms: ModeSolver, cos_k, sin_k, rhs, rows=None) -> np.ndarray:
    """U_k = D (B₀ + c_k B_c + s_k B_s)⁻¹ D⁻¹ rhs at ``rows``, on every r-layer and the full
    x-range, by a plain sparse LU per mode: what `TruncatedModeSolver.solve` must equal."""
    rows = np.arange(ms.n2) if rows is None else np.asarray(rows)
    B0, Bc, Bs = ms.real_blocks()
    g = np.asarray(rhs, dtype=float) / ms.D[:, None]
    out = []
    for c, s in zip(cos_k, sin_k, strict=True):
        lu = spla.splu(sps.csc_matrix(B0 + c * Bc + s * Bs))
        x = lu.solve(np.ascontiguousarray(g.real)) + 1j * lu.solve(np.ascontiguousarray(g.imag))
        out.append((ms.D[:, None] * x)[rows])
    return np.stack(out)


def monolithic_solve(scene: Scene, numerics: Numerics, limiting: np.ndarray) -> np.ndarray:
    """Newton on the full 3-D sparse system for a fixed limiting map, each step a sparse
    direct solve: A₀ (`theta_matrix`) off ω̄, the shell rows at the nodes of ω̄ on r = a.
    Starts from the bonded solution. Returns U on the full grid."""
    fast = ContactSolver(scene, numerics)
    g = fast.grid
    A0 = theta_matrix(ModeSolver(scene, fast.shape, numerics.foundation_stretch), fast.theta)
    cols = g.full_unknowns()
    surface_full = cols[: g.size][g.surface]  # full node index of the ω̄ nodes (component 0)
    shell_rows = np.concatenate([k * g.full.size + surface_full for k in range(3)])
    P = sps.csr_matrix(
        (np.ones(cols.size), (np.arange(cols.size), cols)), shape=(cols.size, A0.shape[0])
    )
    U = np.zeros(A0.shape[0])
    for case_map in (np.zeros_like(limiting), limiting):  # bonded start, then the given map
        for _ in range(numerics.newton_max_iterations):
            R, J = fast.full_rows(U[cols], case_map)
            A = A0.tolil()
            A[shell_rows] = J @ P
            rhs = -(A0 @ U)
            rhs[shell_rows] = -R
            dU = layered_lu(A, fast.shape)(rhs)
            U = U + dU
            if np.linalg.norm(dU) <= numerics.newton_rtol * np.linalg.norm(U):
                break
        else:
            raise ConvergenceError(f"monolithic Newton did not converge in "
                                   f"{numerics.newton_max_iterations} steps")  # fmt: skip
    return U
