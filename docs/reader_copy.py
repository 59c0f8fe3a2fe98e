"""The reader's copy of an executed notebook: its markdown with every value filled in, for any
notebook viewer (Jupyter, GitHub, ``jupyter nbconvert --to html``), which know neither the
site's substitutions nor MyST-NB's glue.

    python -m docs.reader_copy results/notebooks/executed/NN.ipynb --results results \
        --config results/config.json --out results/notebooks/NN.ipynb

In each markdown cell ``{{ name }}`` becomes the site's value (`docs.prose.substitutions`,
read from ``--results``), ``{glue:text}`key``` the text the notebook glued under ``key``, a
value quoted from the paper (``{printed}`0.195```) plain text, and a ``{glue:figure}`` block its
caption in italics (the figure itself is the image output of the
cell that drew it, `docs.notebook.glue_figure`). The site renders the executed notebook,
whose markdown keeps the substitutions, so that it shows the values of the results it is built
from.
"""

import re
import sys
from pathlib import Path

import nbformat

from docs.prose import substitutions
from docs.values import Results
from model.core.command_line import Parser
from model.core.errors import ParameterError
from model.core.files import writable
from model.core.inputs import read_json_object

SUBSTITUTION = re.compile(r"\{\{\s*(\w+)\s*\}\}")
GLUE_TEXT = re.compile(r"\{glue:text\}`([^`:]+)(?::([^`]+))?`")
PRINTED = re.compile(r"\{printed\}`([^`]*)`")  # a value quoted from the paper (docs/roles.py)
GLUE_FIGURE = re.compile(r"^(`{3,}|:{3,})\{glue:figure\}[^\n]*\n(.*?)^\1[ \t]*$", re.S | re.M)
RECORD = "application/papermill.record/text/plain"


def glued_text(notebook) -> dict[str, str]:
    """The text of every value the notebook glued (myst_nb.glue), by name."""
    texts = {}
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            name = output.get("metadata", {}).get("scrapbook", {}).get("name")
            if name and RECORD in output.get("data", {}):
                text = output["data"][RECORD]
                texts[name] = text[1:-1] if text[:1] == text[-1:] and text[:1] in "'\"" else text
    return texts


def caption(block: re.Match) -> str:
    """A ``{glue:figure}`` block as its caption (options lines dropped), in italics."""
    lines = [line for line in block.group(2).splitlines() if not line.startswith(":")]
    text = " ".join(line.strip() for line in lines if line.strip())
    return f"*{text}*" if text else ""


def fill(markdown: str, values: dict[str, str], glued: dict[str, str]) -> str:
    """``markdown`` with its substitutions, glued text and glued figures filled in."""

    def value(match):
        if match.group(1) not in values:
            raise ParameterError(f"no value named {match.group(1)!r} (docs.prose)")
        return values[match.group(1)]

    def glue(match):
        key, spec = match.groups()
        if key not in glued:
            raise ParameterError(f"no glued value named {key!r} in the notebook")
        return format(float(glued[key]), spec) if spec else glued[key]

    text = PRINTED.sub(r"\1", GLUE_FIGURE.sub(caption, markdown))
    return SUBSTITUTION.sub(value, GLUE_TEXT.sub(glue, text))


def reader_copy(notebook, values: dict[str, str]):
    """The nbformat ``notebook`` with every markdown cell filled in (in place; returned)."""
    glued = glued_text(notebook)
    for cell in notebook.cells:
        if cell.cell_type == "markdown":
            cell.source = fill(cell.source, values, glued)
    return notebook


def checked(args):
    """(the executed notebook, the site's values), once the arguments are checked."""
    path = Path(args.notebook)
    if not path.is_file() or path.suffix != ".ipynb":
        raise ParameterError(f"NOTEBOOK = {args.notebook!r}: not an executed notebook (.ipynb)")
    if not Path(args.results).is_dir():
        raise ParameterError(f"--results = {args.results!r}: not a folder")
    config = read_json_object(args.config, "--config")
    writable(args.out, "--out")
    try:
        notebook = nbformat.read(path, as_version=4)
    except Exception as err:  # nbformat raises several kinds for a file that is not one
        raise ParameterError(f"NOTEBOOK = {args.notebook!r}: not a notebook ({err})") from None
    try:
        values = substitutions(Results(Path(args.results)), config)
    except FileNotFoundError as err:
        raise ParameterError(f"--results = {args.results!r}: {err}") from None
    return notebook, values


def main(argv: list[str] | None = None) -> int:
    parser = Parser(prog="python -m docs.reader_copy", description=__doc__)
    parser.add_argument("notebook")
    parser.add_argument("--results", default="results")
    parser.add_argument("--config", default="results/config.json")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    notebook, values = parser.checked(checked, args)
    parser.checked(reader_copy, notebook, values)
    out = Path(args.out)
    tmp = out.with_suffix(".ipynb.tmp")
    nbformat.write(notebook, tmp)
    tmp.replace(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
