"""Manufactured solutions: every generated operator converges at the order of its stencils.

For each case, smooth analytic fields (products of sin/cos/exp, nonzero on the boundaries) are
sampled on a sequence of grids (spacing halved each time); the discrete residual
(`model.core.operator.DiscreteOperator.residual`: generated code on finite-difference jets) is
compared with the residual of the *symbolic* equation set applied to the same fields
(``subs`` + ``doit``, evaluated by `sympy.lambdify`). The max error is measured separately on
the interior nodes, on the boundary nodes of each kind (face, edge, corner) for the interior
equations, and on each boundary's face nodes of each kind for the boundary rows. The observed
order log2(e_h / e_{h/2}) on the two finest grids must be within 0.2 of 2 for the second-order
stencils, within 0.3 of 4 for the fourth-order ones (cases labelled p4: the kinetic membrane,
the default equations); the failure message lists every measured order. Chebyshev
collocation (label spectral) has no order: its errors must fall by 1e4 and end below 1e-8. A
row whose error is at rounding level on every grid (a Dirichlet row, u itself) is reported as
exact. The fields
have no symmetry at the boundaries (a field even about a face makes the leading one-sided
error vanish there and shows third order).
"""

from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass, field

import numpy as np
import pytest
import sympy as sp

from derivations.generate import TARGETS
from derivations.jet import EquationSet
from derivations.readings import READINGS as MEMBRANE_READINGS
from model.core import chebyshev
from model.core.fd import SPECTRAL, Grid
from model.core.operator import DiscreteOperator

KIND = {2: ("interior", "face", "corner"), 3: ("interior", "face", "edge", "corner")}


@dataclass(frozen=True)
class Case:
    """A generated operator on a box with manufactured fields and parameter values.

    fields(x1, ..., xn) -> one SymPy expression per unknown; faces: boundary name -> tuple of
    `Grid.where` conditions (dicts) of the faces where that boundary's rows hold; intervals:
    number of grid intervals per direction on the coarsest grid (doubled twice);
    interior_faces: where the interior (and extra) rows are evaluated (default: all nodes).
    """

    target: str
    lower: tuple
    upper: tuple
    intervals: tuple
    fields: object
    params: dict
    faces: dict
    periodic: tuple = ()
    label: str = ""
    extras: tuple = field(default=())
    interior_faces: tuple = ({},)
    accuracy: int = 2  # of the finite differences (`model.core.fd`): the order expected

    @property
    def id(self):
        return self.target + (f"-{self.label}" if self.label else "")


def _faces(*names):
    return {n: ({n.split("_")[0]: n.split("_")[1]},) for n in names}


MEMBRANE_PARAMS = dict(
    Lambda=2.0, mu=1.5, rho=0.5, g=1.0, V=0.7, nu_F=0.3, c=0.1, r0=1.0, l=2.0, tau0=0.2,
    tau_max=0.4,
)
MEMBRANE_FACES = {
    "T0": ({"x2": "min"},),
    "Tmax": ({"x2": "max"},),
    "free": ({"x1": "min"}, {"x1": "max"}),
}


def _membrane_fields(x1, x2):
    return (
        1 + 0.3 * sp.sin(x1 + 0.4) * sp.cos(x2 + 0.3),
        0.8 + 0.2 * sp.exp(0.3 * x1) * sp.sin(2 * x2 + 1),
    )


def _cylinder_field(x, t, r):
    return (sp.exp(0.5 * x) * sp.cos(t + 0.4) * r**2 + sp.sin(x + r) + sp.sin(2 * t) * r,)


