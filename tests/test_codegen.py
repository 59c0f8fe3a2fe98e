"""Code generation: jets, determinism, staleness, Jacobians, and the assembled system.

- jet conversion round-trips and refuses derivatives of order > 2;
- generation is deterministic (twice in one process, and in a process with another hash seed);
- the committed ``model/generated/*.py`` are current: cheap form, the input and code-generator
  SHA-256 in each header against freshly built equation sets; full form, byte comparison with
  what ``derivations.generate`` writes now;
- every generated ∂R/∂(jet) agrees with central differences of the generated residual, and is
  zero for the jet symbols R does not list;
- Taylor test of the assembled F(U), J(U): the log–log slope of ‖F(U + hV) − F(U) − hJV‖ is 2.
"""

import functools
import importlib
import os
import pickle
import subprocess
import sys
import time

import numpy as np
import pytest
import sympy as sp
from test_manufactured import CASES, _grid, equation_set

from derivations import codegen, generate
from derivations.jet import (
    EquationSet,
    from_jet,
    jet_dependencies,
    jet_symbols,
    parse_jet_name,
    to_jet,
)
from model.core.operator import DiscreteOperator, System

x1, x2 = sp.symbols("x1 x2", real=True)
u1, u2 = sp.Function("u1")(x1, x2), sp.Function("u2")(x1, x2)


def test_jet_round_trip_and_names():
    mu = sp.Symbol("mu")
    expr = mu * u1.diff(x1, x2) + sp.sqrt(u1**2 + u2**2) * u2.diff(x1) + u1.diff(x2, 2)
    jet = to_jet(expr, (x1, x2), (u1, u2))
    s = {n: sp.Symbol(n, real=True) for n in ("u1", "u1_12", "u1_22", "u2", "u2_1")}
    assert jet == mu * s["u1_12"] + sp.sqrt(s["u1"] ** 2 + s["u2"] ** 2) * s["u2_1"] + s["u1_22"]
    assert from_jet(jet, (x1, x2), (u1, u2)) == expr
    assert [d.name for d in jet_dependencies(expr, (x1, x2), (u1, u2))] == list(s)
    assert [j.name for j in jet_symbols((x1, x2), (u1,))] == [
        "u1", "u1_1", "u1_2", "u1_11", "u1_12", "u1_22"
    ]
    assert parse_jet_name("u3_13") == ("u3", (0, 2)) and parse_jet_name("nu_F") == ("nu_F", ())


def test_equation_set_pickles_and_is_read_only():
    eqs = generate.TARGETS["verify_friction"][1]()
    assert pickle.loads(pickle.dumps(eqs)) == eqs
    with pytest.raises(TypeError):
        eqs.boundaries["x1_min"] = ()


def test_jet_errors():
    with pytest.raises(ValueError, match="order 3 > 2"):
        to_jet(u1.diff(x1, 2, x2), (x1, x2), (u1, u2))
    with pytest.raises(ValueError, match="not one of the unknowns"):
        to_jet(sp.Function("w")(x1, x2), (x1, x2), (u1, u2))
    with pytest.raises(ValueError, match="neither coordinates, parameters"):
        EquationSet("bad", (x1, x2), (u1,), (), (u1.diff(x1) - sp.Symbol("k"),))
    with pytest.raises(ValueError, match="not a Python identifier"):
        EquationSet("bad", (x1, x2), (u1,), (), (u1,), {"r = a": (u1,)})
    with pytest.raises(TypeError, match="not an applied function"):
        EquationSet("bad", (x1, x2), (sp.Function("u1")(x1),), (), ())


def test_constants_broadcast_to_the_coordinates():
    m = importlib.import_module("model.generated.verify_friction")
    x = np.linspace(0, 1, 7)
    jet = {n: np.full(7, 0.5) for n in m.JET}
    jac = m.interior_0_jacobian(x, x, jet, {"mu": 1.0, "nu_F": 0.2})
    assert jac["u1_11"].shape == (7,) and np.all(jac["u1_11"] == 1)
    speed = m.extra_tangential_speed_jacobian(x, x, jet, {})
    assert list(speed) == ["u1", "u2"] and np.allclose(speed["u1"], 0.5 / np.sqrt(0.5))


