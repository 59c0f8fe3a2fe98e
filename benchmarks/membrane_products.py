"""Snakemake wall time of the six Section 2.3 products (Figures 4–7, values, sensitivity: their
data CSVs) and their largest 2-D error estimate, for the configured scheme against a baseline.

    python benchmarks/membrane_products.py [--repeats 3] [--cores 2] [--out CSV]

The baseline is second-order differences on 65x13 -> 129x25 -> 257x49 with target 1e-4 and
one refinement (the membrane default before Chebyshev collocation). Each run starts from
scratch in its own copy of the working tree's tracked files (no results/, no .snakemake/):
``snakemake --cores N`` on the six CSVs, the runs interleaved (baseline, configured, baseline,
...) so both see the same machine state. Prints one row per run and the medians; ``--out``
writes the rows (scheme, run, seconds, the largest nu_F error estimate of a 2-D row, jobs).
Run from the repository root with the environment of scripts/setup-env.
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import pandas as pd
import yaml

from model.core import blas
from model.core.command_line import Parser
from model.core.files import write_csv

ROOT = Path(__file__).resolve().parents[1]
PRODUCTS = ("figure4", "figure5", "figure6", "figure7", "values", "sensitivity")
BASELINE = {"accuracy": 2, "grading": [0.0, 0.0], "grids": [[65, 13], [129, 25], [257, 49]],
            "target_error": 1.0e-4, "max_refinements": 1}  # fmt: skip


def scratch_copy(numerics: dict | None) -> Path:
    """A copy of the tracked files, with ``membrane.numerics`` updated by ``numerics``."""
    where = Path(tempfile.mkdtemp(prefix="membrane_products_"))
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")  # fmt: skip
    for name in filter(None, files):
        target = where / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, target)
    if numerics:
        path = where / "config" / "config.yaml"
        text = path.read_text()
        cfg = yaml.safe_load(text)
        cfg["membrane"]["numerics"].update(numerics)
        path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return where


def largest_error(where: Path) -> float:
    """The largest error estimate of a 2-D ν_F among the six products."""
    worst = 0.0
    for name in PRODUCTS:
        table = pd.read_csv(where / "results" / f"{name}.csv")
        error = "error" if name == "values" else "nu_F_error"
        rows = table[table["method"] == "2d"]
        if name == "values":  # law (8) is second order by design (its own variant)
            rows = rows[rows["name"] != "baseline_nu_F_law8"]
        if len(rows):
            worst = max(worst, float(rows[error].max()))
    return worst


def run(scheme: str, numerics: dict | None, cores: int, index: int) -> dict:
    where = scratch_copy(numerics)
    try:
        targets = [f"results/{name}.csv" for name in PRODUCTS]
        start = time.perf_counter()
        done = subprocess.run(["snakemake", "--cores", str(cores), *targets, "--quiet", "all"],
                              cwd=where, capture_output=True, text=True)  # fmt: skip
        seconds = time.perf_counter() - start
        if done.returncode:
            sys.exit(f"snakemake failed for {scheme}:\n{done.stderr[-3000:]}")
        row = {"scheme": scheme, "run": index, "seconds": seconds,
               "largest_2d_error": largest_error(where), "cores": cores}  # fmt: skip
    finally:
        shutil.rmtree(where, ignore_errors=True)
    print(f"{scheme:>10} run {index}: {row['seconds']:.1f} s, largest 2-D error estimate "
          f"{row['largest_2d_error']:.2e}", flush=True)
    return row


def main(argv=None) -> int:
    parser = Parser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=arguments.at_least(1), default=3)
    parser.add_argument("--cores", type=arguments.at_least(1), default=2)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)
    arguments.out(parser, args.out)
    rows = []
    for i in range(args.repeats):
        rows.append(run("baseline", BASELINE, args.cores, i))
        rows.append(run("configured", None, args.cores, i))
    table = pd.DataFrame(rows).assign(machine=blas.machine(), blas_kernel=blas.kernel())
    for scheme, group in table.groupby("scheme", sort=False):
        print(f"{scheme}: median {statistics.median(group['seconds']):.1f} s of "
              f"{len(group)} runs ({', '.join(f'{s:.1f}' for s in group['seconds'])})")
    base = statistics.median(table.loc[table.scheme == "baseline", "seconds"])
    configured = statistics.median(table.loc[table.scheme == "configured", "seconds"])
    print(f"configured / baseline = {configured / base:.2f}")
    if args.out:
        write_csv(table, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
