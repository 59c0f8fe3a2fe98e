"""Every reader of results/ checks what it reads: the site's build (`python -m docs.build`), the
figure commands, ``python -m model infer --chart`` and the chart's interpolation refuse a
NaN, an infinity, a blank, a text cell in a numeric column, a truncated table or figure, a
corrupt notebook and an edited chart node, with exit 2 and one line naming the file (and the
row and column), before any page or figure is made; a failed build leaves the previous site
as it was."""

import json
import os
import shutil
from pathlib import Path

import pytest
import yaml

import docs.performance as performance
from docs import build
from figures import figure4
from figures.common import run
from model import __main__ as cli
from model.core.files import write_json
from model.core.inputs import read_table

ROOT = Path(__file__).parents[1]
REFERENCE = ROOT / "tests" / "reference"
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
NOTEBOOK = {"cells": [], "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
PNG = (b"\x89PNG\r\n\x1a\n" + b"\x00\x00\x00\rIHDR" + b"\x00" * 17
       + b"\x00\x00\x00\x00IEND\xaeB`\x82")  # a signature, a header, the end chunk


def replaced(path: Path, old: str, new: str, count: int = 1) -> None:
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, count))


def set_cell(path: Path, row: int, column: int, value: str) -> None:
    """Cell (``row``, ``column``) of the CSV ``path`` (row 1: the first after the header)."""
    lines = path.read_text().splitlines()
    cells = lines[row].split(",")
    cells[column] = value
    lines[row] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


@pytest.fixture
def site(tmp_path, tmp_path_factory, monkeypatch) -> dict:
    """A results folder of the reference copies (the default configuration's tables), a
    notebook, a figure, the rule graph and the configuration: what the site's build reads.
    The Performance page reads no job times (an empty logs folder, not the repository's) and
    the committed benchmark data without its work–precision tables (`docs.performance`'s
    root a copy of benchmarks/ without them: their figures take seconds to draw; a scene of
    each is drawn in tests/test_docs_pages.py)."""
    root = tmp_path_factory.mktemp("root")  # not beside --out: the build leaves nothing there
    shutil.copytree(ROOT / "benchmarks", root / "benchmarks",
                    ignore=shutil.ignore_patterns("work_precision", "__pycache__"))
    monkeypatch.setattr(performance, "ROOT", root)
    results = tmp_path / "results"
    shutil.copytree(REFERENCE, results, ignore=shutil.ignore_patterns(
        "*.yaml", "stress", "chart", "work_precision"))  # the timings' references hold no times
    write_json(read_table(results / "values.csv", "values"), results / "values.json")
    (results / "notebooks").mkdir()
    (results / "notebooks" / "01_capstan_experiment.ipynb").write_text(json.dumps(NOTEBOOK))
    (results / "figure4.png").write_bytes(PNG)
    (results / "rulegraph.svg").write_text("<svg/>")
    (results / "config.json").write_text(json.dumps(CONFIG))
    r = str(results)
    argv = ["--results", r, "--notebooks", f"{r}/notebooks", "--rulegraph", f"{r}/rulegraph.svg",
            "--config", f"{r}/config.json", "--logs", str(tmp_path / "logs"),
            "--out", str(tmp_path / "site")]  # fmt: skip
    return {"results": results, "argv": argv, "out": tmp_path / "site"}


CORRUPT = {  # id: (file, old, new, the words the one line must hold)
    "NaN nu_F in figure4": ("figure4.csv", "0.08078229916513667", "nan",
                            "figure4.csv: row 1 (line 2), column 'nu_F': 'nan' is not a finite"),
    "NaN at Figure 6's minimum": ("figure6.csv", "0.19500050594704124", "NaN",
                                  "figure6.csv: row 2 (line 3), column 'nu_F'"),
    "inf in table1": ("table1.csv", "0.3895954351046222", "inf",
                      "table1.csv: row 1 (line 2), column 'mu_capstan': 'inf'"),
    "NaN baseline in values.json": ("values.json", '"value": 0.195262005087464', '"value": NaN',
                                    "values.json: not JSON with finite numbers"),
    "null baseline in values.json": ("values.json", '"value": 0.195262005087464',
                                     '"value": null', "field 'value': None"),
    "text cell in figure5": ("figure5.csv", "0.0,", "zero,", "column 'rho': 'zero' is text"),
}  # fmt: skip


