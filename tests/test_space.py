"""derivations.space against closed forms: Cartesian, cylindrical and spherical coordinates."""

import itertools

import pytest
import sympy as sp
from symbolic_checks import vanishes_at_random_points

from derivations.space import Space

x1, x2, x3 = sp.symbols("x1 x2 x3", real=True)


def cartesian():
    return Space([x1, x2, x3], (x1, x2, x3))


def cylindrical():
    """(r, theta, z) = (x1, x2, x3)."""
    return Space([x1 * sp.cos(x2), x1 * sp.sin(x2), x3], (x1, x2, x3))


def spherical():
    """(r, theta, phi) = (x1, x2, x3), theta the polar angle."""
    return Space(
        [x1 * sp.sin(x2) * sp.cos(x3), x1 * sp.sin(x2) * sp.sin(x3), x1 * sp.cos(x2)],
        (x1, x2, x3),
    )


def christoffel_dict(space):
    """The nonzero Gamma^k_ij as {(k, i, j): value}."""
    return {
        (k, i, j): space.christoffel[k][i][j]
        for k, i, j in itertools.product(range(3), repeat=3)
        if space.christoffel[k][i][j] != 0
    }


def test_cartesian():
    s = cartesian()
    assert s.metric == sp.eye(3)
    assert christoffel_dict(s) == {}


def test_cylindrical():
    s = cylindrical()
    r = x1
    assert s.metric == sp.diag(1, r**2, 1)
    # Gamma^r_thth = -r, Gamma^th_rth = Gamma^th_thr = 1/r, all others zero
    assert christoffel_dict(s) == {(0, 1, 1): -r, (1, 0, 1): 1 / r, (1, 1, 0): 1 / r}


def test_spherical():
    s = spherical()
    r, th = x1, x2
    assert s.metric == sp.diag(1, r**2, r**2 * sp.sin(th) ** 2)
    expected = {
        (0, 1, 1): -r,
        (0, 2, 2): -r * sp.sin(th) ** 2,
        (1, 0, 1): 1 / r,
        (1, 1, 0): 1 / r,
        (1, 2, 2): -sp.sin(th) * sp.cos(th),
        (2, 0, 2): 1 / r,
        (2, 2, 0): 1 / r,
        (2, 1, 2): sp.cos(th) / sp.sin(th),
        (2, 2, 1): sp.cos(th) / sp.sin(th),
    }
    got = christoffel_dict(s)
    assert got.keys() == expected.keys()
    assert all(sp.simplify(got[k] - v) == 0 for k, v in expected.items())


@pytest.mark.parametrize("make", [cartesian, cylindrical, spherical])
def test_riemann_of_flat_space_vanishes(make):
    R = make().riemann
    assert all(
        R[a][b][c][d] == 0 for a, b, c, d in itertools.product(range(3), repeat=4)
    )


# A polynomial Cartesian vector field U and symmetric tensor field S of the point Y = X(x).
Y1, Y2, Y3 = sp.symbols("Y1 Y2 Y3", real=True)
Y = (Y1, Y2, Y3)
U_CART = sp.Matrix([Y1**2 * Y2 + Y3, Y2 * Y3**2 - Y1, Y1 * Y3 + Y2**3])
S_CART = sp.Matrix(
    [
        [Y1 * Y2, Y3**2, Y1 + Y2 * Y3],
        [Y3**2, Y2**2 * Y1, Y3],
        [Y1 + Y2 * Y3, Y3, Y1**2 * Y3],
    ]
)


def _dual_basis(space):
    return [sum((space.metric_inv[j, k] * space.basis[k] for k in range(3)), sp.zeros(3, 1))
            for j in range(3)]


def _at(space, expr):
    return expr.subs(dict(zip(Y, space.X, strict=True)))


@pytest.mark.parametrize("make", [cylindrical, spherical])
def test_operators_agree_with_cartesian(make):
    """nabla_i u^j, nabla_i T^ij and the vector Laplacian are the Cartesian d_i U, div S and
    Delta U in components: u^j = g^j . U, T^ij = g^i . S g^j."""
    s = make()
    dual = _dual_basis(s)
    u = [dual[j].dot(_at(s, U_CART)) for j in range(3)]
    T = sp.Matrix(3, 3, lambda i, j: dual[i].dot(_at(s, S_CART) * dual[j]))

    grad = s.grad_vector(u)
    lap = s.vector_laplacian(u)
    div_T = s.divergence_contravariant(T)
    lap_cart = _at(s, sp.Matrix([sum(U_CART[a].diff(y, 2) for y in Y) for a in range(3)]))
    div_cart = _at(s, sp.Matrix([sum(S_CART[a, b].diff(Y[a]) for a in range(3))
                                 for b in range(3)]))
    div_mixed = s.divergence_mixed(T * s.metric)  # nabla_i T^i_j = g_jk nabla_i T^ik
    for j in range(3):
        for i in range(3):
            assert vanishes_at_random_points(
                grad[i, j] - dual[j].dot(_at(s, U_CART).diff(s.coords[i]))
            )
        assert vanishes_at_random_points(lap[j] - dual[j].dot(lap_cart))
        assert vanishes_at_random_points(div_T[j] - dual[j].dot(div_cart))
        lowered = sum(s.metric[j, k] * div_T[k] for k in range(3))
        assert vanishes_at_random_points(div_mixed[j] - lowered)
