"""The forensic study (model/membrane/forensics.py, model/foundation/forensics.py): every reading
is generated and solvable, gauge (in)dependence as the symbolic relations say, the criteria and
trends on curves whose answer is known, the whole-surface synthesis, and the study on a small
configuration."""

import copy
import importlib
import warnings
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
import yaml

from model.core.errors import ParameterError
from model.core.parallel import run_all
from model.membrane import forensics as mf
from model.membrane.scene import LAW8_VARIANTS, VARIANTS, Numerics, Scene
from model.membrane.solver import solve

warnings.filterwarnings("ignore", category=RuntimeWarning)
with open("config/config.yaml") as f:
    CONFIG = yaml.safe_load(f)
GRID = Numerics(n1=17, n2=7)
INVARIANT = {"derived", "componentwise_lb", "componentwise_lb_lower", "typo_only"}


def test_every_variant_is_generated():
    for variant in VARIANTS:
        importlib.import_module(f"model.generated.membrane_{variant}_kinetic")
    for variant in LAW8_VARIANTS:
        importlib.import_module(f"model.generated.membrane_{variant}_regularised")
    assert set(CONFIG["forensics"]["membrane"]["readings"]) == set(VARIANTS)
    assert set(CONFIG["forensics"]["membrane"]["own_compatibility"]) <= INVARIANT


def test_law8_is_refused_for_a_reading_without_it():
    with pytest.raises(ParameterError, match="law8"):
        replace(GRID, variant="hodge", friction="law8").check()


@pytest.mark.parametrize("variant", VARIANTS)
def test_gauge_dependence_follows_the_rotation_image(variant):
    """u² → u² + a on ∂ω_T0 (c = 1/8): ν_F unchanged to round-off for the readings that
    annihilate the rotation (tests/test_readings.py), changed beyond it for the others."""
    scene = Scene(c=0.125)
    ref = solve(scene, replace(GRID, variant=variant))
    shifted = solve(scene, replace(GRID, variant=variant, gauge_offset=1e-4), ref)
    change = abs(shifted.nu_F - ref.nu_F)
    if variant in INVARIANT:
        assert change < 1e-12, change
    else:
        assert change > 1e-7, change


def test_on_the_cylinder_every_reading_gives_the_derived_nu_F():
    scene = Scene(c=0.0)
    derived = solve(scene, GRID).nu_F
    for variant in VARIANTS:
        assert abs(solve(scene, replace(GRID, variant=variant)).nu_F - derived) < 1e-12


def curve(nu, err=1e-5, cs=None):
    cs = np.arange(len(nu)) / 40 if cs is None else cs
    return pd.DataFrame({"c": cs, "nu_F": nu, "nu_F_error": err})


def test_minimum_criterion():
    valley = 0.2 + (np.arange(10) / 40 - 0.125) ** 2
    assert mf.minimum(curve(valley), (0.075, 0.175)) == (0.125, True)
    assert mf.minimum(curve(valley), (0.15, 0.2)) == (0.125, False)  # outside the range
    assert mf.minimum(curve(valley, err=1e-3), (0.075, 0.175)) == (0.125, True)  # in [0.1, 0.15]
    assert mf.minimum(curve(valley, err=3e-3), (0.075, 0.175)) == (0.125, False)  # unresolved
    flat = valley.copy()
    flat[4] = flat[5] + 1e-6  # c = 0.1 and 0.125 within the errors: the minimum between them
    assert mf.minimum(curve(flat), (0.075, 0.175)) == (0.125, True)
    assert mf.minimum(curve(flat), (0.11, 0.175)) == (0.125, False)
    falling = 0.2 - np.arange(10) / 400
    assert mf.minimum(curve(falling), (0.075, 0.175)) == (0.225, False)  # at the end