def test_the_site_refuses_a_blank_cell(site, capsys):
    set_cell(site["results"] / "figure8.csv", 2, 1, "")
    err = refused(build.main, site["argv"], capsys)
    assert "figure8.csv: row 2 (line 3), column 'total_displacement': an empty cell" in err


def refused(command, argv, capsys) -> str:
    """The one line ``command(argv)`` printed as it exited 2."""
    with pytest.raises(SystemExit) as exit_:
        command(argv)
    err = capsys.readouterr().err
    assert exit_.value.code == 2 and err.count("\n") == 1 and "Traceback" not in err, err
    return err


@pytest.mark.parametrize("case", sorted(CORRUPT))
def test_the_site_is_not_built_from_corrupt_results(case, site, capsys):
    name, old, new, words = CORRUPT[case]
    replaced(site["results"] / name, old, new)
    assert words in refused(build.main, site["argv"], capsys)
    assert not site["out"].exists()


def test_the_site_refuses_a_truncated_table_figure_or_notebook(site, capsys):
    table = site["results"] / "figure7.csv"
    table.write_text(table.read_text()[:-40])
    assert "figure7.csv: truncated" in refused(build.main, site["argv"], capsys)
    shutil.copy(REFERENCE / "figure7.csv", table)
    figure = site["results"] / "figure4.png"
    figure.write_bytes(PNG[:20])
    assert "figure4.png': not a whole PNG" in refused(build.main, site["argv"], capsys)
    figure.write_bytes(PNG)
    notebook = site["results"] / "notebooks" / "01_capstan_experiment.ipynb"
    notebook.write_text('{"cells": [')
    assert "is not a valid notebook" in refused(build.main, site["argv"], capsys)


class FakeSphinx:
    """Stands in for Sphinx's process: writes a page into the output folder and myst-nb's
    jupyter_execute/ beside it, exits ``status``."""

    status = 1

    def __init__(self, command, env=None):
        self.out = Path(command[-1])
        self.out.mkdir(parents=True, exist_ok=True)
        (self.out.parent / "jupyter_execute").mkdir(exist_ok=True)
        (self.out / "index.html").write_text("new site")
        (self.out / ".buildinfo").write_text("")

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def wait(self):
        return self.status

    def poll(self):
        return self.status


@pytest.mark.parametrize("status", [1, 0])
def test_the_site_is_swapped_in_only_when_the_build_succeeds(status, site, monkeypatch):
    """A Sphinx that fails (a corrupt notebook it cannot render) leaves the previous site as
    it was, and no temporary folder; one that succeeds replaces it."""
    site["out"].mkdir()
    (site["out"] / ".buildinfo").write_text("")
    (site["out"] / "index.html").write_text("previous site")
    monkeypatch.setattr(FakeSphinx, "status", status)
    monkeypatch.setattr(build.subprocess, "Popen", FakeSphinx)
    assert build.main(site["argv"]) == status
    page = (site["out"] / "index.html").read_text()
    assert page == ("new site" if status == 0 else "previous site")
    assert sorted(p.name for p in site["out"].parent.iterdir()) == ["results", "site"]


FIGURE_CASES = {  # id: (old, new, words)
    "NaN": ("0.08078229916513667", "nan", "column 'nu_F': 'nan' is not a finite number"),
    "inf": ("0.08078229916513667", "inf", "'inf' is not a finite number"),
    "text cell": ("0.08078229916513667", "oops", "'oops' is text where the table promises"),
    "truncated": ("belt\n", "be", "truncated"),
    "underscores": ("0.08078229916513667", "0_0_8", "'0_0_8' is text"),  # float(): 8.0
}


@pytest.mark.parametrize("case", sorted(FIGURE_CASES))
def test_a_figure_is_not_drawn_from_a_corrupt_table(case, tmp_path, capsys):
    data = tmp_path / "figure4.csv"
    shutil.copy(REFERENCE / "figure4.csv", data)
    old, new, words = FIGURE_CASES[case]
    text = data.read_text()
    data.write_text(text.replace(old, new, 1) if case != "truncated" else text[:-3])
    cfg = tmp_path / "job.json"
    cfg.write_text(json.dumps({"membrane": {"scene": CONFIG["membrane"]["scene"]}}))
    argv = [str(data), str(tmp_path / "f.png"), "--config", str(cfg)]
    assert words in refused(lambda a: run(figure4.draw, a), argv, capsys)
    assert not (tmp_path / "f.png").exists()


