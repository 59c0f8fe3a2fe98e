"""The layout of model/: one package per paper section plus shared numerics, small modules, no
SymPy at run time (model reads only model/generated/), and every rule's code list covering what
its job imports (Snakemake reruns a rule when a listed file changes, and only then)."""

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest
from small_config import small_config

from rules.code import SECTION_CODE

ROOT = Path(__file__).parents[1]
MODEL = sorted(p for p in (ROOT / "model").rglob("*.py") if "generated" not in p.parts)
MAX_LINES = 400
PROJECT = ("model", "derivations", "figures", "benchmarks", "rules")  # the project's code


def imported_modules(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_model_imports_neither_sympy_nor_derivations():
    bad = {str(p.relative_to(ROOT)): sorted(m for m in imported_modules(p)
                                            if m.split(".")[0] in ("sympy", "derivations"))
           for p in MODEL}  # fmt: skip
    assert not {k: v for k, v in bad.items() if v}


def test_model_modules_are_small():
    long = {str(p.relative_to(ROOT)): n for p in MODEL
            if (n := len(p.read_text().splitlines())) > MAX_LINES}  # fmt: skip
    assert not long, f"modules over {MAX_LINES} lines: {long}"


JOBS = {  # job: (product, the config sections it reads, its code list in rules/code.py)
    "experiment": ("table1", ("experiment",), "experiment"),
    "experiment_extended": ("table1_extended", ("experiment",), "experiment_extended"),
    "membrane": ("figure6", ("membrane",), "membrane"),
    "foundation": ("figure8", ("foundation",), "foundation"),
    "forensics/membrane": ("forensics/membrane", ("membrane", "forensics"),
                           "forensics_membrane"),
    "forensics/foundation": ("forensics/foundation", ("foundation", "forensics"),
                             "forensics_foundation"),
    "stress/membrane": ("stress/membrane", ("membrane", "stress"), "membrane"),
    "chart": ("chart/nodes", ("membrane", "chart"), "membrane"),
    "stress/foundation": ("stress/foundation", ("foundation", "stress"), "foundation"),
}
PROBE = """
import json, sys
from model.__main__ import main
status = main(sys.argv[1:])
files = sorted({m.__file__ for m in list(sys.modules.values()) if getattr(m, "__file__", None)})
print(json.dumps({"status": status, "files": files, "sympy": "sympy" in sys.modules}))
"""


@pytest.mark.slow  # imports each job's modules in a fresh interpreter: 1-4 s each
@pytest.mark.parametrize("job", sorted(JOBS))
def test_rule_code_covers_what_the_job_imports(job, tmp_path):
    """Run one product of each kind of job as its rule does (``python -m model run``) and list
    the project files the process imported: each must be in the job's code list
    (rules/code.py), and SymPy must not be among the modules."""
    product, reads, section = JOBS[job]
    cfg = small_config()
    args = ["run", product, "--config-json", json.dumps({k: cfg[k] for k in reads}),
            "--out", str(tmp_path / "out.csv")]  # fmt: skip
    out = subprocess.run([sys.executable, "-c", PROBE, *args], cwd=ROOT, capture_output=True,
                         text=True, check=True)  # fmt: skip
    report = json.loads(out.stdout.splitlines()[-1])
    assert report["status"] == 0, out.stderr
    assert not report["sympy"], "the job imported SymPy"
    files = [Path(f).resolve() for f in report["files"]]
    project = {str(f.relative_to(ROOT)) for f in files
               if f.is_relative_to(ROOT) and f.relative_to(ROOT).parts[0] in PROJECT}
    missing = sorted(project - set(SECTION_CODE[section]))
    assert not missing, f"{job}: imported but not listed in rules/code.py: {missing}"
