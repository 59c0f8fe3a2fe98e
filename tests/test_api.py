"""The public API (`model.membrane`, `model.foundation`, `model.experiment`): the documented
example (docs/pages/api.md; the README shows the same block) runs and gives Figure 7's reported
ν_F with its error estimate; the configured numerics are the default and change by keyword;
a one-grid `Numerics` is refused; the scenes' defaults are the configuration's; the packages
import their names lazily; every public name is on the API page."""

import copy
import dataclasses
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml
from small_config import small_config

from model import __main__ as cli
from model import experiment, foundation, membrane
from model.core.config import load
from model.core.errors import ParameterError
from model.core.products import compute
from model.membrane.belt import belt_nu_F
from model.membrane.grid_sequence import grid_text, plan_from

ROOT = Path(__file__).parents[1]
API_PAGE = ROOT / "docs" / "pages" / "api.md"
MARKER = "<!-- example: use it from Python -->"
REFERENCE = ROOT / "tests" / "reference"
CONFIG = load(ROOT / "config" / "config.yaml")


def example(path: Path) -> str:
    """The python block after `MARKER` in the Markdown file ``path``."""
    text = path.read_text()
    assert MARKER in text, f"{path.name} has no {MARKER}"
    block = re.match(r"\s*```python\n(.*?)\n```", text.split(MARKER, 1)[1], re.S)
    assert block, f"{path.name}: no python block right after {MARKER}"
    return block.group(1)


def test_the_documented_example_gives_figure_7s_value_with_its_error(capsys):
    """Five lines; the estimate is Figure 7's row at τ_max = 7/4, c = 2/40 (collocation on
    the configured grids) within the figure's regression tolerance, and it prints it."""
    code = example(API_PAGE)
    assert len(code.splitlines()) <= 5
    namespace: dict = {}
    exec(compile(code, str(API_PAGE), "exec"), namespace)
    estimate = namespace["estimate"]
    table = pd.read_csv(REFERENCE / "figure7.csv")
    row = table[(table["tau_max"] == 1.75) & (table["c"] == 0.05)].iloc[0]
    with open(REFERENCE / "tolerances.yaml") as f:
        atol = yaml.safe_load(f)["figure7"]["default"]["atol"]
    assert abs(estimate.value - row["nu_F"]) <= atol
    assert abs(estimate.error - row["nu_F_error"]) <= atol and 0 < estimate.error < 1e-6
    assert grid_text(estimate.grids) == row["grids"]
    assert estimate.method == row["method"] == "2d"
    assert f"nu_F = {row['nu_F']:.7f} ± {row['nu_F_error']:.1e}" in capsys.readouterr().out


def test_the_readme_shows_the_same_example():
    readme = ROOT / "README.md"
    if MARKER not in readme.read_text():
        pytest.skip(f"README.md has no example block yet (the line {MARKER} and the block of "
                    "docs/pages/api.md after it)")
    assert example(readme) == example(API_PAGE)


def test_the_default_numerics_are_the_configured_ones():
    plan = membrane.configured_numerics()
    assert plan == plan_from(CONFIG) and plan.numerics.accuracy == "spectral"
    assert foundation.configured_numerics() == foundation.Numerics.from_config(
        CONFIG["foundation"]["numerics"])


def test_numerics_change_by_keyword_and_refuse_an_unknown_entry():
    grids = [[17, 25], [33, 49], [65, 97]]
    plan = membrane.configured_numerics(accuracy=2, grids=grids, max_refinements=0)
    assert plan.numerics.accuracy == 2 and plan.grids == tuple(map(tuple, grids))
    assert (plan.numerics.n1, plan.numerics.n2) == (17, 25) and plan.max_refinements == 0
    with pytest.raises(ParameterError, match="membrane.numerics has no grid"):
        membrane.configured_numerics(grid=grids)
    assert foundation.configured_numerics(n_x_contact=24).n_x_contact == 24


