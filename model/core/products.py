"""Every data file the workflow makes: its name, the function computing it, and the config
entries it reads. The Snakemake rules (which pass each job exactly those entries, so that a
change elsewhere does not rerun it), the CLI (``python -m model``) and the regression tests
all go through this table, so a figure's data is computed one way only.

A compute function takes the configuration (a dict shaped like config/config.yaml, validated
by `model.core.config`) and returns a pandas DataFrame; it reads only the entries it declares.
"""

import importlib
from dataclasses import dataclass

import numpy as np
import pandas as pd

from model.core.config import entry, validate

MEMBRANE_SCAN = ("membrane.scene", "membrane.numerics")
FOUNDATION_SCAN = ("foundation.scene", "foundation.numerics", "foundation.fields_dir")
# Figures 6 and 7 are one scan (`model.membrane.products.curvature_scan`)
CURVATURE = ("membrane.figure6", "membrane.figure7")


@dataclass(frozen=True)
class Product:
    name: str  # results/<name>.csv
    compute: str  # "module:function"
    reads: tuple[str, ...]  # the config entries the function reads ("section.key", "section")

    def function(self):
        module, function = self.compute.split(":")
        return getattr(importlib.import_module(module), function)

    def config(self, config: dict) -> dict:
        """The part of ``config`` this product reads (ParameterError if an entry is missing);
        an entry of value null is kept, an entry without a dot is a whole section."""
        out: dict = {}
        for dotted in self.reads:
            section, _, key = dotted.partition(".")
            if key:
                out.setdefault(section, {})[key] = entry(config, dotted)
            else:
                out[section] = entry(config, section)
        return out


PRODUCTS = {
    p.name: p
    for p in (
        Product("table1", "model.experiment.table1:table1", ("experiment.raw_data",
                "experiment.contact_angle_deg")),
        Product("figure3", "model.experiment.table1:figure3_data", ("experiment.raw_data",
                "experiment.contact_angle_deg")),
        Product("table1_extended", "model.experiment.extended:table1_extended", (
                "experiment.raw_data", "experiment.contact_angle_deg", "experiment.extended")),
        *[Product(name, f"model.membrane.products:{name}", (*MEMBRANE_SCAN, *reads))
          for name, reads in (("figure4", ("membrane.figure4",)),
                              ("figure5", ("membrane.figure5",)),
                              ("figure6", CURVATURE), ("figure7", CURVATURE),
                              ("sensitivity", ("membrane.sensitivity",)))],
        Product("values", "model.membrane.products:values", (*MEMBRANE_SCAN,
                "membrane.paper_grid", "membrane.variants", "membrane.extension")),
        *[Product(name, f"model.foundation.products:{name}",
                  (*FOUNDATION_SCAN, f"foundation.{name}"))
          for name in ("figure8", "figure9", "figure10")],
        *[Product(f"forensics/{name}", f"model.membrane.forensics:membrane_{table}",
                  (*MEMBRANE_SCAN, "membrane.figure6", "membrane.figure7",
                   "forensics.membrane"))
          for name, table in (("membrane", "table"), ("membrane_summary", "summary"))],
        *[Product(f"forensics/{name}", f"model.foundation.forensics:foundation_{table}",
                  (*FOUNDATION_SCAN, "foundation.figure9", "foundation.figure10",
                   "foundation.grid_study", "forensics.foundation"))
          for name, table in (("foundation", "table"), ("foundation_summary", "summary"))],
        Product("stress/membrane", "model.membrane.stress:membrane", (*MEMBRANE_SCAN,
                "stress.membrane")),
        *[Product(f"chart/{name}", f"model.membrane.chart:{function}", (*MEMBRANE_SCAN,
                  "chart"))
          for name, function in (("nodes", "chart"), ("interpolation_error", "chart_error"))],
        Product("stress/foundation", "model.foundation.stress:foundation", (
                "foundation.scene", "foundation.numerics", "stress.foundation")),
    )
}  # fmt: skip

# every product in paper order (Sections 2.1, 2.3, 3.3, then the studies of the reproduction),
# with one line of what it is (``python -m model list``); tests/test_cli.py holds the names
# those of PRODUCTS
DESCRIPTIONS = {
    "table1": "Table 1: the tensometer readings recomputed from the raw repeats",
    "figure3": "Figure 3: the tension ratio against applied mass, and the capstan fit",
    "table1_extended": "Table 1 read by the belt equation with the fabric's weight",
    "figure4": "Figure 4: nu_F against tau_max (c = 0), the capstan and belt values",
    "figure5": "Figure 5: nu_F against the membrane's mass density rho",
    "figure6": "Figure 6: nu_F against the curvature c >= 0 (barrels)",
    "figure7": "Figure 7: nu_F against the curvature c (saddles and barrels)",
    "values": "Section 2.3: every number the text quotes, with its grid and error",
    "sensitivity": "Section 2.3: nu_F against Poisson's ratio, Young's modulus and speed",
    "figure8": "Figure 8: surface displacement and shear against the foundation E_bar",
    "figure9": "Figure 9: surface displacement and shear against the inner radius a0",
    "figure10": "Figure 10: surface stress against the inner radius a0",
    "forensics/membrane": "Figures 6, 7 by every reading of the tangential operator",
    "forensics/membrane_summary": "per reading of the operator: the paper's four criteria",
    "forensics/foundation": "Figures 9, 10 by every reading of the surface measures",
    "forensics/foundation_summary": "per reading of the measures: the trend with thickness",
    "stress/membrane": "the membrane's stress suite: every parameter at its extremes",
    "stress/foundation": "the foundation's stress suite: every parameter at its extremes",
    "chart/nodes": "the correction chart nu_F/mu_capstan over R, beta and c, every arc",
    "chart/interpolation_error": "the chart interpolated off its nodes against direct solves",
}


def compute(name: str, config: dict) -> pd.DataFrame:
    """Compute product ``name`` from ``config`` (checked for the entries it reads first); raise
    ValueError for non-finite output."""
    product = PRODUCTS[name]
    table = product.function()(validate(product.config(config)))
    numeric = table.select_dtypes(include=[np.number, bool])
    finite = np.isfinite(numeric.to_numpy(dtype=float))
    if not finite.all():
        row, col = np.argwhere(~finite)[0]
        raise ValueError(
            f"{name}: non-finite value in column {numeric.columns[col]!r}, row {row}; "
            "nothing written"
        )
    return table
