"""The figure scripts: PDFs that are the same bytes on every run, bad input refused in one line
(exit 2), titles from the configured scene, Section 3.3's measures one per panel, and Figures
9-10 against the thickness a - a0. Drawn from the reference copies of the results
(tests/reference/)."""

import importlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from figures.common import run

ROOT = Path(__file__).parents[1]
REFERENCE = ROOT / "tests" / "reference"

FIGURES = {  # figure -> config section of its scene
    "figure3": None, "table1_extended": None, "figure4": "membrane", "figure5": "membrane",
    "figure6": "membrane", "figure7": "membrane", "sensitivity": "membrane",
    "figure8": "foundation", "figure9": "foundation", "figure10": "foundation",
}  # fmt: skip


def scene(section: str) -> dict:
    with open(ROOT / "config" / "config.yaml") as f:
        return yaml.safe_load(f)[section]["scene"]


def draw(name: str, **changes):
    module = importlib.import_module(f"figures.{name}")
    data = pd.read_csv(REFERENCE / f"{name}.csv")
    if FIGURES[name] is None:
        return module.draw(data)
    return module.draw(data, {**scene(FIGURES[name]), **changes})


@pytest.mark.slow  # draws each figure twice: 1-2 s each
@pytest.mark.parametrize("name", sorted(FIGURES))
def test_pdf_is_the_same_bytes_on_every_run(name, tmp_path):
    """Drawn as rule figure does: the scene from the data job's configuration file."""
    args = []
    if FIGURES[name] is not None:
        cfg = tmp_path / "job.json"
        cfg.write_text(json.dumps({FIGURES[name]: {"scene": scene(FIGURES[name])}}))
        args = ["--config", str(cfg)]
    module = importlib.import_module(f"figures.{name}")
    for out in ("a.pdf", "b.pdf"):
        run(module.draw, [str(REFERENCE / f"{name}.csv"), str(tmp_path / out), *args])
    first = (tmp_path / "a.pdf").read_bytes()
    assert b"/CreationDate" not in first
    assert first == (tmp_path / "b.pdf").read_bytes()


@pytest.mark.parametrize(("name", "key", "value"), [
    ("figure4", "E", 2345.0), ("figure5", "V", 0.0234), ("figure6", "rho", 0.0234),
    ("figure7", "rho", 0.0234), ("sensitivity", "tau_max", 1.2345), ("figure8", "a0", 0.345),
    ("figure9", "E_bar", 23.45), ("figure10", "nu_F", 2.345),
])  # fmt: skip
def test_title_comes_from_the_scene(name, key, value):
    fig = draw(name, **{key: value})
    titles = [fig._suptitle.get_text() if fig._suptitle else ""]
    titles += [ax.get_title() for ax in fig.axes]
    assert any(f"{value:g}" in t for t in titles), titles


@pytest.mark.parametrize(("name", "panels"), [("figure8", 7), ("figure9", 7), ("figure10", 11)])
def test_each_measure_has_its_own_panel(name, panels):
    """One line per axis (no twin axes sharing a panel), one axis per measure, and no empty
    panel: every axis drawn is visible and holds its measure."""
    fig = draw(name)
    assert all(ax.get_visible() for ax in fig.axes)
    assert len(fig.axes) == panels
    assert all(len(ax.get_lines()) == 1 for ax in fig.axes)


def test_figure10_draws_the_total_beside_its_shear_and_normal_parts():
    fig = draw("figure10")
    titles = [sub.get_suptitle() for sub in fig.subfigs]
    assert [t.split(" ")[0] for t in titles] == ["total", "shear", "normal"], titles


GRID_STUDY = pd.DataFrame([  # the grid study's columns: two sequences through the figure grid
    {"figure": f, "value": 0.5, "sequence": seq, "n_x_contact": 16, "n_theta_contact": n,
     "theta_width": 1e-5, "n_r": n_r, "stretch_x": 256.0, "shear_l2_band_change": change}
    for f in ("figure8", "figure9", "figure10")
    for seq, n, n_r, change in (("theta", 60, 61, 0.02), ("theta", 120, 61, None),
                                ("r", 60, 61, 0.01), ("r", 60, 81, None))
])  # fmt: skip


