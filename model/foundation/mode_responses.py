"""Section 3.3: the foundation's response on r = a to loads on r = a, mode by mode in θ, solved
on the top r-layers only (the fast path of the contact solver).

Every mode has the same right-hand side (the load, at one θ), each mode matrix is one real
combination B₀ + c B_c + s B_s of three fixed sparse matrices (`model.foundation.modes`), and
mode k decays with depth below r = a the faster the higher k. So the high modes are solved
on the top r-layers only, with an a-posteriori check of the truncation (the response on the
layer above the cut at most `TruncatedModeSolver.TAIL` of its maximum, else deeper); it
equals the untruncated solve to round-off (tested).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from model.foundation.modes import ModeSolver
from model.foundation.ordering import nested_dissection


@dataclass
class _Reduced:
    """`ModeSolver.real_blocks` on the unknowns solved for (`TruncatedModeSolver._reduced`)."""

    unknowns: np.ndarray  # (component, x, r) index of each reduced unknown
    restrict: sps.csr_matrix  # reduced rows of a right-hand side (R, or I)
    expand: sps.csr_matrix  # the (component, x, r) vector of a reduced one (P, or I)
    labels: sps.csc_matrix  # the union pattern of the three blocks, data 1 … nnz
    data: tuple  # (b0, bc, bs) on that pattern
    comp: np.ndarray  # component of each reduced unknown
    ix: np.ndarray  # x index
    layer: np.ndarray  # r-layers below r = a (0 on r = a)
    trivial: np.ndarray  # rows with the diagonal entry only (u = 0 on ∂Ω₀)
    depths: dict = field(default_factory=dict)


@dataclass
class _Truncated:
    """The mode matrices on the top ``d`` r-layers, in a fixed fill-reducing order."""

    n: int
    indptr: np.ndarray
    indices: np.ndarray
    data: tuple  # (b0, bc, bs) in that order and pattern
    ordering: str  # which of `ModeSolver.ORDERINGS`
    order: np.ndarray  # reduced index of each solve position
    where: np.ndarray  # solve position of each reduced unknown (n if not solved), then n
    last: np.ndarray  # solve positions in the deepest layer solved
    by_layer: np.ndarray  # solve positions sorted by layer
    starts: np.ndarray  # start in by_layer of each layer present
    layers: np.ndarray  # those layers

    def matrix(self, c: float, s: float) -> sps.csc_matrix:
        """B₀ + c B_c + s B_s."""
        b0, bc, bs = self.data
        return sps.csc_matrix((b0 + c * bc + s * bs, self.indices, self.indptr), (self.n,) * 2)

    def factor(self, c: float, s: float, pivot: float):
        """SuperLU of B₀ + c B_c + s B_s in this order (diagonal pivots unless below
        ``pivot`` times the column's largest entry)."""
        return _splu(self.matrix(c, s), "NATURAL", pivot)


def _splu(A, permc_spec, pivot):
    return spla.splu(A, permc_spec=permc_spec, diag_pivot_thresh=pivot,
                     options={"SymmetricMode": True})  # fmt: skip


class TruncatedModeSolver:
    """The r-truncated mode solves of one `ModeSolver` (module docstring); the fill-reducing
    orders and patterns of each truncation depth are kept for the next call."""

    TAIL = 1e-15  # r-truncation: the response on the layer above the cut, relative to its max
    MIN_LAYERS = 4  # r-layers always solved (the shell rows read the top four)
    DEPTH_GROWTH = 1.25  # truncation depths are rounded up to MIN_LAYERS · 1.25^j: each new
    # depth costs a choice of ordering (three trial factorizations, `_truncated`)
    PIVOT = 0.0  # SuperLU diag_pivot_thresh: diagonal pivots (symmetric orderings), unless 0
    ORDERINGS = ("nested dissection", "x-major", "MMD_AT_PLUS_A")

    _orderings: dict = {}  # the choice of `_truncated` per sparsity pattern, for every solver

    def __init__(self, modes: ModeSolver):
        self.modes = modes
        self._reduced_cache = {}
        self.depths, self.resolves, self.folded = None, 0, None  # of the last `solve`

    @classmethod
    def _depth(cls, d: int, n_r: int) -> int:
        """The least depth ⌈MIN_LAYERS · DEPTH_GROWTH^j⌉ ≥ d, at most n_r."""
        depth, j = cls.MIN_LAYERS, 0
        while depth < min(d, n_r):
            j += 1
            depth = math.ceil(cls.MIN_LAYERS * cls.DEPTH_GROWTH**j - 1e-9)
        return min(n_r, depth)

    def _reduced(self, symmetric: bool) -> _Reduced:
        """The real blocks on the unknowns solved for: R B P (the fold, x ≤ 0) for a symmetric
        right-hand side, else B; on one CSC pattern, the union of the three blocks'."""
        cache = self._reduced_cache
        if symmetric not in cache:
            n_x, _, n_r = self.modes.shape
            blocks = self.modes.real_blocks()
            if symmetric:
                P, R, _, _ = self.modes.fold()
                unknowns = R.indices.copy()  # R keeps one row per reduced unknown
                blocks = [R @ B @ P for B in blocks]
            else:
                P = R = sps.identity(self.modes.n2, format="csr")
                unknowns = np.arange(self.modes.n2)
            blocks = [sps.csc_matrix(B) for B in blocks]
            n = unknowns.size
            labels = sps.csc_matrix(sum(abs(B) for B in blocks))
            labels.sort_indices()
            col = np.repeat(np.arange(n), np.diff(labels.indptr))
            key = col * n + labels.indices
            data = []
            for B in blocks:
                B = B.tocoo()
                nz = B.data != 0
                values = np.zeros(labels.nnz)
                np.add.at(values, np.searchsorted(key, B.col[nz] * n + B.row[nz]), B.data[nz])
                data.append(values)
            labels.data = np.arange(1.0, labels.nnz + 1)
            on_diagonal = np.zeros(n, dtype=bool)
            on_diagonal[labels.indices[labels.indices == col]] = True
            c, ix, ir = np.unravel_index(unknowns, (3, n_x, n_r))
            cache[symmetric] = _Reduced(
                unknowns=unknowns, restrict=sps.csr_matrix(R), expand=sps.csr_matrix(P),
                labels=labels, data=tuple(data), comp=c, ix=ix, layer=n_r - 1 - ir,
                trivial=on_diagonal & (np.bincount(labels.indices, minlength=n) == 1),
            )  # fmt: skip
        return cache[symmetric]

    def _truncated(self, red: _Reduced, d: int, drop: bool, c: float, s: float):
        """(T, LU): the system on the top ``d`` r-layers (zero on the layer below: the cut),
        without the trivial rows if ``drop`` (their unknowns are zero), in a fill-reducing
        order fixed per depth at its first mode (c, s): of ``ORDERINGS`` (nested dissection of
        the (x, r) nodes; x-major, then r, then component: banded; SuperLU's minimum degree on
        A + Aᵀ), the one with the least fill. With diagonal pivots the fill depends on the
        sparsity pattern alone, so the choice is kept per pattern for every later solver (the
        scenes of a scan on one grid; `clear_orderings`). LU: T's factorization at (c, s) if
        just made (else None)."""
        if (d, drop) in red.depths:
            return red.depths[(d, drop)], None
        sel = np.flatnonzero((red.layer < d) & ~(red.trivial & drop))
        sub = red.labels[sel][:, sel]
        layer, ix, comp = red.layer[sel], red.ix[sel], red.comp[sel]
        key = hashlib.sha256(b"".join(np.ascontiguousarray(a).tobytes() for a in (
            sub.indptr, sub.indices, layer, ix, comp))).hexdigest()  # fmt: skip
        if key in self._orderings:
            ordering, perm = self._orderings[key]
            T = self._truncated_in(red, sel, sub, perm, ordering, d)
            red.depths[(d, drop)] = T
            return T, None
        best = None
        for ordering in self.ORDERINGS:
            if ordering in ("nested dissection", "x-major"):
                if ordering == "x-major":
                    perm = np.lexsort((comp, layer, ix))
                else:
                    graph = sps.csr_matrix(sub + sub.T)
                    perm = nested_dissection(graph, np.stack([ix, layer], axis=1).astype(float))
                T = self._truncated_in(red, sel, sub, perm, ordering, d)
                lu = T.factor(c, s, self.PIVOT)
                fill = lu.L.nnz + lu.U.nnz
            else:  # SuperLU's own: its (postordered) order kept, with the same fill
                plain = self._truncated_in(red, sel, sub, np.arange(sel.size), ordering, d)
                own = _splu(plain.matrix(c, s), ordering, self.PIVOT)
                perm, fill, T, lu = np.argsort(own.perm_c), own.L.nnz + own.U.nnz, None, None
            if best is None or fill < best[0]:
                best = (fill, ordering, perm, T, lu)
        _, ordering, perm, T, lu = best
        if T is None:
            T = self._truncated_in(red, sel, sub, perm, ordering, d)
        self._orderings[key] = (ordering, perm)
        red.depths[(d, drop)] = T
        return T, lu

    @classmethod
    def clear_orderings(cls):
        """Forget the orderings chosen (a cold solve, as a benchmark times it)."""
        cls._orderings.clear()

    @staticmethod
    def _truncated_in(red, sel, sub, perm, ordering, d) -> _Truncated:
        A = sps.csc_matrix(sub[perm][:, perm])
        A.sort_indices()
        pos = A.data.astype(np.int64) - 1
        order = sel[perm]
        n = order.size
        where = np.full(red.unknowns.size + 1, n)
        where[order] = np.arange(n)
        layer = red.layer[order]
        by_layer = np.argsort(layer, kind="stable")
        layers, starts = np.unique(layer[by_layer], return_index=True)
        return _Truncated(
            n=n, indptr=A.indptr, indices=A.indices, data=tuple(b[pos] for b in red.data),
            ordering=ordering, order=order, where=where, last=np.flatnonzero(layer == d - 1),
            by_layer=by_layer, starts=starts, layers=layers,
        )  # fmt: skip

    def solve(self, cos_k, sin_k, rhs, rows=None) -> np.ndarray:
        """U_k[ρ, σ] (complex, shape (K, len(rows), m)): the responses in every mode k of the
        mode matrices D⁻¹A_kD = B₀ + c_k B_c + s_k B_s (`ModeSolver.real_blocks`) to the load
        ``rhs`` (real (n2, m), in the (component, x, r) ordering of n2), at ``rows`` (default:
        all). The modes come in an order in which they decay ever faster with depth:

        - per mode: U_k = D x, (B₀ + c_k B_c + s_k B_s) x = D⁻¹f, whose real part
          (components 0, 2: f) and imaginary part
          (component 1: −f) are solved as real columns, the zero columns skipped; a
          right-hand side symmetric under x → −x (u¹ odd) on x ≤ 0 only (`fold`;
          ``self.folded``); the rows u = 0 of ∂Ω₀ left out if unloaded (their u is 0);
          a fill-reducing order fixed per depth (`_truncated`), diagonal pivots;
        - truncation in r: mode k decays with depth below r = a, faster the higher k; only the
          top d layers are solved, with u = 0 on the layer below (the cut). The solution is
          accepted if, in every column, its maximum on the layer above the cut is at most
          ``TAIL`` times its maximum; otherwise d grows and the mode is solved again. k = 0 is
          solved on all layers; each next mode starts from the least d whose layer above the
          cut met that bound in this mode, d ≥ ``MIN_LAYERS`` and ≥ the deepest loaded layer
          + 2 (loads above the cut), rounded up to one of a geometric set of depths
          (`_depth`). Rows below the cut are 0. ``self.depths``: the layers
          solved per mode (N_r: all); ``self.resolves``: the solves repeated deeper.
        """
        n_x, _, n_r = self.modes.shape
        n2 = self.modes.n2
        K = len(cos_k)
        rhs = np.asarray(rhs)
        if np.iscomplexobj(rhs) or rhs.ndim != 2 or rhs.shape[0] != n2:
            raise ValueError(f"rhs must be real of shape ({n2}, m), not {rhs.dtype} {rhs.shape}")
        rhs = rhs.astype(float)
        rows = np.arange(n2) if rows is None else np.asarray(rows, dtype=np.int64).ravel()
        m = rhs.shape[1]
        symmetric = self.modes.symmetric(rhs)
        self.folded = symmetric
        red = self._reduced(symmetric)
        g = red.restrict @ rhs
        second = (red.comp == 1)[:, None]
        g_re, g_im = np.where(second, 0.0, g), np.where(second, -g, 0.0)  # D⁻¹f = g_re + i g_im
        cols_re = np.flatnonzero(np.any(g_re != 0, axis=0))
        cols_im = np.flatnonzero(np.any(g_im != 0, axis=0))
        G = np.hstack([g_re[:, cols_re], g_im[:, cols_im]])
        self.depths, self.resolves = np.full(K, n_r), 0
        if G.shape[1] == 0:
            return np.zeros((K, rows.size, m), dtype=complex)
        # U = D P x at the rows: x's real column j goes to the real part of output column
        # cols_re[j] (components 0, 2) or to its imaginary part (component 1: D = i); an
        # imaginary column to the imaginary part, or to the real part with sign −1
        E = red.expand[rows]  # at most one entry (±1) per row
        present = np.diff(E.indptr) > 0
        row_unknown = np.full(rows.size, -1)
        row_unknown[present] = E.indices[E.indptr[:-1][present]]
        row_sign = np.zeros(rows.size)
        row_sign[present] = E.data[E.indptr[:-1][present]]
        row_second = (rows // (n_x * n_r) == 1)[:, None]
        is_im = np.arange(G.shape[1]) >= cols_re.size
        target = np.concatenate([cols_re, cols_im])[None, :]
        part = row_second ^ is_im[None, :]  # 1: imaginary part
        sign = row_sign[:, None] * np.where(row_second & is_im[None, :], -1.0, 1.0)
        base = (np.arange(rows.size)[:, None] * m + target) * 2 + part
        out = np.zeros((K, rows.size, m, 2))
        flat = out.reshape(-1)
        loaded = np.any(G != 0, axis=1)
        drop = not np.any(loaded & red.trivial)
        d_low = min(n_r, max(self.MIN_LAYERS, int(red.layer[loaded].max()) + 2))
        d = n_r
        gathers = {}
        for k in range(K):
            c, s = float(cos_k[k]), float(sin_k[k])
            while True:
                T, lu = self._truncated(red, d, drop, c, s)
                lu = lu or T.factor(c, s, self.PIVOT)
                X = lu.solve(G[T.order])
                size = np.abs(X)
                top = size.max(axis=0)
                if d >= n_r or np.all(size[T.last].max(axis=0) <= self.TAIL * top):
                    break
                d = self._depth(d + max(2, d // 2), n_r)
                self.resolves += 1
            self.depths[k] = d
            if d not in gathers:
                pos = T.where[row_unknown]
                gathers[d] = (np.minimum(pos, T.n - 1), sign * (pos < T.n)[:, None])
            pos, factor = gathers[d]
            flat[base + 2 * rows.size * m * k] = X[pos] * factor
            if d > d_low:
                tail = np.zeros(d)
                per_layer = np.maximum.reduceat(size[T.by_layer], T.starts, axis=0)
                tail[T.layers] = (per_layer / top).max(axis=1)
                met = np.flatnonzero(tail[d_low - 1 :] <= self.TAIL)
                d = self._depth(d_low + int(met[0]), n_r) if met.size else d
        return out.view(np.complex128)[..., 0]
