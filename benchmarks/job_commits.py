"""One data job's wall time at two commits, in turn: ``python -m model run PRODUCTS --config
CFG`` in a worktree of each commit (committed work only), single-threaded (one BLAS thread, one
model worker), the runs interleaved (baseline, measured, baseline, ...) so both see the same
machine.

    python benchmarks/job_commits.py --baseline COMMIT [--commit HEAD] --config CFG
        [--repeats 3] [--out CSV] PRODUCT [PRODUCT ...]

CFG is a job's configuration file (results/config/<job>.json); both commits must read it, and
each worktree reads this repository's results/ (the inputs of a job that reads products).
Prints each run, the medians and their ratio, and per numeric column of each product the
largest relative difference between the two commits' tables (0: the same numbers); ``--out``
writes the runs (commit, products, run, seconds, machine, blas_kernel). Run from the
repository root with the environment of scripts/setup-env.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import numpy as np
import pandas as pd

from model.core import blas
from model.core.command_line import Parser
from model.core.files import write_csv

ROOT = Path(__file__).resolve().parents[1]


def worktree(commit: str, where: Path) -> str:
    """A detached worktree of ``commit`` at ``where``; its full hash."""
    subprocess.run(["git", "worktree", "add", "--quiet", "--detach", str(where), commit],
                   cwd=ROOT, check=True)  # fmt: skip
    return subprocess.run(["git", "rev-parse", "HEAD"], cwd=where, check=True,
                          capture_output=True, text=True).stdout.strip()  # fmt: skip


def run(where: Path, products: list[str], cfg: Path, outs: list[Path]) -> float:
    """Wall seconds of one run of the job in ``where``."""
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "MODEL_WORKERS": "1",
           "PYTHONPATH": str(where)}  # fmt: skip
    command = [sys.executable, "-m", "model", "run", *products, "--config", str(cfg)]
    for out in outs:
        command += ["--out", str(out)]
    start = time.perf_counter()
    done = subprocess.run(command, cwd=where, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode:
        raise RuntimeError(f"{' '.join(command)} in {where} failed:\n{done.stderr[-2000:]}")
    return seconds


def differences(a: pd.DataFrame, b: pd.DataFrame) -> dict[str, float]:
    """Per numeric column, max |a − b| / max(|a|, tiny); NaN where the tables' shapes or
    non-numeric columns differ."""
    if list(a.columns) != list(b.columns) or len(a) != len(b):
        return {"shape": float("nan")}
    out = {}
    for column in a.columns:
        x, y = a[column], b[column]
        if x.dtype.kind in "fi" and y.dtype.kind in "fi":
            x, y = x.to_numpy(float), y.to_numpy(float)
            both = np.isnan(x) & np.isnan(y)
            scale = np.maximum(np.abs(x), np.finfo(float).tiny)
            out[column] = float(np.max(np.where(both, 0.0, np.abs(x - y) / scale), initial=0.0))
        elif not x.astype(str).equals(y.astype(str)):
            out[column] = float("nan")
    return out


def main(argv=None) -> int:
    parser = Parser(description=__doc__.split("\n\n")[0])
    parser.add_argument("products", nargs="+", help="the job's products (python -m model run)")
    parser.add_argument("--baseline", required=True, help="the commit measured against")
    parser.add_argument("--commit", default="HEAD")
    parser.add_argument("--config", type=Path, required=True, help="the job's configuration")
    parser.add_argument("--repeats", type=arguments.at_least(1), default=3)
    parser.add_argument("--out", type=Path, help="write the runs as a CSV")
    args = parser.parse_args(argv)
    arguments.out(parser, args.out)
    for flag, commit in (("--baseline", args.baseline), ("--commit", args.commit)):
        found = subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{commit}^{{commit}}"],
                               cwd=ROOT, capture_output=True)  # fmt: skip
        if not commit or found.returncode != 0:
            parser.error(f"{flag} = {commit!r}: not a commit of this repository")
    if not args.config.is_file():
        parser.error(f"--config = {str(args.config)!r}: no such file")
    cfg = args.config.resolve()
    parent = Path(tempfile.mkdtemp(prefix="job_commits_"))
    trees, shas, outs = {}, {}, {}
    try:
        for label, commit in (("baseline", args.baseline), ("measured", args.commit)):
            trees[label] = parent / label
            shas[label] = worktree(commit, trees[label])
            (trees[label] / "results").symlink_to(ROOT / "results")  # the inputs the job reads
            outs[label] = [parent / f"{label}_{p.replace('/', '_')}.csv" for p in args.products]
        rows = []
        for repeat in range(args.repeats):
            for label in ("baseline", "measured"):
                seconds = run(trees[label], args.products, cfg, outs[label])
                print(f"{label} {shas[label][:10]} run {repeat + 1}: {seconds:.1f} s", flush=True)
                rows.append({"commit": shas[label], "clone": label,
                             "products": " ".join(args.products), "run": repeat + 1,
                             "seconds": round(seconds, 2), "machine": blas.machine(),
                             "blas_kernel": blas.kernel()})  # fmt: skip
        table = pd.DataFrame(rows)
        medians = table.groupby("clone")["seconds"].median()
        print(f"medians of {args.repeats}: measured {medians['measured']:.1f} s, baseline "
              f"{medians['baseline']:.1f} s, ratio {medians['measured'] / medians['baseline']:.3f}")
        for product, a, b in zip(args.products, outs["baseline"], outs["measured"], strict=True):
            diff = differences(pd.read_csv(a), pd.read_csv(b))
            worst = {k: f"{v:.1e}" for k, v in diff.items() if not v == 0.0}
            print(f"{product}: largest relative difference per column {worst or 'none: equal'}")
        if args.out:
            write_csv(table, args.out)
    except RuntimeError as failure:
        print(f"error: {failure}", file=sys.stderr)
        return 1
    finally:
        for tree in trees.values():
            subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT,
                           capture_output=True)  # fmt: skip
        shutil.rmtree(parent, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
