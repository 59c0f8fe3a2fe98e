"""The files the command lines write (`model.__main__`, the figure scripts, the site, the
benchmarks), so that a bad path is one `ParameterError` naming it (exit 2) and not a
traceback after minutes of solves; what they read: `model.core.inputs`.

Every file is written to a temporary file beside its target and renamed onto it
(``atomic_write``), so a reader never sees a partial file; the temporary file is removed when
the write fails or the process is ended by SIGTERM or SIGINT. A target that exists and is not
a regular file (a folder, a device node, a FIFO, a symbolic link) is refused, never replaced.
The outputs of one command are renamed together (``write_all``): the signals are held during
the renames, and a rename that fails puts back the files already replaced. ``writable``
checks a target before any work, the length of its name (and of its temporary file's)
included. JSON is written without NaN or infinity (``json_text``)."""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
import signal
import stat
import tempfile
import threading
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from model.core.errors import ParameterError
from model.core.inputs import first_non_finite, named

if TYPE_CHECKING:  # numpy and pandas imported where a table or arrays are written: the
    import pandas as pd  # job-configuration writer (rules/scripts/write_params.py) writes text

TEMP_SUFFIX = ".tmp"
NAME_KEPT = 40  # characters of the target's name kept in its temporary file's name


def temp_prefix(path: Path) -> str:
    """The prefix of ``path``'s temporary files: a dot, its name cut to `NAME_KEPT` characters
    (so that a name near the system's limit still has a temporary file), a dot."""
    return f".{path.name[:NAME_KEPT]}."


def refuse_foreign(path: Path, flag: str | None = None) -> None:
    """ParameterError if ``path`` exists and is not a regular file (a symbolic link, even to a
    file, a folder, a device node, a FIFO, a socket): not this project's to replace."""
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return
    except OSError as err:
        raise ParameterError(f"{named(path, flag)}: cannot be examined ({err.strerror})") \
            from None  # fmt: skip
    if stat.S_ISREG(mode):
        return
    what = ("a symbolic link" if stat.S_ISLNK(mode) else "a folder, not a file"
            if stat.S_ISDIR(mode) else "a device node" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode)
            else "a FIFO" if stat.S_ISFIFO(mode) else "a socket" if stat.S_ISSOCK(mode)
            else "not a regular file")  # fmt: skip
    raise ParameterError(f"{named(path, flag)}: {what}; not replaced")


def _name_limits(folder: Path) -> tuple[int, int]:
    """(NAME_MAX, PATH_MAX) of the file system of ``folder`` (or of its folder, if a file)."""
    try:
        where = folder if folder.is_dir() else folder.parent
        return os.pathconf(where, "PC_NAME_MAX"), os.pathconf(where, "PC_PATH_MAX")
    except (OSError, ValueError):
        return 255, 4096


def _existing_folder(path: Path) -> Path:
    """The nearest ancestor of ``path`` that exists (it may be a file)."""
    folder = path.parent
    while not os.path.lexists(folder):
        folder = folder.parent
    return folder


def writable(path: str | Path, flag: str) -> Path:
    """``path``, checked to be writable as a file by the writers here: a regular file or
    nothing yet (`refuse_foreign`), a name (and the name of its temporary file) within the
    file system's limits, and a trial file made and removed in its nearest existing folder;
    ParameterError naming ``flag`` otherwise."""
    if str(path) == "":
        raise ParameterError(f"{flag} = '': an empty path")
    path = Path(path)
    name_max, path_max = _name_limits(_existing_folder(path))
    for part in path.parts:
        if len(os.fsencode(part)) > name_max:
            raise ParameterError(f"{flag}: the name {part[:20]}... has {len(os.fsencode(part))} "
                                 f"bytes, more than the {name_max} this file system allows")
    if len(os.fsencode(os.path.abspath(path))) + 16 > path_max:
        raise ParameterError(f"{flag}: the path {str(path)[:40]}... is longer than the "
                             f"{path_max} bytes this system allows")  # fmt: skip
    refuse_foreign(path, flag)
    folder = _existing_folder(path)
    if not folder.is_dir():
        raise ParameterError(f"{flag} = {str(path)!r}: {folder} is a file, not a folder")
    try:
        fd, trial = tempfile.mkstemp(dir=folder, prefix=temp_prefix(path), suffix=TEMP_SUFFIX)
    except OSError as err:
        raise ParameterError(f"{flag} = {str(path)!r}: cannot write in {folder} "
                             f"({err.strerror})") from None  # fmt: skip
    os.close(fd)
    os.remove(trial)
    return path


