"""The shell-membrane on the foundation with the friction condition of Hypothesis 1
(Section 3): the reduced solve on ω against the monolithic 3-D solve, the x → −x symmetry,
the friction condition and the bonded/limiting map, global equilibrium, failure modes. The
physics tests run on both θ-grids (`model.core.theta_grid`): the uniform one and the clustered
spectral one of the figures."""

import copy
import dataclasses
import json

import numpy as np
import pandas as pd
import pytest
import yaml

from model import __main__ as cli
from model.core.errors import ParameterError
from model.core.products import compute
from model.foundation.balance import resultants
from model.foundation.contact import ContactSolver
from model.foundation.grid import grid_shape
from model.foundation.products import base_scene, numerics
from model.foundation.reference import monolithic_solve
from model.foundation.scene import Scene

with open("config/config.yaml") as _f:  # the paper's Section 3.3 scene and numerics
    CONFIG = yaml.safe_load(_f)
PAPER = dataclasses.asdict(base_scene(CONFIG))
SOLVER = dict(newton_rtol=1e-10, newton_max_iterations=40, friction_rtol=1e-10,
              band_fraction=0.25, x_symmetric=False, limiting_variant="derived",
              cycle_multiplier_rtol=1e-4)  # fmt: skip
# small grids of either θ-grid: ω̄ 5 × 5 nodes on the uniform grid (N = 9 × 16 × 6); 5 × 7 on
# the clustered one (9 × 17 × 8), graded in x and r
GRIDS = {
    "uniform": dict(n_x_contact=4, n_theta_contact=4, theta_width=None, n_r=6,
                    foundation_stretch=(1.0, 1.0)),
    "clustered": dict(n_x_contact=4, n_theta_contact=6, theta_width=0.01, n_r=8,
                      foundation_stretch=(4.0, 8.0)),
}  # fmt: skip
# the config's numerics on a grid small enough for a test: its clustered θ-grid, with the
# grading and width a 4 × 12 grid can carry (N_x × N_θ × N_r = 9 × 33 × 7), and the force
# balance such a grid closes (7-9 % measured, against 0.1-0.24 % on the figure grid)
COARSE = dict(n_x_contact=4, n_theta_contact=12, n_r=None, foundation_stretch=[2.0, 4.0],
              theta_width=0.05, band_fraction=0.25, balance_rtol=0.2)  # fmt: skip


def settings(grid="uniform", **changes):
    """The config's numerics with the test solver settings, a grid of GRIDS and changes."""
    return numerics(CONFIG, **{**SOLVER, **GRIDS[grid], **changes})


def solve(scene=None, grid="uniform", **changes):
    solver = ContactSolver(scene or Scene(**PAPER), settings(grid, **changes))
    return solver, solver.solve()


@pytest.fixture(scope="module", params=sorted(GRIDS))
def limiting_full(request):
    """The paper's scene (ν_F = 1) on a small grid of each θ-grid, full (non-symmetric)
    solve."""
    return (request.param, *solve(grid=request.param))


def assert_equals_monolithic_solve(solver, sol):
    """u on ω̄ of the reduced solve equals Newton on the 3-D system with its limiting map."""
    U = monolithic_solve(sol.scene, solver.numerics, sol.limiting)
    g = solver.grid
    surface = g.full_unknowns()[: g.size][g.surface]
    u = np.stack([U[k * g.full.size + surface] for k in range(3)])
    rel = np.abs(u - sol.u).max() / np.abs(u).max()
    assert rel < 1e-11, f"reduced and monolithic solutions differ by {rel:.3g}"


# the 3-D factorisation of the clustered grid takes 5 s: in the full suite only
@pytest.mark.parametrize("kind", [pytest.param("clustered", marks=pytest.mark.slow), "uniform"])
def test_reduced_solve_equals_monolithic_solve(kind):
    """The reduced problem on ω (mode responses synthesised on the θ-grid, Schur complement)
    gives the solution of Newton on the assembled 3-D system with the same limiting map, to
    round-off: on the uniform grid and on the clustered spectral one (graded in x and r)."""
    solver, sol = solve(grid=kind)
    assert sol.limiting.any() and not sol.limiting.all()
    if kind == "clustered":
        assert solver.grid.jt.size == 7
        assert solver.theta.spacing().min() < 0.25 * 2 * np.pi / solver.theta.size
    assert_equals_monolithic_solve(solver, sol)


def test_solution_has_the_x_symmetry(limiting_full):
    """u¹ is odd and u², u³ even in x (full solve, no symmetry imposed)."""
    _, solver, sol = limiting_full
    nx, nt = solver.grid.ix.size, solver.grid.jt.size
    u = sol.u.reshape(3, nx, nt)
    scale = np.abs(u).max()
    for k, sign in ((0, -1.0), (1, 1.0), (2, 1.0)):
        err = np.abs(u[k] - sign * u[k, ::-1]).max() / scale
        assert err < 1e-10, f"u{k + 1}(-x) != {sign:+.0f} u{k + 1}(x): {err:.3g}"
    assert np.array_equal(sol.limiting.reshape(nx, nt), sol.limiting.reshape(nx, nt)[::-1])


