"""The foundation of Section 3.3 and its mode-by-mode solve: the Kronecker form of A₀ against
the assembled 3-D matrix, the r-truncated mode solves against plain sparse solves, the synthesis
on both θ-grids against the monolithic solve, and parameter checks before any solve.

The foundation operator itself (interior, traction and Dirichlet rows) is verified against a
manufactured solution by tests/test_manufactured.py (case "foundation", observed order 2).
"""

import copy
import dataclasses
import itertools
import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import yaml

import model.foundation.contact as contact
from model.core.errors import ParameterError
from model.core.products import compute
from model.core.theta_grid import SpectralThetaGrid, UniformThetaGrid
from model.foundation import job_layout, responses
from model.foundation.assembly import (
    foundation_module,
    foundation_system,
    linear_matrix,
    module_params,
)
from model.foundation.contact_grid import ContactGrid
from model.foundation.grid import foundation_grid, grid_shape
from model.foundation.mode_responses import TruncatedModeSolver
from model.foundation.modes import ModeSolver
from model.foundation.products import base_scene, numerics, study_scene
from model.foundation.reduction import load_sources
from model.foundation.reference import layered_lu, theta_matrix, untruncated_mode_solve
from model.foundation.scene import Scene

with open("config/config.yaml") as _f:  # the paper's Section 3.3 scene
    PAPER = dataclasses.asdict(base_scene(yaml.safe_load(_f)))
SHAPE = (9, 16, 6)


@pytest.mark.parametrize("nu_bar", [0.0, 0.3])
def test_kronecker_form_equals_the_assembled_matrix(nu_bar):
    """A₀ = Σ_o M_o ⊗ S_o from the 5-node slab, written with the uniform grid's D₁, D₂
    (`theta_matrix`), is the matrix assembled on the full 3-D grid, to round-off."""
    scene = Scene(**{**PAPER, "nu_bar": nu_bar})
    A = linear_matrix(foundation_system(foundation_grid(scene, SHAPE), scene))
    K = theta_matrix(ModeSolver(scene, SHAPE), UniformThetaGrid(SHAPE[1]))
    diff = abs(A - K).max()
    assert diff <= 1e-12 * abs(A).max(), f"Kronecker form and assembly differ by {diff:.3g}"