_LIVE: set[str] = set()  # temporary files being written by this process
_LOCK = threading.Lock()


def _remove_live(signum, frame):
    """SIGTERM: remove this process's temporary files, then end as SIGTERM would."""
    for tmp in list(_LIVE):
        with contextlib.suppress(OSError):
            os.remove(tmp)
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)


@contextlib.contextmanager
def _cleanup_on_signals():
    """While writing: SIGTERM removes the temporary files before the process ends (SIGINT
    raises KeyboardInterrupt, whose unwinding removes them); in the main thread only."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.getsignal(signal.SIGTERM)
    if previous in (signal.SIG_DFL, None):
        signal.signal(signal.SIGTERM, _remove_live)
    try:
        yield
    finally:
        if previous in (signal.SIG_DFL, None):
            signal.signal(signal.SIGTERM, previous or signal.SIG_DFL)


def _new_temp(path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=temp_prefix(path), suffix=TEMP_SUFFIX)
    with _LOCK:
        _LIVE.add(tmp)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())  # as an ordinary new file (mkstemp: owner-only)
    return tmp


def _drop(tmp: str) -> None:
    with _LOCK:
        _LIVE.discard(tmp)
    with contextlib.suppress(FileNotFoundError):
        os.remove(tmp)


def write_all(writes: Iterable[tuple[str | Path, Callable[[str], None]]]) -> None:
    """Each ``write(tmp)`` into a temporary file beside its ``path``, then every temporary
    file renamed onto its path, together: SIGINT and SIGTERM are held during the renames, and
    if one rename fails the files already replaced are put back. An existing target that is
    not a regular file is refused (nothing written). An OSError is a ParameterError naming
    the path; every temporary file is removed when anything fails."""
    writes = [(Path(p), w) for p, w in writes]
    named = [os.path.realpath(path) for path, _ in writes]
    for path, _ in writes:
        refuse_foreign(path)
        if named.count(os.path.realpath(path)) > 1:
            raise ParameterError(f"{path}: named twice as an output; nothing written")
    temps: list[str] = []
    with _cleanup_on_signals():
        try:
            for path, write in writes:
                try:
                    temps.append(_new_temp(path))
                    write(temps[-1])
                except OSError as err:
                    raise ParameterError(f"{path}: cannot be written ({err.strerror})") from None
            _rename_together([p for p, _ in writes], temps)
        finally:
            for tmp in temps:
                _drop(tmp)


HELD = (signal.SIGINT, signal.SIGTERM)


@contextlib.contextmanager
def _signals_held():
    """SIGINT and SIGTERM held while the block runs and acted on after it: blocked in this
    thread, and a Python handler that would run meanwhile (the signal delivered to another of
    the process's threads, as OpenBLAS's, and run by the interpreter here) deferred. In the
    main thread only, where Python runs signal handlers."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []
    handlers = {s: signal.signal(s, lambda signum, frame: pending.append(signum)) for s in HELD}
    old = signal.pthread_sigmask(signal.SIG_BLOCK, set(HELD))
    try:
        yield
    finally:
        for s, handler in handlers.items():
            signal.signal(s, signal.SIG_DFL if handler is None else handler)
        signal.pthread_sigmask(signal.SIG_SETMASK, old)
        for s in pending:
            signal.raise_signal(s)


def _rename_together(paths: list[Path], temps: list[str]) -> None:
    """Rename ``temps`` onto ``paths``, all or none (`write_all`), with the signals held."""
    backups: list[tuple[Path, str | None]] = []
    with _signals_held():
        try:
            for path, tmp in zip(paths, temps, strict=True):
                refuse_foreign(path)  # again: it may have appeared since
                backup = None
                if len(paths) > 1 and path.exists():
                    backup = f"{tmp}.old"
                    with _LOCK:
                        _LIVE.add(backup)
                    try:
                        os.link(path, backup)
                    except OSError:  # a file system without hard links
                        shutil.copyfile(path, backup)
                try:
                    os.replace(tmp, path)
                except OSError:
                    if backup:
                        _drop(backup)
                    raise
                backups.append((path, backup))
        except (OSError, ParameterError) as err:
            for path, backup in reversed(backups):
                if backup:
                    os.replace(backup, path)
                else:
                    with contextlib.suppress(FileNotFoundError):
                        os.remove(path)
            if isinstance(err, ParameterError):
                raise
            raise ParameterError(f"{path}: cannot be written ({err.strerror}); no output "
                                 "replaced") from None  # fmt: skip
        finally:
            for _, backup in backups:
                if backup:
                    _drop(backup)


