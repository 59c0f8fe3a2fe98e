"""The documentation site, built as the workflow builds it (``snakemake docs``) in a scratch copy
of the repository on the small configuration (tests/small_config.py, given with
``--configfile``, so the real results/ is untouched), then read as a reader would: the
claims table, the links, the provenance of every page, the numbers read from results/ at
build time, and the pages in headless Chromium (no request leaves the site, the math is
rendered, every image loads).
"""

import html
import json
import re
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest
from conftest import copy_of
from scratch import planned_rules, snakemake
from small_config import CONTACT_ANGLE_DEG

from docs.browser import check, chromium, screenshot
from docs.claims import claims
from docs.provenance import commit, config_hash
from docs.values import Results, with_error

ROOT = Path(__file__).parents[1]
VERDICTS = re.compile(r"^(reproduced( \(not by [\w, ]+\))?|not reproduced|"
                      r"reproduced only by variant [\w, ]+|reproduced only by reading .+|"
                      r"reproduced by .+; not by .+|misprint in the paper|"
                      r"not assessed)$")  # fmt: skip
NOTEBOOK_PAGES = sorted(p.stem for p in (ROOT / "paper").glob("[0-9][0-9]_*.py"))
SITE_PAGES = ["running", "outputs", "testing", "performance", "design"]

needs_graphviz = pytest.mark.skipif(
    shutil.which("dot") is None,
    reason="graphviz (dot) is not installed: bash scripts/install-system-packages",
)
needs_chromium = pytest.mark.skipif(
    shutil.which("chromium") is None or shutil.which("chromedriver") is None,
    reason="chromium and chromium-driver are not installed: bash scripts/install-system-packages",
)


@pytest.fixture(scope="module")
def workdir(small_workflow) -> Path:
    """A scratch repository whose workflow and site were built on the small configuration
    (tests/conftest.py: built once per pytest run)."""
    return small_workflow


@pytest.fixture(scope="module")
def site(workdir) -> Path:
    return workdir / "results" / "site"


class Page(HTMLParser):
    """The ids, links, images and text (outside code and scripts) of an HTML page."""

    CODE = {"pre", "code", "script", "style"}

    def __init__(self, path: Path):
        super().__init__()
        self.ids, self.links, self.images, self.text = set(), [], [], []
        self.in_code = 0
        self.feed(path.read_text())

    def handle_endtag(self, tag):
        self.in_code -= tag in self.CODE

    def handle_starttag(self, tag, attrs):
        self.in_code += tag in self.CODE
        attrs = dict(attrs)
        if "id" in attrs:
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])
        if tag == "img":
            self.images.append(attrs.get("src", ""))

    def handle_data(self, data):
        if not self.in_code:
            self.text.append(data)


def claims_rows(site: Path) -> list[list[str]]:
    """The cells (text) of each row of the front page's claims table."""
    page = (site / "index.html").read_text()
    body = page.split('<table class="claims">')[1].split("</table>")[0].split("<tbody>")[1]
    rows = re.findall(r"<tr id=\"claim-[^\"]+\">(.*?)</tr>", body, re.S)
    cells = [re.findall(r"<td[^>]*>(.*?)</td>", row, re.S) for row in rows]
    return [[re.sub(r"<[^>]+>", "", c).strip() for c in row] for row in cells]


@pytest.mark.slow
@needs_graphviz
def test_front_page_has_one_row_per_claim_with_a_verdict(site, workdir):
    rows = claims_rows(site)
    expected = claims(Results(workdir / "results"))
    assert len(rows) == len(expected) >= 20
    for says, value, verdict, _ in rows:
        assert says and value, (says, value)
        assert VERDICTS.match(verdict), verdict


@pytest.mark.slow
@needs_graphviz
def test_every_page_is_there_and_its_links_resolve(site):
    pages = ["index", *NOTEBOOK_PAGES, "errata", "workflow", *SITE_PAGES]
    for name in pages:
        assert (site / f"{name}.html").is_file(), name
    for name in pages:
        for href in Page(site / f"{name}.html").links:
            if re.match(r"^[a-z]+:", href):
                continue  # no links leave the site (the browser test checks requests)
            target, _, anchor = href.partition("#")
            path = (site / target) if target else site / f"{name}.html"
            assert path.is_file(), f"{name}: broken link {href}"
            if anchor and path.suffix == ".html":
                assert anchor in Page(path).ids, f"{name}: no anchor for {href}"
    leftovers = [p.name for p in site.parent.iterdir() if p.name == "jupyter_execute"
                 or p.name.startswith(f".{site.name}.")]  # the build's own folders
    assert not leftovers, leftovers


