"""Regression of every data file the workflow makes against its committed reference copy.

Each product of model.core.products.PRODUCTS, as the workflow makes it on the default
configuration (results/NAME.csv: one Snakemake run per pytest run makes every product the
selected tests read, or finds it up to date; tests/conftest.py), is compared column by column
with tests/reference/NAME.csv, with the tolerances stated (and
justified) in tests/reference/tolerances.yaml. In a text column, a cell that is a number in
both tables compares with the column's tolerance (the stress tables write their values as
text, ``none`` where an error row has none); a column with ``words: true`` compares its words
only, every number in it masked.
"""

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from model.core import columns
from model.core.columns import column_kinds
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


def unchecked(column: pd.Series, kind: str) -> int | None:
    """The first row of ``column`` that is not a value of ``kind`` (`model.core.files`): a
    missing, non-finite or text cell where the table promises a number; None if every row is."""
    if kind == columns.TEXT:
        return None
    cells = column.astype(object).to_numpy()
    for i, cell in enumerate(cells):
        if cell == columns.NONE and kind in (columns.NUMBER_OR_NONE, columns.FLAG_OR_NONE):
            continue
        if kind in (columns.FLAG, columns.FLAG_OR_NONE):
            if not (isinstance(cell, bool | np.bool_) or cell in ("True", "False")):
                return i
            continue
        if kind == columns.NUMBER_OR_BLANK and (cell is None or cell != cell):  # NaN: a blank cell
            continue
        try:
            value = float(cell)
        except (TypeError, ValueError):
            return i
        if isinstance(cell, bool | np.bool_) or not math.isfinite(value):
            return i
    return None


def compare_tables(computed: pd.DataFrame, reference: pd.DataFrame, tol: dict,
                   kinds: dict | None = None) -> list[str]:
    """Every way ``computed`` differs from ``reference`` beyond ``tol``, as messages. Each
    column must hold values of its kind in both tables (``kinds``, as the product declares
    them, `model.core.columns`; a column not declared holds finite numbers): a
    missing or non-finite value is a difference, whatever the tolerance."""
    problems = []
    kinds = kinds or {}
    if list(computed.columns) != list(reference.columns):
        return [f"columns differ: {list(computed.columns)} != {list(reference.columns)}"]
    if len(computed) != len(reference):
        return [f"row counts differ: {len(computed)} != {len(reference)}"]
    for column in reference.columns:
        ref, new = reference[column], computed[column]
        kind = columns.kind_of(kinds, column)
        t = tol.get("columns", {}).get(column, tol["default"])
        bad = [(which, row) for which, table in (("reference", ref), ("result", new))
               if (row := unchecked(table, kind)) is not None]  # fmt: skip
        if bad:
            which, i = bad[0]
            cell = (ref if which == "reference" else new).iloc[i]
            problems.append(f"{column}: row {i} of the {which} is {cell!r}, not a {kind}")
        elif kind in (columns.NUMBER, columns.NUMBER_OR_BLANK):
            ref_v, new_v = ref.to_numpy(float), new.to_numpy(float)
            both_blank = np.isnan(ref_v) & np.isnan(new_v)
            excess = np.abs(new_v - ref_v) - (t["atol"] + t["rtol"] * np.abs(ref_v))
            excess = np.where(both_blank, -1.0, np.where(np.isnan(excess), np.inf, excess))
            if (excess > 0).any():
                i = int(np.argmax(excess))
                problems.append(
                    f"{column}: row {i} is {new_v[i]:.17g}, reference {ref_v[i]:.17g} "
                    f"(rtol {t['rtol']}, atol {t['atol']})"
                )
        else:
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
    problems = compare_tables(computed, pd.read_csv(reference_file), tol[name],
                              column_kinds(name))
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
    problems = compare_tables(computed, pd.read_csv(reference_file), tolerances()[name],
                              column_kinds(name))
    assert not problems, f"{name} differs from its reference copy:\n" + "\n".join(problems)


