"""The files the command lines read and write (`model.__main__`, the figure scripts, the
benchmarks): tables read and output paths checked before any work, so that a bad path is one
`ParameterError` naming its argument (exit 2) and not a traceback after minutes of solves, and
tables written atomically (a partial file is never left behind)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import pandas as pd

from model.core.errors import ParameterError


def read_table(path: str | Path, flag: str, reader=pd.read_csv, columns=()) -> pd.DataFrame:
    """The CSV at ``path`` read by ``reader``; ParameterError naming ``flag`` if it is missing,
    unreadable, not a table, without rows, or without one of ``columns``."""
    try:
        table = reader(path)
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
    """The JSON object in the file ``path``; ParameterError naming ``flag`` otherwise."""
    try:
        value = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ParameterError(f"{flag} = {str(path)!r}: no such file") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ParameterError(f"{flag} = {str(path)!r}: not JSON ({type(err).__name__})") \
            from None  # fmt: skip
    if not isinstance(value, dict):
        raise ParameterError(f"{flag} = {str(path)!r}: not a JSON object")
    return value


def writable(path: str | Path, flag: str) -> Path:
    """``path``, checked to be writable as a file (a trial file made and removed in its
    nearest existing folder); ParameterError naming ``flag`` otherwise."""
    if str(path) == "":
        raise ParameterError(f"{flag} = '': an empty path")
    path = Path(path)
    if path.is_dir():
        raise ParameterError(f"{flag} = {str(path)!r}: a folder, not a file")
    folder = path.parent
    while not folder.exists():
        folder = folder.parent
    if not folder.is_dir():
        raise ParameterError(f"{flag} = {str(path)!r}: {folder} is a file, not a folder")
    try:
        fd, trial = tempfile.mkstemp(dir=folder, prefix=".write-check.")
    except OSError as err:
        raise ParameterError(f"{flag} = {str(path)!r}: cannot write in {folder} "
                             f"({err.strerror})") from None  # fmt: skip
    os.close(fd)
    os.remove(trial)
    return path


def write_csv(table: pd.DataFrame, path: str | Path) -> None:
    """Write ``table`` to ``path`` atomically, floats as their shortest round-trip text."""
    _write(path, lambda tmp: table.to_csv(tmp, index=False,
                                          float_format=lambda x: repr(float(x))))  # fmt: skip


def write_json(table: pd.DataFrame, path: str | Path) -> None:
    """Write ``table`` to ``path`` atomically as one JSON object keyed by its first column
    (which must be unique): ``{key: {column: value, ...}, ...}``."""
    key = table.columns[0]
    if table[key].duplicated().any():
        raise ParameterError(f"{path}: first column {key!r} is not unique; nothing written")
    records = json.loads(table.set_index(key).to_json(orient="index", double_precision=15))
    _write(path, lambda tmp: Path(tmp).write_text(json.dumps(records, indent=2) + "\n"))


def _write(path: str | Path, write) -> None:
    """``write(tmp)`` to a temporary file beside ``path``, then renamed onto it (removed if
    anything fails); an OSError is a ParameterError naming the path."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as err:
        raise ParameterError(f"{path}: cannot be written ({err.strerror})") from None
    os.close(fd)
    try:
        os.chmod(tmp, 0o666 & ~_umask())  # as an ordinary new file (mkstemp: owner-only)
        write(tmp)
        os.replace(tmp, path)
    except OSError as err:
        raise ParameterError(f"{path}: cannot be written ({err.strerror})") from None
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