@pytest.mark.slow
@needs_graphviz
def test_every_page_states_commit_configuration_and_date(site, workdir):
    config = json.loads((workdir / "results" / "config.json").read_text())
    assert config["experiment"]["contact_angle_deg"] == CONTACT_ANGLE_DEG
    for path in site.glob("*.html"):
        if path.name in ("search.html", "genindex.html"):
            continue
        line = re.search(r'<p class="provenance">(.*?)</p>', path.read_text(), re.S)
        assert line, f"{path.name}: no provenance line"
        assert f"configuration <code>{config_hash(config)}</code>" in line.group(1), path.name
        assert re.search(r"Results of commit <code>[^<]+</code>", line.group(1)), path.name
        if path.stem in ("index", *NOTEBOOK_PAGES):
            assert re.search(r"dated \d{4}-\d\d-\d\d \d\d:\d\d UTC", line.group(1)), path.name


def test_commit_names_the_checkout():
    head = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=ROOT,
                          capture_output=True, text=True)  # fmt: skip
    if head.returncode != 0:
        pytest.skip("not a git checkout: git rev-parse HEAD failed")
    assert commit(ROOT).startswith(head.stdout.strip())


@pytest.mark.slow
@needs_graphviz
def test_notebooks_ran_with_the_workflows_configuration(site):
    """The --configfile's contact angle reached notebook 01 (it prints θ)."""
    text = html.unescape((site / "01_capstan_experiment.html").read_text())  # outputs too
    assert "configuration: the workflow's configuration" in text
    assert "theta = 1.047198 rad" in text  # 60 degrees


@pytest.mark.slow
@needs_graphviz
def test_no_substitution_left_unresolved(site):
    for path in site.glob("*.html"):
        text = "".join(Page(path).text)
        assert "{{" not in text, f"{path.name}: unresolved substitution"


@pytest.mark.slow
@needs_graphviz
def test_a_changed_value_reaches_the_pages(workdir, tmp_path):
    """Change the baseline ν_F in values.json and rebuild (in a copy of the built repository):
    the front page and notebook 04's prose show the new number (they read it at build time),
    and nothing else reran."""
    workdir = copy_of(workdir, tmp_path)
    site = workdir / "results" / "site"
    path = workdir / "results" / "values.json"
    values = json.loads(path.read_text())
    row = values["baseline_nu_F"]
    row["value"] = 0.4321987654
    path.write_text(json.dumps(values))
    assert planned_rules(workdir, "docs", "--configfile", "small.yaml") == {"docs"}
    snakemake(workdir, "docs", "--configfile", "small.yaml")
    shown = with_error(row["value"], row["error"])
    assert shown.startswith("0.432"), shown
    assert shown in (site / "index.html").read_text()
    assert shown in (site / "04_membrane_results.html").read_text()


@pytest.mark.slow
@needs_graphviz
def test_reader_copy_of_a_notebook_shows_figures_and_values(workdir, site):
    """results/notebooks/NN.ipynb, exported by `jupyter nbconvert --to html`, shows its figures
    as images and the site's values where the markdown names them."""
    target = "results/notebooks/01_capstan_experiment.ipynb"
    snakemake(workdir, target, "--configfile", "small.yaml")
    done = subprocess.run([sys.executable, "-m", "jupyter", "nbconvert", "--to", "html",
                           "--stdout", str(workdir / target)], capture_output=True, text=True,
                          check=True)  # fmt: skip
    page = html.unescape(done.stdout)
    assert page.count("data:image/png;base64,") >= 2  # Figure 3, Table 1 with the weight
    assert "{{" not in page and "{glue:" not in page and "{printed}" not in page
    mean = Results(workdir / "results").table("table1").iloc[0]["mean_g"]
    assert f"{mean:g}" in page


@pytest.mark.slow
@needs_graphviz
def test_errata_and_generated_pages_show_their_numbers(site):
    """The errata's effects, the performance and design pages: built, their substitutions and
    math resolved (the browser test renders the math)."""
    errata = "".join(Page(site / "errata.html").text)
    assert errata.count("Effect:") >= 10
    assert "Design decisions" in (site / "design.html").read_text()
    performance = (site / "performance.html").read_text()
    assert "Job times of the last run" in performance


