"""The files of `model.core.results` and `model.core.files`: the checked reader of results/
refuses a missing, non-finite or text value where a table promises a number, and a truncated
file, naming the file, row and column; the writers replace a file only atomically, never a
file that is not a regular file, rename several outputs together, leave no temporary file
when a write fails or the process is ended, and check a name's length before any work."""

import json
import math
import os
import signal
import stat
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from model import __main__ as cli
from model.core import files, results
from model.core.columns import NUMBER_OR_BLANK, NUMBER_OR_NONE, TEXT
from model.core.errors import ParameterError
from model.core.files import writable, write_all, write_csv, write_json_object
from model.core.results import (
    check_png,
    parse_results_table,
    read_results_json,
    read_results_table,
)

ROOT = Path(__file__).parents[1]
REFERENCE = ROOT / "tests" / "reference"
GOOD = "tau_max,nu_F,method\n1.5,0.195,2d\n2.0,0.3,belt\n"
KINDS = {"method": TEXT}


def refusal(text: str, kinds=KINDS) -> str:
    with pytest.raises(ParameterError) as err:
        parse_results_table(text, kinds, "t.csv")
    return str(err.value)


def test_a_good_table_reads_with_its_declared_kinds():
    table = parse_results_table(GOOD, KINDS, "t.csv")
    assert table["nu_F"].tolist() == [0.195, 0.3] and table["method"].tolist() == ["2d", "belt"]
    none = parse_results_table("a,b\n1,none\n2,3.5\n", {"b": NUMBER_OR_NONE}, "t.csv")
    assert none["b"].tolist() == ["none", "3.5"]
    blank = parse_results_table("a,b\n1,\n2,3.5\n", {"b": NUMBER_OR_BLANK}, "t.csv")
    assert math.isnan(blank["b"][0]) and blank["b"][1] == 3.5


@pytest.mark.parametrize(("text", "words"), [
    (GOOD.replace("0.195", "nan"), "row 1 (line 2), column 'nu_F': 'nan' is not a finite"),
    (GOOD.replace("0.195", "NaN"), "column 'nu_F'"),
    (GOOD.replace("0.3", "inf"), "row 2 (line 3), column 'nu_F': 'inf' is not a finite"),
    (GOOD.replace("0.3", "-Infinity"), "not a finite number"),
    (GOOD.replace("0.195", ""), "row 1 (line 2), column 'nu_F': an empty cell"),
    (GOOD.replace("0.195", "abc"), "'abc' is text where the table promises a number"),
    (GOOD.replace("2d", ""), "column 'method': an empty cell where the table promises text"),
    (GOOD[:-3], "truncated (the last line does not end with a newline)"),
    (GOOD.replace("\n2.0,0.3,belt\n", "\n2.0,0.3\n"), "row 2 (line 3) has 2 fields"),
    ("tau_max,nu_F,method\n", "no rows"),
    ("", "empty"),
    ("a,a\n1,2\n", "repeats a column"),
])  # fmt: skip
def test_a_corrupt_table_is_refused_naming_file_row_and_column(text, words):
    message = refusal(text)
    assert message.startswith("t.csv: ") and words in message, message


def test_undeclared_text_and_none_are_refused():
    """A column not declared holds numbers: `none` or a word there is refused."""
    assert "'none' is text" in refusal("a,b\n1,none\n", {})
    assert "'True' is text" in refusal("a,b\n1,True\n", {})


def test_a_binary_or_missing_file_is_refused(tmp_path):
    (tmp_path / "b.csv").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff")
    for path, words in ((tmp_path / "b.csv", "not a CSV table"), (tmp_path / "no.csv",
                        "no such file"), (tmp_path, "not a CSV table")):  # fmt: skip
        with pytest.raises(ParameterError, match=words):
            read_results_table(path, "figure4", flag="DATA.csv")


def test_every_reference_copy_reads_with_its_product_declaration():
    for path in sorted(REFERENCE.rglob("*.csv")):
        name = path.relative_to(REFERENCE).with_suffix("").as_posix()
        assert len(read_results_table(path, name)) > 0


def test_values_json_refuses_nan_null_and_text(tmp_path):
    good = {"baseline_nu_F": {"value": 0.195, "error": 1e-10, "method": "2d",
                              "grids": "33x17", "note": "the configured grid"}}  # fmt: skip
    path = tmp_path / "values.json"
    path.write_text(json.dumps(good))
    assert read_results_json(path, "values") == good
    for field, bad in (("value", "NaN"), ("error", "null"), ("value", '"0.2"'),
                       ("error", "Infinity")):  # fmt: skip
        text = json.dumps(good).replace(json.dumps(good["baseline_nu_F"][field]), bad, 1)
        path.write_text(text)
        with pytest.raises(ParameterError, match="values.json"):
            read_results_json(path, "values")