def test_symmetric_solve_equals_full_solve(limiting_full):
    kind, _, full = limiting_full
    _, sym = solve(grid=kind, x_symmetric=True)
    assert np.array_equal(sym.limiting, full.limiting)
    rel = np.abs(sym.u - full.u).max() / np.abs(full.u).max()
    assert rel < 1e-11, f"symmetric and full solves differ by {rel:.3g}"


def test_friction_condition_holds_after_convergence(limiting_full):
    """g = 2ν_F u³ + (u_α u^α)^{1/2} ≤ 0 at every node of ω̄; g = 0 on the limiting set to
    Newton tolerance; its multiplier λ ≥ 0; the map is where the condition says: limiting
    exactly where g = 0 (to tolerance), bonded where g < 0."""
    _, _, sol = limiting_full
    tol = 1e-10 * np.abs(sol.u).max()
    g = sol.indicator
    assert g.max() <= tol, f"friction condition violated: max g = {g.max():.3g}"
    assert np.abs(g[sol.limiting]).max() <= tol
    assert (sol.multiplier[sol.limiting] >= 0).all()
    assert (g[~sol.limiting] < -tol).all(), "a bonded node sits on the limit g = 0"
    assert 0 < sol.limiting_fraction < 1
    assert sol.residual < 1e-10, f"shell rows not solved: relative residual {sol.residual:.3g}"


