"""The stability stress suite (results/stress/; model/core/stress.py, model/membrane/stress.py,
model/foundation/stress.py).

On the default configuration (slow: about 1 and 2 minutes, made once per session by the
workflow with the regression test's products, tests/conftest.py) every scene ends in a checked
result or a named error, one row per scene, no value NaN or inf, and the known limits were
applied. On small sweeps (fast), each way a scene can end outside the two is recorded as such:
a traceback, a result off the belt equation, a ν_F falling with τ_max, a broken Ē/h
similarity, so that the slow test can fail."""

import copy
import math
import re

import numpy as np
import pandas as pd
import pytest
from conftest import load_config

from model.core.stress import NONE, OUTCOMES
from model.foundation import stress as foundation_stress
from model.membrane import stress as membrane_stress

CONFIG = load_config()
SCENES = {"membrane": membrane_stress.scenes, "foundation": foundation_stress.scenes}
VALUES = {"membrane": ["method", "nu_F", "nu_F_error", "asymptotic", "max_strain", "grids"],
          "foundation": ["grid", *foundation_stress.VALUES]}  # fmt: skip
NUMERIC = {"membrane": ["nu_F", "nu_F_error", "max_strain"],
           "foundation": list(foundation_stress.VALUES)}  # fmt: skip
SECTIONS = [pytest.param(s, marks=pytest.mark.products(f"stress/{s}")) for s in sorted(SCENES)]


@pytest.mark.slow
@pytest.mark.parametrize("section", SECTIONS)
def test_every_scene_ends_in_a_result_or_a_named_error(section, product_table):
    table = product_table(f"stress/{section}")
    third = table[~table["outcome"].isin(OUTCOMES)]
    assert third.empty, "scenes ending a third way:\n" + third.to_string()
    assert len(table) == len(list(SCENES[section](CONFIG))), "not one row per scene"
    assert not table.duplicated([c for c in ("sweep", "path", "value") if c in table]).any()
    errors = table[table["outcome"] != "result"]
    assert (errors["message"] != NONE).all(), "an error row without its message"


@pytest.mark.slow
@pytest.mark.parametrize("section", SECTIONS)
def test_a_value_is_a_finite_number_or_none(section, product_table):
    """A result's values are finite numbers; an error row has none (the text ``none``)."""
    table = product_table(f"stress/{section}")
    done = table["outcome"] == "result"
    assert (table.loc[~done, VALUES[section]] == NONE).all().all()
    values = table.loc[done, NUMERIC[section]].astype(float).to_numpy()
    assert np.isfinite(values).all()
    assert not re.search(r"\b(nan|inf)\b", table.to_csv(index=False), re.IGNORECASE)


@pytest.mark.slow
@pytest.mark.products("stress/membrane")
def test_membrane_results_passed_the_known_limits(product_table):
    """Every 2-D result at c = 0 was compared with the belt equation, every result at c = 0
    and ϱ = 0 with the capstan value, and every τ_max sweep with two results or more checked
    for monotony; each check was applied somewhere."""
    t = product_table("stress/membrane")
    done = t[t["outcome"] == "result"]
    cylinder = done[(done["c"] == 0) & (done["method"] == "2d")]
    capstan = done[(done["c"] == 0) & (done["rho"] == 0)]
    tau = done[done["sweep"].isin(membrane_stress.MONOTONE_SWEEPS)]
    for rows, check in ((cylinder, "belt"), (capstan, "capstan"), (tau, "monotone_tau_max")):
        assert len(rows) and rows["checks"].str.contains(check).all(), check


@pytest.mark.slow
@pytest.mark.products("stress/foundation")
def test_foundation_results_passed_their_checks(product_table):
    t = product_table("stress/foundation")
    done = t[t["outcome"] == "result"]
    for check in foundation_stress.CHECKS:
        assert done["checks"].str.contains(check).all(), check
    assert done["checks"].str.contains("similarity").sum() >= 2


# -- small sweeps: the suite records what it exists to find ---------------------------------

def small_membrane(**sweeps) -> dict:
    """The config with one 2-D path at c = 0, the coarsest grids and ``sweeps`` only."""
    cfg = copy.deepcopy(CONFIG)
    cfg["membrane"]["numerics"].update(grids=[[7, 5], [13, 9], [25, 17]], max_refinements=0)
    cfg["stress"]["membrane"] = {"paths": {"2d_cylinder": {"c": 0.0, "belt_at_c0": False}},
                                 "sweeps": sweeps, "capstan_tau_max": [], "grids": [], "c": []}
    return cfg


