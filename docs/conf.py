"""Sphinx configuration of the documentation site (MyST-NB, the book theme, MathJax served from
the site itself). docs.build stages the pages and passes its settings in the file named by the
environment variable SITE_SETTINGS: the results directory, the workflow's configuration, and
the results files each page reads (for the provenance line of every page)."""

import json
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from docs.prose import substitutions  # noqa: E402
from docs.provenance import blas_kernel, commit, config_hash, newest  # noqa: E402
from docs.values import Results  # noqa: E402

SETTINGS = json.loads(Path(os.environ["SITE_SETTINGS"]).read_text())
RESULTS = Path(SETTINGS["results"])
CONFIG = SETTINGS["config"]

project = "Skin–fabric friction: the paper and its reproduction"
author = "Jayawardana, Ovenden & Cottenden (2017), reproduced"
extensions = ["myst_nb", "sphinx-mathjax-offline", "sphinx.ext.autodoc", "sphinx.ext.autosummary",
              "docs.roles"]
autodoc_member_order = "bysource"  # the API page (pages/api.md): the models' docstrings
autosummary_generate = False  # its tables link to the entries on the page itself
exclude_patterns = ["_settings.json"]
root_doc = "index"

myst_enable_extensions = ["substitution", "dollarmath", "amsmath", "colon_fence"]
myst_substitutions = substitutions(Results(RESULTS), CONFIG)
myst_heading_anchors = 3
nb_execution_mode = "off"  # the workflow executes each notebook (rules/notebooks.smk)
nb_ipywidgets_js = {}  # nothing from a CDN
nb_merge_streams = True
suppress_warnings = ["mystnb.unknown_mime_type"]

html_theme = "sphinx_book_theme"
html_title = "Paper and reproduction"
html_extra_path = [SETTINGS["extra"]]  # the figures, staged by docs.build
html_static_path = ["_static"]  # docs/_static
html_css_files = ["site.css"]
html_last_updated_fmt = None
html_copy_source = False
html_show_sourcelink = False
html_theme_options = {
    "show_navbar_depth": 1,
    "use_download_button": False,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "navigation_with_keys": False,
    "secondary_sidebar_items": {"index": []},  # the claims table takes the width
}

PROVENANCE = {"commit": commit(), "config": config_hash(CONFIG), "blas": blas_kernel()}


def provenance(app, pagename, templatename, context, doctree):
    """State the commit, the configuration hash and the results' date at the top of a page."""
    if "body" not in context:
        return
    inputs = [Path(p) for p in SETTINGS["pages"].get(pagename, [])]
    dated = (f"dated {newest(inputs)} (the newest of the {len(inputs)} results files this page "
             "reads)" if inputs else "this page reads no results files")  # fmt: skip
    line = (f'<p class="provenance">Results of commit <code>{PROVENANCE["commit"]}</code>, '
            f'configuration <code>{PROVENANCE["config"]}</code>, BLAS kernels '
            f'<code>{PROVENANCE["blas"]}</code>; {dated}.</p>')  # fmt: skip
    context["body"] = line + context["body"]


def setup(app):
    app.connect("html-page-context", provenance)
