"""The site's pages written from data (docs/performance.py, docs/decisions.py) and the errata's
folder of entries waiting to be placed (paper/errata.d/): each builds from what exists and
says what is missing, so a fresh clone builds the site too."""

import re
from pathlib import Path

import jupytext
import pandas as pd
import pytest

import docs.build
import docs.performance as performance
from docs.decisions import FIELDS, decisions, decisions_page

ROOT = Path(__file__).parents[1]


@pytest.fixture
def empty_root(tmp_path, monkeypatch):
    """A repository root without committed benchmark data (benchmarks/fresh_clone.py kept:
    the page reads its aims)."""
    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "benchmarks" / "fresh_clone.py").write_text(
        (ROOT / "benchmarks" / "fresh_clone.py").read_text())
    (tmp_path / "benchmarks" / "arguments.py").write_text(
        (ROOT / "benchmarks" / "arguments.py").read_text())
    monkeypatch.setattr(performance, "ROOT", tmp_path)
    return tmp_path


def test_performance_page_builds_from_nothing_and_says_so(empty_root, tmp_path):
    page = performance.page(tmp_path / "results", tmp_path / "logs", tmp_path / "site")
    assert "No work–precision table for the membrane" in page
    assert "No work–precision table for the foundation" in page
    assert "No job times" in page
    assert "No history" in page
    assert "`benchmarks/results/skips.csv` does not exist" in page
    assert "No stress tables" in page
    assert "![" not in page


def test_performance_page_draws_what_exists(empty_root, tmp_path):
    """The job times, the fresh-clone history, a stress table and the committed work–precision
    tables are drawn or tabled: of the latter the first scene each (a panel takes about a
    second to draw; the site of the small workflow, tests/test_site.py, draws them whole)."""
    logs = tmp_path / "logs" / "benchmarks"
    for rule, seconds in (("foundation_grid_study", 184.0), ("figure", 3.5), ("docs", 20.0)):
        (logs / rule).mkdir(parents=True)
        pd.DataFrame({"s": [seconds], "h:m:s": ["0:00:01"], "max_rss": [500.0]}).to_csv(
            logs / rule / f"{rule}.tsv", sep="\t", index=False)
    history = empty_root / "benchmarks" / "history"
    history.mkdir()
    (history / "fresh_clone.csv").write_text(
        (ROOT / "benchmarks" / "history" / "fresh_clone.csv").read_text())
    stress = tmp_path / "results" / "stress"
    stress.mkdir(parents=True)
    (stress / "membrane.csv").write_text(
        (ROOT / "tests" / "reference" / "stress" / "membrane.csv").read_text())
    work_precision = empty_root / "benchmarks" / "results" / "work_precision"
    work_precision.mkdir(parents=True)
    for study in performance.STUDIES:
        table = pd.read_csv(ROOT / "benchmarks" / "results" / "work_precision" / f"{study}.csv")
        first = table[table["scene"] == table["scene"].iloc[0]]
        first.to_csv(work_precision / f"{study}.csv", index=False)
    site = tmp_path / "site"
    site.mkdir()
    page = performance.page(tmp_path / "results", tmp_path / "logs", site)
    for study in performance.STUDIES:
        assert f"![work against precision, {study}, the committed benchmark](" in page, study
    figures = sorted((site / "performance").glob("work_precision_*.png"))
    assert len(figures) == 2 and all(f.stat().st_size > 1000 for f in figures), figures
    assert "3 jobs whose wall times sum to 208 s" in page
    assert page.index("| foundation_grid_study |") < page.index("| docs |")
    assert "![the longest jobs](performance/jobs.png)" in page
    assert (site / "performance" / "jobs.png").stat().st_size > 1000
    assert (site / "performance" / "fresh_clone.png").stat().st_size > 1000
    assert "| tau_max |" in page  # the stress outcomes, one row per sweep
    assert "No `results/stress/foundation.csv`." in page


def test_every_committed_history_row_has_the_contract_columns():
    history = pd.read_csv(ROOT / "benchmarks" / "history" / "fresh_clone.csv")
    assert list(history.columns)[:7] == ["date", "commit", "machine", "blas_kernel",
                                         "reproduce_s", "test_s", "tier_s"]  # fmt: skip
    assert history[["reproduce_s", "test_s", "tier_s"]].gt(0).all().all()


def test_design_decisions_are_complete_entries():
    entries = decisions()
    assert len({e["key"] for e in entries}) == len(entries) >= 10
    assert any(not e["adopted"] for e in entries), "the measured, not adopted, are there"
    page = decisions_page()
    for entry in entries:
        assert set(FIELDS) <= set(entry)
        assert f"(decision-{entry['key']})=" in page


