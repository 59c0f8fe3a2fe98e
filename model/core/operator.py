"""Discrete residuals and sparse Jacobians from a generated module on a `model.core.fd.Grid`.

A discrete field U stacks the unknowns of the module (``UNKNOWNS`` order), each a flat array
over all grid nodes: U[k * grid.size + node]. Its jet is jet_m = D_m @ u_k for every jet symbol
(u_k, m) (the module's ``JET_INDEX``). A residual R (a key of the module's ``INTERIOR``,
``BOUNDARIES`` or ``EXTRAS``: e.g. ``normal``, ``T0_shear``, ``extra_f3``) evaluated at a node
set is R(x, jet, p) at those nodes, and its Jacobian with respect to U is
Σ_m diag(∂R/∂jet_m) D_m[nodes, :] (Newton's matrix; boundary rows included).

Parameters ``p`` are a mapping name -> value. A value is a scalar, or an array over all grid
nodes (shape ``(grid.size,)``), which is sliced at the nodes evaluated. A scalar extra unknown
(e.g. nu_F in a bordered system) is passed as a parameter; its column ∂F/∂p is
`System.param_column`; an extra row such as a quadrature of an integrand in ``EXTRAS`` is
``w @ op.residual("extra_<name>", U, nodes)`` with gradient ``w @ op.jacobian(...)`` (quadrature
weights w), and the caller borders J with them, e.g.
``scipy.sparse.bmat([[J, col[:, None]], [row[None, :], None]])``.
"""

from __future__ import annotations

import functools

import numpy as np
import scipy.sparse as sps

from model.core.fd import Grid


def equation_position(module, key: str) -> int:
    """The position of equation ``key`` in its group (``INTERIOR`` or a boundary's tuple): the
    unknown whose rows it takes in a `System` unless a block says otherwise."""
    for group in (module.INTERIOR, *module.BOUNDARIES.values()):
        if key in group:
            return group.index(key)
    raise KeyError(f"{module.NAME} has no equation {key!r}")


SPARSE_FILL = 0.25  # `derivative_rows`: D_m[nodes, :] kept as its entries below this fill


@functools.lru_cache(maxsize=128)  # about two grids' node sets and directions
def _rows(grid: Grid, index: tuple, nodes: bytes):
    D = grid.derivative(index)[np.frombuffer(nodes, dtype=np.intp), :].tocoo()
    D.sum_duplicates()
    return D.row, D.col, D.data, D.nnz > SPARSE_FILL * D.shape[0] * D.shape[1]


def derivative_rows(grid: Grid, index: tuple, nodes: np.ndarray):
    """(row, column, value, filled) of the entries of D_m[nodes, :] (each once, row-major);
    ``filled``: more than `SPARSE_FILL` of it is (dense: add it whole); cached per grid, m and
    node set."""
    return _rows(grid, index, np.asarray(nodes, dtype=np.intp).tobytes())


