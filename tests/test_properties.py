"""Properties the models promise, stated for generated inputs (Hypothesis), as Devito states its
numerics: a change of units, or scaling the forces and the fabric's density together, leaves
``infer`` unchanged; Ē and h scaled together leave the foundation's displacement unchanged;
the foundation's full solve is symmetric under x → −x; the belt equation at ϱ = 0 is the
capstan equation (1); and every reader of results/ refuses a generated corrupt table.

Kept to the edit–test tier: few examples where each is a solve (a 9 × 17 × 5 foundation grid,
about half a second), no deadline (a solve's time is not the property); derandomized, so
that every run tries the same examples (a failure reproduces, the tier's time is fixed) and
no example database is kept."""

import json
import math
import shutil
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from small_config import small_config

from docs.values import Results
from figures import figure4
from figures.common import run
from model.core.columns import NUMBER, column_kinds, kind_of
from model.core.errors import ConvergenceError, InadmissibleScene, ParameterError
from model.core.results import read_results_table
from model.experiment import rig
from model.experiment.inference import infer
from model.membrane import chart
from model.membrane.belt import NU_F_MAX, belt_nu_F, capstan_nu_F

REFERENCE = Path(__file__).parent / "reference"
settings.register_profile("project", derandomize=True, database=None, deadline=None)
settings.load_profile("project")
FAST = settings(max_examples=25)
SOLVES = settings(max_examples=2, suppress_health_check=[HealthCheck.too_slow])

measurements = st.builds(
    rig.Measurement,
    t0=st.floats(0.05, 5.0),
    tmax=st.tuples(st.floats(1.1, 2.5), st.floats(1.1, 2.5)),  # ratios, scaled below
    arc=st.floats(0.3, math.pi),
    width=st.floats(0.01, 0.1),
    density=st.floats(0.0, 0.2),
    r0=st.floats(0.02, 0.2),
)


def with_ratios(m: rig.Measurement) -> rig.Measurement:
    """``m`` with its T_max repeats read as ratios of T_0."""
    return replace(m, tmax=tuple(r * m.t0 for r in m.tmax))


def outcome(m: rig.Measurement):
    """The capstan and belt ν_F of ``m`` (means over the repeats), or the error the model
    raised."""
    try:
        return {k: e.mean for k, e in infer(m, resamples=10).items()}
    except (InadmissibleScene, ParameterError) as err:
        return type(err).__name__


@FAST
@given(measurements, st.floats(1e-3, 1e3))
def test_forces_and_density_scaled_together_leave_infer_unchanged(m, k):
    """T_0, T_max and ϱ_A times k: β = ϱ_A g r_0 w/T_0 and T_max/T_0 are unchanged."""
    m = with_ratios(m)
    scaled = replace(m, t0=k * m.t0, tmax=tuple(k * t for t in m.tmax), density=k * m.density)
    a, b = outcome(m), outcome(scaled)
    if isinstance(a, str) or isinstance(b, str):
        assert a == b
    else:
        assert a == pytest.approx(b, rel=1e-9, abs=1e-12)


@FAST
@given(st.floats(1e-4, 10.0), st.sampled_from([("m", 1.0), ("cm", 1e-2), ("mm", 1e-3)]))
def test_a_length_in_any_unit_is_the_same_length(metres, unit):
    """A length written in m, cm or mm (with an exponent, as repr writes it) is one length."""
    name, scale = unit
    assert rig.length("--radius", f"{metres / scale!r}{name}") == pytest.approx(metres,
                                                                              rel=1e-12)


@settings(max_examples=60)
@given(st.floats(1.0001, 20.0), st.floats(0.05, math.pi), st.floats(0.1, 10.0))
def test_the_belt_equation_at_zero_density_is_the_capstan_equation(tau_max, arc, tau0):
    """ϱ = 0: dT/dθ = ν_F T, so ν_F = ln(τ_max/τ₀)/θ, equation (1); beyond the root-find's
    bracket [0, NU_F_MAX] both refuse."""
    capstan = capstan_nu_F(tau_max * tau0, tau0, arc=arc)
    if capstan >= NU_F_MAX:
        with pytest.raises(InadmissibleScene, match="friction cannot raise the tension"):
            belt_nu_F(tau_max * tau0, tau0, 1.0, 0.0, 9.81, 0.0, arc=arc)
        return
    belt = belt_nu_F(tau_max * tau0, tau0, 1.0, 0.0, 9.81, 0.0, arc=arc)
    assert belt == pytest.approx(capstan, rel=1e-10)


# --- the foundation (Section 3.3), on a cheap grid -------------------------------------------

CFG = small_config()
CHEAP = {"n_theta_contact": 6, "n_r": 5, "balance_rtol": 1.0}


def solved(scene, **numerics):
    from model.foundation.contact import ContactSolver
    from model.foundation.products import numerics as configured

    try:
        return ContactSolver(scene, configured(CFG, "figure8", **CHEAP, **numerics)).solve()
    except ConvergenceError:
        assume(False)


