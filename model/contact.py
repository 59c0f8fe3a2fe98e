"""The shell-membrane on the elastic foundation with the displacement-based static friction
condition of Hypothesis 1 (Section 3), solved on the contact region ω only.

Discrete problem. The foundation unknowns U live on the grid of `model.foundation`. All rows
except those of r = a on ω̄ = [−ℓ, ℓ] × [−π/2, 0] are the foundation's (Navier–Lamé, u = 0 on
∂Ω₀, zero traction on ∂Ω_f); on ω̄ the three rows per node are the shell's (generated from
``derivations.shell.shell_equations``):

- interior of ω, bonded: Tan¹, Tan², Norm (∇_α τ^αβ − t^β/h = 0, b_αβ τ^αβ − T³₃/h = 0);
- interior of ω, limiting equilibrium: ν_F Tan^β(ū) − ½(u^β/s) Norm(ū) = 0 and the
  constraint g = 2ν_F u³ + s = 0, s = (u_α u^α)^{1/2};
- on the edges θ = −π/2 (τ₀), θ = 0 (τ_max), x = ±ℓ (free): the two edge conditions
  (normal − τ, shear) and the third row (Norm, or g in limiting equilibrium); at the four
  corners the two normal conditions of the meeting edges and the third row (the two shear
  conditions coincide there).

The shell's tangential derivatives at ω̄ nodes use the finite differences of ω itself
(second-order one-sided at its edges): the shell ends at ∂ω, its strain is not differenced
across it (`ContactGrid`).

Reduction to ω. Let A₀ be the foundation operator with traction rows on all of r = a
(`model.foundation`); the coupled matrix differs from A₀ only in the 3n_ω rows of ω̄. Write
the load on those rows as y (the traction the shell exerts): U = A₀⁻¹E y solves every
foundation row exactly, and the shell rows R_S(Z y) = 0, Z = (A₀⁻¹E) restricted to the nodes
the shell rows read, are 3n_ω equations for y (a Neumann-to-Dirichlet map of the foundation).
Z is built once per scene from 3 n_x,ω solves by the θ-DFT (θ-translation gives the other
columns), and reused by every Newton and active-set iteration; the result is the monolithic
solve of the same discrete system (tested).

Friction: a primal–dual active-set iteration. At a node of the active set 𝒜 the limiting rows
hold; elsewhere the bonded rows. With the multiplier λ = h Norm(u)/(2ν_F) of the constraint
(the Euler–Lagrange equations of the energy with the constraint g ≤ 0: Tan^β = λ u^β/(h s),
Norm = 2ν_F λ/h), a node leaves 𝒜 when λ < 0 and joins it when g > 0. Stopping rule: 𝒜 is
unchanged by an update after Newton has converged on it (‖δy‖ ≤ rtol ‖y‖ and the residual at
round-off), so that at exit g ≤ tol off 𝒜, g = 0 to Newton tolerance on 𝒜 and λ ≥ −tol on 𝒜:
the discrete KKT conditions. A scene whose bonded solution has g ≤ tol everywhere stops after
that one linear solve.
"""

from __future__ import annotations

import functools
import importlib
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps

from model.fd import Grid
from model.foundation import Scene, foundation_grid, foundation_module, mode_solver, module_params
from model.operator import DiscreteOperator


class ConvergenceError(RuntimeError):
    """An iteration that did not converge; the message says what it reached."""


def shell_module(case: str):
    """The generated shell residuals, ``case`` in {"bonded", "limiting"} (derived variant)."""
    return importlib.import_module(f"model.generated.shell_{case}_derived")