@pytest.mark.parametrize("name", ["figure8", "figure9", "figure10"])
def test_grid_error_is_drawn_and_stated(name):
    """With the grid study, a measure's panel has error bars of its grid error (the largest
    change at the figure grid, 2 % here) and says so; without it, the panel says it is not
    measured."""
    module = importlib.import_module(f"figures.{name}")
    data = pd.read_csv(REFERENCE / f"{name}.csv")
    fig = module.draw(data, scene(FIGURES[name]), grid_study=GRID_STUDY)
    (shear,) = [sub for sub in fig.subfigs if sub.get_suptitle().startswith("shear")]
    band = [ax for ax in shear.axes if ax.get_title(loc="left").startswith("banded")]
    assert band and all("grid error ±2 %" in ax.get_title(loc="left") for ax in band)
    (bars,) = band[0].containers[0].lines[2]  # the error bars' segments
    y = band[0].get_lines()[0].get_ydata()
    heights = np.array([seg[1, 1] - seg[0, 1] for seg in bars.get_segments()])
    np.testing.assert_allclose(heights, 2 * 0.02 * np.abs(y), rtol=1e-12)
    others = [ax for ax in fig.axes if ax not in band]
    assert all("grid error not measured" in ax.get_title(loc="left") for ax in others)


@pytest.mark.parametrize("name", ["figure9", "figure10"])
def test_drawn_against_the_thickness(name):
    a = 1.25
    fig = draw(name, a=a)
    data = pd.read_csv(REFERENCE / f"{name}.csv")
    ax = fig.axes[0]
    np.testing.assert_allclose(ax.get_lines()[0].get_xdata(), a - data["a0"])
    assert any("thickness" in x.get_xlabel() for x in fig.axes)


def figure4_args(tmp_path, **changes) -> list[str]:
    """Figure 4's command line as rule figure gives it, with ``changes`` to its arguments."""
    cfg = tmp_path / "job.json"
    cfg.write_text(json.dumps({"membrane": {"scene": scene("membrane")}}))
    args = {"source": str(REFERENCE / "figure4.csv"), "out": str(tmp_path / "f.png"),
            "--config": str(cfg), **changes}  # fmt: skip
    return [args["source"], args["out"]] + (["--config", args["--config"]]
                                            if args["--config"] else [])  # fmt: skip


def refused(draw, argv) -> bool:
    """Whether `run` exited 2 on ``argv`` (`model.core.command_line.Parser.checked`)."""
    with pytest.raises(SystemExit) as exit_:
        run(draw, argv)
    return exit_.value.code == 2


@pytest.mark.parametrize(("changes", "named"), [
    ({"source": "missing.csv"}, "DATA.csv = 'missing.csv': no such file"),
    ({"source": str(REFERENCE)}, "not a CSV table"),
    ({"source": str(REFERENCE / "figure8.csv")}, "no column or scene parameter 'tau_max'"),
    ({"out": "figure.xyz"}, "OUT = 'figure.xyz': no format"),
    ({"out": "/proc/no/figure.png"}, "OUT = '/proc/no/figure.png': cannot write in /proc"),
    ({"--config": None}, "--config: this figure's title needs"),
    ({"--config": "missing.json"}, "--config = 'missing.json': no such file"),
    ({"--config": str(REFERENCE / "figure4.csv")}, "not JSON"),
])  # fmt: skip
def test_bad_input_is_refused_in_one_line_naming_it(changes, named, tmp_path, capsys):
    """Exit 2 and one line on standard error naming the argument; nothing written."""
    module = importlib.import_module("figures.figure4")
    assert refused(module.draw, figure4_args(tmp_path, **changes))
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and ": error: " in err and named in err, err
    assert not (tmp_path / "f.png").exists()


def test_empty_table_and_unwanted_scene_are_refused(tmp_path, capsys):
    module = importlib.import_module("figures.figure3")
    header = tmp_path / "header.csv"
    header.write_text((REFERENCE / "figure3.csv").read_text().splitlines()[0] + "\n")
    assert refused(module.draw, [str(header), str(tmp_path / "f.png")])
    assert "no rows" in capsys.readouterr().err
    cfg = tmp_path / "job.json"
    cfg.write_text(json.dumps({"membrane": {"scene": scene("membrane")}}))
    assert refused(module.draw, [str(REFERENCE / "figure3.csv"), str(tmp_path / "f.png"),
                                 "--config", str(cfg)])  # fmt: skip
    assert "this figure takes no scene" in capsys.readouterr().err


def test_the_command_exits_2_without_a_traceback(tmp_path):
    """``python -m figures.NAME`` itself, as a user runs it."""
    done = subprocess.run([sys.executable, "-m", "figures.chart", "missing.csv", "arc90.csv",
                           "--out", str(tmp_path / "chart.png")], cwd=ROOT,
                          capture_output=True, text=True)  # fmt: skip
    assert done.returncode == 2
    assert done.stderr == "chart.py: error: ERROR.csv = 'missing.csv': no such file\n"