CASES = [
    Case(
        "verify_laplace_sphere",
        (np.pi / 6, 0.0),
        (5 * np.pi / 6, 2 * np.pi),
        (16, 48),
        lambda t, p: (sp.exp(sp.sin(t)) * (1.5 + sp.cos(p)) + sp.cos(2 * t) * sp.sin(2 * p),),
        dict(R=1.3, k=0.7, alpha=0.4),
        _faces("x1_min", "x1_max"),
        periodic=(False, True),
    ),
    Case(
        "verify_navier_polar",
        (1.0, 0.0),
        (2.0, np.pi / 2),
        (16, 16),
        lambda r, t: (
            sp.exp(0.5 * r) * sp.cos(t + 0.3) + 0.3 * r * t,
            sp.sin(r + 0.2) * sp.cos(2 * t + 0.5) + 1,
        ),
        dict(lam=1.7, mu=0.9),
        _faces("x1_min", "x1_max", "x2_min", "x2_max"),
    ),
    Case(
        "verify_friction",
        (0.0, -0.5),
        (1.0, 1.0),
        (16, 16),
        lambda x, y: (1.2 + sp.sin(x + 2 * y), sp.exp(0.5 * x) * sp.cos(y) + 0.5),
        dict(mu=1.3, nu_F=0.6),
        _faces("x1_min", "x1_max", "x2_min", "x2_max"),
        extras=("tangential_speed",),
    ),
    Case(
        "verify_laplace_cylinder",
        (-1.0, 0.0, 0.5),
        (1.0, 2 * np.pi, 1.0),
        (12, 12, 12),
        _cylinder_field,
        dict(k=0.8),
        _faces("x1_min", "x1_max", "x3_min", "x3_max"),
        periodic=(False, True, False),
        label="periodic",
    ),
    Case(
        "verify_laplace_cylinder",
        (-1.0, 0.0, 0.5),
        (1.0, 1.0, 1.0),
        (12, 12, 12),
        _cylinder_field,
        dict(k=0.8),
        _faces("x1_min", "x1_max", "x3_min", "x3_max"),
        label="sector",
    ),
]
for _variant in MEMBRANE_READINGS:  # every reading of the tangential operator, kinetic
    CASES.append(
        Case(
            f"membrane_{_variant}_kinetic",
            (0.0, -np.pi / 2),
            (MEMBRANE_PARAMS["l"], 0.0),
            (16, 16),
            _membrane_fields,
            MEMBRANE_PARAMS,
            MEMBRANE_FACES,
            extras=("derived_balance_friction", "eq10_sqrt2_friction"),
        )
    )
for _variant in ("derived", "printed"):
    CASES.append(
        Case(
            f"membrane_{_variant}",
            (0.0, -np.pi / 2),
            (MEMBRANE_PARAMS["l"], 0.0),
            (16, 16),
            _membrane_fields,
            MEMBRANE_PARAMS,
            MEMBRANE_FACES,
            extras=("f3",),
        )
    )
    CASES.append(  # Chebyshev collocation on the default equations
        Case(
            f"membrane_{_variant}_kinetic",
            (0.0, -np.pi / 2),
            (MEMBRANE_PARAMS["l"], 0.0),
            (4, 4),
            _membrane_fields,
            MEMBRANE_PARAMS,
            MEMBRANE_FACES,
            extras=("derived_balance_friction", "f3", "strain_12"),
            label="spectral",
            accuracy=SPECTRAL,
        )
    )
    CASES.append(  # the fourth-order scheme on the default equations
        Case(
            f"membrane_{_variant}_kinetic",
            (0.0, -np.pi / 2),
            (MEMBRANE_PARAMS["l"], 0.0),
            (16, 16),
            _membrane_fields,
            MEMBRANE_PARAMS,
            MEMBRANE_FACES,
            extras=("derived_balance_friction", "f3", "strain_12"),
            label="p4",
            accuracy=4,
        )
    )
    # both branches of the regularisation: |u| > eps everywhere, and |u| < eps everywhere
    for eps, label in ((0.05, "slip"), (50.0, "eps")):
        CASES.append(
            Case(
                f"membrane_{_variant}_regularised",
                (0.0, -np.pi / 2),
                (MEMBRANE_PARAMS["l"], 0.0),
                (16, 16),
                _membrane_fields,
                {**MEMBRANE_PARAMS, "eps": eps},
                MEMBRANE_FACES,
                label=label,
            )
        )


