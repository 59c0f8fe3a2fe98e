"""Execute a jupytext notebook (paper/NN_*.py) top to bottom; optionally render it to HTML.

    python scripts/run_notebook.py paper/01_capstan_experiment.py --html results/notebooks/x.html

The notebook runs with the repository root as working directory, so it reads
config/config.yaml and results/ by relative path. A failing cell exits non-zero.
"""

import argparse
import sys
import time
from pathlib import Path

import jupytext
import nbconvert
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]


def execute(path: str | Path, timeout: int = 600):
    """The executed notebook (nbformat object); raises CellExecutionError on failure."""
    notebook = jupytext.read(path)
    NotebookClient(
        notebook, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": ROOT}}
    ).execute()
    return notebook


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("notebook")
    parser.add_argument("--html", help="write the executed notebook as HTML here")
    args = parser.parse_args()
    start = time.perf_counter()
    notebook = execute(args.notebook)
    print(f"executed {args.notebook} in {time.perf_counter() - start:.1f} s", file=sys.stderr)
    if args.html:
        html, _ = nbconvert.HTMLExporter().from_notebook_node(notebook)
        out = Path(args.html)
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_suffix(".html.tmp")
        tmp.write_text(html)
        tmp.replace(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
