"""The site's build (`python -m docs.build`), its browser check (`python -m docs.browser`) and
the notebook runner (scripts/run_notebook.py) on bad input: exit 2 and one line naming the
argument, before any work; an existing folder that is not a built site is never replaced."""

import importlib.util
from pathlib import Path

import pytest

from docs import browser, build

ROOT = Path(__file__).parents[1]
_spec = importlib.util.spec_from_file_location("run_notebook", ROOT / "scripts" / "run_notebook.py")
run_notebook = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(run_notebook)


@pytest.fixture
def inputs(tmp_path) -> dict:
    """A results folder with what the build checks first, and bad files beside it."""
    (tmp_path / "results" / "notebooks").mkdir(parents=True)
    (tmp_path / "results" / "rulegraph.svg").write_text("<svg/>")
    (tmp_path / "results" / "config.json").write_text("{}")
    (tmp_path / "plain").write_text("x\n")
    (tmp_path / "list.json").write_text("[1]")
    (tmp_path / "folder" / "keep").parent.mkdir()
    (tmp_path / "folder" / "keep").write_text("mine\n")
    return {"dir": str(tmp_path), "results": str(tmp_path / "results"),
            "plain": str(tmp_path / "plain"), "list": str(tmp_path / "list.json"),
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
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_exits_2_in_one_line(case, inputs, capsys, monkeypatch):
    command, argv, words = CASES[case]
    if isinstance(argv, str):  # "site EXTRA...": the build's full command line, then EXTRA
        argv = site_args(inputs, *argv.split()[1:])
    monkeypatch.chdir(ROOT)
    assert command([a.format(**inputs) for a in argv]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "error: " in err and words in err, err
    assert (Path(inputs["folder"]) / "keep").read_text() == "mine\n"
    assert not (Path(inputs["dir"]) / "site").exists()
