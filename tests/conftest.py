"""Shared by the test modules: every data product of the default configuration computed at
most once per session (the regression test and tests/test_stress.py read the same stress
tables, minutes of solves), and the products slow enough for the ``slow`` marker."""

from pathlib import Path

import pytest
import yaml

from model.core.products import compute

ROOT = Path(__file__).parents[1]
# measured in the regression test (one core): the stress tables 56 s and 85 s, the chart
# (two arcs, 64 2-D solves and 8 holdouts: about 60 s, shared by its two products), the figure
# products 5-20 s each (Figures 9 and 10 share their solves), the forensic study ~1000 scenes
# (minutes; its two membrane and two foundation products share one computation each); the
# others below 1 s
SLOW_PRODUCTS = ("stress/membrane", "stress/foundation", "figure6", "figure7", "figure8",
                 "figure9", "figure10", "values", "forensics/membrane",
                 "forensics/membrane_summary", "forensics/foundation",
                 "forensics/foundation_summary", "chart/nodes",
                 "chart/interpolation_error")  # fmt: skip


def load_config() -> dict:
    with open(ROOT / "config" / "config.yaml") as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="session")
def product_table():
    """``product_table(name)``: product ``name`` on config/config.yaml, computed on first use
    (do not modify the table returned)."""
    config, tables = load_config(), {}

    def table(name):
        if name not in tables:
            tables[name] = compute(name, config)
        return tables[name]

    return table
