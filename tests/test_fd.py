"""model/fd.py: second-order finite-difference matrices on tensor grids.

Properties: every D_m (|m| ≤ 2) is exact on polynomials of degree ≤ 2, boundary rows included
(and not on degree 3, so the test can fail); the observed order on smooth functions is 2 on the
interior and on each kind of boundary node; on a periodic direction the central stencils act
on Fourier modes by their exact symbols sin(kh)/h and −(2 − 2 cos kh)/h².
"""

import itertools

import numpy as np
import pytest

from derivations.jet import multi_indices
from model.core.fd import Grid, diff_matrix_1d, diff_matrix_nodes, geometric_nodes, graded_grid

GRIDS = [
    Grid((0.0,), (1.5,), (7,)),
    Grid((0.0, -1.0), (1.0, 2.0), (6, 9)),
    Grid((0.5, 0.0, -1.0), (1.0, 1.0, 0.0), (5, 4, 6)),
    Grid((0.0, 0.0), (1.0, 2 * np.pi), (6, 8), (False, True)),
]


def _monomial_derivative(powers, index, coords):
    """∂^index of Π x_i^{p_i} at the nodes."""
    coeff = 1.0
    p = list(powers)
    for i in index:
        coeff *= p[i]
        p[i] -= 1
    if coeff == 0:
        return np.zeros_like(coords[0])
    return coeff * np.prod([c ** q for c, q in zip(coords, p, strict=True)], axis=0)


def _grid_id(g):
    return f"{g.ndim}d-{'periodic' if any(g.periodic) else 'box'}"


@pytest.mark.parametrize("grid", GRIDS, ids=_grid_id)
def test_exact_on_quadratics_all_rows(grid):
    """D_m f = ∂^m f to rounding at every node for every monomial of degree ≤ 2 (periodic
    directions excluded: a polynomial is not periodic)."""
    dirs = [i for i in range(grid.ndim) if not grid.periodic[i]]
    x = grid.coords
    for m in multi_indices(grid.ndim):
        if any(grid.periodic[i] for i in m):
            continue
        for degree in range(3):
            for combo in itertools.combinations_with_replacement(dirs, degree):
                powers = [combo.count(i) for i in range(grid.ndim)]
                f = np.prod([c**q for c, q in zip(x, powers, strict=True)], axis=0)
                err = np.abs(grid.derivative(m) @ f - _monomial_derivative(powers, m, x)).max()
                assert err < 1e-10, f"D_{m} on x^{powers}: max error {err:.2e}"


def test_first_derivative_not_exact_on_cubics():
    """Second order, not more: D_1 x³ ≠ 3x² (the test above can fail)."""
    g = Grid((0.0,), (1.0,), (9,))
    (x,) = g.coords
    err = np.abs(g.derivative((0,)) @ x**3 - 3 * x**2)
    assert err.max() > 1e-3 and err[0] > 1e-3 and err[4] > 1e-3


def _smooth(coords):
    """A smooth non-polynomial test function, with its exact derivatives (dict by index)."""
    ndim = len(coords)
    a = np.array([0.7, -0.4, 0.5][:ndim])
    b = np.array([1.3, 0.9, -1.1][:ndim])
    phase = sum(bi * c for bi, c in zip(b, coords, strict=True))
    growth = np.exp(sum(ai * c for ai, c in zip(a, coords, strict=True)))
    # f = exp(a·x) sin(b·x); ∂_i f and ∂_ij f in closed form via complex exponent z = a + i b
    z = a + 1j * b
    F = np.exp(sum(zi * c for zi, c in zip(z, coords, strict=True)))
    out = {}
    for m in multi_indices(ndim):
        out[m] = np.imag(np.prod([z[i] for i in m]) * F) if m else np.imag(F)
    assert np.allclose(out[()], growth * np.sin(phase))
    return out


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_observed_order_two_by_node_kind(ndim):
    """max |D_m f − ∂^m f| over interior, face, edge and corner nodes falls like h²: the
    observed order log2(e_h / e_{h/2}) is within 0.2 of 2 for every m and every node kind."""
    sizes = {1: [21, 41, 81], 2: [17, 33, 65], 3: [9, 17, 33]}[ndim]
    errors = {}
    for n in sizes:
        g = Grid((0.1,) * ndim, (1.1, 0.9, 1.0)[:ndim], (n,) * ndim)
        exact = _smooth(g.coords)
        kind = g.boundary_count()
        for m in multi_indices(ndim):
            if not m:
                continue
            e = np.abs(g.derivative(m) @ exact[()] - exact[m])
            for k in range(ndim + 1):
                errors.setdefault((m, k), []).append(e[kind == k].max())
    orders = {key: np.log2(np.array(v[:-1]) / np.array(v[1:])) for key, v in errors.items()}
    print({key: o.round(3).tolist() for key, o in orders.items()})
    bad = {key: o.round(3).tolist() for key, o in orders.items() if abs(o[-1] - 2) > 0.2}
    assert not bad, f"observed orders (m, node kind) -> per refinement: {bad}"