def test_limiting_zone_starts_at_the_pulled_edge(limiting_full):
    """Slip starts where the shell is pulled hardest: the edge θ = 0 (τ_max) is at limiting
    equilibrium, the middle of ω is bonded."""
    _, solver, sol = limiting_full
    nx, nt = solver.grid.ix.size, solver.grid.jt.size
    lim = sol.limiting.reshape(nx, nt)
    assert lim[:, -1].all()
    assert not lim[nx // 2, nt // 2]


def test_a_warm_start_from_a_neighbouring_scene_ends_at_a_kkt_point():
    """From the previous scene's load and limiting map (a scan's warm start; not used by the
    products, paper/errata.md) the iteration must still meet the Newton tolerance before it
    stops: the first step is not the linear bonded one, and from Ē/1.01 the map does not
    change after it (stopping there left a residual of 5e-8). It ends at the discrete KKT
    conditions in fewer steps; ‖u‖ may differ from the cold solve by another KKT point's."""
    scene = Scene(**PAPER)
    _, previous = solve(dataclasses.replace(scene, E_bar=scene.E_bar / 1.01))
    solver, cold = solve(scene)
    warm = solver.solve(start=previous)
    tol = 1e-10 * np.abs(warm.u).max()
    assert warm.residual < 1e-10, f"stopped before converging: residual {warm.residual:.3g}"
    assert warm.indicator.max() <= tol and np.abs(warm.indicator[warm.limiting]).max() <= tol
    assert (warm.multiplier[warm.limiting] >= 0).all()
    assert warm.newton_iterations < cold.newton_iterations
    norm = [np.sqrt(s.weights @ s.displacement_squared) for s in (cold, warm)]
    assert abs(norm[1] / norm[0] - 1) < 1e-3


BONDED = {**PAPER, "nu_F": 1e4, "tau_max": 1.0}  # τ₀ = τ_max: u³ < 0 on all of ω̄ here


def test_a_contact_region_too_coarse_for_the_stencils_is_a_parameter_error():
    """Two intervals across ω̄ (3 x-nodes) reached the finite differences, which raised a
    ValueError (a traceback); the grid refuses it first, naming n_x_contact."""
    with pytest.raises(ParameterError, match="n_x_contact = 2"):
        grid_shape(Scene(**PAPER), 2, 12)


def test_large_nu_F_stays_bonded_after_one_solve():
    """A scene whose bonded solution meets the condition everywhere pays for one linear solve
    and no active-set update."""
    _, sol = solve(Scene(**BONDED))
    assert sol.limiting_fraction == 0.0
    assert sol.newton_iterations == 1 and sol.active_set_iterations == 0
    assert sol.indicator.max() < 0


def imbalance(scene, grid, n_x, n_theta):
    """|edge forces − traction resultant| / |edge forces| on a grid of the kind ``grid``."""
    _, sol = solve(scene, grid, n_x_contact=n_x, n_theta_contact=n_theta, n_r=None,
                   x_symmetric=True)
    r = resultants(sol)
    return sol, np.linalg.norm(r["foundation"] - r["edges"]) / np.linalg.norm(r["edges"])


@pytest.mark.parametrize("grid", sorted(GRIDS))
def test_bonded_global_equilibrium_converges(grid):
    """Fully bonded: the resultant of the shell's edge forces 2ℓh(0, τ_max, −τ₀) equals the
    resultant of the traction the shell passes to the foundation, to discretisation accuracy:
    the relative imbalance falls on three grids (measured 0.45, 0.24, 0.17 on the uniform
    grid: order ≈ 0.9, the edge singularity; 0.074, 0.043, 0.034 on the clustered one, order
    0.6; see paper/errata.md)."""
    scene = Scene(**BONDED)
    out = []
    for n_x, n_theta in ((4, 12), (8, 24), (12, 36)):
        sol, value = imbalance(scene, grid, n_x, n_theta)
        # the clustered grid resolves nodes at the edges of ω where u³ → 0⁻ (measured max u³
        # −4e-9 and −3e-13 at ν_F = 1e4 and 1e8): no ν_F holds them, and 4 and 12 nodes
        # (0.6 %, 0.7 % of ω) are at the limit on the two finer grids
        assert sol.limiting_fraction < (0.01 if grid == "clustered" else 1e-300)
        out.append(value)
    assert out[0] > out[1] > out[2], out
    order = np.log(out[1] / out[2]) / np.log(12 / 8)
    assert order > 0.5, f"imbalances {out}: order {order:.2f}"


@pytest.mark.parametrize("grid", sorted(GRIDS))
def test_limiting_zone_leaves_an_imbalance(grid):
    """With a limiting zone the foundation receives less than the edge forces: the limiting
    rows balance the shell with the constraint's reaction, not with the foundation. The
    imbalance stays far above the bonded one on the same grid (measured on the 8 × 24 grid:
    0.74 against 0.24 uniform, 0.40 against 0.043 clustered; errata, Section 3.3)."""
    _, limiting = imbalance(Scene(**PAPER), grid, 8, 24)
    _, bonded = imbalance(Scene(**BONDED), grid, 8, 24)
    assert limiting > 2 * bonded, (limiting, bonded)


def test_nonconvergence_raises_and_writes_nothing(tmp_path, capsys):
    """A friction iteration cut short raises with what it reached (ConvergenceError, exit
    status 4, one line); the CLI writes no file."""
    with open("config/config.yaml") as f:
        cfg = yaml.safe_load(f)
    cfg = {"foundation": copy.deepcopy(cfg["foundation"])}
    cfg["foundation"]["numerics"].update(**COARSE, newton_max_iterations=2)
    cfg["foundation"]["figure8"]["E_bar"] = [10.0]
    out = tmp_path / "figure8.csv"
    assert cli.main(["run", "figure8", "--config-json", json.dumps(cfg), "--out", str(out)]) == 4
    err = capsys.readouterr().err
    assert "limiting nodes" in err and "of the edge loads" in err
    assert not out.exists()


def test_fields_are_saved_for_the_notebook(tmp_path):
    """With fields_dir set, every scene's fields on ω̄ are written (after all converged)."""
    with open("config/config.yaml") as f:
        cfg = {"foundation": copy.deepcopy(yaml.safe_load(f)["foundation"])}
    cfg["foundation"]["numerics"].update(COARSE)
    cfg["foundation"]["figure8"]["E_bar"] = [10.0, 20.0]
    cfg["foundation"]["fields_dir"] = str(tmp_path)
    table = compute("figure8", cfg)
    assert list(table.columns[:5]) == [
        "E_foundation", "total_displacement", "total_shear", "displacement_l2", "shear_l2"
    ]  # fmt: skip
    for value in (10, 20):
        fields = np.load(tmp_path / f"figure8_E_foundation_{value}.npz")
        n = len(np.unique(fields["x"])) * len(np.unique(fields["theta"]))  # the shell's ω̄
        assert n == fields["x"].size > 4 * 4
        assert fields["u"].shape == (3, n) and fields["traction"].shape == (3, n)
        assert fields["limiting"].dtype == bool and fields["limiting"].any()


def test_figures_9_and_10_in_one_process_solve_each_scene_once(tmp_path):
    """``python -m model run figure9 figure10 --out A --out B``: both tables and each figure's
    fields ("{figure}" in fields_dir) from one process, Figure 10 served by Figure 9's
    solves (the memo of `solve_scene`); a missing --out is refused before any solve."""
    import model.foundation.contact as contact

    with open("config/config.yaml") as f:
        cfg = {"foundation": copy.deepcopy(yaml.safe_load(f)["foundation"])}
    cfg["foundation"]["numerics"].update(COARSE)
    for name in ("figure9", "figure10"):
        cfg["foundation"][name]["a0"] = [0.4, 0.6]
    cfg["foundation"]["fields_dir"] = str(tmp_path / "fields" / "{figure}")
    out9, out10 = tmp_path / "figure9.csv", tmp_path / "figure10.csv"
    args = ["run", "figure9", "figure10", "--config-json", json.dumps(cfg)]
    with pytest.raises(SystemExit):
        cli.main([*args, "--out", str(out9)])
    assert not out9.exists()
    contact.solve_scene.cache_clear()
    assert cli.main([*args, "--out", str(out9), "--out", str(out10)]) == 0
    info = contact.solve_scene.cache_info()
    assert (info.misses, info.hits) == (2, 2)
    assert len(pd.read_csv(out9)) == len(pd.read_csv(out10)) == 2
    for name in ("figure9", "figure10"):
        saved = sorted(p.name for p in (tmp_path / "fields" / name).iterdir())
        assert saved == [f"{name}_a0_0.4.npz", f"{name}_a0_0.6.npz"]
