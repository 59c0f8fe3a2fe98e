"""Build the documentation site from the workflow's outputs.

    python -m docs.build --results results --notebooks results/notebooks/executed \
        --rulegraph results/rulegraph.svg --config results/config.json \
        --pages-json '{"index": [...], ...}' --out results/site

Stages the pages in a scratch directory (docs/pages/*.md, the front page's claims table,
paper/errata.md with any entries waiting in paper/errata.d/, the design decisions and the
performance page written from their data, the executed notebooks, the rule graph and the
figures) and runs Sphinx on it with docs/conf.py; warnings are errors. Every results table the
pages read is checked first (`docs.values.Results`: the checked reader), every figure a whole
PNG and every notebook valid, so bad results exit 2 naming the file before Sphinx starts.
Sphinx builds into a temporary folder beside ``--out``, swapped in only when the build
succeeds: a failed build leaves the previous site as it was.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat

from docs.decisions import decisions_page
from docs.front_page import claims_table, tally_html
from docs.notebook import without_figure_copies
from docs.performance import page as performance_page
from docs.prose import substitutions
from docs.values import Results
from model.core.command_line import Parser
from model.core.errors import ParameterError
from model.core.files import replace_folder, writable
from model.core.inputs import read_json_object
from model.core.results import check_png

ROOT = Path(__file__).resolve().parents[1]
PAGES = ROOT / "docs" / "pages"
ERRATA = ROOT / "paper" / "errata.md"
ERRATA_D = ROOT / "paper" / "errata.d"
CLAIMS_MARKER = "<!-- claims table -->"
TALLY_MARKER = "<!-- claims tally -->"


def errata() -> str:
    """paper/errata.md, with the entries waiting in paper/errata.d/*.md (each a Markdown entry
    in the errata's format, to be folded into its section) appended under a heading of their
    own, so that none is lost before it is folded."""
    text = ERRATA.read_text()
    waiting = sorted(ERRATA_D.glob("*.md")) if ERRATA_D.is_dir() else []
    if waiting:
        text += "\n(errata-waiting)=\n## Entries not yet placed in their section\n\n"
        text += "\n\n".join(p.read_text().strip() for p in waiting) + "\n"
    return text


def check_notebook(path: Path) -> None:
    """ParameterError naming ``path`` unless it is a valid notebook (nbformat)."""
    try:
        nbformat.validate(nbformat.read(path, as_version=4))
    except Exception as err:  # nbformat raises JSON, validation and reader errors of its own
        raise ParameterError(f"--notebooks: {path} is not a valid notebook "
                             f"({type(err).__name__})") from None  # fmt: skip


def stage(src: Path, args, config: dict) -> None:
    """Write every page of the site into ``src``, once every input is checked: the results
    the pages read (the claims and the prose's numbers), the notebooks and the figures."""
    results = Results(Path(args.results))
    table = claims_table(results)
    substitutions(results, config)  # what docs/conf.py will read: refused here, not in Sphinx
    notebooks = sorted(Path(args.notebooks).glob("*.ipynb"))
    figures = sorted(Path(args.results).glob("*.png"))
    forensic = sorted((Path(args.results) / "forensics").glob("*.png"))
    for path in notebooks:
        check_notebook(path)
    for figure in figures + forensic:
        check_png(figure, "--results")
    for page in PAGES.glob("*.md"):
        text = page.read_text()
        if CLAIMS_MARKER in text:
            text = text.replace(CLAIMS_MARKER, table)
        if TALLY_MARKER in text:
            text = text.replace(TALLY_MARKER, tally_html(results))
        (src / page.name).write_text(text)
    (src / "errata.md").write_text(errata())
    (src / "design.md").write_text(decisions_page())
    (src / "performance.md").write_text(performance_page(Path(args.results), Path(args.logs),
                                                         src))  # fmt: skip
    for path in notebooks:
        notebook = nbformat.read(path, as_version=4)
        without_figure_copies(notebook)
        nbformat.write(notebook, src / path.name)
    extra = src.parent / "extra"
    (extra / "figures").mkdir(parents=True)
    shutil.copy(args.rulegraph, src / "rulegraph.svg")
    for figure in figures:
        shutil.copy(figure, extra / "figures" / figure.name)
    if forensic:  # the forensic figures the claims link to
        (extra / "figures" / "forensics").mkdir()
    for figure in forensic:
        shutil.copy(figure, extra / "figures" / "forensics" / figure.name)


def main(argv: list[str] | None = None) -> int:
    parser = Parser(prog="python -m docs.build", description=__doc__)
    parser.add_argument("--results", default="results")
    parser.add_argument("--notebooks", default="results/notebooks/executed",
                        help="the executed notebooks (their markdown's substitutions kept)")
    parser.add_argument("--logs", default="logs", help="the workflow's logs (job times)")
    parser.add_argument("--rulegraph", default="results/rulegraph.svg")
    parser.add_argument("--config", default="results/config.json",
                        help="the workflow's configuration (JSON)")
    parser.add_argument("--pages-json", default="{}",
                        help="JSON: page name -> the results files it reads")
    parser.add_argument("--out", default="results/site")
    args = parser.parse_args(argv)
    config, pages = parser.checked(checked, args)
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))  # clean up
    with tempfile.TemporaryDirectory(prefix="site-") as tmp:
        return parser.checked(build, args, config, pages, Path(tmp))


def checked(args) -> tuple[dict, dict]:
    """(the configuration, the pages' reads), once every argument is checked (ParameterError
    naming the first bad one). An existing ``--out`` is replaced only if it is a site Sphinx
    built (its .buildinfo) or empty: never another folder."""
    for flag, folder in (("--results", args.results), ("--notebooks", args.notebooks)):
        if not Path(folder).is_dir():
            raise ParameterError(f"{flag} = {folder!r}: not a folder")
    if not Path(args.rulegraph).is_file():
        raise ParameterError(f"--rulegraph = {args.rulegraph!r}: no such file")
    config = read_json_object(args.config, "--config")
    try:
        pages = json.loads(args.pages_json)
    except json.JSONDecodeError:
        raise ParameterError("--pages-json: not JSON") from None
    if not isinstance(pages, dict):
        raise ParameterError("--pages-json: not a JSON object")
    out = Path(args.out)
    if out.is_symlink():
        raise ParameterError(f"--out = {args.out!r}: a symbolic link; not replaced")
    if out.exists() and not (out.is_dir() and ((out / ".buildinfo").is_file()
                                               or not any(out.iterdir()))):  # fmt: skip
        raise ParameterError(f"--out = {args.out!r}: exists and is not a built site (no "
                             ".buildinfo): not replaced")  # fmt: skip
    writable(out / "index.html", "--out")
    return config, pages


def build(args, config: dict, pages: dict, tmp: Path) -> int:
    """Stage the pages in ``tmp``, run Sphinx into a temporary folder beside ``--out`` and swap
    it in if Sphinx succeeds (`model.core.files.replace_folder`); Sphinx's exit status."""
    src = tmp / "src"
    src.mkdir()
    stage(src, args, config)
    settings = {"results": str(Path(args.results).resolve()), "extra": str(tmp / "extra"),
                "config": config, "pages": pages}  # fmt: skip
    (src / "_settings.json").write_text(json.dumps(settings))
    env = {**os.environ, "SITE_SETTINGS": str(src / "_settings.json")}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    building = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name[:40]}.build-"))
    built = building / "site"  # myst-nb writes jupyter_execute/ beside it: in ``building``
    command = [sys.executable, "-m", "sphinx", "-b", "html", "-q", "-W", "--keep-going",
               "-c", str(ROOT / "docs"), "-d", str(tmp / "doctrees"), str(src),
               str(built)]  # fmt: skip
    try:
        with subprocess.Popen(command, env=env) as sphinx:
            try:
                status = sphinx.wait()
            finally:
                if sphinx.poll() is None:  # ended by a signal: end Sphinx too
                    sphinx.terminate()
        if status == 0:
            replace_folder(built, out)
        return status
    finally:
        shutil.rmtree(building, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