def test_a_truncated_png_is_refused(tmp_path):
    whole = REFERENCE.parent.parent / "docs" / "_static"
    png = next(iter(sorted(whole.rglob("*.png"))), None)
    data = png.read_bytes() if png else (results.PNG_SIGNATURE + b"x" + results.PNG_END)
    (tmp_path / "f.png").write_bytes(data)
    assert check_png(tmp_path / "f.png")
    (tmp_path / "f.png").write_bytes(data[: len(data) // 2])
    with pytest.raises(ParameterError, match="not a whole PNG"):
        check_png(tmp_path / "f.png")


def test_json_output_never_holds_nan(tmp_path):
    with pytest.raises(ParameterError, match=r"methods\.membrane\.values\[1\] is not a finite"):
        write_json_object({"methods": {"membrane": {"values": [0.3, math.nan]}}},
                          tmp_path / "o.json")  # fmt: skip
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("kind", ["symlink", "fifo", "device", "folder"])
def test_a_target_that_is_not_a_regular_file_is_never_replaced(kind, tmp_path):
    """A symbolic link (to a file of someone else's), a FIFO, a device node, a folder: refused
    by the writability check and by the writer, and left as it was."""
    other = tmp_path / "theirs.txt"
    other.write_text("theirs\n")
    target = tmp_path / "out.csv"
    if kind == "symlink":
        target.symlink_to(other)
    elif kind == "fifo":
        os.mkfifo(target)
    elif kind == "folder":
        target.mkdir()
    else:  # a node of its own like /dev/null (as root), else the system's, which a user
        try:  # cannot replace anyway: a regression here must not replace the system's node
            os.mknod(target, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
        except PermissionError:
            target = Path("/dev/null")
    with pytest.raises(ParameterError, match="--out = "):
        writable(target, "--out")
    with pytest.raises(ParameterError, match="not replaced"):
        write_csv(pd.DataFrame({"a": [1.0]}), target)
    assert other.read_text() == "theirs\n"
    if kind == "symlink":
        assert target.is_symlink()
    if kind == "device":
        assert target.is_char_device()


def test_several_outputs_are_renamed_together_or_none(tmp_path, monkeypatch):
    """The second rename fails: the first output is put back as it was, no temporary file."""
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    a.write_text("old a\n")
    b.write_text("old b\n")
    replace, calls = os.replace, []

    def failing(src, dst):
        calls.append(dst)
        if Path(dst) == b:
            raise OSError(28, "No space left on device")
        return replace(src, dst)

    monkeypatch.setattr(files.os, "replace", failing)
    with pytest.raises(ParameterError, match="no output replaced"):
        write_all([(a, lambda t: Path(t).write_text("new a\n")),
                   (b, lambda t: Path(t).write_text("new b\n"))])  # fmt: skip
    assert a.read_text() == "old a\n" and b.read_text() == "old b\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "b.csv"]


def test_a_failed_write_leaves_no_file(tmp_path):
    def full_disk(tmp):
        Path(tmp).write_text("part")
        raise OSError(28, "No space left on device")

    with pytest.raises(ParameterError, match="No space left"):
        files.atomic_write(tmp_path / "o.json", full_disk)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_temporary_files_are_removed_when_the_process_is_ended(signum, tmp_path):
    """A process ended by SIGTERM or SIGINT while it writes leaves neither a temporary file
    nor a partial output."""
    script = textwrap.dedent(f"""
        import sys, time
        from pathlib import Path
        from model.core.files import write_all
        def slow(tmp):
            Path(tmp).write_text("partial")
            print("writing", flush=True)
            time.sleep(30)
        write_all([({str(tmp_path / 'a.csv')!r}, slow)])
    """)
    # A shell without job control starts a background command with SIGINT ignored, which
    # Python then keeps: the writer starts with the default disposition, as in a terminal.
    def default_sigint():
        signal.signal(signal.SIGINT, signal.SIG_DFL)

    proc = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True,
                            preexec_fn=default_sigint)  # fmt: skip
    try:
        assert proc.stdout.readline().strip() == "writing"
        proc.send_signal(signum)
        assert proc.wait(timeout=60) != 0
    finally:
        proc.kill()  # if the signal did not end it
    assert not list(tmp_path.iterdir())


def test_a_long_name_is_checked_with_the_writability_check(tmp_path, capsys):
    """A 250-character name (within the file system's 255) is written, its temporary file's
    name cut; a 300-character one is refused before any work."""
    long = tmp_path / ("t" * 246 + ".csv")
    assert cli.main(["run", "table1", "--out", str(long)]) == 0
    assert long.is_file() and [p.name for p in tmp_path.iterdir()] == [long.name]
    too_long = tmp_path / ("t" * 296 + ".csv")
    assert cli.main(["run", "table1", "--out", str(too_long)]) == 2
    err = capsys.readouterr().err
    assert "more than the 255 this file system allows" in err and "computing" not in err


def test_a_signal_in_the_renames_is_acted_on_after_the_last(tmp_path, monkeypatch):
    """SIGTERM sent from another thread (as a signal reaches one of OpenBLAS's threads) after
    the first of three renames: its handler runs once every output is the new one."""
    paths = [tmp_path / f"k{i}.csv" for i in range(3)]
    for path in paths:
        path.write_text("old")
    seen = []
    previous = signal.signal(signal.SIGTERM,
                             lambda signum, frame: seen.append([p.read_text() for p in paths]))
    replace = os.replace

    def replace_then_signal(src, dst):
        replace(src, dst)
        if Path(dst) == paths[0]:
            sender = threading.Thread(target=os.kill, args=(os.getpid(), signal.SIGTERM))
            sender.start()
            sender.join()
            time.sleep(0.05)  # the interpreter would run the handler here

    monkeypatch.setattr(files.os, "replace", replace_then_signal)
    try:
        write_all([(p, lambda tmp: Path(tmp).write_text("new")) for p in paths])
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert seen == [["new"] * 3]


def test_the_same_file_for_two_products_is_refused_before_any_work(tmp_path, capsys):
    """``--out x.csv --out x.csv`` kept only the second product's table, with exit 0."""
    out = str(tmp_path / "same.csv")
    with pytest.raises(SystemExit) as exit_:
        cli.main(["run", "table1", "figure3", "--out", out, "--out", out])
    assert exit_.value.code == 2 and "the same file for two products" in capsys.readouterr().err
    assert not Path(out).exists()
    with pytest.raises(ParameterError, match="named twice"):
        write_all([(out, lambda tmp: None), (tmp_path / "." / "same.csv", lambda tmp: None)])