@pytest.mark.slow  # rebuilds the derivations: 2-9 s
def test_deterministic_in_process_and_across_hash_seeds():
    name = "shell_limiting_derived"
    first = generate.module_text(name)
    assert first == generate.module_text(name)
    code = f"from derivations.generate import module_text; print(module_text({name!r}), end='')"
    env = {**os.environ, "PYTHONHASHSEED": "12345"}
    other = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    ).stdout
    assert other == first


@functools.cache
def built(name: str):
    """The equation set of the target ``name``, built from the derivations once per test
    process: both staleness checks below read the same fresh build."""
    return generate.TARGETS[name][1]()


@pytest.mark.slow  # rebuilds the derivations: 2-9 s
def test_generated_headers_current():
    """Cheap staleness check (about 3 s cold: building the equation sets): each file's
    INPUT_SHA256 and CODEGEN_SHA256 against freshly built equation sets."""
    start = time.perf_counter()
    stale = []
    for name in generate.TARGETS:
        path = generate.OUT_DIR / f"{name}.py"
        now = (codegen.input_sha256(built(name)), codegen.codegen_sha256())
        if generate.header_hashes(path) != now:
            stale.append(name)
    elapsed = time.perf_counter() - start
    assert not stale, (
        f"stale generated modules {stale}: run python -m derivations.generate ({elapsed:.1f} s)"
    )


@pytest.mark.slow  # rebuilds the derivations: 2-9 s
def test_generated_files_byte_identical():
    """Full staleness check (about 6 s): every file equals what the generator writes now."""
    stale = [
        name
        for name in generate.TARGETS
        if (generate.OUT_DIR / f"{name}.py").read_text() != generate.module_text(name, built(name))
    ]
    assert not stale, f"stale generated modules {stale}: run python -m derivations.generate"


def test_committed_modules_are_the_targets():
    """The workflow takes its code-generation targets from the committed modules'
    names (rules/codegen.smk): they must be exactly derivations.generate.TARGETS."""
    committed = {p.stem for p in generate.OUT_DIR.glob("*.py")} - {"__init__"}
    assert committed == set(generate.TARGETS), (
        f"without a target: {sorted(committed - set(generate.TARGETS))}; without a module: "
        f"{sorted(set(generate.TARGETS) - committed)} (run python -m derivations.generate)"
    )


def test_check_cli_names_stale_files(tmp_path, monkeypatch, capsys):
    name = "verify_laplace_sphere"
    monkeypatch.setattr(generate, "OUT_DIR", tmp_path)
    monkeypatch.setattr(generate, "ROOT", tmp_path)
    assert generate.main([name]) == 0
    assert generate.main(["--check", name]) == 0
    path = tmp_path / f"{name}.py"
    path.write_text(path.read_text().replace("k*u1", "2*k*u1"))
    assert generate.main(["--check", name]) == 1
    assert f"{name}.py" in capsys.readouterr().err
    assert generate.main([name]) == 0  # the input hash matches, the code generator's too:
    assert generate.main(["--check", name]) == 1  # the cache keeps the edited file ...
    assert generate.main(["--force", name]) == 0
    assert generate.main(["--check", name]) == 0  # ... until forced
    with pytest.raises(SystemExit):
        generate.main(["no_such_target"])


def _sample(case, n=40, seed=1):
    """Random coordinates in the case's box and random jets in (0.5, 1.5)."""
    rng = np.random.default_rng(seed)
    module = importlib.import_module(f"model.generated.{case.target}")
    x = [rng.uniform(lo, hi, n) for lo, hi in zip(case.lower, case.upper, strict=True)]
    jet = {name: rng.uniform(0.5, 1.5, n) for name in module.JET}
    return module, x, jet


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_jacobian_matches_central_differences(case):
    module, x, jet = _sample(case)
    worst = {}
    for key, deps in module.DEPENDS.items():
        residual = getattr(module, f"{key}_residual")
        jac = getattr(module, f"{key}_jacobian")(*x, jet, case.params)
        assert list(jac) == list(deps)
        for name in module.JET:
            step = 1e-6 * np.maximum(1, np.abs(jet[name]))
            plus = residual(*x, {**jet, name: jet[name] + step}, case.params)
            minus = residual(*x, {**jet, name: jet[name] - step}, case.params)
            fd = (plus - minus) / (2 * step)
            if name not in deps:
                assert np.all(fd == 0), f"{key} depends on {name}, not listed in DEPENDS"
                continue
            scale = 1 + np.abs(jac[name]).max() + np.abs(plus).max() * 1e-3
            worst[key, name] = np.abs(fd - jac[name]).max() / scale
    bad = {k: f"{v:.1e}" for k, v in worst.items() if v > 1e-6}
    assert not bad, f"{case.id}: analytic vs central-difference Jacobian (scaled error): {bad}"