def foundation_scene(nu_F: float, tau_max: float, E_bar: float):
    from model.foundation.products import base_scene

    return replace(base_scene(CFG), nu_F=nu_F, tau_max=tau_max, E_bar=E_bar)


@SOLVES
@given(st.floats(0.3, 3.0), st.floats(1.2, 3.0), st.floats(5.0, 50.0), st.floats(0.2, 5.0))
def test_e_bar_and_h_scaled_together_leave_u_unchanged(nu_F, tau_max, E_bar, k):
    """The shell rows are h times the membrane's and the foundation's traction is Ē times its
    response at Ē = 1: (h, Ē) → (k h, k Ē) leaves u unchanged."""
    scene = foundation_scene(nu_F, tau_max, E_bar)
    a = solved(scene)
    b = solved(replace(scene, h=k * scene.h, E_bar=k * E_bar))
    assert np.abs(a.u - b.u).max() <= 1e-8 * np.abs(a.u).max()
    assert np.array_equal(a.limiting, b.limiting)


@SOLVES
@given(st.floats(0.3, 3.0), st.floats(1.2, 3.0), st.floats(5.0, 50.0))
def test_the_full_foundation_solve_is_symmetric_under_x_to_minus_x(nu_F, tau_max, E_bar):
    """Solved for every load (not only the symmetric ones): u¹ odd and u², u³ even in x."""
    sol = solved(foundation_scene(nu_F, tau_max, E_bar), x_symmetric=False)
    where = {(round(x, 12), round(t, 12)): i for i, (x, t) in enumerate(zip(sol.x, sol.theta,
                                                                          strict=True))}
    mirror = np.array([where[(round(-x, 12), round(t, 12))]
                       for x, t in zip(sol.x, sol.theta, strict=True)])  # fmt: skip
    scale = np.abs(sol.u).max()
    assert np.abs(sol.u[0] + sol.u[0][mirror]).max() <= 1e-9 * scale
    assert np.abs(sol.u[1:] - sol.u[1:, mirror]).max() <= 1e-9 * scale
    assert np.array_equal(sol.limiting, sol.limiting[mirror])


# --- every reader refuses a corrupt table ----------------------------------------------------

BAD_NUMBERS = ["", " ", "nan", "NaN", "inf", "-inf", "Infinity", "none", "1.2.3", "abc", "0x"]
TABLES = ["figure4", "table1", "figure8", "stress/membrane", "chart/nodes", "values"]


def readers(table: str):
    """Every reader of results/ that reads ``table``, each a function of its path."""
    out = [lambda p: read_results_table(p, table)]
    if table == "chart/nodes":
        out.append(chart.read)
    if table in ("figure4", "table1", "figure8", "values"):
        out.append(lambda p: Results(p.parent).table(p.stem))
    if table == "figure4":
        def draw(p):
            scene = p.with_suffix(".json")
            scene.write_text(json.dumps({"membrane": {"scene": CFG["membrane"]["scene"]}}))
            run(figure4.draw, [str(p), str(p.with_suffix(".png")), "--config", str(scene)])

        out.append(draw)
    return out


@st.composite
def corrupt_tables(draw):
    """(table, its corrupt text, the row and column named, or None for a cut file)."""
    table = draw(st.sampled_from(TABLES))
    lines = (REFERENCE / f"{table}.csv").read_text().splitlines()
    header = lines[0].split(",")
    numeric = [j for j, c in enumerate(header) if kind_of(column_kinds(table), c) == NUMBER]
    if draw(st.booleans()):
        row = draw(st.integers(1, len(lines) - 1))
        j = draw(st.sampled_from(numeric))
        cells = lines[row].split(",")
        if len(cells) != len(header):  # a quoted comma: leave this row alone
            assume(False)
        cells[j] = draw(st.sampled_from(BAD_NUMBERS))
        lines[row] = ",".join(cells)
        return table, "\n".join(lines) + "\n", (row, header[j])
    text = "\n".join(lines) + "\n"
    cut = draw(st.integers(len(lines[0]) + 2, len(text) - 2))
    assume(text[cut - 1] != "\n")  # cut inside a line
    return table, text[:cut], None


@settings(max_examples=40)
@given(corrupt_tables())
def test_every_reader_refuses_a_generated_corrupt_table(case):
    table, text, where = case
    folder = Path(tempfile.mkdtemp())
    try:
        path = folder / f"{table.replace('/', '_')}.csv"  # the docs' readers: by its name
        path.write_text(text)
        for read in readers(table):
            with pytest.raises((ParameterError, SystemExit)) as refused:
                read(path)
            if refused.type is SystemExit:
                assert refused.value.code == 2
                continue
            message = str(refused.value)
            if where:
                row, column = where
                assert f"row {row} (line {row + 1}), column {column!r}" in message, message
            else:
                assert "truncated" in message or "fields" in message, message
    finally:
        shutil.rmtree(folder)
