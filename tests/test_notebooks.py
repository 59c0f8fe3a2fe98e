"""The notebooks in paper/. Each is executed top to bottom by the workflow (rule notebook), and
`tests/test_site.py` builds the site through that rule on the small configuration, so a
notebook that fails fails the site's tests; a second execution here of the heavy ones on the
full configuration would repeat that on the figure grids, which `bash scripts/reproduce` runs.

Here: each notebook runs from wherever it is opened (its set-up cell finds the repository
root), an executed notebook shows its figures as ordinary images in any viewer (nbconvert),
and the reader's copy fills in every value (docs/reader_copy.py)."""

import base64
import subprocess
import sys
from pathlib import Path

import jupytext
import nbformat
import pytest
from nbconvert import HTMLExporter

from docs.notebook import FIGURE_COPY, without_figure_copies
from docs.reader_copy import fill, glued_text, reader_copy

ROOT = Path(__file__).parents[1]
NOTEBOOKS = sorted((ROOT / "paper").glob("[0-9][0-9]_*.py"))
PNG = base64.b64encode(b"\x89PNG\r\n\x1a\n").decode()


def test_there_are_notebooks():
    assert NOTEBOOKS


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_set_up_cell_finds_the_root_from_paper(path, tmp_path):
    """The first code cell (hidden on the site) moves to the repository root, from paper/ as
    from the root: the notebook reads config/, data/ and results/ by relative path."""
    cell = next(c for c in jupytext.read(path).cells if c.cell_type == "code")
    assert cell.metadata.get("tags") == ["remove-cell"]
    script = tmp_path / "setup.py"
    script.write_text(cell.source + "\nprint(os.getcwd(), Path('config/config.yaml').is_file())")
    for where in (ROOT / "paper", ROOT):
        done = subprocess.run([sys.executable, str(script)], cwd=where, capture_output=True,
                              text=True, check=True)  # fmt: skip
        assert done.stdout.split() == [str(ROOT), "True"], (where, done.stdout, done.stderr)


def test_plumbing_cells_are_hidden_on_the_site():
    """A code cell that only imports, glues or sets up carries remove-input or hide-input."""
    for path in NOTEBOOKS:
        for cell in jupytext.read(path).cells:
            if cell.cell_type != "code":
                continue
            tags = set(cell.metadata.get("tags", []))
            plumbing = "glue(" in cell.source or "glue_figure(" in cell.source or (
                cell.source.lstrip().startswith(("import ", "from ")))  # fmt: skip
            if plumbing:
                assert tags & {"remove-cell", "remove-input", "hide-input"}, (
                    f"{path.name}: a plumbing cell shows on the site: {cell.source[:60]!r}")
            assert "# noqa" not in cell.source, f"{path.name}: {cell.source[:60]!r}"


def executed_with_a_figure():
    """A small executed notebook as docs.notebook.glue_figure leaves one: a glue record and
    the figure's marked image output, a glued text, and markdown that uses both."""
    nb = nbformat.v4.new_notebook()
    code = nbformat.v4.new_code_cell("draw()")
    code.outputs = [
        nbformat.v4.new_output("display_data", data={"application/papermill.record/image/png":
                                                     PNG},
                               metadata={"scrapbook": {"name": "fig", "mime_prefix": ""}}),
        nbformat.v4.new_output("display_data", data={"image/png": PNG, "text/plain": "<Image>"},
                               metadata={FIGURE_COPY: "fig"}),
        nbformat.v4.new_output("display_data",
                               data={"application/papermill.record/text/plain": "'0.0123'"},
                               metadata={"scrapbook": {"name": "spread", "mime_prefix": ""}}),
    ]  # fmt: skip
    text = ("Spread {glue:text}`spread`, ν_F = {{ baseline_nu_F }}, printed {printed}`0.195`.\n\n"
            "```{glue:figure} fig\n:name: figure-x\n**Figure X.** {{ claim_x_verdict }}\n```")
    nb.cells = [code, nbformat.v4.new_markdown_cell(text)]
    return nb


def test_reader_copy_fills_in_every_value_and_keeps_the_figure():
    nb = reader_copy(executed_with_a_figure(), {"baseline_nu_F": "0.1953 ± 1e-10",
                                                "claim_x_verdict": "reproduced"})  # fmt: skip
    markdown = nb.cells[1].source
    assert markdown == ("Spread 0.0123, ν_F = 0.1953 ± 1e-10, printed 0.195.\n\n"
                        "***Figure X.** reproduced*")  # fmt: skip
    body, _ = HTMLExporter().from_notebook_node(nb)
    assert f"data:image/png;base64,{PNG}" in body
    assert "{{" not in body and "{glue" not in body


def test_reader_copy_refuses_an_unknown_name():
    from model.core.errors import ParameterError

    with pytest.raises(ParameterError, match="baseline_nu_F"):
        fill("{{ baseline_nu_F }}", {}, {})
    with pytest.raises(ParameterError, match="spread"):
        fill("{glue:text}`spread`", {}, {})


def test_the_site_drops_the_figure_copies_only():
    nb = executed_with_a_figure()
    without_figure_copies(nb)
    kinds = [o.metadata for o in nb.cells[0].outputs]
    assert all(FIGURE_COPY not in k for k in kinds) and len(kinds) == 2
    assert glued_text(nb) == {"spread": "0.0123"}


@pytest.mark.slow
def test_notebook_runs_from_paper_and_its_export_shows_the_figures(monkeypatch):
    """Notebook 01 executed with paper/ as its working directory, as Jupyter opens it (about
    10 s): it runs, and its HTML export shows Figure 3 as an image."""
    from nbclient import NotebookClient

    monkeypatch.delenv("PAPER_CONFIG_JSON", raising=False)  # config/config.yaml, as in Jupyter
    notebook = jupytext.read(ROOT / "paper" / "01_capstan_experiment.py")
    NotebookClient(notebook, timeout=300, kernel_name="python3",
                   resources={"metadata": {"path": str(ROOT / "paper")}}).execute()  # fmt: skip
    images = [o for c in notebook.cells if c.cell_type == "code" for o in c.outputs
              if "image/png" in o.get("data", {})]  # fmt: skip
    assert len(images) >= 2, "Figure 3 and Table 1 with the fabric's weight as images"
    body, _ = HTMLExporter().from_notebook_node(notebook)
    assert body.count("data:image/png;base64,") >= 2