def _system(case, level=0):
    """The System of a case on its coarsest grid: on each boundary's faces (an earlier boundary
    taking shared edge and corner nodes) that boundary's rows, elsewhere, and for components
    the boundary has no row for, the interior rows."""
    grid = _grid(case, level)
    module = importlib.import_module(f"model.generated.{case.target}")
    op = DiscreteOperator(module, grid, case.params)
    owner = {}
    for b in module.BOUNDARIES:
        for cond in case.faces[b]:
            for node in grid.where(**cond):
                owner.setdefault(int(node), b)
    blocks = []
    for k, interior in enumerate(module.INTERIOR):
        rest = set(range(grid.size))
        for b, keys in module.BOUNDARIES.items():
            nodes = sorted(n for n, o in owner.items() if o == b)
            if k < len(keys) and nodes:
                blocks.append((np.array(nodes), keys[k]))
                rest -= set(nodes)
        blocks.append((np.array(sorted(rest)), interior))
    return System(op, blocks), grid


def _fields(case, grid):
    eqs = equation_set(case.target)
    fns = [sp.lambdify(eqs.coords, f, "numpy") for f in case.fields(*eqs.coords)]
    x = grid.coords
    return np.concatenate([np.broadcast_to(f(*x), x[0].shape) for f in fns])


TAYLOR_IDS = (
    "verify_friction",
    "membrane_derived",
    "membrane_printed_regularised-slip",
    "shell_limiting_derived",
)
TAYLOR_CASES = [c for c in CASES if c.id in TAYLOR_IDS]


@pytest.mark.parametrize("case", TAYLOR_CASES, ids=lambda c: c.id)
def test_taylor_slope_two(case):
    """‖F(U + hV) − F(U) − hJ(U)V‖ ∝ h²: fitted log–log slope within 0.1 of 2."""
    system, grid = _system(case)
    U = _fields(case, grid)
    V = np.random.default_rng(2).uniform(-1, 1, U.size) * 0.1
    F0, J0 = system.F(U), system.J(U)
    hs = 2.0 ** -np.arange(1, 7)
    r = [np.linalg.norm(system.F(U + h * V) - F0 - h * (J0 @ V)) for h in hs]
    slope = np.polyfit(np.log(hs), np.log(r), 1)[0]
    print(f"{case.id}: Taylor slope {slope:.4f}")
    assert abs(slope - 2) < 0.1, f"{case.id}: Taylor slope {slope:.3f}, remainders {r}"


def test_system_coverage_errors_and_param_column():
    case = next(c for c in CASES if c.id == "membrane_derived")
    system, grid = _system(case)
    U = _fields(case, grid)
    blocks = [(nodes, key) for nodes, key, _ in system.blocks]
    with pytest.raises(ValueError, match="not covered by any block"):
        System(system.op, blocks[:-1])
    with pytest.raises(ValueError, match="already covered"):
        System(system.op, blocks + blocks[:1])
    with pytest.raises(ValueError, match="extra scalar"):
        System(system.op, [(grid.interior(), "extra_f3")])
    # F is affine in nu_F (the friction law), so the central difference is exact to rounding
    col = system.param_column(U, "nu_F")
    F0 = system.F(U)
    F1 = system.F(U, {"nu_F": case.params["nu_F"] + 1.0})
    assert np.abs(F1 - F0 - col).max() < 1e-6 * (1 + np.abs(F0).max())
    # a parameter given per node is sliced at the nodes evaluated
    field = np.full(grid.size, case.params["nu_F"])
    assert np.array_equal(system.F(U, {"nu_F": field}), F0)
    with pytest.raises(ValueError, match="expected a scalar"):
        system.F(U, {"nu_F": np.ones(3)})