def test_saddles_higher_criterion():
    cs = np.arange(-4, 3) / 40
    assert mf.saddles_higher(curve(0.2 - cs, cs=cs))
    assert not mf.saddles_higher(curve(0.2 + cs, cs=cs))  # lower for saddles
    assert not mf.saddles_higher(curve(0.2 - cs / 1e4, err=1e-5, cs=cs))  # within the errors
    peak = 0.2 - np.abs(cs + 0.05)
    assert not mf.saddles_higher(curve(peak, cs=cs))  # above ν(0) but not growing
    assert mf.within(0.1953, 1e-5, 0.195, 1e-3) and not mf.within(0.1953, 8e-4, 0.195, 1e-3)


def test_trend_with_thickness():
    from model.foundation.forensics import trend_with_thickness

    a0 = [0.25, 0.5, 0.75]
    assert trend_with_thickness(a0, [3, 2, 1]) == "increases"  # larger where a0 is smaller
    assert trend_with_thickness(a0[::-1], [1, 2, 3]) == "increases"
    assert trend_with_thickness(a0, [1, 2, 3]) == "decreases"
    assert trend_with_thickness(a0, [1, 3, 2]) == "not monotone"


def _pair(x, y):
    return x * 10 + y


def test_run_all_gives_the_same_results_on_two_workers(monkeypatch):
    tasks = [(i, i + 1) for i in range(5)]
    serial = run_all(_pair, tasks)
    monkeypatch.setenv("MODEL_WORKERS", "2")
    assert run_all(_pair, tasks) == serial == [1, 12, 23, 34, 45]
    monkeypatch.setenv("MODEL_WORKERS", "0")
    with pytest.raises(ValueError, match="MODEL_WORKERS"):
        run_all(_pair, tasks)


SMALL_FOUNDATION = dict(n_x_contact=4, n_theta_contact=12, n_r=None)


@pytest.mark.parametrize("grid", [dict(foundation_stretch=[2.0, 4.0], theta_width=0.05),
                                  dict(foundation_stretch=[1.0, 1.0], theta_width=None),
                                  dict(foundation_stretch=[1.0, 1.0], theta_width=None,
                                       x_symmetric=False)])  # fmt: skip
def test_whole_surface_displacement_is_the_solution_on_omega(grid):
    """The synthesis on all of r = a equals the solver's u on ω̄ to round-off (both θ-grids,
    with and without the x-symmetry) and vanishes on x = ±L (clamped)."""
    from model.core.theta_grid import theta_grid
    from model.foundation.contact import solve_scene
    from model.foundation.contact_grid import ContactGrid
    from model.foundation.forensics import surface_displacement
    from model.foundation.grid import numerics_shape
    from model.foundation.products import numerics, scenes

    num = numerics(CONFIG, "figure9", **SMALL_FOUNDATION, **grid)
    _, scene = scenes(CONFIG, "figure9")[0]
    sol = solve_scene(scene, num)
    u = surface_displacement(sol, num)
    shape = numerics_shape(scene, num)
    g = ContactGrid(scene, shape, num.foundation_stretch, theta_grid(shape[1], num.theta_width))
    on_omega = u[:, g.ix][:, :, g.jt].reshape(3, -1)
    assert np.abs(on_omega - sol.u).max() < 1e-12 * np.abs(sol.u).max()
    assert np.abs(u[:, [0, -1]]).max() == 0.0
    assert np.abs(u).max() > 0.0


def small_config() -> dict:
    cfg = copy.deepcopy(CONFIG)
    m, f = cfg["membrane"], cfg["forensics"]["membrane"]
    m["figure7"] = {"tau_max": [1.5], "c_over_40": [-2, -1, 0, 1, 2, 3, 4, 5, 6]}
    m["figure6"] = {"tau_max": [1.5], "c_over_40": [0, 1, 2, 3, 4, 5, 6]}
    f.update(readings=["derived", "componentwise_lb"], closures=["derived_balance"],
             own_compatibility=["componentwise_lb"])  # fmt: skip
    f["numerics"] = {"grids": [[9, 5], [17, 9], [33, 17]], "max_refinements": 0}
    f["gauge"] = {**f["gauge"], "grid": [17, 9]}
    return cfg