@pytest.mark.slow
@needs_graphviz
def test_report_groups_every_figure_and_table_by_section(workdir, tmp_path):
    """``snakemake --report``: every figure and table of the workflow, with its caption, under
    its paper section (the small workflow ran rule all: the report needs every file it
    shows)."""
    snakemake(workdir, "--report", str(tmp_path / "report.html"), "--configfile", "small.yaml")
    report = (tmp_path / "report.html").read_text()
    for section in ("Section 2.1: Table 1 and Figure 3", "Section 2.3: the membrane",
                    "Section 3.3: the shell-membrane"):  # fmt: skip
        assert section in report, section
    for caption in ("Table 1 recomputed", "against the applied tension", "Figure 9: the same",
                    "Variant law8", "The grid-refinement study"):  # fmt: skip
        assert caption in report, caption


@pytest.mark.slow
@needs_graphviz
@needs_chromium
@pytest.mark.parametrize("page", ["index", "01_capstan_experiment", "05_foundation_results",
                                  "errata", "performance"])
def test_page_in_chromium(site, page, tmp_path):
    """No request leaves file:// or localhost, every math element is rendered by MathJax and
    no raw TeX shows, every image loads; the front page's screenshot goes to
    results/site/screenshots/."""
    driver = chromium(str(tmp_path / "profile"))
    try:
        report = check(driver, site / f"{page}.html")
        if page == "index":
            screenshot(driver, site / "index.html", site / "screenshots" / "index.png")
    finally:
        driver.quit()
    assert report.requests, "no request recorded: the network log is not working"
    assert not report.problems(), report.problems()
    if page != "performance":  # tables and charts only
        assert report.math_elements > 0
    if page not in ("index", "errata"):
        assert report.images, "the page shows no figure"
    if page == "index":
        assert (site / "screenshots" / "index.png").stat().st_size > 10_000


# the rows and the tally the front page adds to its claims (docs/claims.py, docs/front_page.py)
NEW_ROWS = ("normal_stresses", "figure10_shear")
READ_ROWS = """
return Array.from(document.querySelectorAll('table.claims tbody tr')).map(tr => ({
  id: tr.id, visible: tr.offsetHeight > 0,
  cells: Array.from(tr.cells).map(td => td.innerText.trim()),
  verdictClass: tr.cells[2].className,
  links: Array.from(tr.querySelectorAll('a')).map(a => a.getAttribute('href'))}));
"""
READ_TALLY = """
const p = document.getElementById('claims-tally');
return p ? {text: p.innerText, visible: p.offsetHeight > 0,
            counts: Array.from(p.querySelectorAll('span')).map(s => parseInt(s.innerText))}
         : null;
"""


def front_page_in_chromium(site: Path, tmp_path: Path):
    """The claims table's rows and the tally, as Chromium renders the front page."""
    driver = chromium(str(tmp_path / "profile"))
    try:
        check(driver, site / "index.html")
        return driver.execute_script(READ_ROWS), driver.execute_script(READ_TALLY)
    finally:
        driver.quit()


@pytest.mark.slow
@needs_graphviz
@needs_chromium
def test_new_claims_rows_and_tally_in_chromium(site, tmp_path):
    """The two Figure 10 rows are shown with a verdict per measure; the tally above the table
    counts every row once; Table 1's 10 g row reads "misprint in the paper"; the rows of
    Figures 6 and 7 link the forensic figure, which the site holds."""
    rows, tally = front_page_in_chromium(site, tmp_path)
    by_id = {r["id"].removeprefix("claim-"): r for r in rows}
    for key in NEW_ROWS:
        row = by_id[key]
        says, value, verdict, _ = row["cells"]
        assert row["visible"] and says and value, row
        assert VERDICTS.match(verdict), verdict
        for measure in ("grid sum", "L² norm", "banded L² norm", "resultant"):
            assert measure in value, (key, value)
    assert "normal" in by_id["normal_stresses"]["cells"][0]
    assert by_id["table1_m10"]["cells"][2] == "misprint in the paper"
    assert by_id["table1_m10"]["verdictClass"] == "verdict-misprint"
    for key in ("minimum", "saddles"):
        forensic = [h for h in by_id[key]["links"] if "forensics" in h]
        assert forensic == ["figures/forensics/membrane.png"], by_id[key]["links"]
        assert (site / forensic[0]).stat().st_size > 10_000
    assert tally and tally["visible"], tally
    assert sum(tally["counts"]) == len(rows), (tally, len(rows))
    assert tally["text"].startswith(f"Of the {len(rows)} claims")