class ContactGrid:
    """The foundation nodes the shell rows read: x and θ over ω̄ and one node beyond, r over the
    top four layers (the one-sided ∂_r stencil), with the same spacing as the foundation grid.

    ``derivative(m)`` is the local grid's D_m, except that at the nodes of ω̄ on r = a the
    tangential part of m is differenced on ω itself (`model.fd.Grid` over ω̄, one-sided at ∂ω):
    D_m = T_t D_n with t the (x, θ) and n the r part of m. Duck-types `model.fd.Grid` for
    `model.operator.DiscreteOperator`.
    """

    ndim = 3

    def __init__(self, scene: Scene, shape: tuple[int, int, int]):
        full = foundation_grid(scene, shape)
        x, th, r = full.axes
        hx, hth, _ = full.h
        ix = np.flatnonzero(np.abs(x) <= scene.ell + 1e-9 * hx)
        jt = np.flatnonzero((th >= -math.pi / 2 - 1e-9 * hth) & (th <= 1e-9 * hth))
        if not (np.isclose(x[ix[0]], -scene.ell) and np.isclose(x[ix[-1]], scene.ell)):
            raise ValueError(f"x = ±ell = ±{scene.ell} are not nodes of the grid {shape}")
        if not (np.isclose(th[jt[0]], -math.pi / 2) and np.isclose(th[jt[-1]], 0.0)):
            raise ValueError(f"θ = −π/2 and θ = 0 are not nodes of the grid {shape}")
        if shape[2] < 4:
            raise ValueError(f"{shape[2]} nodes in r; the one-sided stencils need 4")
        self.full, self.ix, self.jt = full, ix, jt
        self.local = Grid(
            (x[ix[0] - 1], th[jt[0] - 1], r[-4]),
            (x[ix[-1] + 1], th[jt[-1] + 1], r[-1]),
            (ix.size + 2, jt.size + 2, 4),
        )
        self.omega = Grid((-scene.ell, -math.pi / 2), (scene.ell, 0.0), (ix.size, jt.size))
        ii, jj = np.meshgrid(np.arange(ix.size) + 1, np.arange(jt.size) + 1, indexing="ij")
        self.surface = np.ravel_multi_index(
            (ii.ravel(), jj.ravel(), np.full(ii.size, 3)), self.local.shape
        )
        self.shape = self.local.shape
        self.size = self.local.size
        self.coords = self.local.coords
        self.multi_index = self.local.multi_index
        self._cache = {}

    def derivative(self, index) -> sps.csr_matrix:
        index = tuple(sorted(index))
        if index not in self._cache:
            t = tuple(i for i in index if i < 2)
            n = index.count(2)
            D = self.local.derivative(index)
            if t:
                keep = np.ones(self.size)
                keep[self.surface] = 0.0
                embed = sps.csr_matrix(
                    (np.ones(self.surface.size), (self.surface, np.arange(self.surface.size))),
                    shape=(self.size, self.surface.size),
                )
                T = sps.diags(keep) @ self.local.derivative(t)
                T = T + embed @ self.omega.derivative(t) @ embed.T
                D = sps.csr_matrix(T @ self.local.derivative((2,) * n)) if n else T.tocsr()
            self._cache[index] = D
        return self._cache[index]

    def edge_sets(self) -> dict[str, np.ndarray]:
        """Positions (into ``surface``) of the ω̄ nodes by kind: ``inner``, ``T0`` (θ = −π/2),
        ``Tmax`` (θ = 0), ``free`` (x = ±ℓ), each edge without the corners, and the corners
        ``corner_T0``, ``corner_Tmax``."""
        nx, nt = self.ix.size, self.jt.size
        i, j = np.divmod(np.arange(nx * nt), nt)
        x_edge = (i == 0) | (i == nx - 1)
        return {
            "inner": np.flatnonzero(~x_edge & (j > 0) & (j < nt - 1)),
            "T0": np.flatnonzero(~x_edge & (j == 0)),
            "Tmax": np.flatnonzero(~x_edge & (j == nt - 1)),
            "free": np.flatnonzero(x_edge & (j > 0) & (j < nt - 1)),
            "corner_T0": np.flatnonzero(x_edge & (j == 0)),
            "corner_Tmax": np.flatnonzero(x_edge & (j == nt - 1)),
        }

    def weights(self, scene: Scene, band: float = 0.0) -> np.ndarray:
        """Trapezoidal weights of ∫_ω f dω = ∫∫ f a dθ dx at the ω̄ nodes; with ``band`` > 0
        the integral over ω less a band of that fraction of each side's extent along ∂ω
        (its edges must be nodes)."""
        x, th = self.omega.axes
        w = []
        for axis, lo, hi in ((x, -scene.ell, scene.ell), (th, -math.pi / 2, 0.0)):
            d = band * (hi - lo)
            inside = (axis >= lo + d - 1e-9) & (axis <= hi - d + 1e-9)
            k = np.flatnonzero(inside)
            if band > 0 and not (
                np.isclose(axis[k[0]], lo + d) and np.isclose(axis[k[-1]], hi - d)
            ):
                raise ValueError(f"band {band}: its edges are not grid nodes")
            wk = np.zeros(axis.size)
            step = axis[1] - axis[0]
            wk[k] = step
            wk[k[0]] = wk[k[-1]] = step / 2
            w.append(wk)
        return scene.a * np.outer(w[0], w[1]).ravel()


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
    newton_iterations: int
    active_set_iterations: int
    residual: float  # ‖R_S‖ at exit relative to ‖R_S(0)‖ (the edge loads)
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


