"""Regression of every data file the workflow makes against its committed reference copy.

Each product of model.core.products.PRODUCTS, as the workflow makes it on the default
configuration (results/NAME.csv: one Snakemake run per test session makes every product the
selected tests read, or finds it up to date; tests/conftest.py), is compared column by column
with tests/reference/NAME.csv, with the tolerances stated (and
justified) in tests/reference/tolerances.yaml. In a text column, a cell that is a number in
both tables compares with the column's tolerance (the stress tables write their values as
text, ``none`` where an error row has none); a column with ``words: true`` compares its words
only, every number in it masked.
"""

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from model.core.products import PRODUCTS

REFERENCE = Path(__file__).parent / "reference"
# products whose jobs take more than a few seconds (solves on the figure grids, the forensic
# and stress studies, the chart): out of the edit-test tier (-m "not slow")
SLOW_PRODUCTS = ("stress/membrane", "stress/foundation", "figure6", "figure7", "figure8",
                 "figure9", "figure10", "values", "forensics/membrane",
                 "forensics/membrane_summary", "forensics/foundation",
                 "forensics/foundation_summary", "chart/nodes",
                 "chart/interpolation_error")  # fmt: skip
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def tolerances() -> dict:
    with open(REFERENCE / "tolerances.yaml") as f:
        return yaml.safe_load(f)


def text(column: pd.Series) -> np.ndarray:
    """A non-numeric column as strings, an empty cell as "" (pandas reads it as missing)."""
    return column.astype(object).where(column.notna(), "").astype(str).to_numpy()


def compare_tables(computed: pd.DataFrame, reference: pd.DataFrame, tol: dict) -> list[str]:
    """Every way ``computed`` differs from ``reference`` beyond ``tol``, as messages."""
    problems = []
    if list(computed.columns) != list(reference.columns):
        return [f"columns differ: {list(computed.columns)} != {list(reference.columns)}"]
    if len(computed) != len(reference):
        return [f"row counts differ: {len(computed)} != {len(reference)}"]
    for column in reference.columns:
        ref, new = reference[column], computed[column]
        if pd.api.types.is_numeric_dtype(ref) and not pd.api.types.is_bool_dtype(ref):
            t = tol.get("columns", {}).get(column, tol["default"])
            ref_v, new_v = ref.to_numpy(float), new.to_numpy(float)
            excess = np.abs(new_v - ref_v) - (t["atol"] + t["rtol"] * np.abs(ref_v))
            if (excess > 0).any() or np.isnan(new_v).any():
                i = int(np.nanargmax(excess))
                problems.append(
                    f"{column}: row {i} is {new_v[i]:.17g}, reference {ref_v[i]:.17g} "
                    f"(rtol {t['rtol']}, atol {t['atol']})"
                )
        else:
            t = tol.get("columns", {}).get(column, tol["default"])
            differ = [i for i, (a, b) in enumerate(zip(text(ref), text(new), strict=True))
                      if not same_text(a, b, t)]  # fmt: skip
            if differ:
                i = differ[0]
                problems.append(f"{column}: row {i} is {new.iloc[i]!r}, reference "
                                f"{ref.iloc[i]!r}")  # fmt: skip
    return problems


def same_text(ref: str, new: str, t: dict) -> bool:
    """Two text cells agree: equal, or both numbers within the tolerance ``t``; with
    ``t["words"]``, equal once every number in them is masked."""
    if t.get("words"):
        return NUMBER.sub("#", ref) == NUMBER.sub("#", new)
    if NUMBER.fullmatch(ref) and NUMBER.fullmatch(new):
        return abs(float(new) - float(ref)) <= t["atol"] + t["rtol"] * abs(float(ref))
    return ref == new


def product(name: str):
    """The parameter of product ``name``: reading it (tests/conftest.py), slow if it is."""
    marks = [pytest.mark.products(name)] + [pytest.mark.slow] * (name in SLOW_PRODUCTS)
    return pytest.param(name, marks=marks)


@pytest.mark.parametrize("name", [product(n) for n in sorted(PRODUCTS)])
def test_product_matches_reference(name, product_table):
    reference_file = REFERENCE / f"{name}.csv"
    assert reference_file.is_file(), f"no {reference_file}: run scripts/update-references"
    tol = tolerances()
    assert name in tol, f"no tolerances for {name} in tests/reference/tolerances.yaml"
    computed = product_table(name)
    problems = compare_tables(computed, pd.read_csv(reference_file), tol[name])
    assert not problems, f"{name} differs from its reference copy:\n" + "\n".join(problems)


# the work-precision tables' columns of the machine, not of the numerics
TIMINGS = ["seconds", "platform", "cpus", "blas_threads", "machine", "blas_kernel"]


@pytest.mark.slow
@pytest.mark.parametrize("section", ["membrane", "foundation"])
def test_work_precision_errors_match_reference(section, small_workflow):
    """The work-precision study's values, references and errors (not its timings: the
    machine's) as `snakemake benchmarks` makes them on the small configuration (the small
    workflow of tests/conftest.py) against tests/reference/work_precision/<section>.csv."""
    name = f"work_precision/{section}"
    reference_file = REFERENCE / f"{name}.csv"
    assert reference_file.is_file(), f"no {reference_file}: run scripts/update-references"
    table = pd.read_csv(small_workflow / "results" / f"{name}.csv")
    assert table["seconds"].gt(0).all() and table["blas_kernel"].notna().all()
    computed = table.drop(columns=TIMINGS)
    problems = compare_tables(computed, pd.read_csv(reference_file), tolerances()[name])
    assert not problems, f"{name} differs from its reference copy:\n" + "\n".join(problems)


def test_comparison_catches_a_change_beyond_tolerance():
    """The comparator fails a table whose value moved by more than the tolerance."""
    reference = pd.DataFrame({"x": [1.0, 2.0], "kind": ["a", "b"]})
    tol = {"default": {"rtol": 1e-12, "atol": 0.0}}
    assert compare_tables(reference.copy(), reference, tol) == []
    moved = reference.copy()
    moved.loc[1, "x"] = 2.0 * (1 + 1e-9)
    assert compare_tables(moved, reference, tol)
    relabelled = reference.copy()
    relabelled.loc[0, "kind"] = "c"
    assert compare_tables(relabelled, reference, tol)
    blank = pd.DataFrame({"x": [1.0, 2.0], "kind": [None, "b"]})  # empty cells compare equal
    assert compare_tables(blank.copy(), blank, tol) == []
    assert compare_tables(reference, blank, tol)



def test_text_numbers_compare_with_the_tolerance_and_words_without_numbers():
    """A number in a text column moves within its tolerance, not beyond; ``none`` against a
    number differs; a ``words`` column ignores its numbers but not its words."""
    tol = {"default": {"rtol": 1e-9, "atol": 0.0}, "columns": {"message": {"words": True}}}
    reference = pd.DataFrame({"nu_F": ["0.25", "none"], "message": ["none", "x = 1.5 > 1"]})
    near = pd.DataFrame({"nu_F": ["0.2500000000001", "none"], "message": ["none", "x = 1.7 > 2"]})
    assert compare_tables(near, reference, tol) == []
    for column, cell in (("nu_F", "0.2500001"), ("nu_F", "none"), ("message", "y = 1.5 > 1")):
        moved = reference.copy()
        moved.loc[0 if column == "nu_F" else 1, column] = cell
        if cell == "none":
            moved.loc[0, "nu_F"], moved.loc[1, "nu_F"] = "none", "0.25"
        assert compare_tables(moved, reference, tol), (column, cell)