def test_small_membrane_sweep_checks_each_result_against_the_belt_equation():
    t = membrane_stress.membrane(small_membrane(tau_max=[1.05, 1.5, 2.0]))
    assert list(t["outcome"]) == ["InadmissibleScene", "result", "result"]
    assert (t["checks"][1:] == "belt; monotone_tau_max").all()
    assert "nu_F = " in t["message"][0]


def test_a_traceback_is_recorded_as_such(monkeypatch):
    def broken(scene, plan):
        raise ZeroDivisionError("a bug")

    monkeypatch.setattr(membrane_stress, "nu_F_estimate", broken)
    t = membrane_stress.membrane(small_membrane(tau_max=[1.5]))
    assert list(t["outcome"]) == ["traceback"] and t["message"][0] == "ZeroDivisionError: a bug"


def test_a_result_off_the_belt_equation_fails_its_check(monkeypatch):
    real = membrane_stress.nu_F_by_belt
    monkeypatch.setattr(membrane_stress, "nu_F_by_belt", lambda scene: real(scene) + 1e-3)
    t = membrane_stress.membrane(small_membrane(tau_max=[1.5]))
    assert list(t["outcome"]) == ["failed_check"] and t["message"][0].startswith("belt:")


def test_a_nu_F_falling_with_tau_max_fails_monotony():
    t = pd.DataFrame({"path": "p", "sweep": "tau_max", "tau_max": [1.5, 2.0, 3.0],
                      "outcome": "result", "nu_F": ["0.2", "0.4", "0.3"], "checks": NONE,
                      "message": NONE})  # fmt: skip
    membrane_stress.check_monotone(t)
    assert list(t["outcome"]) == ["result", "failed_check", "failed_check"]
    assert t["checks"][0] == "monotone_tau_max" and "monotone" in t["message"][1]


def test_the_similarity_check_fails_on_a_displacement_that_does_not_scale():
    """h = 1e-4 against Ē = 100 (the paper's Ē/h = 1e4 times 10): the same displacement and
    a tenth of the shear resultant pass; a displacement 1e-6 off fails both rows."""
    def table(displacement):
        return pd.DataFrame({
            "sweep": ["h", "E_bar"], "h": [1e-4, 1e-3], "E_bar": [10.0, 100.0],
            "outcome": "result", "displacement_l2": ["8e-06", displacement],
            "shear_resultant": ["7e-05", "7e-04"], "checks": NONE, "message": NONE})  # fmt: skip

    good, bad = table("8e-06"), table(repr(8e-06 * (1 + 1e-6)))
    foundation_stress.check_similarity(good)
    foundation_stress.check_similarity(bad)
    assert (good["checks"] == "similarity").all() and (good["outcome"] == "result").all()
    assert (bad["outcome"] == "failed_check").all()


def test_a_grid_the_force_balance_refuses_is_refined():
    """A scene refused on the first grid of ``refinement`` (ResolutionError: the force
    balance) is solved on the next, and the row says so; the grid sweep solves its own
    grids."""
    cfg = copy.deepcopy(CONFIG)
    small = dict(n_x_contact=4, n_theta_contact=12, n_r=None, foundation_stretch=[2.0, 4.0],
                 theta_width=0.05, balance_rtol=0.2)  # fmt: skip
    cfg["foundation"]["numerics"].update(small)
    cfg["stress"]["foundation"] = {"refinement": [{"n_theta_contact": 3}, {}],
                                   "sweeps": {"E_bar": [10.0]}, "grids": [{"n_r": 4}]}
    t = foundation_stress.foundation(cfg)
    assert list(t["sweep"]) == ["E_bar", "grids"]
    assert t["outcome"][0] == "result" and t["grid"][0] == "9x33x7"
    assert t["message"][0].startswith("refined: E_bar = 10.0: ") and "balance" in t["message"][0]
    assert math.isfinite(float(t["displacement_l2"][0]))


@pytest.mark.parametrize("section", sorted(SCENES))
def test_the_scenes_do_not_depend_on_the_order_of_the_configuration_keys(section):
    """A job's configuration file (results/config/<job>.json) sorts its keys: the table the
    workflow wrote once came out in another row order than the one from config/config.yaml."""
    def reversed_keys(value):
        if isinstance(value, dict):
            return {k: reversed_keys(value[k]) for k in reversed(list(value))}
        return [reversed_keys(v) for v in value] if isinstance(value, list) else value

    assert list(SCENES[section](reversed_keys(CONFIG))) == list(SCENES[section](CONFIG))