# --- infer --chart --------------------------------------------------------------------------

RIG = ["infer", "--mass-g", "10", "--tmax-g", "16", "15", "15", "15", "16", "--arc-deg", "63.5",
       "--width", "5cm", "--radius", "5cm", "--density-gsm", "50", "--curvature", "2mm"]


@pytest.fixture
def chart_dir(tmp_path) -> Path:
    """results/chart/ as the workflow writes it, from the reference copies (default
    configuration): one table per arc and the interpolation error."""
    lines = (REFERENCE / "chart" / "nodes.csv").read_text().splitlines()
    folder = tmp_path / "chart"
    folder.mkdir()
    for arc in ("90.0", "63.5"):
        rows = [r for r in lines[1:] if r.split(",")[1] == arc]
        (folder / f"arc{float(arc):g}.csv").write_text("\n".join([lines[0], *rows]) + "\n")
    shutil.copy(REFERENCE / "chart" / "interpolation_error.csv", folder)
    return folder


def infer_status(chart_dir, capsys, *extra) -> tuple[int, str]:
    status = cli.main([*RIG, "--chart", str(chart_dir), *extra])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return status, err


def test_infer_reads_a_good_chart(chart_dir, tmp_path, capsys):
    status, _ = infer_status(chart_dir, capsys, "--json", str(tmp_path / "o.json"))
    assert status == 0
    result = json.loads((tmp_path / "o.json").read_text())  # valid JSON: no NaN token
    assert 0.3 < result["methods"]["membrane"]["nu_F"] < 0.4


def node_row(chart_dir: Path, beta: str, c: str) -> tuple[Path, str]:
    """(the arc 63.5 table, its row at R = 1.5 with ``beta`` and ``c``)."""
    path = chart_dir / "arc63.5.csv"
    row = next(r for r in path.read_text().splitlines()
               if r.split(",")[2:5] == ["1.5", beta, c])  # fmt: skip
    return path, row


def scaled(row: str, columns: list[int], factor: float) -> str:
    cells = row.split(",")
    for j in columns:
        cells[j] = repr(float(cells[j]) * factor)
    return ",".join(cells)


CHART_CASES = {  # id: (how the chart is corrupted, the words)
    "empty": (lambda d: (d / "arc63.5.csv").write_text(""), "arc63.5.csv': empty"),
    "header only": (lambda d: (d / "arc63.5.csv").write_text(
        (d / "arc63.5.csv").read_text().splitlines()[0] + "\n"), "no rows"),
    "binary": (lambda d: (d / "arc63.5.csv").write_bytes(b"\x00\xff\xfe" * 50),
               "not a CSV table"),
    "NaN stated error": (lambda d: replaced(d / "interpolation_error.csv", ",0.0035160054179474987",
                                            ",nan"), "'nan' is not a finite number"),
    "negative stated error": (lambda d: (d / "interpolation_error.csv").write_text(
        (d / "interpolation_error.csv").read_text().replace(",2.0,0.0035", ",-2.0,0.0035")),
        "is negative"),
    "NaN node": (lambda d: set_cell(d / "arc63.5.csv", 30, 8, "nan"),
                 "row 30 (line 31), column 'nu_F': 'nan' is not a finite number"),
    "a node's nu_F times 1.5": (lambda d: replaced(d / "arc63.5.csv", node_row(d, "0.05",
                                "0.1")[1], scaled(node_row(d, "0.05", "0.1")[1], [8], 1.5)),
                                "column 'correction'"),
    "a c = 0 node times 1.5 throughout": (lambda d: replaced(d / "arc63.5.csv", node_row(
        d, "0.05", "0.0")[1], scaled(node_row(d, "0.05", "0.0")[1], [8, 9, 10, 11], 1.5)),
        "but the belt equation gives"),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(CHART_CASES))
def test_infer_refuses_a_corrupt_chart(case, chart_dir, tmp_path, capsys):
    corrupt, words = CHART_CASES[case]
    corrupt(chart_dir)
    status, err = infer_status(chart_dir, capsys, "--json", str(tmp_path / "o.json"))
    lines = [line for line in err.splitlines() if "error" in line]
    assert status == 2 and len(lines) == 1 and words in lines[0], err
    assert not (tmp_path / "o.json").exists()


