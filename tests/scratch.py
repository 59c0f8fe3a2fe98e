"""A scratch copy of the repository (without results/, logs or the environment), and Snakemake
run in it, for the tests that run the workflow without touching the real results/."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[1]
LEFT_OUT = (".git", ".venv", ".cache", "__pycache__", "*.egg-info")
TOP_LEFT_OUT = ("results", ".snakemake", "logs")  # the workflow's, at the top only (not
# benchmarks/results/, which is committed)


def scratch_copy(parent: Path) -> Path:
    """The repository copied to ``parent/repo``."""
    copy = parent / "repo"
    patterns = shutil.ignore_patterns(*LEFT_OUT)

    def ignore(directory, names):
        top = set(TOP_LEFT_OUT) & set(names) if Path(directory) == ROOT else set()
        return patterns(directory, names) | top

    shutil.copytree(ROOT, copy, ignore=ignore)
    return copy


def snakemake(workdir: Path, *args: str) -> str:
    """Run Snakemake on 2 cores in ``workdir``; its output (it must succeed)."""
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    result = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", *args],
                            cwd=workdir, capture_output=True, text=True, env=env)  # fmt: skip
    assert result.returncode == 0, result.stdout[-5000:] + result.stderr[-5000:]
    return result.stdout + result.stderr


def planned_rules(workdir: Path, *args: str) -> set[str]:
    """The rules a dry run (``snakemake -n ARGS``) would execute (without the working
    directory's lock: the products' run of tests/conftest.py may hold it)."""
    out = snakemake(workdir, "-n", "--nolock", *args)
    if "Nothing to be done" in out:
        return set()
    table = out.split("Job stats:")[1]
    return {m.group(1) for m in re.finditer(r"^(\w+)\s+\d+$", table, re.M)} - {"total"}