FOUNDATION_PARAMS = dict(
    lam_bar=1.2, mu_bar=0.8, Lambda=1.5, mu=1.1, h=0.3, a=1.0, nu_F=0.4, tau0=0.2, tau_max=0.5
)


def _foundation_fields(x, t, r):
    return (
        0.5 + sp.sin(x + 0.3) * sp.cos(t + 0.8) * r,
        0.3 + 0.4 * sp.exp(0.5 * x) * sp.sin(2 * t + 0.7) * r**2,
        -0.6 + 0.2 * sp.cos(x * r + 0.1) + 0.1 * sp.sin(t + 0.5),
    )


CASES.append(
    Case(
        "foundation",
        (-1.0, -np.pi, 0.6),
        (1.0, np.pi, FOUNDATION_PARAMS["a"]),
        (12, 12, 12),
        _foundation_fields,
        FOUNDATION_PARAMS,
        {
            "outer_free": ({"x3": "max"},),
            "dirichlet": ({"x3": "min"}, {"x1": "min"}, {"x1": "max"}),
        },
        periodic=(False, True, False),
        extras=("shear_squared", "stress_squared"),
    )
)
for _case in ("bonded", "limiting"):
    for _variant in ("derived", "printed"):
        CASES.append(
            Case(
                f"shell_{_case}_{_variant}",
                (-1.0, -np.pi / 2, 0.6),
                (1.0, 0.0, FOUNDATION_PARAMS["a"]),
                (12, 12, 12),
                _foundation_fields,
                FOUNDATION_PARAMS,
                {
                    "T0": ({"x2": "min", "x3": "max"},),
                    "Tmax": ({"x2": "max", "x3": "max"},),
                    "free": ({"x1": "min", "x3": "max"}, {"x1": "max", "x3": "max"}),
                },
                extras=("friction_indicator",),
                interior_faces=({"x3": "max"},),
            )
        )

CASES_BY_ID = {c.id: c for c in CASES}


@functools.cache
def equation_set(target):
    return TARGETS[target][1]()


def _grid(case, refinement):
    periodic = case.periodic or (False,) * len(case.lower)
    shape = tuple(
        m * 2**refinement + (0 if p else 1) for m, p in zip(case.intervals, periodic, strict=True)
    )
    nodes = ()
    if case.accuracy == SPECTRAL:
        nodes = tuple(chebyshev.nodes(lo, hi, n)
                      for lo, hi, n in zip(case.lower, case.upper, shape, strict=True))
    return Grid(case.lower, case.upper, shape, periodic, nodes, accuracy=case.accuracy)


@functools.cache
def exact_residual(target, fields, params, key):
    """Row ``key`` of ``target``'s symbolic equations applied to ``fields`` with the parameter
    values ``params`` ((name, value) pairs), as a numpy function of the coordinates: shared
    by the cases that differ only in scheme or extras (spectral, p4). The values replace
    the parameters in one pass (``xreplace``; ``subs`` rebuilt the expression once per
    parameter, seconds per case, for the same expression up to rounding)."""
    eqs = equation_set(target)
    subs = dict(zip(eqs.unknowns, fields(*eqs.coords), strict=True))
    values = dict(params)
    expr = eqs.residuals()[key].subs(subs).doit().xreplace({s: values[s.name]
                                                             for s in eqs.params})
    return sp.lambdify(eqs.coords, expr, "numpy")


@functools.cache
def exact_functions(case_id):
    """(key -> numpy function of the coordinates: the symbolic residual on the fields,
    the fields as numpy functions)."""
    case = CASES_BY_ID[case_id]
    eqs = equation_set(case.target)
    keys = [(k, None) for k in eqs.keys("interior")]
    keys += [(k, b) for b in case.faces for k in eqs.keys(b)]
    keys += [(f"extra_{e}", None) for e in case.extras]
    params = tuple(sorted(case.params.items()))
    out = {(key, face): exact_residual(case.target, case.fields, params, key)
           for key, face in keys}  # face: the boundary a boundary row holds on (None: interior)
    field_fns = [sp.lambdify(eqs.coords, f, "numpy") for f in case.fields(*eqs.coords)]
    return out, field_fns


