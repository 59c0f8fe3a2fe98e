"""Section 3.3: the foundation's Neumann-to-Dirichlet map on the contact region ω̄, Z, from its
θ-modes.

A load σ on the rows of r = a at θ-node q has the mode amplitudes V⁻¹[m, q] of the θ-grid
(`model.core.theta_grid.ThetaModes`); the foundation answers each mode m with R_m, the
response to the load in that mode alone (`mode_responses`, solved by
`model.foundation.mode_responses`), so its response at θ-node j is

    Z[(ρ, j), (σ, q)] = Σ_m w_m Re(V[j, m] V⁻¹[m, q] R_m[ρ, σ])

(`synthesise`): one real matrix product over the θ-nodes j, q of ω. This holds for both
θ-grids: on the uniform one V is the Fourier basis (the inverse real DFT), on the clustered
one the eigenvectors of its spectral D₁. A₀ is linear in Ē at fixed ν̄ off its Dirichlet rows,
so the responses are computed for Ē = 1 and scaled. Loads symmetric under x → −x (u¹ odd;
`model.foundation.modes.ModeSolver.fold`) have symmetric responses: then R is kept and Z
synthesised at the x-nodes x ≤ 0 only, and the rows at x > 0 are their mirror images.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace

import numpy as np

from model.core.theta_grid import theta_grid
from model.foundation.contact_grid import SHELL_LAYERS, ContactGrid
from model.foundation.mode_responses import TruncatedModeSolver
from model.foundation.modes import ModeSolver
from model.foundation.scene import Scene


@dataclass(frozen=True)
class Responses:
    """The responses for Ē = 1 (`mode_responses`) in every θ-mode m (complex), at the x-nodes
    x ≤ 0 only if ``half`` (symmetric loads: the rest are mirror images, u¹ odd):

    - ``contact``: R[m, c', i_l, k_l, σ] at component c', the i_l-th x-node of ω̄, r-layer k_l
      of the top `SHELL_LAYERS`, to the load σ (`contact_loads`);
    - ``surface``: S[m, c', i, σ] on r = a at the i-th x-node of the foundation.
    """

    contact: np.ndarray
    surface: np.ndarray
    half: bool


def contact_loads(ms: ModeSolver, grid: ContactGrid, sources) -> np.ndarray:
    """The loads σ = ((c, i, w), ...) (weight w on component c at the i-th x-node of ω̄) on
    r = a, (n2, len(sources)) in the (component, x, r) ordering of ``ms``."""
    n_x, _, n_r = ms.shape
    rhs = np.zeros((3, n_x, n_r, len(sources)))
    for sigma, parts in enumerate(sources):
        for c, i, w in parts:
            rhs[c, grid.ix[i], n_r - 1, sigma] += w
    return rhs.reshape(ms.n2, len(sources))


def layer_rows(ms: ModeSolver, ix, layers) -> np.ndarray:
    """The (component, x, r) rows of ``ms`` at the x-nodes ``ix`` and r-layers ``layers``."""
    n_x, _, n_r = ms.shape
    c, i, k = np.meshgrid(np.arange(3), ix, layers, indexing="ij")
    return ((c * n_x + i) * n_r + k).ravel()


FOUNDATION_FIELDS = ("nu_bar", "a0", "a", "L", "ell")  # all that A₀ at Ē = 1 and the grid read


@dataclass(frozen=True)
class _Foundation:
    """A scene as the foundation sees it at Ē = 1: equal, and hashed, by its
    `FOUNDATION_FIELDS` alone (the shell's parameters enter neither A₀ nor the grid; tested)."""

    key: tuple
    unit: Scene = field(compare=False)


def mode_responses(scene: Scene, shape: tuple, stretch: tuple, theta_width, sources: tuple):
    """The `Responses` for Ē = 1 on ``theta_grid(N_θ, theta_width)`` to the loads σ
    (`contact_loads`). Cached per process by the foundation's own parameters: the scenes of
    a scan in Ē or in a shell parameter (ν_F, τ_max, h, ...) share them, and so do a solve
    and the synthesis on all of r = a after it."""
    foundation = _Foundation(tuple(getattr(scene, f) for f in FOUNDATION_FIELDS),
                             replace(scene, E_bar=1.0))  # fmt: skip
    return _unit_responses(foundation, shape, stretch, theta_width, sources)


@functools.lru_cache(maxsize=16)
def _unit_responses(foundation: _Foundation, shape, stretch, theta_width, sources) -> Responses:
    unit = foundation.unit
    ms = ModeSolver(unit, shape, stretch)
    theta = theta_grid(shape[1], theta_width)
    grid = ContactGrid(unit, shape, stretch, theta)
    n_x, _, n_r = shape
    rhs = contact_loads(ms, grid, sources)
    half = ms.symmetric(rhs)
    ix = grid.ix[: grid.ix.size // 2 + 1] if half else grid.ix
    x_all = np.arange(n_x // 2 + 1 if half else n_x)
    contact = layer_rows(ms, ix, np.arange(n_r - SHELL_LAYERS, n_r))
    surface = layer_rows(ms, x_all, [n_r - 1])
    c, s = theta.modes().stencil(2 * math.pi / shape[1])
    R = TruncatedModeSolver(ms).solve(c, s, rhs, np.concatenate([contact, surface]))
    n_m, n_s = R.shape[0], len(sources)
    return Responses(
        contact=R[:, : contact.size].reshape(n_m, 3, ix.size, SHELL_LAYERS, n_s),
        surface=R[:, contact.size :].reshape(n_m, 3, x_all.size, n_s), half=half,
    )  # fmt: skip


def mirrored(i, c, n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """(index, sign) of the values of component ``c`` at x-node ``i`` of ``n`` in responses
    kept at x ≤ 0 only (``half``): the mirror node for x > 0, sign −1 for u¹ there."""
    i, c = np.asarray(i), np.asarray(c)
    if not half:
        return i, np.ones(i.shape)
    right = i > n // 2
    return np.where(right, n - 1 - i, i), np.where(right & (c == 0), -1.0, 1.0)


def synthesise(grid: ContactGrid, R: Responses, used: tuple) -> np.ndarray:
    """Z[u, (σ, q)] = Σ_m w_m Re(V[j_u, m] V⁻¹[m, q] R_m[ρ_u, σ]) (module docstring) at the
    local unknowns ``used`` = (component, x-node of ω̄, θ-node of ω̄, r-layer) arrays, for the
    loads σ at every θ-node q of ω̄. The product is formed one θ-node j at a time, as
    Y_j[(ρ, σ), q] in one reused buffer: its row block ρ is the row (σ, q) of Z at every
    unknown (ρ, j), copied whole (no temporary of all of Y, no strided gather)."""
    modes = grid.theta.modes()
    jt, nto = grid.jt, grid.jt.size
    n_m, shape_rs = R.contact.shape[0], R.contact.shape[1:]  # (3, x-nodes, layers, sources)
    W = (modes.V[jt] * modes.weights)[:, None, :] * modes.V_inv[:, jt].T[None, :, :]
    W = W.reshape(nto * nto, n_m)  # (j, q) × m
    C = R.contact.reshape(n_m, -1)
    A = np.vstack([C.real, C.imag]).T  # (ρ, σ) × (Re m, Im m)
    B = np.hstack([W.real, -W.imag]).T  # (Re m, Im m) × (j, q)
    c_l, i_l, j_l, k_l = used
    i_l, sign = mirrored(i_l, c_l, grid.ix.size, R.half)
    rho = np.ravel_multi_index((c_l, i_l, k_l), shape_rs[:3])
    Z = np.empty((c_l.size, shape_rs[-1] * nto))
    Y_j = np.empty((A.shape[0], nto))
    rows_by_j = np.argsort(j_l, kind="stable")
    bounds = np.searchsorted(j_l[rows_by_j], np.arange(nto + 1))
    for j in range(nto):
        rows = rows_by_j[bounds[j] : bounds[j + 1]]
        if rows.size:
            np.matmul(A, B[:, j * nto : (j + 1) * nto], out=Y_j)
            Z[rows] = Y_j.reshape(-1, Z.shape[1])[rho[rows]]
    if R.half:  # u¹ of the mirror nodes: sign −1
        Z[np.flatnonzero(sign < 0)] *= -1.0
    return Z


_last = []  # [(responses, used, Z)]: the last unit synthesis (`unit_synthesis`)


def unit_synthesis(grid: ContactGrid, R: Responses, used: tuple) -> np.ndarray:
    """`synthesise` of the responses at Ē = 1 (read-only), kept for the next call with the
    same responses and unknowns: the scenes of a scan in Ē or in a shell parameter on one
    grid share it (Z/Ē is their Z)."""
    if _last and _last[0][0] is R and all(np.array_equal(a, b) for a, b in
                                           zip(_last[0][1], used, strict=True)):  # fmt: skip
        return _last[0][2]
    _last.clear()  # the old Z freed before the new one is made
    Z = synthesise(grid, R, used)
    Z.flags.writeable = False
    _last.append((R, tuple(np.array(a) for a in used), Z))
    return Z
