"""The site's build (`python -m docs.build`), its browser check (`python -m docs.browser`), the
notebook runner (scripts/run_notebook.py) and the benchmarks (benchmarks/*.py) on bad input:
exit 2 and one line naming the argument, before any work or timing; an existing folder that is
not a built site is never replaced."""

import importlib.util
import sys
from pathlib import Path

import pytest

from docs import browser, build
from figures import figure4
from figures.common import run
from model import __main__ as cli

ROOT = Path(__file__).parents[1]
_spec = importlib.util.spec_from_file_location("run_notebook", ROOT / "scripts" / "run_notebook.py")
run_notebook = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(run_notebook)
sys.path.insert(0, str(ROOT / "benchmarks"))
import foundation_benchmark  # noqa: E402
import foundation_grid_study  # noqa: E402
import fresh_clone  # noqa: E402
import job_commits  # noqa: E402
import membrane_products  # noqa: E402
import mode_solver_benchmark  # noqa: E402
import skips  # noqa: E402
import slurm_resources  # noqa: E402
import work_precision  # noqa: E402


@pytest.fixture
def inputs(tmp_path) -> dict:
    """A results folder with what the build checks first, and bad files beside it."""
    (tmp_path / "results" / "notebooks").mkdir(parents=True)
    (tmp_path / "results" / "rulegraph.svg").write_text("<svg/>")
    (tmp_path / "results" / "config.json").write_text("{}")
    (tmp_path / "plain").write_text("x\n")
    (tmp_path / "list.json").write_text("[1]")
    (tmp_path / "empty.json").write_text("{}")
    (tmp_path / "folder" / "keep").parent.mkdir()
    (tmp_path / "folder" / "keep").write_text("mine\n")
    return {"dir": str(tmp_path), "results": str(tmp_path / "results"),
            "plain": str(tmp_path / "plain"), "list": str(tmp_path / "list.json"),
            "empty_json": str(tmp_path / "empty.json"),
            "folder": str(tmp_path / "folder")}  # fmt: skip


def site_args(inputs, *extra) -> list[str]:
    r = inputs["results"]
    return ["--results", r, "--notebooks", f"{r}/notebooks", "--rulegraph", f"{r}/rulegraph.svg",
            "--config", f"{r}/config.json", "--out", f"{inputs['dir']}/site", *extra]


CASES = {  # id: (command, argv with {name} for inputs, the words the message must hold)
    "results missing": (build.main, ["--results", "{dir}/none"], "--results = "),
    "config not an object": (build.main, "site --config {list}", "--config = "),
    "pages not JSON": (build.main, "site --pages-json {{", "--pages-json: not JSON"),
    "out a foreign folder": (build.main, "site --out {folder}", "is not a built site"),
    "out under a file": (build.main, "site --out {plain}/site", "--out = "),
    "results lack a table": (build.main, "site", "table1.csv is missing"),
    "site not built": (browser.main, ["{dir}"], "no index.html"),
    "notebook missing": (run_notebook.main, ["{dir}/none.py"], "NOTEBOOK = "),
    "notebook config": (run_notebook.main, ["paper/01_capstan_experiment.py", "--config",
                                            "{plain}"], "--config = "),  # fmt: skip
    "notebook out": (run_notebook.main, ["paper/01_capstan_experiment.py", "--out",
                                         "{plain}/n.ipynb"], "--out = "),  # fmt: skip
    "repeats 0": (skips.main, ["--repeats", "0"], "--repeats: 0 must be at least 1"),
    "skips section": (skips.main, ["--config", "{empty_json}"], "lacks 'membrane'"),
    "skips out": (skips.main, ["--out", "{plain}/s.csv"], "--out = "),
    "foundation count": (foundation_benchmark.main, ["--out", "{dir}/f.csv", "--skip-solver",
                                                     "--separate-repeats", "-1"],
                         "--separate-repeats: -1 must be at least 0"),  # fmt: skip
    "foundation config": (foundation_benchmark.main, ["--out", "{dir}/f.csv", "--config",
                                                      "{dir}"], "cannot be read"),  # fmt: skip
    "grid study out": (foundation_grid_study.main, ["--out", "{plain}/g.csv"], "--out = "),
    "grid study grids": (foundation_grid_study.main, ["--out", "{dir}/g.csv", "--grids=x"],
                         "--grids 'x'"),  # fmt: skip
    "grid study figures": (foundation_grid_study.main, ["--out", "{dir}/g.csv", "--figures",
                                                        "figure8,figure11"],
                           "--figures 'figure8,figure11'"),  # fmt: skip
    "job baseline": (job_commits.main, ["figure3", "--baseline", "nocommit", "--config",
                                        "{plain}"], "--baseline = 'nocommit'"),  # fmt: skip
    "job config": (job_commits.main, ["figure3", "--baseline", "HEAD", "--config",
                                      "{dir}/none.json"], "--config = "),  # fmt: skip
    "mode shapes": (mode_solver_benchmark.main, ["--shapes", "9x25"], "--shapes entry '9x25'"),
    "mode width": (mode_solver_benchmark.main, ["--shapes", "9x25x9", "--theta-width", "nan"],
                   "cluster width nan"),  # fmt: skip
    "products cores": (membrane_products.main, ["--cores", "0"], "--cores: 0 must be"),
    "work-precision section": (work_precision.main, ["membrane", "--out", "{dir}/w.csv",
                                                     "--config", "{empty_json}"],
                               "lacks 'work_precision'"),  # fmt: skip
    "profile folder": (slurm_resources.main, ["--benchmarks", "{dir}/none"], "not a folder"),
    "profile file": (slurm_resources.main, ["--benchmarks", "{dir}", "--profile",
                                            "{empty_json}"], "not a Snakemake profile"),
    "fresh clone commit": (fresh_clone.main, ["--commit", "no-such-commit"], "not a commit"),
    "unknown product": (cli.main, ["run", "figure99", "--out", "{dir}/o.csv"],
                        "argument NAME: invalid choice: 'figure99'"),
    "missing option": (cli.main, ["infer", "--mass-g", "10"], "required: --width"),
    "figure usage": (lambda argv: run(figure4.draw, argv), [],
                     "the following arguments are required: source"),  # fmt: skip
}


def status(command, argv) -> int:
    """``command(argv)``'s exit status, whether returned or raised (argparse, `arguments`)."""
    try:
        return command(argv)
    except SystemExit as exit_:
        return exit_.code


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_exits_2_in_one_line(case, inputs, capsys, monkeypatch):
    command, argv, words = CASES[case]
    if isinstance(argv, str):  # "site EXTRA...": the build's full command line, then EXTRA
        argv = site_args(inputs, *argv.split()[1:])
    monkeypatch.chdir(ROOT)
    assert status(command, [a.format(**inputs) for a in argv]) == 2
    err = capsys.readouterr().err
    lines = err.splitlines()
    assert len(lines) == 1 and "error: " in lines[0] and words in lines[0], err
    assert (Path(inputs["folder"]) / "keep").read_text() == "mine\n"
    assert not (Path(inputs["dir"]) / "site").exists()
