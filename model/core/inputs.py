"""What the command lines read (`model.__main__`, the figure scripts, the site, the
benchmarks), so that a bad path is one `ParameterError` naming it (exit 2) and not a traceback
after minutes of solves: only a regular file of bounded size (``read_input``: a FIFO or a
device would never end), an input table (``read_table``: a user's, a data file) or a JSON
object with finite numbers (``read_json_object``). The tables of results/ are read by the
checked reader, `model.core.results`; what the project writes, by `model.core.files`."""

from __future__ import annotations

import errno
import json
import math
import os
import stat
from pathlib import Path
from typing import TYPE_CHECKING

from model.core.errors import ParameterError

if TYPE_CHECKING:  # pandas imported where a table is read: the job-configuration writer
    import pandas as pd  # (rules/scripts/write_params.py) reads no table

MAX_INPUT_BYTES = 1 << 28  # 256 MiB: every table and configuration read is far smaller


def read_input(path: str | Path) -> bytes:
    """The bytes of the regular file ``path``; an OSError (its ``strerror`` saying why, as for
    a file that cannot be read) for a FIFO or a device, which may never end or hold no size,
    and for a file over `MAX_INPUT_BYTES`. A folder is IsADirectoryError, as ``open`` says."""
    mode = os.stat(path).st_mode
    if not (stat.S_ISREG(mode) or stat.S_ISDIR(mode)):
        raise OSError(errno.EINVAL, "not a regular file")
    with open(path, "rb") as f:
        data = f.read(MAX_INPUT_BYTES + 1)
    if len(data) > MAX_INPUT_BYTES:
        raise OSError(errno.EFBIG, f"larger than {MAX_INPUT_BYTES >> 20} MiB")
    return data


def read_table(path: str | Path, flag: str, reader=None, columns=()) -> pd.DataFrame:
    """The CSV at ``path`` read by ``reader`` (default `pandas.read_csv`); ParameterError naming
    ``flag`` if it is missing, unreadable, not a table, without rows, or without one of
    ``columns``."""
    import pandas as pd

    try:
        table = (reader or pd.read_csv)(path)
    except FileNotFoundError:
        raise ParameterError(f"{flag} = {str(path)!r}: no such file") from None
    except (OSError, UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as err:
        raise ParameterError(f"{flag} = {str(path)!r}: not a CSV table ({type(err).__name__})") \
            from None  # fmt: skip
    if table.empty:
        raise ParameterError(f"{flag} = {str(path)!r}: no rows")
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ParameterError(f"{flag} = {str(path)!r}: no column {', '.join(missing)}")
    return table


def read_json_object(path: str | Path, flag: str) -> dict:
    """The JSON object in the file ``path``, every number in it finite; ParameterError naming
    ``flag`` (and the key of a NaN or an infinity) otherwise."""
    try:
        value = json.loads(read_input(path).decode("utf-8"))
    except FileNotFoundError:
        raise ParameterError(f"{flag} = {str(path)!r}: no such file") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ParameterError(f"{flag} = {str(path)!r}: not JSON ({type(err).__name__})") \
            from None  # fmt: skip
    if not isinstance(value, dict):
        raise ParameterError(f"{flag} = {str(path)!r}: not a JSON object")
    bad = first_non_finite(value)
    if bad:
        raise ParameterError(f"{flag} = {str(path)!r}: {bad} is not a finite number")
    return value


def named(path, flag: str | None) -> str:
    """``path`` (or a text stream) as a message names it, after its ``flag`` if one."""
    path = "<text>" if hasattr(path, "read") else str(path)
    return f"{flag} = {path!r}" if flag else path


def first_non_finite(value, at: str = "") -> str:
    """The path (a.b[2]) of the first NaN or infinity in ``value``."""
    if isinstance(value, dict):
        for k, v in value.items():
            found = first_non_finite(v, f"{at}.{k}" if at else str(k))
            if found:
                return found
    elif isinstance(value, list | tuple):
        for i, v in enumerate(value):
            found = first_non_finite(v, f"{at}[{i}]")
            if found:
                return found
    elif isinstance(value, float) and not math.isfinite(value):
        return at or "the value"
    return ""
