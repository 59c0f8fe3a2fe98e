"""The Section 2.3 products' numerics (model.membrane.grid_sequence, model.membrane.products):
the plan from the config, the belt shortcut, Richardson and the asymptotic flag, refinement,
variants, Figures 6 and 7 as one scan."""

import copy
import warnings

import numpy as np
import pytest
import yaml

from model.core.errors import ConvergenceError, ParameterError
from model.core.products import compute
from model.membrane.belt import belt_nu_F
from model.membrane.estimates import in_asymptotic_range, richardson
from model.membrane.grid_sequence import Plan, nu_F_estimate, nu_F_on_grids, plan_from
from model.membrane.job_layout import variant_config
from model.membrane.scene import Numerics, Scene

warnings.filterwarnings("ignore", category=RuntimeWarning)
with open("config/config.yaml") as f:
    CONFIG = yaml.safe_load(f)


def test_richardson_order_and_error_on_an_exact_second_order_sequence():
    values = [1 + 4.0, 1 + 1.0, 1 + 0.25]  # nu = 1 + C h^2, h halved
    err, p = richardson(values)
    assert p == pytest.approx(2.0) and err == pytest.approx(0.25)
    assert in_asymptotic_range(values)


def test_an_order_above_the_schemes_estimates_the_error_with_the_schemes():
    """ν = 1 + h³ (observed order 3) gets the error |ν_h − ν_2h|/(2² − 1), not /(2³ − 1): an
    order above 2 is pre-asymptotic, and with it the estimate fell short of the true error
    at c = 0 (3.20e-6 against 3.32e-6 from the belt equation)."""
    values = [1 + 1.0, 1 + 0.125, 1 + 0.015625]
    err, p = richardson(values)
    assert p == pytest.approx(3.0) and err == pytest.approx(0.109375 / 3)


def test_the_error_is_never_below_the_newton_tolerance():
    """At τ_max = 1.0001, ϱ = 0 the grid values agree to round-off (~1e-16); the error stated
    is the Newton tolerance each value is converged to."""
    plan = Plan(Numerics(), ((7, 5), (13, 9), (25, 17)), False, 0.0, 0, 0.1, 0.05)
    r = nu_F_on_grids(Scene(tau_max=1.0001, rho=0.0, V=0.0), plan)
    assert np.ptp(r.grid_values) < 1e-11 and r.error == plan.numerics.newton_tol


def test_a_newton_failure_names_the_scene_and_the_grid():
    plan = Plan(Numerics(max_iter=1), ((7, 5), (13, 9), (25, 17)), False, 0.0, 0, 0.1, 0.05)
    with pytest.raises(ConvergenceError, match=r"tau_max = 1\.5, c = 0\.05.*grid 7x5: Newton") \
            as info:  # fmt: skip
        nu_F_on_grids(Scene(c=0.05), plan)
    assert len(info.value.history) == 1


def test_sign_change_is_flagged_with_the_largest_difference_as_error():
    values = [1.0, 1.001, 1.0005]
    err, p = richardson(values)
    assert p == 0.0 and err == pytest.approx(1e-3)
    assert not in_asymptotic_range(values)
    assert not in_asymptotic_range([1.0, 1.1, 1.101])  # ratio 100: order 6.6


def test_belt_answers_only_c0_scenes_of_the_kinetic_derived_reading():
    plan = plan_from(CONFIG)
    scene = Scene()
    r = nu_F_estimate(scene, plan)
    assert r.method == "belt" and r.value == belt_nu_F(1.5, rho=0.01, V=0.01)
    for p in (plan_from(variant_config(CONFIG, "law8")),
              plan_from(variant_config(CONFIG, "printed"))):
        assert not p.uses_belt(scene)
    assert not plan.uses_belt(Scene(c=0.05))


def test_refinement_adds_a_grid_when_the_error_exceeds_the_target():
    """c = 0.1 on 17x7 -> 33x13 -> 65x25: error ~1e-4 > 1e-5, so one halving is added."""
    grids = ((17, 7), (33, 13), (65, 25))
    scene = Scene(tau_max=2.0, c=0.1)
    r = nu_F_on_grids(scene, Plan(Numerics(), grids, False, 1e-5, 1, 0.1, 0.05))
    assert r.grids == grids + ((129, 49),) and len(r.grid_values) == 4
    plain = nu_F_on_grids(scene, Plan(Numerics(), grids, False, 1e-5, 0, 0.1, 0.05))
    assert plain.grids == grids and plain.grid_values == r.grid_values[:3]


