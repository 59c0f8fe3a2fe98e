"""Curvilinear coordinates on a region of Euclidean space E^3 (Section 3.2).

A diffeomorphism X(x^1, x^2, x^3) of a region of E^3 gives the covariant basis
g_i = d_i X, the metric g_ij = g_i . g_j and its inverse g^ij, the Christoffel symbols of
the second kind Gamma^k_ij = (1/2) g^kl (d_i g_lj + d_j g_li - d_l g_ij), and with them the
covariant derivatives the paper writes with a bar: nabla_i u^j = d_i u^j + Gamma^j_ik u^k,
and the divergence nabla_i T^ij of a contravariant (or nabla_i T^i_j of a mixed) 2-tensor.
Index order of the arrays: ``christoffel[k][i][j] = Gamma^k_ij``,
``grad_vector(u)[i, j] = nabla_i u^j``, ``riemann[r][s][m][n] = R^r_smn``.
"""

from __future__ import annotations

import sympy as sp


def _simplify_trig(expr):
    """simplify after expanding multiple angles (so that e.g. sin 2t tan t + cos 2t - 1 is 0)."""
    return sp.simplify(sp.expand_trig(expr))


class Space:
    """Euclidean space in the curvilinear coordinates ``coords`` given by ``X`` (a 3-vector)."""

    def __init__(self, X, coords):
        self.X = sp.Matrix(X)
        self.coords = tuple(coords)
        self.dim = n = len(self.coords)
        self.basis = [self.X.diff(c) for c in self.coords]
        self.metric = sp.Matrix(n, n, lambda i, j: sp.simplify(self.basis[i].dot(self.basis[j])))
        self.metric_inv = sp.simplify(self.metric.inv())
        self.christoffel = [
            [[self._christoffel(k, i, j) for j in range(n)] for i in range(n)] for k in range(n)
        ]

    def _christoffel(self, k, i, j):
        """Gamma^k_ij = (1/2) g^km (d_i g_mj + d_j g_mi - d_m g_ij)."""
        g, gi, x = self.metric, self.metric_inv, self.coords
        return sp.simplify(
            sum(
                gi[k, m] * (g[m, j].diff(x[i]) + g[m, i].diff(x[j]) - g[i, j].diff(x[m]))
                for m in range(self.dim)
            )
            / 2
        )

    def _riemann(self, r, s, m, n):
        """R^r_smn = d_m G^r_ns - d_n G^r_ms + G^r_mk G^k_ns - G^r_nk G^k_ms (G = Gamma)."""
        G, x = self.christoffel, self.coords
        return _simplify_trig(
            G[r][n][s].diff(x[m])
            - G[r][m][s].diff(x[n])
            + sum(G[r][m][k] * G[k][n][s] - G[r][n][k] * G[k][m][s] for k in range(self.dim))
        )

    @property
    def riemann(self):
        """The Riemann tensor R^r_smn as nested lists [r][s][m][n] (zero for flat space)."""
        d = range(self.dim)
        return [[[[self._riemann(r, s, m, n) for n in d] for m in d] for s in d] for r in d]

    def grad_vector(self, u):
        """nabla_i u^j = d_i u^j + Gamma^j_ik u^k for a contravariant vector u (matrix [i, j])."""
        n, G, x = self.dim, self.christoffel, self.coords
        return sp.Matrix(
            n, n, lambda i, j: u[j].diff(x[i]) + sum(G[j][i][k] * u[k] for k in range(n))
        )

    def divergence(self, u):
        """nabla_i u^i of a contravariant vector."""
        return self.grad_vector(u).trace()

    def raise_gradient(self, f):
        """d^j f = g^jk d_k f of a scalar (the paper's d^j)."""
        n, gi, x = self.dim, self.metric_inv, self.coords
        return [sum(gi[j, k] * f.diff(x[k]) for k in range(n)) for j in range(n)]

    def divergence_contravariant(self, T):
        """nabla_i T^ij = d_i T^ij + Gamma^i_ik T^kj + Gamma^j_ik T^ik (T[i, j] = T^ij)."""
        d, G, x = range(self.dim), self.christoffel, self.coords
        return [
            sum(
                T[i, j].diff(x[i]) + sum(G[i][i][k] * T[k, j] + G[j][i][k] * T[i, k] for k in d)
                for i in d
            )
            for j in d
        ]

    def divergence_mixed(self, T):
        """nabla_i T^i_j = d_i T^i_j + Gamma^i_ik T^k_j - Gamma^k_ij T^i_k (T[i, j] = T^i_j)."""
        d, G, x = range(self.dim), self.christoffel, self.coords
        return [
            sum(
                T[i, j].diff(x[i]) + sum(G[i][i][k] * T[k, j] - G[k][i][j] * T[i, k] for k in d)
                for i in d
            )
            for j in d
        ]

    def vector_laplacian(self, u):
        """Delta u^j = g^ik nabla_i nabla_k u^j (the rough Laplacian; on flat space it equals
        grad div u - curl curl u)."""
        d, G, x, gi = range(self.dim), self.christoffel, self.coords, self.metric_inv
        S = self.grad_vector(u)  # S[k, j] = nabla_k u^j, a (1,1) tensor
        # nabla_i S_k^j = d_i S_k^j + Gamma^j_im S_k^m - Gamma^m_ik S_m^j
        return [
            sum(
                gi[i, k]
                * (
                    S[k, j].diff(x[i])
                    + sum(G[j][i][m] * S[k, m] - G[m][i][k] * S[m, j] for m in d)
                )
                for i in d
                for k in d
            )
            for j in d
        ]