def test_periodic_fourier_symbols():
    """On a periodic direction D_1 sin(kx) = (sin kh / h) cos(kx) and
    D_2 sin(kx) = −((2 − 2 cos kh)/h²) sin(kx) exactly, for every resolvable k; the spectral
    (modified wavenumber) error of D_1 relative to k is (kh)²/6 to leading order."""
    n, length = 32, 2 * np.pi
    g = Grid((0.0,), (length,), (n,), (True,))
    (x,) = g.coords
    (h,) = g.h
    assert h == pytest.approx(length / n) and x[-1] < length - h / 2
    for k in range(1, n // 2):
        d1 = g.derivative((0,)) @ np.sin(k * x)
        d2 = g.derivative((0, 0)) @ np.sin(k * x)
        assert np.abs(d1 - np.sin(k * h) / h * np.cos(k * x)).max() < 1e-12 * n
        assert np.abs(d2 + (2 - 2 * np.cos(k * h)) / h**2 * np.sin(k * x)).max() < 1e-10 * n**2
    rel = 1 - np.sin(h) / h
    assert rel == pytest.approx(h**2 / 6, rel=1e-2)


def test_periodic_order_two():
    """Observed order 2 of D_1 and D_2 on exp(sin x) along a periodic direction."""
    errs = {1: [], 2: []}
    for n in (16, 32, 64):
        g = Grid((0.0,), (2 * np.pi,), (n,), (True,))
        (x,) = g.coords
        f = np.exp(np.sin(x))
        errs[1].append(np.abs(g.derivative((0,)) @ f - np.cos(x) * f).max())
        f2 = (np.cos(x) ** 2 - np.sin(x)) * f
        errs[2].append(np.abs(g.derivative((0, 0)) @ f - f2).max())
    orders = {k: np.log2(np.array(v[:-1]) / np.array(v[1:])) for k, v in errs.items()}
    assert all(abs(o[-1] - 2) < 0.2 for o in orders.values()), f"orders {orders}"


def test_mixed_is_product_and_csr():
    g = Grid((0.0, 0.0, 0.0), (1.0, 2.0, 3.0), (4, 5, 6), (False, True, False))
    d = g.derivative((0, 2))
    assert d.format == "csr"
    diff = g.derivative((0,)) @ g.derivative((2,)) - d
    assert abs(diff).max() < 1e-12
    assert abs(g.derivative((2, 0)) - d).max() == 0


def test_where_faces_edges_corners_and_subrectangle():
    g = Grid((0.0, 0.0, 1.0), (2.0, 1.0, 2.0), (5, 6, 7))
    x1, x2, x3 = g.coords
    face = g.where(x3="max")
    assert len(face) == 5 * 6 and np.all(x3[face] == 2.0)
    edge = g.where(x1="min", x3="max")
    assert len(edge) == 6
    corner = g.where(x1="min", x2="max", x3="max")
    assert len(corner) == 1 and (x1[corner], x2[corner], x3[corner]) == (0.0, 1.0, 2.0)
    patch = g.where(x3="max", x1=(0.5, 1.5), x2=lambda t: t < 0.5)
    assert len(patch) == 3 * 3
    assert np.all((x1[patch] >= 0.5) & (x1[patch] <= 1.5) & (x2[patch] < 0.5))
    counts = np.bincount(g.boundary_count())
    assert counts.tolist() == [3 * 4 * 5, 2 * (3 * 4 + 3 * 5 + 4 * 5), 4 * (3 + 4 + 5), 8]
    assert len(g.interior()) == 3 * 4 * 5
    assert g.mask(face).sum() == len(face)


def test_validation_errors():
    with pytest.raises(ValueError, match="at least 4"):
        Grid((0.0, 0.0), (1.0, 1.0), (3, 8))
    with pytest.raises(ValueError, match="at least 3"):
        Grid((0.0,), (1.0,), (2,), (True,))
    with pytest.raises(ValueError, match="must exceed"):
        Grid((1.0,), (1.0,), (5,))
    with pytest.raises(ValueError, match="entries"):
        Grid((0.0, 0.0), (1.0,), (5, 5))
    with pytest.raises(ValueError, match="dimension"):
        Grid((0.0,) * 4, (1.0,) * 4, (5,) * 4)
    g = Grid((0.0, 0.0), (1.0, 1.0), (5, 5), (False, True))
    with pytest.raises(ValueError, match="order ≤ 2"):
        g.derivative((0, 0, 1))
    with pytest.raises(ValueError, match="periodic"):
        g.where(x2="min")
    with pytest.raises(ValueError, match="unknown coordinate"):
        g.where(x3="min")
    with pytest.raises(ValueError, match="order 3"):
        diff_matrix_1d(5, 0.1, 3)


# -- graded grids (Grid with nodes): the shell's θ-grid of Section 3.3 -----------------------
GRADED = np.concatenate([[0.0], np.cumsum([1, 1, 2, 3, 4, 4, 3, 2, 1, 1])]) / 22.0


def test_node_stencils_equal_the_uniform_ones_on_uniform_nodes():
    x = np.linspace(0.0, 1.5, 7)
    for order in (1, 2):
        diff = diff_matrix_nodes(x, order) - diff_matrix_1d(7, 0.25, order)
        assert abs(diff).max() < 1e-12


@pytest.mark.parametrize("order", [1, 2])
def test_node_stencils_are_exact_on_quadratics_not_cubics(order):
    D = diff_matrix_nodes(GRADED, order)
    x = GRADED
    exact = {1: (2 * x, 3 * x**2), 2: (2 + 0 * x, 6 * x)}[order]
    assert np.abs(D @ x**2 - exact[0]).max() < 1e-9
    assert np.abs(D @ x**3 - exact[1]).max() > 1e-3


def test_node_first_derivative_is_second_order_on_a_graded_grid():
    """Refining a graded grid by halving every spacing: ∂ converges at order 2 (∂² at order 1
    where the spacing jumps: the three-point stencil's (h₊ − h₋)u'''/3)."""
    err = []
    for k in (1, 2, 4, 8):
        x = np.concatenate([[0.0], np.cumsum(np.repeat(np.diff(GRADED), k))]) / k
        err.append(np.abs(diff_matrix_nodes(x, 1) @ np.sin(3 * x) - 3 * np.cos(3 * x)).max())
    orders = np.log2(np.array(err[:-1]) / np.array(err[1:]))
    assert np.all(np.abs(orders - 2) < 0.2), orders


def test_node_grid_mixed_derivative_is_the_kronecker_product():
    g = graded_grid((GRADED, np.linspace(-1.0, 2.0, 5)))
    X, Y = g.coords
    assert np.abs(g.derivative((0, 1)) @ (X**2 * Y**2) - 4 * X * Y).max() < 1e-9


@pytest.mark.parametrize("toward", ["lo", "hi", "both"])
def test_geometric_nodes_grade_by_the_ratio_toward_the_named_ends(toward):
    x = geometric_nodes(-1.0, 2.0, 8, 4.0, toward)
    h = np.diff(x)
    assert x.size == 9 and x[0] == -1.0 and abs(x[-1] - 2.0) < 1e-15 and np.all(h > 0)
    assert abs(h.max() / h.min() - 4.0) < 1e-12
    small = {"lo": [0], "hi": [-1], "both": [0, -1]}[toward]
    assert np.allclose(h[small], h.min())
    assert np.array_equal(geometric_nodes(0.0, 1.0, 4, 1.0, "lo"), np.linspace(0, 1, 5))


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("graded", [False, True])
def test_fourth_order_stencils_exact_on_quartics_and_fourth_order(order, graded):
    """Accuracy 4 (the generated stencils, or Lagrange weights on graded nodes): every row is
    exact on polynomials of degree ≤ 4, and the error on a smooth function falls at least 16×
    per halving at every node kind (interior, the closures at and next to the ends)."""
    def nodes(n):
        x = np.linspace(0.0, 1.0, n)
        return x + 0.1 * np.sin(np.pi * x) / np.pi if graded else x  # smoothly graded

    def matrix(x):
        if graded:
            return diff_matrix_nodes(x, order, accuracy=4)
        return diff_matrix_1d(x.size, x[1] - x[0], order, accuracy=4)

    x = nodes(11)
    for k in range(5):
        exact = (k * x ** (k - 1) if order == 1 else k * (k - 1) * x ** max(k - 2, 0)) if k else 0
        assert np.abs(matrix(x) @ x**k - exact).max() < 1e-9 * (1 + np.abs(exact).max())
    errors = []
    for n in (21, 41, 81):
        x = nodes(n)
        f, exact = np.sin(3 * x), (3 * np.cos(3 * x) if order == 1 else -9 * np.sin(3 * x))
        err = np.abs(matrix(x) @ f - exact)
        errors.append([err[0], err[1], err[n // 2]])
    orders = np.log2(np.array(errors[1]) / np.array(errors[2]))
    # (the 6-node closures of ∂² are fifth order at the ends: measured 4.99)
    assert abs(orders[2] - 4) < 0.3 and np.all(orders > 3.7), f"orders (end, next, mid) {orders}"


def test_chebyshev_derivatives_and_weights_are_exact_on_polynomials_of_degree_n_minus_1():
    """The collocation matrices differentiate, and Clenshaw-Curtis integrates, the interpolant
    through all n Lobatto nodes: exact for degree n - 1, on any interval."""
    from model.core import chebyshev

    x = chebyshev.nodes(-0.3, 1.7, 12)
    p = np.polynomial.Polynomial(np.linspace(1.0, -2.0, 12))  # degree 11
    for order in (0, 1, 2):
        D = chebyshev.differentiation_matrix(x, order)
        assert np.allclose(D @ p(x), p.deriv(order)(x), rtol=0, atol=1e-9 * np.abs(p(x)).max())
    w = chebyshev.clenshaw_curtis_weights(x)
    assert w @ p(x) == pytest.approx(p.integ()(1.7) - p.integ()(-0.3), rel=1e-12)
    assert w @ np.exp(x) == pytest.approx(np.exp(1.7) - np.exp(-0.3), rel=1e-12)  # spectral


def test_collocation_grids_need_the_lobatto_nodes():
    from model.core import chebyshev
    from model.core.fd import SPECTRAL

    good = chebyshev.nodes(0.0, 1.0, 9)
    grid = Grid((0.0,), (1.0,), (9,), nodes=(good,), accuracy=SPECTRAL)
    assert np.allclose(grid.derivative((0, 0)) @ good**3, 6 * good)
    with pytest.raises(ValueError, match="Lobatto"):
        Grid((0.0,), (1.0,), (9,), accuracy=SPECTRAL)  # uniform nodes
    with pytest.raises(ValueError, match="Lobatto"):
        chebyshev.differentiation_matrix(np.linspace(0.0, 1.0, 9), 1)


def test_sine_map_half_is_the_first_half_of_the_full_map():
    from model.core.fd import sine_map
    from model.core.quadrature import axis_weights

    x, jac = sine_map(0.0, 2.0, 17, 0.8)
    half, half_jac = sine_map(0.0, 1.0, 9, 0.8, half=True)
    assert np.allclose(x[:9], half) and np.allclose(jac[:9] / 2, half_jac)
    errors = []
    for n in (17, 33, 65):
        nodes, jacobian = sine_map(0.0, 1.0, n, 0.8)
        errors.append(abs(axis_weights(nodes, 4, jacobian) @ np.exp(nodes) - (np.e - 1)))
    assert errors[1] / errors[2] > 12  # fourth order in the mapped variable
