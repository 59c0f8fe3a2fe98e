"""The checked reader of results/: every table the site (`docs.values`), the figures
(`figures.common`), ``infer --chart`` and the chart's interpolation (`model.membrane.chart`)
read, it trusts nothing. Each column is a finite number in every row unless the table declares
it otherwise (`model.core.columns`: text, a flag, a number or ``none``, a number or blank);
every row has every field; the file ends with its last line (a file cut short is refused).
A ParameterError names the file, the row and the column (exit 2 through the command lines'
`Parser.checked`). ``read_results_json`` holds results/values.json to the same declaration;
``check_png`` refuses a figure that is not a whole PNG."""

from __future__ import annotations

import csv
import io
import json
import math
import re
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pandas as pd

from model.core.columns import (
    FLAG,
    FLAG_OR_NONE,
    NONE,
    NUMBER,
    NUMBER_OR_BLANK,
    NUMBER_OR_NONE,
    TEXT,
    column_kinds,
    kind_of,
)
from model.core.errors import ParameterError
from model.core.inputs import named, read_input

INTEGER = re.compile(r"[-+]?\d+")


def read_text(path: str | Path, flag: str | None = None, what: str = "text file") -> str:
    """The UTF-8 text of the file ``path``; ParameterError naming it if it is missing, not a
    file, unreadable or not text (not ``what``). A text stream is read as it is."""
    if hasattr(path, "read"):
        return path.read()
    path = Path(path)
    try:
        data = read_input(path)
    except FileNotFoundError:
        raise ParameterError(f"{named(path, flag)}: no such file") from None
    except OSError as err:
        raise ParameterError(f"{named(path, flag)}: not a {what} ({err.strerror})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise ParameterError(f"{named(path, flag)}: not a {what} (not UTF-8 text)") from None
    if "\x00" in text:
        raise ParameterError(f"{named(path, flag)}: not a {what} (a NUL byte)")
    return text


def cell_problem(cell: str, kind: str) -> str | None:
    """Why ``cell`` (CSV text) is not a value of ``kind``, or None if it is."""
    if kind == TEXT:
        return None if cell.strip() else "an empty cell where the table promises text"
    if kind in (NUMBER_OR_NONE, FLAG_OR_NONE) and cell == NONE:
        return None
    if kind == NUMBER_OR_BLANK and cell == "":
        return None
    if kind in (FLAG, FLAG_OR_NONE):
        return None if cell in ("True", "False") else f"{cell!r} is not True or False"
    if cell.strip() == "":
        return "an empty cell where the table promises a number"
    try:
        if "_" in cell:  # float() reads 0_0_8 as 8.0
            raise ValueError
        value = float(cell)
    except ValueError:
        return f"{cell!r} is text where the table promises a number"
    return None if math.isfinite(value) else f"{cell!r} is not a finite number"


def _column(cells: list[str], kind: str) -> pd.Series:
    """The cells of one checked column as pandas holds them: numbers as int64 (all integers)
    or float64 (blank: NaN, in memory only), flags as bool, the rest as text."""
    if kind == NUMBER and all(INTEGER.fullmatch(c) for c in cells):
        return pd.Series([int(c) for c in cells], dtype="int64")
    if kind in (NUMBER, NUMBER_OR_BLANK):
        return pd.Series(np.array([float(c) if c != "" else np.nan for c in cells]))
    if kind == FLAG:
        return pd.Series([c == "True" for c in cells], dtype=bool)
    return pd.Series(cells, dtype=str)


def parse_results_table(text: str, kinds: dict[str, str], where: str,
                        columns: Iterable[str] = ()) -> pd.DataFrame:
    """The table of the CSV ``text`` (``where`` names it in errors), every cell checked against
    ``kinds`` (`read_results_table`)."""
    if not text.strip():
        raise ParameterError(f"{where}: empty")
    if not text.endswith("\n"):
        raise ParameterError(f"{where}: truncated (the last line does not end with a newline)")
    try:
        rows = list(csv.reader(io.StringIO(text), strict=True))
    except csv.Error as err:
        raise ParameterError(f"{where}: not a CSV table ({err})") from None
    header, body = rows[0], rows[1:]
    if len(set(header)) != len(header) or any(not h.strip() for h in header):
        raise ParameterError(f"{where}: the header {header} repeats a column or has an empty one")
    missing = [c for c in columns if c not in header]
    if missing:
        raise ParameterError(f"{where}: no column {', '.join(missing)}")
    if not body:
        raise ParameterError(f"{where}: no rows")
    for i, row in enumerate(body, start=1):
        if len(row) != len(header):
            raise ParameterError(f"{where}: row {i} (line {i + 1}) has {len(row)} fields, the "
                                 f"header {len(header)}: truncated or malformed")  # fmt: skip
    table = {}
    for j, name in enumerate(header):
        kind = kind_of(kinds, name)
        cells = [row[j] for row in body]
        for i, cell in enumerate(cells, start=1):
            problem = cell_problem(cell, kind)
            if problem:
                raise ParameterError(f"{where}: row {i} (line {i + 1}), column {name!r}: "
                                     f"{problem}")  # fmt: skip
        table[name] = _column(cells, kind)
    return pd.DataFrame(table)


def read_results_table(path: str | Path, table: str | None = None, *,
                       kinds: dict[str, str] | None = None, flag: str | None = None,
                       columns: Iterable[str] = ()) -> pd.DataFrame:
    """The results table at ``path``, checked: ParameterError naming the file, the row and the
    column of the first missing, non-finite or text value in a column the table promises as a
    number, of a row with fewer or more fields than the header (a truncated file), of a file
    whose last line is cut, and of a missing column of ``columns``. The column kinds are those
    `model.core.columns.column_kinds` declares for ``table``, or ``kinds``."""
    if kinds is None:
        kinds = column_kinds(table) if table else {}
    text = read_text(path, flag, "CSV table")
    return parse_results_table(text, kinds, named(path, flag), columns)


def _reject_constant(name: str):
    raise ValueError(f"{name} is not a finite number")


def read_results_json(path: str | Path, table: str, flag: str | None = None) -> dict:
    """A results JSON object keyed by name (results/values.json: ``python -m model json``),
    each record held to the column kinds of ``table`` as its CSV is (`read_results_table`):
    ParameterError naming the file, the record and the field otherwise."""
    where = named(path, flag)
    text = read_text(path, flag, "JSON file")
    try:
        value = json.loads(text, parse_constant=_reject_constant)
    except ValueError as err:
        raise ParameterError(f"{where}: not JSON with finite numbers ({err})") from None
    if not isinstance(value, dict) or not value:
        raise ParameterError(f"{where}: not a JSON object with records")
    kinds = column_kinds(table)
    for name, record in value.items():
        if not isinstance(record, dict):
            raise ParameterError(f"{where}: record {name!r} is not an object")
        for field, v in record.items():
            kind = kind_of(kinds, field)
            number = isinstance(v, int | float) and not isinstance(v, bool)
            ok = {NUMBER: number and math.isfinite(v), TEXT: isinstance(v, str) and v.strip(),
                  FLAG: isinstance(v, bool)}.get(kind, v is not None)  # fmt: skip
            if not ok:
                raise ParameterError(f"{where}: record {name!r}, field {field!r}: {v!r} is not "
                                     f"a value of kind {kind}")  # fmt: skip
    return value


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PNG_END = b"\x00\x00\x00\x00IEND\xaeB`\x82"


def check_png(path: str | Path, flag: str | None = None) -> Path:
    """``path`` if it is a whole PNG (its signature first, its IEND chunk last); ParameterError
    naming it otherwise (a figure cut short by a full disk or a killed job)."""
    try:
        data = read_input(path)
    except OSError as err:
        raise ParameterError(f"{named(path, flag)}: cannot be read ({err.strerror})") from None
    if not (data.startswith(PNG_SIGNATURE) and data.endswith(PNG_END)):
        raise ParameterError(f"{named(path, flag)}: not a whole PNG (truncated or another "
                             "format)")  # fmt: skip
    return Path(path)