def test_a_further_table_is_read_as_the_table_its_path_names():
    """`--table summary=results/forensics/membrane_summary.csv` is checked as
    forensics/membrane_summary, not as an undeclared ``membrane_summary``."""
    from model.core.columns import table_at

    assert table_at("results/forensics/membrane_summary.csv") == "forensics/membrane_summary"
    assert table_at("x/results/figure4.csv") == "figure4"
    assert table_at("results/variants/law8/figure6.csv") == "variants/law8/figure6"
    assert table_at("results/chart/arc90.csv") == "chart/arc90"
    assert table_at("elsewhere/unknown.csv") == "unknown"


def test_the_site_checks_the_benchmark_stress_and_forensic_files_it_shows(site, capsys):
    """The Performance page's work-precision and stress tables and the forensic figures the
    claims link to were shown unchecked: a NaN run time, a cut stress row and a cut PNG."""
    timings = site["results"] / "work_precision" / "membrane.csv"
    timings.parent.mkdir()
    text = (ROOT / "benchmarks" / "results" / "work_precision" / "membrane.csv").read_text()
    lines = text.splitlines()
    cells = lines[1].split(",")
    cells[lines[0].split(",").index("seconds") + 1] = "nan"  # the scene's comma: one more
    timings.write_text("\n".join([lines[0], ",".join(cells), *lines[2:]]) + "\n")
    assert "column 'seconds': 'nan' is not a finite" in refused(build.main, site["argv"], capsys)
    timings.unlink()
    stress = site["results"] / "stress" / "membrane.csv"
    stress.parent.mkdir()
    stress.write_text((REFERENCE / "stress" / "membrane.csv").read_text()[:-30])
    assert "membrane.csv: truncated" in refused(build.main, site["argv"], capsys)
    stress.unlink()
    (site["results"] / "forensics" / "membrane.png").write_bytes(PNG[:20])
    assert "membrane.png': not a whole PNG" in refused(build.main, site["argv"], capsys)
    assert not site["out"].exists()


@pytest.mark.parametrize("source", ["fifo", "/dev/zero"])
def test_a_figure_refuses_a_stream_or_a_device(source, tmp_path, capsys):
    """A FIFO as the data file hung; /dev/zero ended in a MemoryError traceback."""
    data = tmp_path / "figure4.csv"
    if source == "fifo":
        os.mkfifo(data)
    else:
        data = Path(source)
    cfg = tmp_path / "job.json"
    cfg.write_text(json.dumps({"membrane": {"scene": CONFIG["membrane"]["scene"]}}))
    argv = [str(data), str(tmp_path / "f.png"), "--config", str(cfg)]
    assert "not a regular file" in refused(lambda a: run(figure4.draw, a), argv, capsys)


def test_a_configuration_that_never_ends_is_refused(tmp_path, capsys):
    """/dev/zero as --config ended in a MemoryError traceback."""
    out = tmp_path / "t.csv"
    assert cli.main(["run", "table1", "--out", str(out), "--config", "/dev/zero"]) == 2
    err = capsys.readouterr().err
    assert "/dev/zero cannot be read (not a regular file)" in err and err.count("\n") == 1
    assert not out.exists()


def test_a_nan_in_a_job_configuration_is_refused_naming_its_key(tmp_path, capsys):
    """A NaN tau0 in results/config/<job>.json reached Figure 4's title with exit 0."""
    data = tmp_path / "figure4.csv"
    shutil.copy(REFERENCE / "figure4.csv", data)
    cfg = tmp_path / "job.json"
    cfg.write_text(json.dumps({"membrane": {"scene": {**CONFIG["membrane"]["scene"],
                                                      "tau0": float("nan")}}}))  # fmt: skip
    argv = [str(data), str(tmp_path / "f.png"), "--config", str(cfg)]
    err = refused(lambda a: run(figure4.draw, a), argv, capsys)
    assert "membrane.scene.tau0 is not a finite number" in err


def test_the_readme_table_is_not_made_from_a_nan(tmp_path, capsys):
    """`python -m docs.readme` ended in a TypeError traceback on a NaN in values.csv."""
    from docs import readme

    shutil.copytree(REFERENCE, tmp_path / "ref", ignore=shutil.ignore_patterns("*.yaml"))
    set_cell(tmp_path / "ref" / "values.csv", 1, 1, "nan")
    shutil.copy(ROOT / "README.md", tmp_path / "README.md")
    argv = ["--results", str(tmp_path / "ref"), "--readme", str(tmp_path / "README.md")]
    assert "column 'value': 'nan' is not a finite" in refused(readme.main, argv, capsys)
