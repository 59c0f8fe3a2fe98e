"""Memory estimated before it is taken (`model.core.resources`): a grid that does not fit in the
memory available is refused up front with exit 2, one line naming the grid and the estimate,
before any solve; the estimates hold above the peak memory measured on single solves."""

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from small_config import small_config

from model import __main__ as cli
from model.core import resources

ROOT = Path(__file__).parents[1]
CFG = small_config()


def run(product: str, section: str, numerics: dict, capsys) -> tuple[int, str]:
    cfg = {section: copy.deepcopy(CFG[section])}
    cfg[section]["numerics"].update(numerics)
    status = cli.main(["run", product, "--config-json", json.dumps(cfg), "--out",
                       str(ROOT / "results" / "unwritten.csv")])  # refused before it is written
    return status, capsys.readouterr().err


@pytest.mark.parametrize(("product", "section", "numerics", "words"), [
    ("figure8", "foundation", {"n_theta_contact": 30000},
     "foundation grid 9 x 80001 x 9 (n_x_contact 4, n_theta_contact 30000, n_r 9): needs about"),
    ("figure8", "foundation", {"n_r": 200000}, "n_r 200000): needs about 76 TiB"),
    ("figure6", "membrane", {"accuracy": 2, "grids": [[2049, 1025], [4097, 2049], [8193, 4097]]},
     "membrane grid 2049 x 1025 (accuracy 2): needs about"),
])  # fmt: skip
def test_a_grid_that_does_not_fit_is_refused_before_any_solve(product, section, numerics,
                                                              words, capsys):  # fmt: skip
    status, err = run(product, section, numerics, capsys)
    errors = [line for line in err.splitlines() if "error" in line]
    assert status == 2 and len(errors) == 1 and words in errors[0], err
    assert "of the" in errors[0] and "available" in errors[0]
    assert "solved" not in err and "Traceback" not in err


def test_the_check_is_against_this_machine_s_available_memory(monkeypatch, capsys):
    """The configured grids pass on this machine; with 100 MiB available the figure grid of
    the foundation does not."""
    monkeypatch.setattr(resources, "available", lambda: 100 * 2**20)
    status, err = run("figure8", "foundation", {"n_x_contact": 16, "n_theta_contact": 60,
                                                "n_r": 61}, capsys)  # fmt: skip
    assert status == 2 and "more than 80% of the 100 MiB available" in err, err


def test_bootstrap_resamples_are_bounded(capsys):
    argv = ["infer", "--mass-g", "10", "--tmax-g", "16", "15", "--width", "3cm",
            "--density-gsm", "50", "--radius", "5cm", "--resamples", "1000000000"]
    assert cli.main(argv) == 2
    assert "--resamples = 1000000000: must be in 1 ... 1e+07" in capsys.readouterr().err


PEAK = """
import json, re, sys
sys.path.insert(0, "tests")
from dataclasses import replace
from small_config import small_config
cfg = small_config()
kind, grid = sys.argv[1], json.loads(sys.argv[2])
if kind == "membrane":
    from model.membrane.grid_sequence import plan_from
    from model.membrane.scene import Scene
    from model.membrane.solver import solve
    plan = plan_from(cfg)
    num = replace(plan.numerics, n1=grid[0], n2=grid[1], accuracy=grid[2])
    scene = Scene(**{**cfg["membrane"]["scene"], "c": 0.025})
    run = lambda: solve(scene, num)
else:
    from model.foundation.contact import ContactSolver
    from model.foundation.grid import numerics_shape
    from model.foundation.products import base_scene, numerics
    num, scene = numerics(cfg, "figure8", **grid), base_scene(cfg)
    run = lambda: ContactSolver(scene, num).solve()
def high_water():  # VmHWM: this process's own peak (ru_maxrss keeps the forking parent's)
    text = open("/proc/self/status").read()
    return int(re.search(r"VmHWM:\\s+(\\d+) kB", text).group(1)) * 1024
before = high_water()
run()
print(json.dumps(high_water() - before))
"""


@pytest.mark.slow
@pytest.mark.parametrize(("kind", "grid"), [
    ("membrane", [129, 65, 2]), ("membrane", [129, 65, 4]), ("membrane", [49, 25, "spectral"]),
    ("foundation", {"n_theta_contact": 96}), ("foundation", {"n_r": 200}),
    ("foundation", {"n_x_contact": 32}),
])  # fmt: skip
def test_the_estimate_holds_above_the_measured_peak(kind, grid):
    """One solve in a fresh process (one BLAS thread): its peak resident memory (VmHWM) above
    what it held before, against the estimate (at most 4 times the peak: an estimate that refuses
    grids that fit is no better than none)."""
    done = subprocess.run([sys.executable, "-c", PEAK, kind, json.dumps(grid)], cwd=ROOT,
                          capture_output=True, text=True, check=True,
                          env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})  # fmt: skip
    peak = json.loads(done.stdout.splitlines()[-1])
    if kind == "membrane":
        estimate = resources.membrane_bytes(grid[0], grid[1], grid[2], True)
    else:
        from model.foundation.grid import numerics_shape
        from model.foundation.products import base_scene, numerics

        num = numerics(CFG, "figure8", **grid)
        shape = numerics_shape(base_scene(CFG), num)
        estimate = resources.foundation_bytes(shape, num.n_x_contact, num.n_theta_contact,
                                              num.x_symmetric)  # fmt: skip
    assert peak <= estimate <= 4 * peak, (peak / 2**20, estimate / 2**20)


def test_the_forensic_study_refuses_a_huge_grid_before_any_solve(monkeypatch):
    """A uniform grid of 30000 θ-intervals was refused after most of the study's solves, under
    the hint of foundation.numerics, a key that does not set it."""
    from model.core.errors import ParameterError
    from model.foundation import forensics

    cfg = copy.deepcopy(CFG)
    cfg["forensics"]["foundation"]["uniform_grids"] = [[4, 30000]]
    solved = []
    monkeypatch.setattr(forensics, "solve_scene", lambda *args: solved.append(args))
    monkeypatch.setattr(forensics, "figure_solve", lambda *args: solved.append(args))
    with pytest.raises(ParameterError, match=r"forensics\.foundation\.uniform_grids: the "
                                             r"uniform_4x30000 grid .* use fewer nodes "
                                             r"\(forensics\.foundation\.uniform_grids\)"):
        forensics.foundation_table(cfg)
    assert not solved


def test_every_product_of_a_command_is_estimated_before_the_first_is_computed(capsys):
    """``run figure6 figure8`` with a Figure 8 grid that does not fit solved Figure 6 whole,
    then refused Figure 8."""
    cfg = copy.deepcopy({k: CFG[k] for k in ("membrane", "foundation")})
    cfg["foundation"]["numerics"]["n_theta_contact"] = 30000
    out = [str(ROOT / "results" / f"unwritten{i}.csv") for i in (1, 2)]
    status = cli.main(["run", "figure6", "figure8", "--config-json", json.dumps(cfg),
                       "--out", out[0], "--out", out[1]])  # fmt: skip
    err = capsys.readouterr().err
    assert status == 2 and "n_theta_contact 30000" in err and err.count("\n") == 1, err
    assert "computing figure6" not in err
