"""Finite differences of accuracy 2 or 4 on tensor-product grids in 1, 2 or 3 dimensions,
uniform or graded (explicit nodes per direction: `diff_matrix_nodes`, `graded_grid`,
`geometric_nodes`, `sine_map`), or Chebyshev collocation (``accuracy = SPECTRAL``: every
direction on its Chebyshev–Gauss–Lobatto nodes, `model.core.chebyshev`; dense 1-D factors).

Nodes include both endpoints of a non-periodic direction; a periodic direction of length L has
n nodes at spacing L/n (the endpoint x = upper is the node x = lower and is not duplicated).
Fields are flat arrays in C order (the last coordinate varies fastest), as
``numpy.meshgrid(*axes, indexing="ij")`` flattened.

`Grid.derivative(m)` is the CSR matrix D_m of ∂^m for every multi-index m of order ≤ 2 (0-based
coordinate indices, sorted; ``()`` is the identity), to the grid's ``accuracy`` p. On a uniform
direction the weights are the generated stencils of `derivations.stencils`
(``model.generated.stencils``): central on p + 1 nodes inside, one-sided on p + m nodes within
p/2 nodes of an end (mirrored at the upper end; periodic: central everywhere). On a graded
direction the same node sets carry the Lagrange weights of their coordinates (`stencil_weights`).
Mixed derivatives are Kronecker products of the 1-D first-derivative operators.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from model.core import chebyshev
from model.generated import stencils

SPECTRAL = "spectral"  # Chebyshev collocation (`model.core.chebyshev`)
ACCURACIES = (2, 4, SPECTRAL)
MIN_NODES_PERIODIC = 3


def min_nodes(accuracy) -> int:
    """Nodes a non-periodic direction needs for the one-sided second-derivative stencil (for
    collocation: the nodes of a quadratic)."""
    return chebyshev.MIN_NODES if accuracy == SPECTRAL else accuracy + 2


def check_nodes(n: int, periodic: bool, where: str = "", accuracy=2) -> None:
    """Raise ValueError if n nodes are too few for the stencils of a (periodic) direction."""
    if accuracy not in ACCURACIES:
        raise ValueError(f"{where}finite-difference accuracy {accuracy} not in {ACCURACIES}")
    if accuracy == SPECTRAL and periodic:
        raise ValueError(f"{where}Chebyshev collocation is for non-periodic directions")
    need = max(MIN_NODES_PERIODIC, accuracy + 1) if periodic else min_nodes(accuracy)
    if n < need:
        kind = "periodic" if periodic else "non-periodic"
        raise ValueError(f"{where}{n} nodes along a {kind} direction; accuracy-{accuracy} "
                         f"stencils need at least {need}")  # fmt: skip


def stencil_rows(n: int, order: int, accuracy: int, periodic: bool = False):
    """Per node i: (the nodes of its stencil, the position of i among them, the generated
    stencil's name, the mirror flag) — the layout of the module docstring."""
    half = accuracy // 2
    rows = []
    for i in range(n):
        if periodic or half <= i < n - half:
            rows.append((np.arange(i - half, i + half + 1) % n, half,
                         f"d{order}_p{accuracy}_central", False))  # fmt: skip
        elif i < half:
            rows.append((np.arange(accuracy + order), i, f"d{order}_p{accuracy}_at{i}", False))
        else:
            j = n - 1 - i
            rows.append((np.arange(n - accuracy - order, n), accuracy + order - 1 - j,
                         f"d{order}_p{accuracy}_at{j}", True))  # fmt: skip
    return rows


def _assemble(n: int, rows, weights) -> sps.csr_matrix:
    r = np.concatenate([np.full(nodes.size, i) for i, (nodes, *_) in enumerate(rows)])
    c = np.concatenate([nodes for nodes, *_ in rows])
    return sps.csr_matrix((np.concatenate(weights), (r, c)), shape=(n, n))


def diff_matrix_1d(n: int, h: float, order: int, periodic: bool = False,
                   accuracy: int = 2) -> sps.csr_matrix:  # fmt: skip
    """1-D derivative matrix of ``order`` 0, 1 or 2 on n nodes of spacing h, to ``accuracy``
    (module docstring)."""
    if order not in (0, 1, 2):
        raise ValueError(f"derivative order {order} not in (0, 1, 2)")
    check_nodes(n, periodic, accuracy=accuracy)
    if not h > 0:
        raise ValueError(f"grid spacing h = {h} must be positive")
    if order == 0:
        return sps.identity(n, format="csr")
    rows = stencil_rows(n, order, accuracy, periodic)
    weights = []
    for _, _, name, mirror in rows:
        w = np.asarray(getattr(stencils, name)(h), dtype=float)
        weights.append((-1) ** order * w[::-1] if mirror else w)
    return _assemble(n, rows, weights)


@dataclass(frozen=True)
class Grid:
    """Node grid on the box [lower, upper] with ``shape`` nodes per direction, uniform unless
    ``nodes[i]`` gives direction i's increasing coordinates (from lower[i] to upper[i]; a
    graded grid, differenced by `diff_matrix_nodes`).

    ``periodic[i]`` makes direction i periodic with period upper[i] − lower[i] (uniform).
    Coordinate names are ``x1, x2, x3`` (1-based, as in the generated modules).
    """

    lower: tuple
    upper: tuple
    shape: tuple
    periodic: tuple = ()
    nodes: tuple = ()
    accuracy: int = 2

    def __post_init__(self):
        set_ = object.__setattr__
        ndim = len(self.shape)
        if ndim not in (1, 2, 3):
            raise ValueError(f"grid dimension {ndim} not in (1, 2, 3)")
        periodic = tuple(bool(p) for p in self.periodic) or (False,) * ndim
        if not (len(self.lower) == len(self.upper) == len(periodic) == ndim):
            raise ValueError(
                f"lower {self.lower}, upper {self.upper}, shape {self.shape} and periodic "
                f"{self.periodic} must all have {ndim} entries"
            )
        set_(self, "lower", tuple(float(v) for v in self.lower))
        set_(self, "upper", tuple(float(v) for v in self.upper))
        set_(self, "shape", tuple(int(n) for n in self.shape))
        set_(self, "periodic", periodic)
        nodes = tuple(None if a is None else tuple(float(v) for v in a) for a in self.nodes)
        set_(self, "nodes", nodes or (None,) * ndim)
        for i, a in enumerate(self.nodes):
            if a is None:
                continue
            if periodic[i] or len(a) != self.shape[i] or not np.all(np.diff(a) > 0):
                raise ValueError(f"direction x{i + 1}: nodes must be {self.shape[i]} increasing "
                                 "coordinates of a non-periodic direction")  # fmt: skip
            if not np.allclose([a[0], a[-1]], [self.lower[i], self.upper[i]]):
                raise ValueError(f"direction x{i + 1}: nodes must run from lower to upper")
        for i, (lo, hi, n, p) in enumerate(
            zip(self.lower, self.upper, self.shape, self.periodic, strict=True)
        ):
            if not hi > lo:
                raise ValueError(f"direction x{i + 1}: upper {hi} must exceed lower {lo}")
            check_nodes(n, p, f"direction x{i + 1}: ", self.accuracy)
            if self.accuracy == SPECTRAL and not (
                    self.nodes[i] is not None and chebyshev.is_lobatto(self.nodes[i])):
                raise ValueError(f"direction x{i + 1}: Chebyshev collocation needs the "
                                 "Lobatto nodes (model.core.chebyshev.nodes)")

    @property
    def ndim(self) -> int:
        return len(self.shape)

    @functools.cached_property
    def size(self) -> int:
        return math.prod(self.shape)

    @property
    def h(self) -> tuple[float, ...]:
        """Node spacing per direction (the smallest one of a graded direction)."""
        return tuple(
            (hi - lo) / (n if p else n - 1) if a is None else float(np.diff(a).min())
            for lo, hi, n, p, a in zip(
                self.lower, self.upper, self.shape, self.periodic, self.nodes, strict=True
            )
        )

    @property
    def axes(self) -> tuple[np.ndarray, ...]:
        """1-D node coordinates per direction."""
        return tuple(
            lo + h * np.arange(n) if a is None else np.array(a)
            for lo, h, n, a in zip(self.lower, self.h, self.shape, self.nodes, strict=True)
        )

    @functools.cached_property
    def coords(self) -> tuple[np.ndarray, ...]:
        """Flat coordinate arrays of all nodes (C order)."""
        mesh = np.meshgrid(*self.axes, indexing="ij")
        return tuple(np.ascontiguousarray(m.ravel()) for m in mesh)

    @functools.lru_cache(maxsize=256)  # noqa: B019 (the grid is frozen and hashable)
    def derivative(self, index: tuple[int, ...]) -> sps.csr_matrix:
        """CSR matrix D_m of ∂^m, m a sorted tuple of 0-based directions of length ≤ 2."""
        index = tuple(sorted(index))
        if len(index) > 2 or any(not 0 <= i < self.ndim for i in index):
            raise ValueError(f"multi-index {index} not of order ≤ 2 in {self.ndim} dimensions")
        factors = [
            sps.csr_matrix(chebyshev.differentiation_matrix(a, index.count(i)))
            if self.accuracy == SPECTRAL
            else diff_matrix_1d(n, h, index.count(i), p, self.accuracy) if a is None
            else diff_matrix_nodes(np.array(a), index.count(i), self.accuracy)
            for i, (n, h, p, a) in enumerate(
                zip(self.shape, self.h, self.periodic, self.nodes, strict=True)
            )
        ]  # fmt: skip
        out = factors[0]
        for f in factors[1:]:
            out = sps.kron(out, f, format="csr")
        return sps.csr_matrix(out)

    @functools.lru_cache(maxsize=64)  # noqa: B019 (the grid is frozen and hashable)
    def dense_derivative(self, index: tuple[int, ...]) -> np.ndarray:
        """`derivative` as a dense array (collocation: its factors are dense anyway)."""
        return self.derivative(index).toarray()

    def multi_index(self, flat) -> tuple[np.ndarray, ...]:
        """Per-direction node indices of flat node numbers."""
        return np.unravel_index(np.asarray(flat), self.shape)

    def where(self, **conditions) -> np.ndarray:
        """Sorted flat indices of the nodes meeting every condition, keyed by coordinate name:

        ``"min"`` / ``"max"``: the first / last node of that direction (a face; two of them an
        edge, three a corner); ``"interior"``: neither end node; ``(lo, hi)``: lo ≤ x ≤ hi
        (to 1e-9 h); a callable: a boolean function of that coordinate. E.g. the nodes of
        r = a over a contact rectangle: ``grid.where(x3="max", x1=(x0, x1), x2=(t0, t1))``.
        Cached per grid and conditions (every solve on a grid asks for the same node sets), so
        the array returned is read-only.
        """
        return self._where(tuple(sorted(conditions.items())))

    @functools.lru_cache(maxsize=256)  # noqa: B019 (the grid is frozen and hashable)
    def _where(self, conditions: tuple) -> np.ndarray:
        mask = np.ones(self.shape, dtype=bool)
        for name, cond in conditions:
            axis = self._axis(name)
            n, x, h = self.shape[axis], self.axes[axis], self.h[axis]
            if isinstance(cond, str):
                if cond in ("min", "max", "interior") and self.periodic[axis]:
                    raise ValueError(f"{name} is periodic: it has no {cond!r} nodes")
                sel = {"min": np.arange(n) == 0, "max": np.arange(n) == n - 1}.get(cond)
                if cond == "interior":
                    sel = (np.arange(n) > 0) & (np.arange(n) < n - 1)
                if sel is None:
                    raise ValueError(f"{name}={cond!r}: expected 'min', 'max' or 'interior'")
            elif callable(cond):
                sel = np.asarray(cond(x), dtype=bool)
            else:
                lo, hi = cond
                sel = (x >= lo - 1e-9 * h) & (x <= hi + 1e-9 * h)
            shape = [1] * self.ndim
            shape[axis] = n
            mask &= sel.reshape(shape)
        nodes = np.flatnonzero(mask.ravel())
        nodes.setflags(write=False)
        return nodes

    def interior(self) -> np.ndarray:
        """Nodes not on any boundary of a non-periodic direction."""
        return self.where(
            **{f"x{i + 1}": "interior" for i in range(self.ndim) if not self.periodic[i]}
        )

    def boundary_count(self) -> np.ndarray:
        """Per node, on how many non-periodic boundaries it lies: 0 interior, 1 face,
        2 edge (in 3-D; a corner in 2-D), 3 corner (3-D)."""
        count = np.zeros(self.shape, dtype=int)
        for i, (n, p) in enumerate(zip(self.shape, self.periodic, strict=True)):
            if not p:
                shape = [1] * self.ndim
                shape[i] = n
                end = np.zeros(n, dtype=int)
                end[[0, -1]] = 1
                count += end.reshape(shape)
        return count.ravel()

    def mask(self, nodes) -> np.ndarray:
        """Boolean array over all nodes, true at ``nodes``."""
        out = np.zeros(self.size, dtype=bool)
        out[np.asarray(nodes)] = True
        return out

    def _axis(self, name: str) -> int:
        names = [f"x{i + 1}" for i in range(self.ndim)]
        if name not in names:
            raise ValueError(f"unknown coordinate {name!r}; this grid has {names}")
        return names.index(name)


def stencil_weights(x0: float, nodes: np.ndarray, order: int) -> np.ndarray:
    """Weights w with Σ w_j f(nodes_j) ≈ f^(order)(x0), exact for polynomials of degree
    < len(nodes): the moment conditions Σ w_j (x_j − x0)^p/p! = δ_p,order (a small
    Vandermonde system, in units of the stencil's width)."""
    d = np.asarray(nodes, dtype=float) - x0
    scale = np.abs(d).max()
    p = np.arange(d.size)
    V = (d / scale)[None, :] ** p[:, None] / np.array([math.factorial(k) for k in p])[:, None]
    rhs = (p == order).astype(float)
    return np.linalg.solve(V, rhs) / scale**order


def diff_matrix_nodes(x: np.ndarray, order: int, accuracy: int = 2) -> sps.csr_matrix:
    """1-D derivative matrix of ``order`` 0, 1 or 2 on the increasing nodes x (non-periodic):
    the node sets of `stencil_rows` with the Lagrange weights of their coordinates (accuracy p
    for ∂ on any grid, for ∂² on smoothly graded grids; on a uniform grid the generated
    stencils of `diff_matrix_1d`)."""
    x = np.asarray(x, dtype=float)
    n = x.size
    check_nodes(n, False, accuracy=accuracy)
    if not np.all(np.diff(x) > 0):
        raise ValueError("nodes must be strictly increasing")
    if order == 0:
        return sps.identity(n, format="csr")
    if order not in (1, 2):
        raise ValueError(f"derivative order {order} not in (0, 1, 2)")
    rows = stencil_rows(n, order, accuracy)
    return _assemble(n, rows, [stencil_weights(x[i], x[nodes], order)
                               for i, (nodes, *_) in enumerate(rows)])  # fmt: skip


def graded_grid(axes) -> Grid:
    """The (non-periodic) `Grid` on the given increasing node coordinates per direction."""
    axes = [np.asarray(a, dtype=float) for a in axes]
    return Grid(tuple(a[0] for a in axes), tuple(a[-1] for a in axes),
                tuple(a.size for a in axes), nodes=tuple(axes))  # fmt: skip


def sine_map(lo: float, hi: float, n: int, s: float,
             half: bool = False) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Nodes x_k = lo + (hi − lo) X(ξ_k) on uniform ξ_k = k/(n − 1), X(ξ) = ξ − s sin(2πξ)/(2π),
    clustered toward both ends (spacing end/middle (1 − s)/(1 + s); s = 0: uniform), and
    dx/dξ = (hi − lo) X'(ξ) at them, for quadrature in ξ (`model.core.quadrature`). X is
    smooth, so the Lagrange weights of `diff_matrix_nodes` keep their order. ``half``: the
    first half of that map, X(ξ) = ξ − s sin(πξ)/π, clustered at lo only (the grid of a
    symmetric half domain [lo, hi], the same nodes as the full map's on [lo, 2hi − lo])."""
    if not 0.0 <= s < 1.0:
        raise ValueError(f"grading s = {s} must be in [0, 1)")
    xi = np.linspace(0.0, 1.0, n)
    k = np.pi if half else 2 * np.pi
    x = lo + (hi - lo) * (xi - s * np.sin(k * xi) / k)
    x[0], x[-1] = lo, hi
    return x, (hi - lo) * (1.0 - s * np.cos(k * xi))


def geometric_nodes(lo: float, hi: float, n: int, ratio: float, toward: str) -> np.ndarray:
    """n intervals on [lo, hi] whose lengths grow geometrically away from ``toward`` ("lo",
    "hi" or "both" ends) until the largest is ``ratio`` times the smallest (ratio 1: uniform).
    Refining with the same ratio keeps neighbouring spacings within a factor ratio^(1/n)."""
    if ratio < 1 or n < 1:
        raise ValueError(f"geometric grading needs ratio ≥ 1 and n ≥ 1 (got {ratio}, {n})")
    if toward == "both":
        if n % 2:
            raise ValueError(f"{n} intervals: grading toward both ends needs an even number")
        half = geometric_nodes(lo, (lo + hi) / 2, n // 2, ratio, "lo")
        return np.concatenate([half, (lo + hi) - half[-2::-1]])
    q = ratio ** (1 / max(n - 1, 1))
    steps = q ** np.arange(n)
    x = np.concatenate([[0.0], np.cumsum(steps)]) / steps.sum()
    if toward == "hi":
        x = 1 - x[::-1]
    elif toward != "lo":
        raise ValueError(f"toward = {toward!r}: expected 'lo', 'hi' or 'both'")
    return lo + (hi - lo) * x
