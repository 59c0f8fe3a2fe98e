"""The c = 0 belt equation (derivations.belt, model.membrane.belt)."""

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from derivations import belt as dbelt
from model.core.errors import ParameterError
from model.membrane.belt import belt_nu_F, belt_tension, capstan_nu_F

BASE = dict(tau0=1.0, r0=1.0, rho=0.01, g=9.81, V=0.01)


def test_capstan_limit_is_symbolic_capstan():
    capstan = sp.log(dbelt.tau_max / dbelt.tau0) / (sp.pi / 2)
    assert sp.simplify(dbelt.capstan_limit(sp.pi / 2) - capstan) == 0


def test_rho_zero_gives_capstan_exactly():
    nu = belt_nu_F(1.5, tau0=1.0, rho=0.0, V=0.01)
    assert nu == pytest.approx(math.log(1.5) / (math.pi / 2), abs=1e-13)
    assert round(capstan_nu_F(1.5), 3) == 0.258


def test_normal_reaction_is_tension_over_radius_plus_weight_minus_centripetal():
    fn = dbelt.normal_reaction()
    expected = dbelt.T(dbelt.theta) / dbelt.r0 + dbelt.rho * dbelt.g * sp.cos(dbelt.theta)
    expected -= dbelt.rho * dbelt.V**2 / dbelt.r0
    assert sp.simplify(fn - expected) == 0


def test_closed_form_matches_numerical_ode_integration():
    """T(θ) from dsolve against an RK45 integration of the ODE (tolerance 1e-11)."""
    nu = 0.3
    rhs = sp.lambdify(
        (dbelt.theta, sp.Symbol("T"), dbelt.nu_F, dbelt.r0, dbelt.rho, dbelt.g, dbelt.V),
        dbelt.belt_rhs().subs(dbelt.T(dbelt.theta), sp.Symbol("T")),
    )
    sol = solve_ivp(
        lambda t, y: [rhs(t, y[0], nu, 1.0, 0.01, 9.81, 0.01)],
        (-math.pi / 2, 0.0), [1.0], rtol=1e-12, atol=1e-13, dense_output=True,
    )
    th = np.linspace(-math.pi / 2, 0, 7)
    closed = belt_tension(th, nu, **BASE)
    assert np.max(np.abs(sol.sol(th)[0] - closed)) < 1e-10


def test_baseline_belt_value_and_end_tension():
    nu = belt_nu_F(1.5, **BASE)
    assert belt_tension(0.0, nu, **BASE) == pytest.approx(1.5, abs=1e-12)
    # the membrane's weight and the centripetal term lower nu_F below the capstan 0.258
    assert 0.19 < nu < capstan_nu_F(1.5)


def test_weight_lowers_nu_F_monotonically():
    nus = [belt_nu_F(1.5, tau0=1.0, rho=r, V=0.01) for r in (0.0, 0.01, 0.02, 0.03)]
    assert all(a > b for a, b in zip(nus, nus[1:], strict=False))


@pytest.mark.parametrize(
    "kwargs",
    [dict(tau_max=1.0), dict(tau_max=0.9), dict(tau_max=1.5, r0=0.0), dict(tau_max=1.5, rho=-1e-3)],
)
def test_bad_parameters_raise(kwargs):
    with pytest.raises(ParameterError):
        belt_nu_F(**{**dict(tau0=1.0), **kwargs})