class DiscreteOperator:
    """A generated module (``model.generated.<name>``) on a grid with parameter values."""

    def __init__(self, module, grid: Grid, params: dict):
        if len(module.COORDS) != grid.ndim:
            raise ValueError(
                f"{module.NAME} has coordinates {module.COORDS} but the grid is {grid.ndim}-D"
            )
        missing = sorted(set(module.PARAMS) - set(params))
        if missing:
            raise ValueError(f"{module.NAME}: missing parameter values {missing}")
        self.module = module
        self.grid = grid
        self.params = dict(params)  # fixed: a call's ``params`` override them
        self._fields = {name: self._field(name, v) for name, v in self.params.items()
                        if np.ndim(v) != 0}  # fmt: skip
        self.n_unknowns = len(module.UNKNOWNS)
        self.size = self.n_unknowns * grid.size
        self._jet_of = {name: (k, tuple(index)) for name, (k, index) in module.JET_INDEX.items()}

    def split(self, U) -> list[np.ndarray]:
        """The unknowns of a stacked field U, each over all nodes."""
        U = np.asarray(U, dtype=float)
        if U.shape != (self.size,):
            raise ValueError(
                f"field has shape {U.shape}; expected ({self.size},) = "
                f"{self.n_unknowns} unknowns x {self.grid.size} nodes"
            )
        return [U[k * self.grid.size : (k + 1) * self.grid.size] for k in range(self.n_unknowns)]

    def jets(self, U, names=None) -> dict[str, np.ndarray]:
        """jet_m = D_m @ u_k over all nodes, for the jet symbols ``names`` (default: all)."""
        u = self.split(U)
        out = {}
        for name in names if names is not None else self.module.JET:
            k, index = self._jet_of[name]
            out[name] = self.grid.derivative(index) @ u[k]
        return out

    def _call(self, key, kind, U, nodes, params, jets):
        nodes = np.asarray(nodes)
        if key not in self.module.DEPENDS:
            raise KeyError(
                f"{self.module.NAME} has no residual {key!r}; it has {sorted(self.module.DEPENDS)}"
            )
        deps = self.module.DEPENDS[key]
        jets = jets if jets is not None else self.jets(U, deps)
        jet = {n: jets[n][nodes] for n in deps}
        p = self._params(params, nodes)
        x = [c[nodes] for c in self.grid.coords]
        return getattr(self.module, f"{key}_{kind}")(*x, jet, p)

    def _field(self, name, v) -> np.ndarray:
        """A parameter given per node, checked to be an array over the grid nodes."""
        if np.ndim(v) == 1 and np.shape(v) == (self.grid.size,):
            return np.asarray(v)
        raise ValueError(
            f"parameter {name} has shape {np.shape(v)}; expected a scalar or an "
            f"array over the {self.grid.size} grid nodes"
        )

    def _params(self, params, nodes):
        """The parameter values at ``nodes``: the operator's (per-node arrays checked once, at
        construction), with ``params`` overriding them."""
        p = dict(self.params)
        fields = dict(self._fields)
        for name, v in (params or {}).items():
            p[name] = v
            if np.ndim(v) != 0:
                fields[name] = self._field(name, v)
            else:
                fields.pop(name, None)
        for name, v in fields.items():
            p[name] = v[nodes]
        return p

    def residual(self, key: str, U, nodes, params=None, jets=None) -> np.ndarray:
        """Residual ``key`` at ``nodes`` (flat node indices); ``params`` override values;
        ``jets`` = ``self.jets(U)`` if already computed."""
        return self._call(key, "residual", U, nodes, params, jets)

    def jacobian(self, key: str, U, nodes, params=None, jets=None, dense: bool = False,
                 out: np.ndarray | None = None):
        """∂(residual key at nodes)/∂U = Σ_m diag(∂R/∂jet_m) D_m[nodes, :], per unknown block:
        CSR, or with ``dense`` an ndarray (for collocation, whose D_m are dense: assembling
        them sparse costs more than the dense LU, measured 0.17 s against 0.04 s on 49x25),
        added into ``out`` (zeros of shape (len(nodes), size), e.g. rows of a bordered matrix)
        when given. A D_m of one direction (D₁ ⊗ I, I ⊗ D₂) has a row's nodes of that line only,
        so its entries are added alone (`derivative_rows`); only ∂₁∂₂ fills every column. The
        CSR matrix is made at once from every D_m's entries (duplicates summed)."""
        nodes = np.asarray(nodes)
        coeffs = self._call(key, "jacobian", U, nodes, params, jets)
        if dense:
            out = np.zeros((len(nodes), self.size)) if out is None else out
            n = self.grid.size
            for name, c in coeffs.items():
                k, index = self._jet_of[name]
                c = np.asarray(c)
                r, col, v, filled = derivative_rows(self.grid, index, nodes)
                if filled:  # a mixed derivative of collocation: every entry
                    out[:, k * n : (k + 1) * n] += c[:, None] * self.grid.dense_derivative(
                        index)[nodes]  # fmt: skip
                else:
                    out[r, k * n + col] += c[r] * v
            return out
        rows, cols, values = [], [], []
        for name, c in coeffs.items():
            k, index = self._jet_of[name]
            r, col, v, _ = derivative_rows(self.grid, index, nodes)
            rows.append(r)
            cols.append(col + k * self.grid.size)
            values.append(np.asarray(c)[r] * v)
        if not rows:
            return sps.csr_matrix((len(nodes), self.size))
        return sps.csr_matrix((np.concatenate(values), (np.concatenate(rows),
                                                        np.concatenate(cols))),
                              shape=(len(nodes), self.size))  # fmt: skip


