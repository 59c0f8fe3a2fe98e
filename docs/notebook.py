"""The notebooks' side of the documentation (paper/NN_*.py).

- The configuration a notebook runs with: the workflow's, when the workflow runs it
  (scripts/run_notebook.py passes the config sections the notebook reads in the environment
  variable PAPER_CONFIG_JSON), otherwise config/config.yaml. So a ``--configfile`` run of the
  workflow documents what it computed.
- Its figures: each is glued for the site's ``{glue:figure}`` directive (with its caption)
  and shown as an ordinary image output too, marked ``FIGURE_COPY`` in its metadata, so that
  the executed notebook shows it in any viewer (``jupyter nbconvert --to html``); the site
  drops the marked copy (``without_figure_copies``), which would repeat the captioned one.
"""

import io
import json
import os
from pathlib import Path

from model.core import config as configuration

ENV = "PAPER_CONFIG_JSON"
DEFAULT = Path("config/config.yaml")
FIGURE_COPY = "paper_figure"  # metadata key of a figure's ordinary image output


def workflow_config() -> dict:
    """The workflow's configuration sections (from PAPER_CONFIG_JSON) or config/config.yaml."""
    if os.environ.get(ENV):
        return json.loads(os.environ[ENV])
    return configuration.load(DEFAULT)


def config_source() -> str:
    """Where ``workflow_config`` reads from, for the notebook to state."""
    return "the workflow's configuration" if os.environ.get(ENV) else str(DEFAULT)


def glue_figure(name: str, fig) -> None:
    """Glue the matplotlib figure ``fig`` as a PNG under ``name``, for a ``{glue:figure}``
    directive of the page to show with its caption, and display it as an ordinary image
    output (marked ``FIGURE_COPY``); whatever the backend (figures/ draws with Agg, which
    displays nothing in a notebook)."""
    import matplotlib.pyplot as plt
    from IPython.display import Image, display
    from myst_nb import glue

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight", dpi=110)
    plt.close(fig)
    glue(name, Image(data=buffer.getvalue()), display=False)
    display(Image(data=buffer.getvalue()), metadata={FIGURE_COPY: name})


def without_figure_copies(notebook) -> None:
    """Drop the figures' ordinary image outputs (``glue_figure``) from an nbformat notebook,
    in place: the site shows each figure once, where its ``{glue:figure}`` stands."""
    for cell in notebook.cells:
        if cell.cell_type == "code":
            cell.outputs = [o for o in cell.outputs
                            if FIGURE_COPY not in o.get("metadata", {})]  # fmt: skip