class ContactSolver:
    """The reduced problem on ω for one scene and grid (see module docstring)."""

    def __init__(self, scene: Scene, shape: tuple[int, int, int], solver_cfg: dict):
        self.scene, self.shape = scene, tuple(shape)
        self.cfg = solver_cfg
        self.grid = ContactGrid(scene, self.shape)
        g = self.grid
        self.ops = {
            case: DiscreteOperator(shell_module(case), g, module_params(shell_module(case), scene))
            for case in ("bonded", "limiting")
        }
        fmod = foundation_module()
        self.fop = DiscreteOperator(fmod, g, module_params(fmod, scene))
        self.n = g.surface.size
        self.m = 3 * self.n
        self._responses()
        self.sets = g.edge_sets()
        # ‖R_S(0)‖ of the bonded rows: the edge loads, the scale of the residuals reported
        self.load_norm = float(
            np.linalg.norm(self.rows(np.zeros(3 * g.size), np.zeros(self.n, bool), False)[0])
        )

    # -- the foundation's response on ω -------------------------------------------------
    def _responses(self):
        """resp[j, c', i_l, k_l, (c, i)]: U at local (c', x i_l, θ offset j, layer k_l) for a
        unit load on row c of the r = a node (x index ix[i], θ index 0)."""
        ms = mode_solver(self.scene, self.shape)
        n_x, n_theta, n_r = self.shape
        g = self.grid
        nxo = g.ix.size
        rhs = np.zeros((3, n_x, n_r, 3, nxo))
        for c in range(3):
            rhs[c, g.ix, n_r - 1, c, np.arange(nxo)] = 1.0
        rhs = rhs.reshape(ms.n2, 3 * nxo)
        K = n_theta // 2 + 1
        U_hat = ms.solve_hat(np.broadcast_to(rhs, (K, *rhs.shape)).astype(complex))
        U_hat = U_hat.reshape(K, 3, n_x, n_r, 3 * nxo)
        xs = np.arange(g.ix[0] - 1, g.ix[-1] + 2)
        U_hat = U_hat[:, :, xs][:, :, :, n_r - 4 :]
        self.resp = np.fft.irfft(U_hat, n=n_theta, axis=0)
        self.theta_local = g.jt[0] - 1 + np.arange(g.jt.size + 2)

    def _Zq(self, q: int) -> np.ndarray:
        """Columns of Z for the loads at ω θ-node q: (3·local size, 3 n_x,ω), columns (c, i)."""
        shift = (self.theta_local - self.grid.jt[q]) % self.shape[1]
        Zq = self.resp[shift]  # (nθ_l, 3, nx_l, 4, S)
        return np.ascontiguousarray(Zq.transpose(1, 2, 0, 3, 4)).reshape(-1, Zq.shape[-1])

    def _columns(self, q: int) -> np.ndarray:
        """Positions in y of the columns of `_Zq` (y ordered (c, ω node (i, q)))."""
        nxo, nto = self.grid.ix.size, self.grid.jt.size
        c, i = np.divmod(np.arange(3 * nxo), nxo)
        return c * self.n + i * nto + q

    def local_field(self, y: np.ndarray) -> np.ndarray:
        """U at the local nodes (stacked like the ContactGrid unknowns) for the load y."""
        out = np.zeros(3 * self.grid.size)
        for q in range(self.grid.jt.size):
            out += self._Zq(q) @ y[self._columns(q)]
        return out

    def reduced_matrix(self, J: sps.csr_matrix) -> np.ndarray:
        """J Z (dense m × m) for shell-row Jacobian J over the local unknowns."""
        out = np.empty((J.shape[0], self.m))
        for q in range(self.grid.jt.size):
            out[:, self._columns(q)] = J @ self._Zq(q)
        return out

    # -- the shell rows -------------------------------------------------------------------
    def _blocks(self, limiting: np.ndarray):
        """(positions on ω̄, case, key) for the 3 rows of every ω̄ node, given the limiting
        map."""
        s = self.sets
        blocks = []
        for case, mask in (("bonded", ~limiting), ("limiting", limiting)):
            inner = s["inner"][mask[s["inner"]]]
            blocks += [(inner, case, f"interior_{k}") for k in range(3)]
            for edge in ("T0", "Tmax", "free"):
                nodes = s[edge][mask[s[edge]]]
                blocks += [(nodes, case, f"{edge}_{k}") for k in range(2)]
                blocks.append((nodes, case, "interior_2"))
            for edge in ("T0", "Tmax"):
                nodes = s[f"corner_{edge}"][mask[s[f"corner_{edge}"]]]
                blocks += [(nodes, case, f"{edge}_0"), (nodes, case, "free_0")]
                blocks.append((nodes, case, "interior_2"))
        return blocks

    def rows(self, U_loc, limiting, jacobian=True):
        """Shell residual R_S (m) and, if asked, its Jacobian over the local unknowns."""
        R, J = [], []
        for pos, case, key in self._blocks(limiting):
            nodes = self.grid.surface[pos]
            R.append(self.ops[case].residual(key, U_loc, nodes))
            if jacobian:
                J.append(self.ops[case].jacobian(key, U_loc, nodes))
        R = np.concatenate(R)
        return R, (sps.vstack(J, format="csr") if jacobian else None)

    def surface_values(self, op, key, U_loc) -> np.ndarray:
        return np.broadcast_to(op.residual(key, U_loc, self.grid.surface), (self.n,))

    # -- iterations -----------------------------------------------------------------------
    def newton(self, y, limiting, history):
        """Newton's method on R_S(Z y) = 0 for a fixed limiting map; returns y, iterations,
        final residual. Converged when ‖δy‖ ≤ rtol ‖y‖ (the paper's |1 − ‖u_{m+1}‖/‖u_m‖| rule,
        applied to the step)."""
        rtol, max_it = self.cfg["newton_rtol"], self.cfg["newton_max_iterations"]
        linear = not limiting.any()
        for it in range(1, max_it + 1):
            U_loc = self.local_field(y)
            R, J = self.rows(U_loc, limiting)
            K = self.reduced_matrix(J)
            dy = sla.lu_solve(sla.lu_factor(K, check_finite=False), -R, check_finite=False)
            y = y + dy
            step = float(np.linalg.norm(dy) / max(np.linalg.norm(y), 1e-300))
            history.append({"kind": "newton", "step": step, "limiting": int(limiting.sum())})
            if linear or step <= rtol:
                R_new, _ = self.rows(self.local_field(y), limiting, jacobian=False)
                return y, it, float(np.linalg.norm(R_new) / self.load_norm)
        raise ConvergenceError(
            f"Newton did not converge in {max_it} iterations on a limiting map of "
            f"{int(limiting.sum())} nodes: last relative step {step:.3g} > {rtol}"
        )

    def solve(self) -> Solution:
        """Bonded solve, then the primal–dual active-set iteration if the friction condition
        fails anywhere (see module docstring)."""
        tol = self.cfg["friction_rtol"]
        max_outer = self.cfg["active_set_max_iterations"]
        bonded_op, fop = self.ops["bonded"], self.fop
        limiting = np.zeros(self.n, dtype=bool)
        history = []
        y, newton_its, res = self.newton(np.zeros(self.m), limiting, history)
        outer = 0
        while True:
            U_loc = self.local_field(y)
            u = np.stack([U_loc[k * self.grid.size + self.grid.surface] for k in range(3)])
            g = self.surface_values(bonded_op, "extra_friction_indicator", U_loc)
            scale = tol * max(float(np.abs(u).max()), 1e-300)
            lam = np.where(
                limiting,
                self.scene.h
                * self.surface_values(bonded_op, "interior_2", U_loc)
                / (2 * self.scene.nu_F),
                0.0,
            )
            lam_scale = tol * max(float(np.abs(lam).max()), 1e-300)
            new = (limiting & (lam >= -lam_scale)) | (~limiting & (g > scale))
            history.append(
                {"kind": "active_set", "limiting": int(new.sum()), "max_g": float(g.max())}
            )
            if np.array_equal(new, limiting):
                break
            outer += 1
            if outer > max_outer:
                raise ConvergenceError(
                    f"active set not settled after {max_outer} updates: {int(new.sum())} "
                    f"limiting nodes, {int((new != limiting).sum())} still changing, "
                    f"max indicator {g.max():.3g}"
                )
            limiting = new
            y, its, res = self.newton(y, limiting, history)
            newton_its += its
        shear = self.surface_values(fop, "extra_shear_squared", U_loc)
        stress = self.surface_values(fop, "extra_stress_squared", U_loc)
        traction = np.stack([self.surface_values(fop, f"outer_free_{k}", U_loc) for k in range(3)])
        slip = g - 2 * self.scene.nu_F * u[2]  # (u_α u^α)^{1/2} from the indicator
        X, T = np.meshgrid(*self.grid.omega.axes, indexing="ij")
        return Solution(
            scene=self.scene, shape=self.shape, x=X.ravel(), theta=T.ravel(), u=u,
            traction=traction, shear_squared=shear, stress_squared=stress,
            displacement_squared=slip**2 + u[2] ** 2, indicator=g, limiting=limiting,
            multiplier=lam, weights=self.grid.weights(self.scene),
            band_weights=self.grid.weights(self.scene, self.cfg["band_fraction"]),
            newton_iterations=newton_its, active_set_iterations=outer, residual=res,
            history=history,
        )  # fmt: skip


