"""The files a newcomer looks for (LICENSE, CITATION.cff, CHANGELOG.md), and no committed file
that holds a path of one machine: a log or a configuration written on one computer names its
home, scratch or checkout folders, which mean nothing on another."""

import re
import subprocess
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).parents[1]

# An absolute path into a machine's own folders: users' homes, root's home, a scratch or
# temporary folder, a mounted or work volume. System paths (/usr/bin/env in a shebang,
# /dev/null, /bin) are the same on every machine and are not matched.
MACHINE_PATH = re.compile(r"(?<![\w.~$-])/(?:work|root|home|Users|tmp|mnt|scratch)/[\w.-]")
# (file, the text it may hold, why): none today. A test that needs a path of the kind above
# builds it from tmp_path instead of typing it.
ALLOWED: list[tuple[str, str, str]] = []


def tracked_files() -> list[Path]:
    done = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True)
    if done.returncode != 0:
        pytest.skip("not a git checkout: git ls-files failed")
    return [ROOT / name for name in done.stdout.decode().split("\0") if name]


def machine_paths(text: str) -> list[str]:
    """The machine-specific absolute paths in ``text`` (each line that holds one, trimmed)."""
    return [line.strip()[:120] for line in text.splitlines() if MACHINE_PATH.search(line)]


def test_machine_path_check_finds_them():
    # the paths are built here, not typed: this file is committed and checked too
    work, tmp = "/".join(["", "work", "wt", "results", "x.csv"]), "/".join(["", "tmp", "sm"])
    assert machine_paths(f"log: {work}\nok: /usr/bin/env bash") == [f"log: {work}"]
    assert machine_paths(f"tmpdir={tmp}") == [f"tmpdir={tmp}"]
    assert machine_paths("see results/tmp/x, docs/home/page, ~/home/x, $HOME/tmp/y") == []


def test_no_committed_file_holds_a_path_of_this_machine():
    found = {}
    for path in tracked_files():
        if not path.is_file():
            continue
        try:
            text = path.read_text()
        except UnicodeDecodeError:
            continue  # binary: a reference image, not written from a machine's paths
        name = str(path.relative_to(ROOT))
        lines = [line for line in machine_paths(text)
                 if not any(name == f and allowed in line for f, allowed, _ in ALLOWED)]
        if lines:
            found[name] = lines[:3]
    assert not found, f"files holding paths of one machine: {found}"


def test_the_files_a_newcomer_looks_for():
    assert "MIT License" in (ROOT / "LICENSE").read_text()
    citation = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert citation["cff-version"].startswith("1.2")
    paper = citation["preferred-citation"]
    assert paper["doi"] == "10.3389/fphys.2017.00107"
    assert [a["family-names"] for a in paper["authors"]] == ["Jayawardana", "Ovenden",
                                                             "Cottenden"]  # fmt: skip
    changelog = (ROOT / "CHANGELOG.md").read_text()
    assert re.search(r"^- \S", changelog, re.M), "CHANGELOG.md lists no change"