def measure_orders(case, refinements=3):
    """(errors, orders): (key, where, node kind) -> max errors per grid / observed orders."""
    module = importlib.import_module(f"model.generated.{case.target}")
    exact, field_fns = exact_functions(case.id)
    errors = {}
    for level in range(refinements):
        grid = _grid(case, level)
        op = DiscreteOperator(module, grid, case.params)
        x = grid.coords
        U = np.concatenate([np.broadcast_to(f(*x), x[0].shape) for f in field_fns])
        kind = grid.boundary_count()
        names = KIND[max(grid.ndim, 2)]
        groups = []
        for key, face in exact:
            for cond in case.interior_faces if face is None else case.faces[face]:
                where = ",".join(f"{k}={v}" for k, v in cond.items()) or "all"
                groups += [(key, face, where, grid.where(**cond))]
        for key, face, where, nodes in groups:
            discrete = op.residual(key, U, nodes)
            truth = np.broadcast_to(exact[key, face](*(c[nodes] for c in x)), nodes.shape)
            err = np.abs(discrete - truth)
            scale = 1 + np.abs(truth).max()
            for k in np.unique(kind[nodes]):
                sel = kind[nodes] == k
                errors.setdefault((key, where, names[k]), []).append((err[sel].max(), scale))
    orders = {}
    for label, es in errors.items():
        e = np.array([v for v, _ in es])
        if np.all(e < 1e-11 * np.array([s for _, s in es])):
            orders[label] = "exact"
        else:
            orders[label] = np.round(np.log2(e[:-1] / e[1:]), 3).tolist()
    return errors, orders


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_observed_order(case):
    """Every generated row, at every node kind, converges at the scheme's order: 2 ± 0.2 for
    the second-order stencils, 4 ± 0.3 for the fourth-order ones (on the finest pair)."""
    errors, orders = measure_orders(case)
    if case.accuracy == SPECTRAL:
        check_spectral(case, errors)
        return
    slack = 0.2 if case.accuracy == 2 else 0.3
    bad = {k: o for k, o in orders.items() if o != "exact" and abs(o[-1] - case.accuracy) > slack}
    report = "\n".join(f"  {k}: {o}" for k, o in sorted(orders.items()))
    assert not bad, (f"{case.id}: observed orders off {case.accuracy} by > {slack}: {bad}\n"
                     f"all orders:\n{report}")  # fmt: skip
    assert any(o != "exact" for o in orders.values()), f"{case.id}: nothing was measured"


def check_spectral(case, errors):
    """Collocation has no fixed order: on 5, 9, 17 Lobatto nodes per direction every row's
    error (relative to 1 + max|truth|) must fall by at least 1e4 and end below 1e-8 (the
    fields are entire: the error falls faster than any power of 1/n)."""
    bad = {}
    for label, es in errors.items():
        e = np.array([v / scale for v, scale in es])
        if not (e[-1] < 1e-8 and (e[-1] < 1e-13 or e[0] / e[-1] > 1e4)):
            bad[label] = e.tolist()
    assert not bad, f"{case.id}: collocation errors not spectrally small: {bad}"
    assert errors, f"{case.id}: nothing was measured"


@pytest.mark.slow  # builds every target's equations: 3.6 s
def test_every_generated_target_has_a_case():
    """No generated operator escapes the manufactured-solution check."""
    operators = {name for name, (_, build) in TARGETS.items() if isinstance(build(), EquationSet)}
    missing = sorted(operators - {c.target for c in CASES})
    assert not missing, f"generation targets without a manufactured case: {missing}"