def atomic_write(path: str | Path, write: Callable[[str], None]) -> None:
    """``write(tmp)`` to a temporary file beside ``path``, renamed onto it (`write_all`)."""
    write_all([(path, write)])


def write_bytes(data: bytes, path: str | Path) -> None:
    atomic_write(path, lambda tmp: Path(tmp).write_bytes(data))


def write_text(text: str, path: str | Path) -> None:
    atomic_write(path, lambda tmp: Path(tmp).write_text(text))


def csv_writer(table: pd.DataFrame) -> Callable[[str], None]:
    """A writer of ``table`` as CSV, floats as their shortest round-trip text."""
    return lambda tmp: table.to_csv(tmp, index=False, float_format=lambda x: repr(float(x)))


def write_csv(table: pd.DataFrame, path: str | Path) -> None:
    """Write ``table`` to ``path`` atomically, floats as their shortest round-trip text."""
    atomic_write(path, csv_writer(table))


def json_text(value, where: str) -> str:
    """``value`` as indented JSON; ParameterError naming ``where`` if it holds a NaN or an
    infinity (JSON has none: Python would write the invalid token ``NaN``)."""
    try:
        return json.dumps(value, indent=2, allow_nan=False) + "\n"
    except ValueError:
        raise ParameterError(f"{where}: {first_non_finite(value)} is not a finite number; "
                             "nothing written") from None  # fmt: skip


def write_json_object(value, path: str | Path) -> None:
    """Write ``value`` (dicts, lists, numbers, text) to ``path`` atomically as JSON, refusing a
    NaN or an infinity (`json_text`)."""
    text = json_text(value, str(path))
    write_text(text, path)


def write_json(table: pd.DataFrame, path: str | Path) -> None:
    """Write ``table`` to ``path`` atomically as one JSON object keyed by its first column
    (which must be unique): ``{key: {column: value, ...}, ...}``; a missing or non-finite
    value is refused (pandas would write it as null)."""
    key = table.columns[0]
    if table[key].duplicated().any():
        raise ParameterError(f"{path}: first column {key!r} is not unique; nothing written")
    missing = table.isna().to_numpy()
    if missing.any():
        rows, cols = missing.nonzero()  # row-major: the first missing value
        row, col = rows[0], cols[0]
        raise ParameterError(f"{path}: row {row + 1}, column {table.columns[col]!r} is missing "
                             "or not a number; nothing written")  # fmt: skip
    records = json.loads(table.set_index(key).to_json(orient="index", double_precision=15))
    write_json_object(records, path)


def save_figures(fig, paths: Iterable[str | Path], **options) -> None:
    """``fig`` saved to every path (format from the suffix), all renamed together
    (`write_all`); ``options`` go to savefig, ``metadata`` chosen per suffix if a dict of
    suffixes."""
    metadata = options.pop("metadata_by_suffix", {})

    def saver(path: Path):
        suffix = path.suffix.lower()
        return lambda tmp: fig.savefig(tmp, format=suffix.lstrip("."),
                                       metadata=metadata.get(suffix), **options)

    write_all([(p, saver(Path(p))) for p in paths])


def write_npz(path: str | Path, **arrays) -> None:
    """``arrays`` to ``path`` atomically as a compressed .npz."""

    import numpy as np

    def write(tmp: str):
        with open(tmp, "wb") as f:  # a file object: numpy would add .npz to a name
            np.savez_compressed(f, **arrays)

    atomic_write(path, write)


def replace_folder(built: Path, out: Path) -> None:
    """Swap the folder ``built`` in at ``out`` (both on one file system): the old ``out`` is
    renamed aside, ``built`` renamed onto it, the old one removed; if the second rename fails,
    the old one is put back. ``out`` must be a folder or nothing (`refuse_foreign`)."""
    if os.path.lexists(out) and (os.path.islink(out) or not out.is_dir()):
        raise ParameterError(f"{out}: exists and is not a folder; not replaced")
    aside = out.parent / f".{out.name[:NAME_KEPT]}.old-{secrets.token_hex(4)}"
    with _signals_held():
        had = out.exists()
        if had:
            os.rename(out, aside)
        try:
            os.rename(built, out)
        except OSError as err:
            if had:
                os.rename(aside, out)
            raise ParameterError(f"{out}: cannot be replaced ({err.strerror})") from None
    shutil.rmtree(aside, ignore_errors=True)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