def test_comparison_catches_a_change_beyond_tolerance():
    """The comparator fails a table whose value moved by more than the tolerance."""
    reference = pd.DataFrame({"x": [1.0, 2.0], "kind": ["a", "b"]})
    tol, kinds = {"default": {"rtol": 1e-12, "atol": 0.0}}, {"kind": columns.TEXT}
    assert compare_tables(reference.copy(), reference, tol, kinds) == []
    moved = reference.copy()
    moved.loc[1, "x"] = 2.0 * (1 + 1e-9)
    assert compare_tables(moved, reference, tol, kinds)
    relabelled = reference.copy()
    relabelled.loc[0, "kind"] = "c"
    assert compare_tables(relabelled, reference, tol, kinds)
    blank = pd.DataFrame({"x": [1.0, 2.0], "kind": [None, "b"]})  # a declared text column's
    assert compare_tables(blank.copy(), blank, tol, kinds) == []  # empty cells compare equal
    assert compare_tables(reference, blank, tol, kinds)


def corrupted(table: pd.DataFrame, how: str) -> pd.DataFrame:
    """``table`` with its first numeric column's cell in row 1 blanked or made inf, or the
    whole column blanked."""
    table = table.copy()
    column = next(c for c in table.columns if pd.api.types.is_float_dtype(table[c]))
    if how == "blanked column":
        table[column] = np.nan
    else:
        table.loc[1, column] = np.nan if how == "blanked cell" else np.inf
    return table


@pytest.mark.parametrize("name", ["figure4", "table1", "stress/membrane", "chart/nodes"])
@pytest.mark.parametrize("how", ["blanked cell", "blanked column", "inf cell"])
def test_a_missing_or_infinite_value_fails_the_comparison_in_either_table(name, how):
    """A blanked cell, a blanked column or an inf cell in a reference copy or in a result is a
    difference, whatever the tolerance: NaN compares False with everything, so an excess test
    alone (|new - ref| > tol) would pass it."""
    reference = pd.read_csv(REFERENCE / f"{name}.csv")
    tol, kinds = tolerances()[name], column_kinds(name)
    assert compare_tables(reference.copy(), reference, tol, kinds) == []
    bad = corrupted(reference, how)
    # as the test reads both: through a CSV file
    bad = pd.read_csv(pd.io.common.StringIO(bad.to_csv(index=False)))
    for computed, ref in ((bad, reference), (reference, bad)):
        problems = compare_tables(computed, ref, tol, kinds)
        assert problems and ("not a number" in problems[0]), problems


def test_a_declared_text_column_holds_words_and_a_none_column_numbers_or_none():
    """`none` is a value only where the table declares `number or none`; a word in a column
    declared `number or none` is a difference."""
    tol = {"default": {"rtol": 0.0, "atol": 0.0}}
    kinds = {"nu_F": columns.NUMBER_OR_NONE}
    reference = pd.DataFrame({"nu_F": ["0.25", "none"]})
    assert compare_tables(reference.copy(), reference, tol, kinds) == []
    assert compare_tables(pd.DataFrame({"nu_F": ["0.25", "nan"]}), reference, tol, kinds)
    assert compare_tables(pd.DataFrame({"nu_F": ["0.25", "n/a"]}), reference, tol, kinds)
    assert compare_tables(reference, reference, tol, {})  # undeclared: numbers only



def test_text_numbers_compare_with_the_tolerance_and_words_without_numbers():
    """A number in a text column moves within its tolerance, not beyond; ``none`` against a
    number differs; a ``words`` column ignores its numbers but not its words."""
    tol = {"default": {"rtol": 1e-9, "atol": 0.0}, "columns": {"message": {"words": True}}}
    kinds = {"nu_F": columns.NUMBER_OR_NONE, "message": columns.TEXT}
    reference = pd.DataFrame({"nu_F": ["0.25", "none"], "message": ["none", "x = 1.5 > 1"]})
    near = pd.DataFrame({"nu_F": ["0.2500000000001", "none"], "message": ["none", "x = 1.7 > 2"]})
    assert compare_tables(near, reference, tol, kinds) == []
    for column, cell in (("nu_F", "0.2500001"), ("nu_F", "none"), ("message", "y = 1.5 > 1")):
        moved = reference.copy()
        moved.loc[0 if column == "nu_F" else 1, column] = cell
        if cell == "none":
            moved.loc[0, "nu_F"], moved.loc[1, "nu_F"] = "none", "0.25"
        assert compare_tables(moved, reference, tol, kinds), (column, cell)