def test_a_decision_without_its_why_is_refused(tmp_path):
    (tmp_path / "d.yaml").write_text("- {key: x, title: X, section: '2.3', adopted: true, "
                                     "tried: t, measured: []}\n")  # fmt: skip
    with pytest.raises(ValueError, match="why"):
        decisions(tmp_path / "d.yaml")


def test_errata_entries_waiting_in_errata_d_are_folded_into_the_page(tmp_path, monkeypatch):
    folder = tmp_path / "errata.d"
    folder.mkdir()
    (folder / "b.md").write_text("### B\n\n- **Printed:** b.\n")
    (folder / "a.md").write_text("### A\n\n- **Printed:** a.\n")
    monkeypatch.setattr(docs.build, "ERRATA_D", folder)
    text = docs.build.errata()
    assert text.startswith((ROOT / "paper" / "errata.md").read_text())
    assert text.index("### A") < text.index("### B")
    monkeypatch.setattr(docs.build, "ERRATA_D", tmp_path / "none")
    assert docs.build.errata() == (ROOT / "paper" / "errata.md").read_text()


def test_errata_entries_have_the_four_parts():
    """Every entry of paper/errata.md (a ### heading with bullets) gives the printed form,
    the derived or reproduced one, the test that holds it and the effect."""
    text = (ROOT / "paper" / "errata.md").read_text()
    for entry in text.split("\n### ")[1:]:
        title, body = entry.split("\n", 1)
        if title.startswith("Readings of"):
            continue  # readings of the printed text that change nothing: no effect to state
        for part in ("**Printed:**", "**Held by:**", "**Effect:**"):
            assert part in body, f"errata entry {title!r} lacks {part}"
        assert "**Derived" in body or "**Reproduced" in body, title


@pytest.mark.parametrize("argv, words", [
    (["{dir}/none.ipynb", "--out", "{dir}/o.ipynb"], "NOTEBOOK = "),
    (["{plain}", "--out", "{dir}/o.ipynb"], "NOTEBOOK = "),
    (["{notebook}", "--results", "{dir}/none", "--out", "{dir}/o.ipynb"], "--results = "),
    (["{notebook}", "--results", "{dir}", "--config", "{plain}", "--out", "{dir}/o.ipynb"],
     "--config = "),
    (["{notebook}", "--results", "{dir}", "--config", "{json}", "--out", "{plain}/o.ipynb"],
     "--out = "),
])  # fmt: skip
def test_reader_copy_refuses_bad_input_in_one_line(argv, words, tmp_path, capsys):
    from docs.reader_copy import main

    (tmp_path / "plain").write_text("x\n")
    (tmp_path / "n.ipynb").write_text("{}")
    (tmp_path / "c.json").write_text("{}")
    names = {"dir": tmp_path, "plain": tmp_path / "plain", "notebook": tmp_path / "n.ipynb",
             "json": tmp_path / "c.json"}
    with pytest.raises(SystemExit) as exit_:
        main([a.format(**names) for a in argv])
    assert exit_.value.code == 2
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 1 and words in lines[0], lines
    assert not (tmp_path / "o.ipynb").exists()


def test_readme_tool_refuses_a_readme_without_its_markers(tmp_path, capsys):
    from docs.readme import main

    (tmp_path / "README.md").write_text("# a readme\n")
    with pytest.raises(SystemExit) as exit_:
        main(["--readme", str(tmp_path / "README.md")])
    assert exit_.value.code == 2
    assert "no <!-- verdicts -->" in capsys.readouterr().err
    assert (tmp_path / "README.md").read_text() == "# a readme\n"


def display_math_lines(markdown: str) -> list[str]:
    """The lines inside $$ … $$ that Markdown would read as a list item (``+ x``, ``- x``,
    ``* x`` at the start of a line), where the $$ continues a paragraph (in a list item, after
    text) rather than opening a math block after a blank line: there the marker interrupts the
    paragraph and splits the equation."""
    bad, inside, block, previous = [], False, False, ""
    for line in markdown.splitlines():
        if inside and not block and re.match(r"^\s*[-+*]\s", line):
            bad.append(line.strip())
        if line.count("$$") % 2 == 1:
            inside = not inside
            block = inside and not previous.strip()
        previous = line
    return bad


def test_display_math_is_not_split_into_list_items():
    assert display_math_lines("- text\n  $$a\n  - b$$\n- item") == ["- b$$"]
    assert display_math_lines("text\n\n$$a\n  - b$$\n") == []
    sources = [ROOT / "paper" / "errata.md", *sorted((ROOT / "docs" / "pages").glob("*.md"))]
    texts = [p.read_text() for p in sources]
    texts += [c.source for p in sorted((ROOT / "paper").glob("[0-9][0-9]_*.py"))
              for c in jupytext.read(p).cells if c.cell_type == "markdown"]  # fmt: skip
    bad = [line for text in texts for line in display_math_lines(text)]
    assert not bad, f"display math lines read as list items: {bad}"
