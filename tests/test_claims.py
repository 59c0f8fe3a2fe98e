"""The front page's verdicts (docs/claims.py, docs/front_page.py): a verdict per measure that
names the measures, one word only where every measure agrees; a trend judged to within its
grid error; "reproduced only by reading …" from the forensic summary, the reading named in
words; "misprint in the paper" for Table 1's 10 g mean, computed from the printed readings;
every verdict of a kind the tally counts."""

import pandas as pd
import pytest
from small_config import small_config

from docs.claims import (
    MISPRINT,
    NOT_REPRODUCED,
    REPRODUCED,
    Measured,
    Outcome,
    by_reading,
    per_measure,
    table1_mean,
    trend_within,
)
from docs.front_page import KINDS, verdict_class
from docs.values import Results
from model.core.products import compute


def measured(column, trend, change, error=0.01, robust=None):
    return Measured(column, trend, change, error, robust)


def test_one_word_only_where_every_measure_agrees():
    same = [measured("total_shear", "increases", 0.2), measured("shear_l2", "increases", 0.1)]
    assert per_measure(same, "increases") == REPRODUCED
    assert per_measure(same, "decreases") == NOT_REPRODUCED


def test_the_verdict_names_the_measures_and_why_one_fails():
    parts = [measured("total_shear", "is flat within the grid error", -0.008, error=0.6),
             measured("shear_l2", "is flat within the grid error", 0.002, error=0.08),
             measured("shear_l2_band", "increases", 0.16, error=0.02),
             measured("shear_resultant", "increases", 0.064, error=0.003)]  # fmt: skip
    assert per_measure(parts, "increases") == (
        "reproduced by the banded L² norm and the resultant shear force; not by the paper's "
        "grid sum or the L² norm, whose grid errors exceed their change over the scan")
    contrary = [measured("normal_l2", "decreases", -0.15), measured("total_normal", "increases",
                0.3), measured("normal_resultant", "is flat within the grid error", 0.001)]
    assert per_measure(contrary, "increases") == (
        "reproduced by the paper's grid sum; not by the L² norm, nor by the resultant normal "
        "force, whose grid error exceeds its change over the scan")


@pytest.mark.parametrize(("values", "error", "robust", "expected"), [
    ([1.0, 1.1, 1.2], None, None, "increases"),
    ([1.0, 0.99, 1.2], None, None, "is not monotone"),
    ([1.0, 0.995, 1.2], 0.01, None, "increases"),  # the step back is within the grid error
    ([1.0, 0.95, 1.2], 0.01, None, "is not monotone"),
    ([1.0, 1.01, 1.02], 0.05, None, "is flat within the grid error"),
    ([1.0, 1.01, 1.02], 0.05, True, "increases"),  # the same sign on every grid
    ([1.0, 0.98, 0.97], 0.05, True, "decreases"),
])  # fmt: skip
def test_trend_to_within_the_grid_error(values, error, robust, expected):
    assert trend_within(values, error, robust) == expected


def summary_results(tmp_path, reproduces: dict) -> Results:
    """A results folder with a forensic membrane summary: reading -> reproduces the paper."""
    rows = [{"candidate": reading, "closure": "derived_balance", "reproduces_paper": ok,
             "minimum_near_1_8": ok, "saddles_higher": ok, "c_at_min_tau_1_5": 0.125}
            for reading, ok in reproduces.items()]  # fmt: skip
    (tmp_path / "forensics").mkdir()
    pd.DataFrame(rows).to_csv(tmp_path / "forensics" / "membrane_summary.csv", index=False)
    return Results(tmp_path)


def test_reproduced_only_by_the_reading_named_in_words(tmp_path):
    results = summary_results(tmp_path, {"derived": False, "componentwise_lb": True,
                                         "componentwise_lb_lower": True})  # fmt: skip
    outcome = by_reading(results, Outcome("default value", NOT_REPRODUCED),
                         "minimum_near_1_8", lambda row: "detail")  # fmt: skip
    assert outcome.verdict == ("reproduced only by reading Δu^β as the Laplace–Beltrami "
                               "operator of each component")  # fmt: skip
    assert [v for v, _ in outcome.variants] == [
        "reading Δu^β as the Laplace–Beltrami operator of each component, with the derived "
        "balance (5)",
        "reading Δu^β as the Laplace–Beltrami operator of each component, with ∂_β for ∂^β, "
        "with the derived balance (5)"]  # fmt: skip
    kept = by_reading(results, Outcome("v", REPRODUCED), "minimum_near_1_8", str)
    assert kept.verdict == REPRODUCED  # the default reproduces: the readings are not needed


def test_no_reading_reproduces(tmp_path):
    results = summary_results(tmp_path, {"derived": False, "hodge": False})
    outcome = by_reading(results, Outcome("v", NOT_REPRODUCED), "saddles_higher", str)
    assert outcome.verdict == NOT_REPRODUCED


def test_table1_10g_mean_is_a_misprint_computed_from_the_readings(tmp_path):
    """The printed readings of 10 g average 15.4 g against the printed 15.6 g: the verdict is
    computed from the table, and a table whose printed mean agrees is reproduced."""
    table = compute("table1", small_config())
    table.to_csv(tmp_path / "table1.csv", index=False)
    outcome = table1_mean(10.0)(Results(tmp_path))
    assert outcome.verdict == MISPRINT
    assert "15.40" in outcome.value and "not the printed 15.6 g" in outcome.value
    table.loc[table["applied_mass_g"] == 10.0, "mean_agrees_with_printed"] = True
    table.to_csv(tmp_path / "table1.csv", index=False)
    assert table1_mean(10.0)(Results(tmp_path)).verdict == REPRODUCED


@pytest.mark.parametrize(("verdict", "kind"), [
    ("reproduced", "verdict-reproduced"), ("reproduced (not by law8)", "verdict-partly"),
    ("reproduced only by variant law8", "verdict-partly"),
    ("reproduced only by reading Δu^β as …", "verdict-partly"),
    ("reproduced by the resultant shear force; not by the L² norm", "verdict-partly"),
    ("not reproduced", "verdict-not"), (MISPRINT, "verdict-misprint"),
    ("not assessed", "verdict-unassessed"),
])  # fmt: skip
def test_every_verdict_has_a_kind_the_tally_counts(verdict, kind):
    assert verdict_class(verdict) == kind and kind in KINDS