@pytest.mark.slow  # the study's readings on a small configuration: 3-4 s
def test_membrane_study_on_a_small_configuration():
    """The tables' shape and bookkeeping (c = 0 rows shared, the ϱ = 0 limit, the closures),
    and the finding at this resolution: the derived model has its largest ν_F at c = 0."""
    cfg = small_config()
    table, summary = mf.membrane_table(cfg), mf.membrane_summary(cfg)
    assert list(table.columns[:6]) == ["candidate", "closure", "tau_max", "c", "nu_F",
                                       "nu_F_error"]  # fmt: skip
    assert len(table) == 3 * 9 and len(summary) == 3
    zero = table[table["c"] == 0]
    assert zero["nu_F"].nunique() == 1 and (zero["method"] == "belt").all()
    derived = summary[(summary["candidate"] == "derived")].iloc[0]
    assert not derived["saddles_higher"] and not derived["reproduces_paper"]
    assert derived["c_at_min_tau_1_5"] == 0.15  # the end of the small Figure 6 range
    assert derived["baseline_agrees"] and abs(derived["rho0_nu_F"] - 0.258127) < 1e-5
    own = summary[summary["closure"] == mf.OWN].iloc[0]
    assert own["max_abs_slack"] == 0.0 and own["gauge_spread"] < 1e-12
    assert np.isfinite(table.select_dtypes("number").to_numpy(float)).all()


@pytest.mark.slow  # Figure 9 and the foundation's study on a coarse grid: about 10 s
def coarse_foundation_config() -> dict:
    """The configuration with a coarse foundation grid and a two-scene a₀ sweep."""
    cfg = copy.deepcopy(CONFIG)
    cfg["foundation"]["numerics"].update(n_x_contact=4, n_theta_contact=12, n_r=9,
                                         foundation_stretch=[2.0, 4.0], theta_width=0.05,
                                         balance_rtol=0.2)  # fmt: skip
    cfg["foundation"]["figure9"]["a0"] = cfg["foundation"]["figure10"]["a0"] = [0.25, 0.5]
    cfg["forensics"]["foundation"]["uniform_grids"] = [[4, 12]]
    return cfg


def foundation_study_solving(cfg: dict, monkeypatch) -> tuple:
    """(the foundation's forensic table of ``cfg`` from cold caches, the numerics of every
    `solve_scene` call it made)."""
    import model.foundation.forensics as ff
    from model.core.products import compute

    ff._study.cache_clear()
    ff.solve_scene.cache_clear()
    calls, real = [], ff.solve_scene
    monkeypatch.setattr(ff, "solve_scene", lambda scene, num: calls.append(num)
                        or real(scene, num))  # fmt: skip
    return compute("forensics/foundation", cfg), calls


def test_foundation_study_reads_figure9s_solves_from_its_fields(tmp_path, monkeypatch):
    """With ``foundation.fields_dir`` holding the Figures 9-10 job's fields, the study reads
    Figure 9's figure-grid solves from them (no solve: `solve_scene` is not called for them)
    and its table is the one it makes solving them itself."""
    from model.core.products import compute

    cfg = coarse_foundation_config()
    cfg["foundation"]["grid_study"] = {}  # no grid-study grids: the figure grid's readings alone
    solved = compute("forensics/foundation", cfg)
    cfg["foundation"]["fields_dir"] = str(tmp_path / "{figure}")
    compute("figure9", cfg)  # writes the fields
    read, calls = foundation_study_solving(cfg, monkeypatch)
    assert all(num.limiting_variant == "printed" or num.theta_width is None for num in calls)
    assert len(calls) == 2 * 2  # the printed rows and the uniform grid, per a0
    pd.testing.assert_frame_equal(read, solved, check_exact=False, rtol=1e-12)