@functools.lru_cache(maxsize=64)
def _solve_cached(scene: Scene, shape: tuple, solver_items: tuple) -> Solution:
    return ContactSolver(scene, shape, dict(solver_items)).solve()


def solve_scene(scene: Scene, shape: tuple, solver_cfg: dict) -> Solution:
    """Solve one scene (cached per process: the figures share scenes)."""
    return _solve_cached(scene, tuple(shape), tuple(sorted(solver_cfg.items())))


def local_to_full(grid: ContactGrid) -> np.ndarray:
    """Full-grid unknown index of every local unknown (stacked like the ContactGrid's)."""
    il, jl, kl = grid.local.multi_index(np.arange(grid.size))
    n_r = grid.full.shape[2]
    node = np.ravel_multi_index(
        (grid.ix[0] - 1 + il, grid.jt[0] - 1 + jl, n_r - 4 + kl), grid.full.shape
    )
    return np.concatenate([k * grid.full.size + node for k in range(3)])


def monolithic_solve(scene: Scene, shape: tuple, solver_cfg: dict, limiting: np.ndarray):
    """Reference: Newton on the full 3-D sparse system (A₀ rows off ω̄, shell rows on ω̄) for
    a fixed limiting map, each step a sparse direct solve. Returns the full field U."""
    from scipy.sparse.linalg import spsolve

    from model.foundation import foundation_system, linear_matrix

    fast = ContactSolver(scene, shape, solver_cfg)
    g = fast.grid
    A0 = linear_matrix(foundation_system(g.full, scene)).tolil()
    cols = local_to_full(g)
    surface_full = cols[: g.size][g.surface]  # full node index of the ω̄ nodes (component 0)
    shell_rows = np.concatenate([k * g.full.size + surface_full for k in range(3)])
    P = sps.csr_matrix(
        (np.ones(cols.size), (np.arange(cols.size), cols)), shape=(cols.size, A0.shape[0])
    )
    U = np.zeros(A0.shape[0])
    for case_map in (np.zeros_like(limiting), limiting):  # bonded start, then the given map
        for _ in range(solver_cfg["newton_max_iterations"]):
            R, J = fast.rows(U[cols], case_map)
            A = A0.copy()
            A[shell_rows] = J @ P
            rhs = -(A0.tocsr() @ U)
            rhs[shell_rows] = -R
            dU = spsolve(A.tocsc(), rhs)
            U = U + dU
            if np.linalg.norm(dU) <= solver_cfg["newton_rtol"] * np.linalg.norm(U):
                break
        else:
            raise ConvergenceError("monolithic Newton did not converge")
    return U
