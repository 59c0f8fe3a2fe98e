"""Execute a jupytext notebook (paper/NN_*.py) top to bottom; optionally write it executed.

    python scripts/run_notebook.py paper/01_capstan_experiment.py \
        [--config FILE.json] [--out results/notebooks/01_capstan_experiment.ipynb]

The notebook runs with the repository root as working directory, so it reads results/ by
relative path; ``--config`` (a JSON file of the workflow's config sections the notebook reads,
results/config/notebooks/<name>.json) reaches it as the environment variable that
docs.notebook.workflow_config reads. A failing cell exits non-zero.
The executed notebook (.ipynb) is what the documentation site renders.
"""

import os
import sys
import time
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from docs.notebook import ENV  # noqa: E402
from model.core.command_line import Parser  # noqa: E402
from model.core.errors import ParameterError  # noqa: E402
from model.core.files import atomic_write, writable  # noqa: E402
from model.core.inputs import read_json_object  # noqa: E402


def execute(path: str | Path, timeout: int = 600, config_json: str | None = None):
    """The executed notebook (nbformat object); raises CellExecutionError on failure.
    ``config_json``: the configuration the notebook reads (default: config/config.yaml)."""
    notebook = jupytext.read(path)
    previous = os.environ.pop(ENV, None)
    if config_json is not None:
        os.environ[ENV] = config_json  # inherited by the kernel
    try:
        NotebookClient(
            notebook, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": ROOT}}
        ).execute()
    finally:
        os.environ.pop(ENV, None)
        if previous is not None:
            os.environ[ENV] = previous
    return notebook


def checked(args) -> str | None:
    """The configuration's JSON text, once the arguments are checked (ParameterError naming
    the first bad one): a notebook file, a JSON object, an output path that can be written."""
    path = Path(args.notebook)
    if not path.is_file() or path.suffix != ".py":
        raise ParameterError(f"NOTEBOOK = {args.notebook!r}: not a jupytext notebook file "
                             "(paper/NN_*.py)")  # fmt: skip
    if args.out:
        writable(args.out, "--out")
    if not args.config:
        return None
    read_json_object(args.config, "--config")
    return Path(args.config).read_text()


def main(argv: list[str] | None = None) -> int:
    parser = Parser(description=__doc__)
    parser.add_argument("notebook")
    parser.add_argument("--config", help="JSON file of the configuration sections it reads")
    parser.add_argument("--out", help="write the executed notebook (.ipynb) here")
    args = parser.parse_args(argv)
    config_json = parser.checked(checked, args)
    start = time.perf_counter()
    notebook = execute(args.notebook, config_json=config_json)
    print(f"executed {args.notebook} in {time.perf_counter() - start:.1f} s", file=sys.stderr)
    if args.out:
        atomic_write(args.out, lambda tmp: nbformat.write(notebook, tmp))
    return 0


if __name__ == "__main__":
    sys.exit(main())