class System:
    """A square system F(U) = 0 stacked from blocks (nodes, residual key[, component]).

    The rows of a block are the residual at its nodes, placed at the positions of unknown
    ``component`` at those nodes (row = component * grid.size + node), so that F and J are
    ordered like U. ``component`` defaults to the equation's position in its group
    (`equation_position`: the i-th equation of a group takes the rows of the i-th unknown).
    Every (component, node) must be covered by exactly one block.
    """

    def __init__(self, op: DiscreteOperator, blocks):
        self.op = op
        self.blocks = []
        owner = np.full(op.size, -1)
        for b, block in enumerate(blocks):
            nodes, key, *rest = block
            if key.startswith("extra_") or key not in op.module.DEPENDS:
                raise ValueError(f"block {b}: {key} is an extra scalar or not a residual")
            component = rest[0] if rest else equation_position(op.module, key)
            rows = component * op.grid.size + np.asarray(nodes)
            taken = owner[rows] >= 0
            if taken.any():
                raise ValueError(
                    f"block {b} ({key}) covers {int(taken.sum())} rows already covered by "
                    f"block(s) {sorted(set(owner[rows][taken].tolist()))}"
                )
            owner[rows] = b
            self.blocks.append((np.asarray(nodes), key, rows))
        uncovered = np.flatnonzero(owner < 0)
        if uncovered.size:
            k, node = np.divmod(uncovered[:5], op.grid.size)
            examples = [
                (op.module.UNKNOWNS[int(kk)], tuple(int(i) for i in op.grid.multi_index(n)))
                for kk, n in zip(k, node, strict=True)
            ]
            raise ValueError(
                f"{uncovered.size} of {op.size} (unknown, node) pairs are not covered by any "
                f"block, e.g. {examples}"
            )

    def F(self, U, params=None) -> np.ndarray:
        """The stacked residual vector."""
        out = np.empty(self.op.size)
        jets = self.op.jets(U)
        for nodes, key, rows in self.blocks:
            out[rows] = self.op.residual(key, U, nodes, params, jets)
        return out

    def J(self, U, params=None) -> sps.csr_matrix:
        """The sparse Jacobian ∂F/∂U (CSR)."""
        jets = self.op.jets(U)
        parts = [self.op.jacobian(key, U, nodes, params, jets) for nodes, key, _ in self.blocks]
        rows = np.concatenate([r for _, _, r in self.blocks])
        stacked = sps.vstack(parts, format="csr")
        perm = sps.csr_matrix(
            (np.ones(len(rows)), (rows, np.arange(len(rows)))), shape=(len(rows), len(rows))
        )
        return sps.csr_matrix(perm @ stacked)

    def param_column(self, U, name: str, step: float = 1e-6) -> np.ndarray:
        """∂F/∂p for a scalar parameter, by the central difference (F(p+s) − F(p−s))/2s with
        s = step·max(1, |p|) (exact up to rounding when F is linear in p, as the friction terms
        are in nu_F)."""
        p = float(self.op.params[name])
        s = step * max(1.0, abs(p))
        return (self.F(U, {name: p + s}) - self.F(U, {name: p - s})) / (2 * s)