def test_variant_config_merges_numerics_only():
    cfg = variant_config(CONFIG, "law8")
    assert cfg["membrane"]["numerics"]["friction"] == "law8"
    assert cfg["membrane"]["scene"] == CONFIG["membrane"]["scene"]
    assert CONFIG["membrane"]["numerics"]["friction"] == "kinetic"  # not mutated
    with pytest.raises(ParameterError):
        variant_config(CONFIG, "nonesuch")


@pytest.mark.parametrize(
    "numerics, message",
    [(dict(grids=[[65, 13], [129, 25]]), "grids"), (dict(target_error=-1.0), "target_error"),
     (dict(max_refinements=-1), "max_refinements"), (dict(grids=[[4, 13], [7, 25], [13, 49]]),
     "grids"), (dict(grids=[[17, 9]] * 3, accuracy=2), "does not halve"),
     (dict(grids=[[17, 9]] * 3), "does not add nodes"),
     (dict(grids=[[65, 13], [33, 7], [17, 4]]), "grids"),
     (dict(grids=[[65, 13], [129, 25], [257, 49.5]]), "grids"),
     (dict(grids=[[17.9, 9], [33, 17], [65, 33]]), "grids"),
     (dict(target_error=float("nan")), "target_error"), (dict(max_iter=0), "max_iter")],
)  # fmt: skip
def test_bad_product_numerics_raise_before_any_solve(numerics, message, monkeypatch):
    """Every bad grid sequence or setting is a ParameterError naming it, before any solve:
    too few grids, sequences that do not halve the spacing (equal, decreasing, a fraction of
    a node), a negative or NaN target, no Newton iteration."""
    import model.membrane.grid_sequence as grid_sequence

    def refuse(*args, **kwargs):
        raise AssertionError("a solve was started before the parameters were checked")

    monkeypatch.setattr(grid_sequence, "solve", refuse)
    cfg = copy.deepcopy(CONFIG)
    cfg["membrane"]["numerics"].update(numerics)
    cfg["membrane"]["figure6"] = {"tau_max": [1.5], "c_over_40": [1]}
    with pytest.raises(ParameterError, match=message):
        compute("figure6", cfg)


def test_figures_6_and_7_are_one_scan_whatever_the_order(monkeypatch):
    """The workflow computes Figures 7 and 6 in one job: their shared scenes are solved once,
    and each figure's rows are the one scan's, to the bit, whichever figure is computed first
    and whether or not the other is (no value depends on the order of the scans)."""
    from small_config import small_config

    import model.membrane.grid_sequence as grid_sequence
    import model.membrane.products as products

    cfg = small_config()
    cfg["membrane"]["figure7"] = {"tau_max": [1.5], "c_over_40": [-1, 1, 2]}
    cfg["membrane"]["figure6"] = {"tau_max": [1.5], "c_over_40": [1, 2, 3]}
    calls = []
    original = grid_sequence.nu_F_on_grids
    monkeypatch.setattr(grid_sequence, "nu_F_on_grids",
                        lambda *a, **k: calls.append(a[0]) or original(*a, **k))
    products._curvature_table.cache_clear()
    six_first = compute("figure6", cfg), compute("figure7", cfg)
    assert len(calls) == 4  # -1, 1, 2 (Figure 7's), then 3 (Figure 6's own), each once
    products._curvature_table.cache_clear()
    seven_first = compute("figure7", cfg), compute("figure6", cfg)
    products._curvature_table.cache_clear()
    assert six_first[0].equals(seven_first[1]) and six_first[1].equals(seven_first[0])
    assert list(six_first[0]["c"]) == [0.025, 0.05, 0.075]
    assert six_first[0].iloc[:2].reset_index(drop=True).equals(
        six_first[1].iloc[1:].reset_index(drop=True))


def test_a_scene_met_twice_in_a_scan_is_solved_once(monkeypatch):
    """The sensitivity scan meets the baseline once per parameter: solved once, one row each."""
    import model.membrane.products as products

    calls = []
    original = products.nu_F_estimate
    monkeypatch.setattr(products, "nu_F_estimate",
                        lambda *a, **k: calls.append(a[0]) or original(*a, **k))
    cfg = copy.deepcopy(CONFIG)
    cfg["membrane"]["sensitivity"] = {"nu": [0.25], "E": [1000.0], "V": [0.01, 0.1]}
    table = compute("sensitivity", cfg)
    assert len(table) == 4 and len(calls) == 2
    assert table["nu_F"].iloc[0] == table["nu_F"].iloc[1] == table["nu_F"].iloc[2]
