"""The columns of each results table (results/<name>.csv) that are not a finite number in every
row: text, a flag (True/False), a number or `none` (a row of an outcome that has none: the
stress tables, the chart), a number or blank (the grid study's change past a sequence's finest
grid). Every other column is a finite number in every row. The checked reader of results/
(`model.core.results.read_results_table`: docs/, figures/, infer --chart, the chart) refuses
anything else, naming the file, row and column, and the regression test holds the reference
copies and the recomputed tables to the same declaration (tests/test_regression.py)."""

from fnmatch import fnmatchcase

from model.core.errors import ParameterError

NUMBER, TEXT, FLAG = "number", "text", "flag"
NUMBER_OR_NONE, FLAG_OR_NONE, NUMBER_OR_BLANK = "number or none", "flag or none", "number or blank"
KINDS = (NUMBER, TEXT, FLAG, NUMBER_OR_NONE, FLAG_OR_NONE, NUMBER_OR_BLANK)
NONE = "none"  # the word of a value an outcome does not have (`model.core.stress`)

SCAN_TEXT = {"asymptotic": FLAG, "method": TEXT, "variant": TEXT, "friction": TEXT,
             "grids": TEXT}  # a Section 2.3 scan: how each nu_F was obtained
STRESS_TEXT = {"sweep": TEXT, "path": TEXT, "value": TEXT, "outcome": TEXT, "method": TEXT,
               "grids": TEXT, "grid": TEXT, "checks": TEXT, "message": TEXT,
               "asymptotic": FLAG_OR_NONE}  # a stress row: its value columns NUMBER_OR_NONE
CHART_TEXT = {"status": TEXT, "method": TEXT, "grids": TEXT, "message": TEXT,
              **dict.fromkeys(("nu_F", "nu_F_error", "correction", "correction_error"),
                              NUMBER_OR_NONE)}  # fmt: skip
WORK_PRECISION_TEXT = {"scene": TEXT, "method": TEXT, "grid": TEXT, "measure": TEXT,
                       "reference_method": TEXT, "operating_point": FLAG, "resolved": FLAG,
                       "platform": TEXT, "blas_threads": TEXT, "machine": TEXT,
                       "blas_kernel": TEXT}  # fmt: skip
# the declared columns of each table (module docstring); keys may be fnmatch patterns
COLUMN_KINDS = {
    "table1": {"mean_agrees_with_printed": FLAG},
    "figure3": {"kind": TEXT},
    "table1_extended": {},
    **dict.fromkeys(("figure4", "figure5", "figure6", "figure7"), SCAN_TEXT),
    "sensitivity": {**SCAN_TEXT, "parameter": TEXT},
    "values": {"name": TEXT, "method": TEXT, "grids": TEXT, "note": TEXT},
    **dict.fromkeys(("figure8", "figure9", "figure10", "chart/interpolation_error"), {}),
    "forensics/membrane": {"candidate": TEXT, "closure": TEXT, "asymptotic": FLAG,
                           "method": TEXT, "grids": TEXT},
    "forensics/membrane_summary": {"candidate": TEXT, "closure": TEXT, "*_agrees": FLAG,
                                   "minimum_near_1_8": FLAG, "saddles_higher": FLAG,
                                   "reproduces_paper": FLAG},
    "forensics/foundation": {"reading": TEXT, "measure": TEXT, "grid": TEXT},
    "forensics/foundation_summary": {"reading": TEXT, "measure": TEXT, "grid": TEXT,
                                     "trend": TEXT, "paper_trend": TEXT, "agrees": FLAG,
                                     "grid_kind": TEXT, "robust": FLAG},
    "stress/membrane": {**STRESS_TEXT, **dict.fromkeys(("nu_F", "nu_F_error", "max_strain",
                        "nu_F_belt", "nu_F_capstan"), NUMBER_OR_NONE)},
    "stress/foundation": {**STRESS_TEXT, **dict.fromkeys(("displacement_l2", "shear_resultant",
                          "limiting_fraction", "force_imbalance", "newton_iterations"),
                          NUMBER_OR_NONE)},
    "chart/nodes": CHART_TEXT,
    "foundation_grid_study": {"figure": TEXT, "sequence": TEXT, "balance_resolved": FLAG,
                              "theta_width": NUMBER_OR_BLANK, "*_change": NUMBER_OR_BLANK,
                              "*_order": NUMBER_OR_BLANK, "*_extrapolated": NUMBER_OR_BLANK,
                              "*_error_estimate": NUMBER_OR_BLANK, "machine": TEXT,
                              "blas_kernel": TEXT},
    "work_precision/membrane": WORK_PRECISION_TEXT,
    "work_precision/foundation": WORK_PRECISION_TEXT,
}  # fmt: skip


def column_kinds(table: str) -> dict[str, str]:
    """The declared kinds of the columns of results table ``table`` (`COLUMN_KINDS`): a
    variant's table (variants/<name>/figure4) as its product's, an arc's chart or chunk
    (chart/arc90, chart/chunks/arc90_0) as ``chart/nodes``; ParameterError for another name."""
    name = table.removesuffix(".csv")
    parts = name.split("/")
    if parts[0] == "variants" and len(parts) == 3:
        name = parts[2]
    elif parts[0] == "chart" and parts[-1].startswith("arc"):
        name = "chart/nodes"
    if name not in COLUMN_KINDS:
        raise ParameterError(f"{table!r} is not a results table (one of "
                             f"{', '.join(sorted(COLUMN_KINDS))})")  # fmt: skip
    return COLUMN_KINDS[name]


def table_at(path) -> str:
    """The results table a file holds, by its path's last components (results/forensics/
    membrane_summary.csv: ``forensics/membrane_summary``; any/figure4.csv: ``figure4``): the
    longest that `column_kinds` declares, else the file's stem (refused there)."""
    parts = str(path).removesuffix(".csv").replace("\\", "/").split("/")
    for n in (3, 2, 1):
        name = "/".join(parts[-n:])
        try:
            column_kinds(name)
        except ParameterError:
            continue
        return name
    return parts[-1]


def kind_of(kinds: dict[str, str], column: str) -> str:
    """The declared kind of ``column`` (a name or an fnmatch pattern of ``kinds``), else
    `NUMBER`."""
    if column in kinds:
        return kinds[column]
    return next((k for pattern, k in kinds.items() if fnmatchcase(column, pattern)), NUMBER)