def test_a_trend_is_robust_only_with_one_sign_on_every_grid():
    """`robust`: a measure whose sign is the same on the figure grid, the grid study's grids
    and the uniform grids; a reading of the measures (not a grid) neither counts nor is
    robust."""
    import pandas as pd

    from model.foundation.forensics import grid_kind, robust

    rows = [("omega", "a", 1), ("study_x_24", "a", 1), ("uniform_10x30", "a", 1),
            ("omega", "b", 1), ("study_x_24", "b", -1), ("uniform_10x30", "b", 1),
            ("omega", "c", -1), ("study_x_24", "c", -1), ("uniform_10x30", "c", -1),
            ("limiting_printed", "c", 1)]  # fmt: skip
    summary = pd.DataFrame(rows, columns=["reading", "measure", "sign"])
    summary["grid_kind"] = summary["reading"].map(grid_kind)
    got = robust(summary)
    assert got.tolist() == [True] * 3 + [False] * 3 + [True] * 3 + [False]


def test_grid_study_grids_are_named_and_solved_once():
    """`study_grids`: each grid of the grid study for Figures 9-10 once, the figure grid
    left out (it is the ``omega`` reading), named by sequence and refined value; they are
    solved at the ends of the sweep, which are the grid study's scenes of Figures 9 and 10."""
    from small_config import small_config

    from model.foundation.forensics import study_ends, study_grids
    from model.foundation.products import study_scene

    cfg = small_config()
    grids = study_grids(cfg)
    assert "study_theta_24" in grids and "study_width_0.1" in grids
    assert not any(name.endswith("_4") or name == "study_theta_12" for name in grids)
    assert len(grids) == len({tuple(sorted(map(str, g.items()))) for g in grids.values()})
    assert [a0 for a0, _ in study_ends(cfg)] == [0.25, 0.75]
    assert [study_scene(cfg, f) for f in ("figure9", "figure10")] == study_ends(cfg)


@pytest.mark.slow  # two grid studies and two forensic studies on coarse grids: about 10 s
def test_foundation_study_reads_the_sweep_ends_from_the_grid_study(tmp_path, monkeypatch):
    """With ``forensics.foundation.grid_study_table`` naming the grid study's table, the
    sweep ends' solves on the study grids are read from it (`solve_scene` is not called on
    a study grid) and the study's table is the one it makes solving them itself; a table of
    another configuration (a grid of foundation.grid_study changed) is refused by the key."""
    import model.foundation.forensics as ff
    from model.core.files import write_csv
    from model.core.products import compute
    from model.foundation.products import grid_study

    cfg = coarse_foundation_config()
    cfg["foundation"]["grid_study"] = {f: {"x": [[4, 12], [6, 12]],
                                           "r": [{"n_r": 9}, {"n_r": 11}]}
                                       for f in ("figure8", "figure9", "figure10")}  # fmt: skip
    solved = compute("forensics/foundation", cfg)
    table = tmp_path / "foundation_grid_study.csv"
    write_csv(grid_study(cfg), table)
    cfg["forensics"]["foundation"]["grid_study_table"] = str(table)
    read, calls = foundation_study_solving(cfg, monkeypatch)
    study = {ff.numerics(cfg, "figure9", **g) for g in ff.study_grids(cfg).values()}
    assert len(study) == 2 and calls and not study & set(calls)
    pd.testing.assert_frame_equal(read, solved, check_exact=False, rtol=1e-12)
    ff._study.cache_clear()
    cfg["foundation"]["grid_study"]["figure10"]["x"][1] = [8, 12]  # not the table's grid
    with pytest.raises(ParameterError, match=r"forensics\.foundation\.grid_study_table: row "
                                             r"\d+ is not the x grid"):
        compute("forensics/foundation", cfg)
