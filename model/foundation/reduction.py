"""Section 3.3: the shell's rows on the contact region ω̄ reduced to the load y it passes to
the foundation.

The foundation unknowns live on the grid of `model.foundation.grid` (x and r optionally graded
toward the edges of ω; θ on either grid of `model.core.theta_grid`). All rows except those of
r = a on ω̄ are the foundation's (Navier–Lamé, u = 0 on ∂Ω₀, zero traction on ∂Ω_f); at the
nodes of ω̄ on r = a the three rows are the shell's (generated from
``derivations.shell.shell_equations``):

- interior of ω, bonded: Tan¹, Tan², Norm (``tangential_1``, ``tangential_2``, ``normal``:
  ∇_α τ^αβ − t^β/h = 0, b_αβ τ^αβ − T³₃/h = 0);
- interior of ω, limiting equilibrium: ν_F Tan^β(ū) − ½(u^β/s) Norm(ū) = 0 and the
  constraint g = 2ν_F u³ + s = 0, s = (u_α u^α)^{1/2} (``constraint``);
- on the edges θ = −π/2 (τ₀), θ = 0 (τ_max), x = ±ℓ (free): the two edge conditions
  (``<edge>_normal``: normal − τ, ``<edge>_shear``) and the third row (Norm, or g in limiting
  equilibrium); at the four corners the two normal conditions of the meeting edges and the
  third row (the two shear conditions coincide there).

The shell's tangential derivatives use the finite differences of ω̄ itself (second-order
one-sided at its edges): the shell ends at ∂ω, its strain is not differenced across it
(`model.foundation.contact_grid.ContactGrid`).

Reduction to ω. Let A₀ be the foundation operator with traction rows on all of r = a; the
coupled matrix differs from A₀ only in the 3n_ω rows of ω̄. Write the load on those rows as y
(the traction the shell exerts): U = A₀⁻¹y solves every foundation row exactly, and the shell
rows R_S(Z y) = 0, Z = A₀⁻¹ restricted to the nodes the shell rows read (the foundation's
Neumann-to-Dirichlet map, `model.foundation.responses`), are 3n_ω equations for y. Z is built
once per scene and reused by every Newton and active-set iteration; the result is the
monolithic solve of the same discrete system (tested; `model.foundation.reference`).
Optionally (``x_symmetric``) only loads symmetric under x → −x are solved for (half the
unknowns); the full solve shows the symmetry and gives the same solution (tested).

Each Newton step solves K δy = −R with the dense reduced Jacobian K: by its float64 LU, or,
from ``mixed_precision_n`` rows on, by a float32 LU of the power-of-2 equilibrated K refined
in float64 to a bounded componentwise backward error (`model.core.refined_lu`, which falls
back to the float64 LU where refinement does not reach the bound).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sps

from model.core import resources
from model.core.operator import DiscreteOperator
from model.core.refined_lu import RefinedLU, double_solve
from model.core.theta_grid import theta_grid
from model.foundation.assembly import foundation_module, module_params, shell_module
from model.foundation.contact_grid import ContactGrid
from model.foundation.grid import numerics_shape
from model.foundation.responses import mode_responses, unit_synthesis
from model.foundation.scene import Numerics, Scene


def load_sources(n_x_omega: int, symmetric: bool) -> tuple:
    """The loads z of y = B z on r = a at one θ, ((c, i, w), ...) each (weight w on component
    c at the i-th of the ``n_x_omega`` x-nodes of ω̄). Without symmetry B = I: a unit load per
    component and node. With the x → −x symmetry (u¹ and the x-traction odd in x, the rest
    even) z is the load at x ≤ 0, mirrored with sign −1 for the x-component, which vanishes
    at x = 0."""
    if not symmetric:
        return tuple(((c, i, 1.0),) for c in range(3) for i in range(n_x_omega))
    if n_x_omega % 2 == 0:
        raise ValueError("the x-symmetric solve needs x = 0 to be a node")
    center = n_x_omega // 2
    sources = []
    for c in range(3):
        sign = -1.0 if c == 0 else 1.0
        sources += [((c, i, 1.0), (c, n_x_omega - 1 - i, sign)) for i in range(center)]
        if c != 0:
            sources.append(((c, center, 1.0),))
    return tuple(sources)


class ReducedProblem:
    """The shell rows R_S(Z y) on ω̄ for one scene and grid (module docstring)."""

    def __init__(self, scene: Scene, numerics: Numerics):
        self.scene, self.numerics = scene, numerics
        self.shape = numerics_shape(scene, numerics)
        resources.require_foundation(self.shape, numerics)  # before anything is allocated
        self.symmetric = bool(numerics.x_symmetric)
        self.theta = theta_grid(self.shape[1], numerics.theta_width)
        self.grid = ContactGrid(scene, self.shape, numerics.foundation_stretch, self.theta)
        g = self.grid
        # the bonded rows (and the multiplier) always derived: the printed bonded rows agree
        # (up to a factor −a on Norm); the limiting rows of either variant
        modules = {
            "bonded": shell_module("bonded"),
            "limiting": shell_module("limiting", numerics.limiting_variant),
        }
        self.ops = {
            case: DiscreteOperator(mod, g, module_params(mod, scene))
            for case, mod in modules.items()
        }
        fmod = foundation_module()
        self.fop = DiscreteOperator(fmod, g, module_params(fmod, scene))
        self.n = g.surface.size
        self.m = 3 * self.n
        self.layout = self._layout(g.edge_sets())
        self._reduce()

    def _layout(self, sets):
        """The fixed row layout: row s·n + p is slot s of ω̄ node p; per node kind, the keys of
        its three slots in each case (the third: ``normal`` bonded, ``constraint`` limiting)."""
        third = {case: op.module.INTERIOR[2] for case, op in self.ops.items()}
        layout = [(sets["inner"], {c: self.ops[c].module.INTERIOR for c in self.ops})]
        for edge in ("T0", "Tmax", "free"):
            layout.append((sets[edge], {c: (f"{edge}_normal", f"{edge}_shear", third[c])
                                        for c in self.ops}))  # fmt: skip
        for edge in ("T0", "Tmax"):
            layout.append((sets[f"corner_{edge}"], {c: (f"{edge}_normal", "free_normal",
                                                        third[c]) for c in self.ops}))  # fmt: skip
        return layout

    def _rows(self, case, U_loc, mask, jacobian=True):
        """(row indices, residual, Jacobian over the local unknowns) of ``case``'s rows at the
        ω̄ nodes where ``mask`` holds."""
        op = self.ops[case]
        jets = op.jets(U_loc)  # shared by every row kind
        idx, R, J = [], [], []
        for pos, keys in self.layout:
            keys = keys[case]
            pos = pos[mask[pos]]
            if pos.size == 0:
                continue
            nodes = self.grid.surface[pos]
            for slot, key in enumerate(keys):
                idx.append(slot * self.n + pos)
                R.append(np.broadcast_to(op.residual(key, U_loc, nodes, jets=jets), pos.shape))
                if jacobian:
                    J.append(op.jacobian(key, U_loc, nodes, jets=jets))
        J = sps.vstack(J, format="csr") if jacobian else None
        return np.concatenate(idx), np.concatenate(R), J

    # -- the foundation's response on ω, and the reduced system -----------------------------
    def _basis(self):
        """Loads y = B z (`load_sources`) and the rows kept. Without symmetry B = I. With the
        x → −x symmetry the rows kept are those of the nodes at x ≤ 0, less the rows odd in x
        at x = 0 (Tan¹ and the edge shear), which the symmetric field meets exactly."""
        g = self.grid
        nxo = g.ix.size
        i_node = np.arange(self.n) // g.jt.size
        sources = load_sources(nxo, self.symmetric)
        if not self.symmetric:
            self.half = np.ones(self.n, dtype=bool)
            return sources, np.arange(self.m)
        center = nxo // 2
        self.half = i_node <= center
        odd_slot = [0, 1, 1, 1, None, None]  # per layout entry: inner, T0, Tmax, free, corners
        rows = []
        for (pos, _), odd in zip(self.layout, odd_slot, strict=True):
            pos = pos[self.half[pos]]
            for slot in range(3):
                p = pos[i_node[pos] < center] if slot == odd else pos
                rows.append(slot * self.n + p)
        return sources, np.sort(np.concatenate(rows))

    def _reduce(self):
        """Z on the local unknowns the shell rows read (``used``) for the load basis, the
        bonded rows' reduced matrix K_b = J_b Z and their loads R_b(0) (bonded rows are
        linear)."""
        g = self.grid
        sources, self.rows_kept = self._basis()
        self.row_pos = np.full(self.m, -1)
        self.row_pos[self.rows_kept] = np.arange(self.rows_kept.size)
        everywhere = np.ones(self.n, dtype=bool)
        zero = np.zeros(3 * g.size)
        idx_b, R_b0, J_b = self._rows("bonded", zero, everywhere)
        probe = np.random.default_rng(0).standard_normal(3 * g.size)  # generic point
        _, _, J_l = self._rows("limiting", probe, everywhere)
        J_f = sps.vstack(  # the traction read for the outputs
            [
                self.fop.jacobian(k, zero, g.surface)
                for k in self.fop.module.BOUNDARIES["outer_free"]
            ]
        ).tocsr()
        self.used = np.unique(np.concatenate([J_b.indices, J_l.indices, J_f.indices]))
        num = self.numerics
        R = mode_responses(self.scene, self.shape, num.foundation_stretch, num.theta_width,
                           sources)  # fmt: skip
        # Z = Z₁/Ē, Z₁ the map at Ē = 1 (shared by the scenes of one foundation and grid)
        self.Z1 = unit_synthesis(g, R, self._used_rows())
        if self.Z1.shape[1] != self.rows_kept.size:
            raise ValueError(f"{self.Z1.shape[1]} loads but {self.rows_kept.size} rows")
        pos = self.row_pos[idx_b]
        keep = pos >= 0
        self.R_b0 = np.empty(self.rows_kept.size)
        self.R_b0[pos[keep]] = R_b0[keep]
        self.K_b = np.empty((self.rows_kept.size, self.Z1.shape[1]))
        self.K_b[pos[keep]] = self.through_Z(J_b[np.flatnonzero(keep)][:, self.used])
        self._K = np.empty(self.K_b.shape, order="F")  # the Newton matrix (Fortran order)
        threshold = self.numerics.mixed_precision_n
        self.mixed_lu = (RefinedLU(self.K_b.shape[0]) if threshold is not None
                         and self.K_b.shape[0] >= threshold else None)  # fmt: skip
        # ‖R_S(0)‖ of the bonded rows: the edge loads, the scale of the residuals reported
        self.load_norm = float(np.linalg.norm(self.R_b0))

    def _used_rows(self):
        """(component, x-node of ω̄, θ-node of ω̄, r-layer of the top four) of every used local
        unknown."""
        c_l, node_l = np.divmod(self.used, self.grid.size)
        return (c_l, *self.grid.local.multi_index(node_l))

    def mirror(self, values: np.ndarray) -> np.ndarray:
        """With the symmetric solve: values at x > 0 copied from their mirror nodes."""
        if not self.symmetric:
            return values
        g = self.grid
        i, q = np.divmod(np.arange(self.n), g.jt.size)
        return values[np.where(self.half, i, g.ix.size - 1 - i) * g.jt.size + q]

    def through_Z(self, J) -> np.ndarray:
        """J Z = (J Z₁)/Ē for a sparse J over the used local unknowns."""
        out = J @ self.Z1
        out /= self.scene.E_bar
        return out

    def local_field(self, y: np.ndarray) -> np.ndarray:
        """U at the local nodes (stacked like the ContactGrid unknowns; zero where no shell
        row reads it) for the load y."""
        out = np.zeros(3 * self.grid.size)
        out[self.used] = self.Z1 @ (y / self.scene.E_bar)
        return out

    def full_rows(self, U_loc, limiting):
        """R_S and its Jacobian over the local unknowns at U_loc, rows in the layout order."""
        parts = [
            self._rows(case, U_loc, mask)
            for case, mask in (("bonded", ~limiting), ("limiting", limiting))
            if mask.any()
        ]
        idx = np.concatenate([p[0] for p in parts])
        order = np.argsort(idx)
        R = np.concatenate([p[1] for p in parts])[order]
        J = sps.vstack([p[2] for p in parts], format="csr")[order]
        return R, J

    def surface_values(self, op, key, U_loc) -> np.ndarray:
        return np.broadcast_to(op.residual(key, U_loc, self.grid.surface), (self.n,))

    # -- iterations -----------------------------------------------------------------------
    def residual(self, y, limiting, jacobian=True):
        """R_S(Z y) on the rows kept and (if asked) its reduced Jacobian: bonded rows from
        K_b, limiting rows evaluated. The Jacobian is written into one buffer, reused by every
        step (the previous step's matrix is no longer needed: `newton_step` may factor it in
        place)."""
        R = self.R_b0 + self.K_b @ y
        K = None
        if jacobian:
            K = self._K
            np.copyto(K, self.K_b)
        mask = limiting & self.half
        if mask.any():
            idx, R_l, J_l = self._rows("limiting", self.local_field(y), mask, jacobian)
            pos = self.row_pos[idx]
            keep = pos >= 0
            R[pos[keep]] = R_l[keep]
            if jacobian:
                K[pos[keep]] = self.through_Z(J_l[np.flatnonzero(keep)][:, self.used])
        return R, K

    def newton_step(self, y, limiting):
        """One Newton step on R_S(Z y) = 0 with the rows of the limiting map: returns the new
        y and the relative step ‖δy‖/‖y‖. K δy = −R by the float64 LU, or by the refined
        float32 LU (``mixed_lu``, module docstring)."""
        R, K = self.residual(y, limiting)
        dy = (self.mixed_lu.solve if self.mixed_lu else double_solve)(K, -R)
        y = y + dy
        return y, float(np.linalg.norm(dy) / max(np.linalg.norm(y), 1e-300))

    def state(self, y, limiting):
        """(U_loc, u on ω̄, indicator g, multiplier λ) at the load y."""
        U_loc = self.local_field(y)
        u = np.stack([U_loc[k * self.grid.size + self.grid.surface] for k in range(3)])
        bonded = self.ops["bonded"]
        g = self.surface_values(bonded, "extra_friction_indicator", U_loc)
        norm = self.surface_values(bonded, "normal", U_loc)
        lam = np.where(limiting, self.scene.h * norm / (2 * self.scene.nu_F), 0.0)
        return U_loc, u, g, lam
