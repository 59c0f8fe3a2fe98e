"""The configuration a notebook of paper/ runs with: the workflow's, when the workflow runs it
(scripts/run_notebook.py passes the config sections the notebook reads in the environment
variable PAPER_CONFIG_JSON), otherwise config/config.yaml. So a ``--configfile`` run of the
workflow documents what it computed."""

import io
import json
import os
from pathlib import Path

from model.core import config as configuration

ENV = "PAPER_CONFIG_JSON"
DEFAULT = Path("config/config.yaml")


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
    directive of the page to show with its caption; whatever the backend (figures/ draws with
    Agg, which displays nothing in a notebook)."""
    import matplotlib.pyplot as plt
    from IPython.display import Image
    from myst_nb import glue

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight", dpi=110)
    plt.close(fig)
    glue(name, Image(data=buffer.getvalue()), display=False)
