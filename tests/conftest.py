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


# -- two workers: scripts/test runs ``pytest -n 2 --dist loadgroup`` -------------------------
# A group runs in one worker: a module's tests (its module fixtures are built once), a product's
# regression with the tests reading the same computation (products sharing one computation are
# one group), the stress tables with tests/test_stress.py. The heaviest groups go first, so the
# two workers end together; durations measured on this 2-core machine, s.
# (the foundation's forensic study reads Figure 9's solves on the figure grid: solve_scene's
# cache)
SHARED = {"figure6": "figure7", "figure10": "figure9",
          "forensics/membrane_summary": "forensics/membrane",
          "forensics/foundation": "figure9", "forensics/foundation_summary": "figure9",
          "chart/interpolation_error": "chart/nodes"}  # fmt: skip
HEAVIEST = ("tests/test_site.py",  # 215: the small workflow, the site, the report
            "figure9",  # 140: Figures 9 and 10, the foundation's forensic study
            "forensics/membrane",  # 95 (collocation; 196 with second-order differences)
            "stress/foundation", "stress/membrane",  # 61, 51
            "tests/test_cluster.py")  # 44


def group(item) -> str:
    """The xdist group of a test: its own mark (a product's computation, test_regression.py
    and test_stress.py), else its module."""
    mark = item.get_closest_marker("xdist_group")
    return mark.args[0] if mark is not None else item.nodeid.split("::")[0]


def pytest_collection_modifyitems(config, items):
    groups = {id(item): group(item) for item in items}
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(groups[id(item)]))
    first = {g: i for i, g in enumerate(dict.fromkeys(groups.values()))}
    rank = {g: (HEAVIEST.index(g) if g in HEAVIEST else len(HEAVIEST), first[g]) for g in first}
    items.sort(key=lambda item: rank[groups[id(item)]])