def test_mode_matrices_are_real_after_scaling():
    """D⁻¹A_kD with D = diag(1, i, 1) is real (θ → −θ symmetry): the check in ModeSolver
    holds for every mode of a small grid."""
    ms = ModeSolver(Scene(**PAPER), SHAPE)
    for k in range(SHAPE[1] // 2 + 1):
        A = ms.mode_matrix(k)
        assert abs(A.imag).max() <= 1e-13 * abs(A).max(), f"mode {k} is not real"


def test_uniform_modes_give_the_fourier_mode_matrices():
    """On the uniform grid the stencil of the modes is (cos kh, sin kh): D⁻¹A_kD =
    B₀ + c B_c + s B_s for every Fourier mode k."""
    ms = ModeSolver(Scene(**{**PAPER, "nu_bar": 0.3}), SHAPE)
    B0, Bc, Bs = ms.real_blocks()
    c, s = UniformThetaGrid(SHAPE[1]).modes().stencil(2 * np.pi / SHAPE[1])
    for k in range(SHAPE[1] // 2 + 1):
        phi = 2 * np.pi * k / SHAPE[1]
        assert np.isclose(c[k], np.cos(phi)) and np.isclose(s[k], np.sin(phi))
        A = ms.mode_matrix(k)
        diff = abs(B0 + c[k] * Bc + s[k] * Bs - A).max()
        assert diff <= 1e-13 * abs(A).max(), f"mode {k}: {diff:.3g}"


def test_grid_shape_puts_contact_edges_on_nodes():
    scene = Scene(**PAPER)
    n_x, n_theta, n_r = grid_shape(scene, 20, 60)
    assert (n_x, n_theta, n_r) == (41, 240, 31)
    x = np.linspace(-scene.L, scene.L, n_x)
    assert np.isclose(x, -scene.ell).any() and np.isclose(x, scene.ell).any()
    theta = UniformThetaGrid(n_theta).nodes
    assert np.isclose(theta, -np.pi / 2).any() and np.isclose(theta, 0).any()


BAD = [
    ("a0", 1.0, "a0"), ("a0", 1.5, "a0"), ("ell", 0.5, "ell"), ("h", 0.0, "h"),
    ("h", -1e-3, "h"), ("nu", 0.5, "nu"), ("nu", -1.0, "nu"), ("nu_bar", 0.5, "nu_bar"),
    ("nu_bar", -1.2, "nu_bar"), ("nu_F", 0.0, "nu_F"), ("nu_F", -1.0, "nu_F"),
    ("tau_max", 0.5, "tau_max"),
]  # fmt: skip


@pytest.fixture(scope="module")
def config():
    with open("config/config.yaml") as f:
        return yaml.safe_load(f)


@pytest.fixture
def no_solve(monkeypatch):
    """Any attempt to build a solver fails the test: the check must come first."""

    def refuse(*args, **kwargs):
        raise AssertionError("a solve was started before the parameters were checked")

    monkeypatch.setattr(contact.ContactSolver, "__init__", refuse)


@pytest.mark.parametrize("key, value, name", BAD)
def test_bad_parameters_fail_before_any_solve(config, no_solve, key, value, name):
    """Every product raises ParameterError naming the parameter, before any solve."""
    for product in ("figure8", "figure9", "figure10"):
        cfg = copy.deepcopy(config)
        cfg["foundation"]["scene"][key] = value
        with pytest.raises(ParameterError, match=name):
            compute(product, cfg)


def test_bad_scanned_value_fails_before_any_solve(config, no_solve):
    """A bad value late in a scan is refused before the first scene is solved."""
    cfg = copy.deepcopy(config)
    cfg["foundation"]["figure9"]["a0"] = [0.25, 1.2]
    with pytest.raises(ParameterError, match="a0"):
        compute("figure9", cfg)


def contact_loads(ms: ModeSolver, scene: Scene, symmetric: bool, theta, stretch=(1.0, 1.0)):
    """Unit loads on r = a over the contact region's x-nodes as `model.foundation.responses`
    builds them: with ``symmetric``, the pairs of `ReducedProblem._basis` (u¹ odd in x); the
    rows: the top four r-layers over those x-nodes and one more on each side."""
    n_x, _, n_r = ms.shape
    ix = ContactGrid(scene, ms.shape, stretch, theta).ix
    center = ix.size // 2
    if symmetric:
        sources = [((c, i, 1.0), (c, ix.size - 1 - i, -1.0 if c == 0 else 1.0))
                   for c in range(3) for i in range(center)]  # fmt: skip
        sources += [((c, center, 1.0),) for c in (1, 2)]
    else:
        sources = [((c, i, 1.0),) for c in range(3) for i in range(0, ix.size, 2)]
    rhs = np.zeros((3, n_x, n_r, len(sources)))
    for sigma, parts in enumerate(sources):
        for c, i, w in parts:
            rhs[c, ix[i], n_r - 1, sigma] += w
    xs = np.arange(ix[0] - 1, ix[-1] + 2)
    c, i, k = np.meshgrid(np.arange(3), xs, np.arange(n_r - 4, n_r), indexing="ij")
    return rhs.reshape(ms.n2, -1), ((c * n_x + i) * n_r + k).ravel()


TRUNCATED = (9, 512, 16)  # h_θ a/h_r ≈ 0.25: the high modes decay within 10-13 of 16 r-layers


# 2-3 s each: ν̄ = 0 in the full suite only
@pytest.mark.parametrize("nu_bar", [pytest.param(0.0, marks=pytest.mark.slow), 0.3])
@pytest.mark.parametrize("symmetric", [True, False])
def test_truncated_modes_equal_the_untruncated_solve(nu_bar, symmetric):
    """The mode solves of `TruncatedModeSolver` (real blocks, real and imaginary columns, the
    x-fold, r-truncation of the high modes) equal a plain sparse LU of every mode matrix on
    the whole (x, r) grid to round-off, at every row (those below the cut included), on a grid
    where the truncation happens; a symmetric load takes the fold."""
    scene = Scene(**{**PAPER, "nu_bar": nu_bar})
    ms = ModeSolver(scene, TRUNCATED)
    theta = UniformThetaGrid(TRUNCATED[1])
    rhs, rows = contact_loads(ms, scene, symmetric, theta)
    _, _, mirror, sign = ms.fold()
    top = np.zeros((3, TRUNCATED[0], TRUNCATED[2], 2))
    top[:, :, -1] = np.random.default_rng(3).standard_normal((3, TRUNCATED[0], 2))
    top = top.reshape(ms.n2, 2)
    rhs = np.hstack([rhs, top + sign[:, None] * top[mirror] if symmetric else top])
    c, s = theta.modes().stencil(2 * np.pi / TRUNCATED[1])
    fast = TruncatedModeSolver(ms)
    every_row = untruncated_mode_solve(ms, c, s, rhs)  # one LU per mode, read at either rows
    for rows_ in (rows, np.arange(ms.n2)):
        U = fast.solve(c, s, rhs, rows_)
        assert fast.folded is symmetric
        assert fast.depths.min() < TRUNCATED[2], "no mode was truncated"
        ref = every_row[:, rows_]
        assert U.shape == ref.shape == (c.size, rows_.size, rhs.shape[1])
        rel = np.abs(U - ref).max() / np.abs(ref).max()
        assert rel < 1e-12, f"truncated and untruncated mode solves differ by {rel:.3g}"


def test_the_foundation_reads_only_its_own_fields():
    """`model.foundation.responses` caches the mode responses by ``FOUNDATION_FIELDS`` (at
    Ē = 1): every other field of a scene (the shell's) leaves A₀'s parameters, the grid and the
    contact region's nodes unchanged; a scene differing in ν_F and τ_max gets the cached
    responses, which equal its own cold solve."""
    base = Scene(**PAPER)
    shape = (9, 16, 6)
    theta = UniformThetaGrid(shape[1])

    def seen(scene):
        unit = dataclasses.replace(scene, E_bar=1.0)
        grid = ContactGrid(unit, shape, (1.0, 2.0), theta)
        nodes = [c.tolist() for c in foundation_grid(unit, shape, stretch=(1.0, 2.0)).coords]
        local = [c.tolist() for c in grid.local.coords]
        return module_params(foundation_module(), unit), nodes, grid.ix.tolist(), local

    others = [f.name for f in dataclasses.fields(Scene)
              if f.name not in (*responses.FOUNDATION_FIELDS, "E_bar")]  # fmt: skip
    assert others, "every field is the foundation's"
    for name in others:
        value = getattr(base, name)
        changed = dataclasses.replace(base, **{name: value * 1.25 if value else 0.1})
        assert seen(changed) == seen(base), f"the foundation reads the shell's {name}"
    sources = load_sources(ContactGrid(base, shape, (1.0, 1.0), theta).ix.size, True)
    other = dataclasses.replace(base, nu_F=0.3, tau_max=3.0, E_bar=7.0)
    responses._unit_responses.cache_clear()
    first = responses.mode_responses(base, shape, (1.0, 1.0), None, sources)
    assert responses.mode_responses(other, shape, (1.0, 1.0), None, sources) is first
    responses._unit_responses.cache_clear()
    cold = responses.mode_responses(other, shape, (1.0, 1.0), None, sources)
    assert np.array_equal(cold.contact, first.contact)
    assert np.array_equal(cold.surface, first.surface)


def _shares_responses(cfg, first, second) -> bool:
    """Whether the study scenes of two figures get the same mode responses: the same
    foundation (`responses.FOUNDATION_FIELDS`) on the same numerics."""
    scenes = [study_scene(cfg, f)[1] for f in (first, second)]
    keys = [tuple(getattr(s, k) for k in responses.FOUNDATION_FIELDS) for s in scenes]
    return keys[0] == keys[1] and numerics(cfg, first) == numerics(cfg, second)


@pytest.mark.parametrize("change", ["paper", "figure9_a0", "figure8_numerics", "scene_a0"])
def test_grid_study_jobs_join_exactly_the_figures_sharing_responses(config, change):
    """`job_layout.grid_study_jobs` (read by the rules without the solver) joins consecutive
    figures exactly where the solver's own cache key says their study scenes share the mode
    responses, on the paper's configuration (Figures 8 and 9: a₀ = 1/4) and on changed ones,
    and its jobs cover every figure once, in order."""
    cfg = copy.deepcopy(config)
    f = cfg["foundation"]
    if change == "figure9_a0":
        f["figure9"]["a0"] = [0.3, *f["figure9"]["a0"][1:]]
    elif change == "figure8_numerics":
        f["figure8"]["numerics"] = {"n_r": 41}
    elif change == "scene_a0":
        f["scene"]["a0"] = 0.3
    jobs = job_layout.grid_study_jobs(f)
    assert [fig for job in jobs for fig in job] == list(f["grid_study"])
    for job in jobs:
        assert all(_shares_responses(cfg, a, b) for a, b in itertools.pairwise(job))
    for left, right in itertools.pairwise(jobs):
        assert not _shares_responses(cfg, left[-1], right[0])
    assert (jobs[0] == ["figure8", "figure9"]) == (change == "paper")


def test_orderings_kept_from_another_scene_give_the_same_solves():
    """The fill-reducing orderings `TruncatedModeSolver` keeps per sparsity pattern: a scene
    solved after another (a₀ differs; the truncation depths they share have one pattern)
    reuses its choices and gets the same responses, bit for bit, as from a cold start;
    clearing them makes the choices again."""
    theta = UniformThetaGrid(TRUNCATED[1])
    c, s = theta.modes().stencil(2 * np.pi / TRUNCATED[1])

    def responses(a0):
        ms = ModeSolver(Scene(**{**PAPER, "a0": a0}), TRUNCATED)
        rhs, rows = contact_loads(ms, Scene(**PAPER), True, theta)
        return TruncatedModeSolver(ms).solve(c, s, rhs, rows)

    TruncatedModeSolver.clear_orderings()
    cold = responses(0.25)
    own = set(TruncatedModeSolver._orderings)
    TruncatedModeSolver.clear_orderings()
    responses(0.3)
    shared = own & set(TruncatedModeSolver._orderings)
    assert len(shared) >= 2, f"{len(shared)} truncation depths shared: nothing to reuse"
    assert np.array_equal(responses(0.25), cold)
    TruncatedModeSolver.clear_orderings()
    assert not TruncatedModeSolver._orderings


@pytest.mark.parametrize("nu_bar", [0.0, 0.3])
def test_truncated_modes_of_loads_everywhere(nu_bar):
    """Loads on every row (Dirichlet rows included; nothing truncated), symmetric or not."""
    scene = Scene(**{**PAPER, "nu_bar": nu_bar})
    ms = ModeSolver(scene, SHAPE)
    _, _, mirror, sign = ms.fold()
    f = np.random.default_rng(4).standard_normal((ms.n2, 3))
    c, s = UniformThetaGrid(SHAPE[1]).modes().stencil(2 * np.pi / SHAPE[1])
    fast = TruncatedModeSolver(ms)
    for rhs, symmetric in ((f, False), (f + sign[:, None] * f[mirror], True)):
        U = fast.solve(c, s, rhs)
        assert fast.folded is symmetric and (fast.depths == SHAPE[2]).all()
        ref = untruncated_mode_solve(ms, c, s, rhs)
        rel = np.abs(U - ref).max() / np.abs(ref).max()
        assert rel < 1e-12, f"truncated and untruncated mode solves differ by {rel:.3g}"


THETA_GRIDS = {
    "clustered": lambda: SpectralThetaGrid.clustered(25, 10, 0.002),
    "uniform": lambda: UniformThetaGrid(24),
}


@pytest.fixture(scope="module", params=sorted(THETA_GRIDS))
def theta_system(request):
    """A θ-grid, its foundation (graded in r), the 3-D matrix on it and its sparse direct
    solve (`layered_lu`)."""
    scene = Scene(**PAPER)
    theta = THETA_GRIDS[request.param]()
    shape = (9, theta.size, 20)
    A = theta_matrix(ModeSolver(scene, shape, stretch=(1.0, 16.0)), theta).tocsc()
    return scene, theta, shape, A, layered_lu(A, shape)


@pytest.mark.slow  # the monolithic 3-D factorisation of the fixture: 4-9 s per θ-grid
@pytest.mark.parametrize("symmetric", [True, False])
def test_synthesised_modes_solve_the_3d_system(theta_system, symmetric):
    """On either θ-grid (`model.core.theta_grid`): the mode responses, synthesised with the
    grid's eigenvectors (U = Σ_m w_m Re(V_m (V⁻¹F)_m)), solve the 3-D system to round-off
    (backward error ‖AU − F‖/(‖A‖ ‖U‖) below 1e-15; measured 2e-18 on the clustered grid) and
    equal its sparse direct solve to the conditioning of that system (measured 1.7e-10
    relative on the clustered grid, the direct solve's own residual twice the modes'), for
    loads on r = a at two θ-nodes; on the clustered grid the r-truncation of the high modes
    happens."""
    scene, theta, shape, A, direct_solve = theta_system
    ms = ModeSolver(scene, shape, stretch=(1.0, 16.0))
    rhs, rows = contact_loads(ms, scene, symmetric, theta, (1.0, 16.0))
    modes = theta.modes()
    c_k, s_k = modes.stencil(2 * math.pi / shape[1])
    fast = TruncatedModeSolver(ms)
    all_modes = fast.solve(c_k, s_k, rhs, np.arange(ms.n2))
    U_modes = fast.solve(c_k, s_k, rhs, rows)
    assert fast.folded is symmetric
    if isinstance(theta, SpectralThetaGrid):  # (the uniform grid's truncation: tested above)
        assert fast.depths.min() < shape[2], "no mode was truncated"
    n_x, n_theta, n_r = shape
    c, i, k = np.unravel_index(rows, (3, n_x, n_r))
    Vw = modes.V * modes.weights
    for q in (0, 5):
        F = np.zeros((3, n_x, n_theta, n_r, rhs.shape[1]))
        F[:, :, q] = rhs.reshape(3, n_x, n_r, -1)
        F = F.reshape(A.shape[0], -1)
        U_all = np.einsum("jm,m,mrs->jrs", Vw, modes.V_inv[:, q], all_modes).real
        U_all = np.moveaxis(U_all.reshape(n_theta, 3, n_x, n_r, -1), 0, 2).reshape(F.shape)
        backward = np.abs(A @ U_all - F).max() / (spla.norm(A, np.inf) * np.abs(U_all).max())
        assert backward < 1e-15, f"backward error {backward:.3g}"
        U = np.einsum("jm,m,mrs->jrs", Vw, modes.V_inv[:, q], U_modes).real
        ref = direct_solve(F).reshape(3, n_x, n_theta, n_r, -1)
        ref = np.moveaxis(ref[c, i, :, k], 1, 0)  # (θ, row, load)
        rel = np.abs(U - ref).max() / np.abs(ref).max()
        assert rel < 1e-9, f"synthesised responses and the 3-D solve differ by {rel:.3g}"


def test_grid_study_x_edge_sequence_reads_the_smallest_x_spacing():
    """The grid study's x_edge sequence (edge layers added at a fixed grading ratio): h is the
    smallest x-spacing of each grid on ω̄ (next to x = ±ℓ), strictly decreasing, and every row
    records its x-grading."""
    from small_config import small_config

    from model.foundation.products import grid_study

    cfg = small_config()
    grids = [{"n_x_contact": n, "foundation_stretch": [g, 4.0]}
             for n, g in ((4, 2.0), (6, 4.0), (8, 8.0))]  # fmt: skip
    cfg["foundation"]["grid_study"] = {"figure9": {"x_edge": grids}}
    table = grid_study(cfg)
    assert np.all(np.diff(table["h"].to_numpy()) < 0)
    assert table["stretch_x"].tolist() == [2.0, 4.0, 8.0]
    scene = base_scene(cfg)
    for h, entry in zip(table["h"], grids, strict=True):
        shape = grid_shape(scene, entry["n_x_contact"], 12, clustered=True, n_r=9)
        x = np.asarray(foundation_grid(scene, shape, stretch=entry["foundation_stretch"]).nodes[0])
        inside = x[np.abs(x) <= scene.ell + 1e-12]
        assert h == pytest.approx(np.diff(inside).min(), rel=1e-12)


def test_grid_study_reports_a_grid_whose_force_balance_does_not_close():
    """Every solve of the grid study is checked as a stress-suite result is: a grid whose
    force balance does not close is marked ``balance_resolved`` False (not refused: a coarse
    grid of a sequence), one that closes True."""
    from small_config import small_config

    from model.foundation.products import grid_study

    cfg = small_config()
    cfg["foundation"]["grid_study"] = {"figure9": {"theta": [{"n_theta_contact": 3}, {}]}}
    table = grid_study(cfg)
    assert table["balance_resolved"].tolist() == [False, True]
    assert table["force_imbalance"][0] > cfg["foundation"]["numerics"]["balance_rtol"]