def test_one_grid_numerics_are_refused():
    """`Numerics()` is one second-order 17 x 25 grid: no error estimate, so not a ν_F's."""
    with pytest.raises(TypeError, match="must be a Plan"):
        membrane.nu_F(membrane.Scene(c=0.05), membrane.Numerics())


def test_a_c0_scene_is_the_belt_equation_and_a_bad_scene_is_refused():
    estimate = membrane.nu_F(membrane.Scene(tau_max=2.0))
    assert estimate.method == "belt" and estimate.value == belt_nu_F(2.0, rho=0.01, V=0.01)
    with pytest.raises(ParameterError, match="tau_max"):
        membrane.nu_F(membrane.Scene(tau_max=0.5))


def test_the_scenes_defaults_are_the_configuration():
    scene = membrane.Scene()
    assert {k: getattr(scene, k) for k in CONFIG["membrane"]["scene"]} == \
        CONFIG["membrane"]["scene"]  # fmt: skip
    assert foundation.Scene() == foundation.Scene.from_config(CONFIG["foundation"]["scene"])


def test_foundation_solve_is_a_figure_row():
    """`solve` with the numerics of a figure gives that figure's row (on a coarse grid)."""
    cfg = small_config()
    numerics = foundation.configured_numerics(**cfg["foundation"]["numerics"])
    solution = foundation.solve(foundation.Scene(E_bar=50.0), numerics)
    cfg["foundation"]["figure8"]["E_bar"] = [50.0]
    row = compute("figure8", {"foundation": cfg["foundation"]}).iloc[0]
    measures = foundation.measures(solution)
    for column in ("total_displacement", "shear_l2", "shear_resultant"):
        assert measures[column] == row[column]


def test_experiment_infer_is_the_command_lines(tmp_path, capsys):
    """`infer` gives what ``python -m model infer`` reports for the same measurement, the
    membrane model too when c is not 0."""
    args = ["--t0", "0.098", "--tmax", "0.157", "0.147", "0.152", "--arc-deg", "63.5",
            "--width", "0.03", "--density-gsm", "50", "--radius", "0.05", "--curvature",
            "0.0005", "--json", str(tmp_path / "out.json")]  # fmt: skip
    cfg = copy.deepcopy(CONFIG)
    cfg["membrane"]["numerics"].update(small_config()["membrane"]["numerics"])
    (tmp_path / "small.yaml").write_text(yaml.safe_dump(cfg))
    assert cli.main(["infer", *args, "--config", str(tmp_path / "small.yaml")]) == 0
    reported = json.loads((tmp_path / "out.json").read_text())["methods"]
    m = experiment.Measurement(t0=0.098, tmax=(0.157, 0.147, 0.152), arc=math.radians(63.5),
                               width=0.03, density=0.05, r0=0.05, c=0.0005)
    got = experiment.infer(m, numerics=plan_from(cfg))
    assert sorted(got) == sorted(reported) == ["belt", "capstan", "membrane"]
    for method, e in got.items():
        assert e.mean == pytest.approx(reported[method]["nu_F"], rel=1e-9)
    assert sorted(experiment.infer(dataclasses.replace(m, c=0.0))) == ["belt", "capstan"]


def test_the_packages_import_their_names_lazily():
    """Importing the belt equation (or a rig measurement) imports no solver."""
    probe = ("import sys, model.membrane.belt, model.experiment.rig, model.foundation.scene; "
             "print(sorted(m for m in sys.modules if m.endswith(('solver', 'contact'))))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True, cwd=ROOT)  # fmt: skip
    assert out.stdout.strip() == "[]"


@pytest.mark.parametrize("package", [membrane, foundation, experiment], ids=lambda p: p.__name__)
def test_every_public_name_is_documented_on_the_api_page(package):
    page = API_PAGE.read_text()
    assert f".. currentmodule:: {package.__name__}" in page
    missing = [n for n in package.__all__ if not re.search(rf"^\.\. auto\w+:: {n}$", page, re.M)]
    assert not missing, f"{package.__name__}: not on docs/pages/api.md: {missing}"
    for name in package.__all__:
        assert getattr(package, name).__doc__, f"{package.__name__}.{name} has no docstring"
