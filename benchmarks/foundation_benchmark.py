"""Timings of the Section 3.3 solver (a plain script writing a table; medians of repeats):

- small grids: the monolithic sparse Newton solve of the 3-D system against the reduced
  solve on ω (same discrete solution, tests/test_contact.py);
- one scene on the figure grid (Figure 8's first), from cold caches;
- Figures 8, 9 and 10 in one process (as the regression test computes them; Figure 10
  reuses Figure 9's scenes), from cold caches;
- the regression test of figures 8-10 (one pytest process; pytest ``--durations`` per product);
- the workflow's Figures 8-10 data on 2 cores: one process per figure, two at a time (the rule
  layout before Figures 9 and 10 shared a rule), against ``snakemake --cores 2`` with the
  current rules (``foundation_data``: Figure 8; ``foundation_data_a0``: Figures 9 and 10 in one
  process).

    OPENBLAS_NUM_THREADS=1 python benchmarks/foundation_benchmark.py \
        --out results/foundation_benchmark.csv [--repeats 3] [--figure-repeats 1] \
        [--regression-repeats 3] [--separate-repeats 3] [--workflow-repeats 3] [--skip-solver]

(a count of 0 skips that part). The rules' ``python`` is the interpreter running this script.
"""

import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import pandas as pd

import model.foundation.contact as contact
import model.foundation.responses as responses
from model.core import blas
from model.core.command_line import Parser
from model.core.files import write_csv
from model.core.products import compute
from model.foundation.grid import numerics_shape
from model.foundation.mode_responses import TruncatedModeSolver
from model.foundation.products import numerics, scenes
from model.foundation.reference import monolithic_solve


def clear_caches():
    responses._unit_responses.cache_clear()
    TruncatedModeSolver.clear_orderings()
    contact.solve_scene.cache_clear()


def timed(fn, repeats):
    times = []
    for _ in range(repeats):
        clear_caches()
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times), max(times)


FIGURES = ("figure8", "figure9", "figure10")
PYTHON = sys.executable


def regression_durations() -> dict[str, float]:
    """pytest ``--durations`` of the regression test of figures 8-10, in one process."""
    out = subprocess.run(
        [PYTHON, "-m", "pytest", "tests/test_regression.py", "-k", " or ".join(FIGURES),
         "--durations=0", "-q", "-p", "no:cacheprovider"],
        capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    found = re.findall(r"([\d.]+)s call .*test_product_matches_reference\[(\w+)\]", out)
    durations = {name: float(t) for t, name in found}
    return {name: durations.get(name, 0.0) for name in FIGURES}  # < 5 ms is not listed


def separate_processes(cfg_json: str, out_dir: str) -> None:
    """Figures 8-10 as one process each, two at a time (2 cores)."""

    def run(name):
        subprocess.run(
            [PYTHON, "-m", "model", "run", name, "--config-json", cfg_json,
             "--out", f"{out_dir}/{name}.csv"],
            check=True, capture_output=True,
        )  # fmt: skip

    with ThreadPoolExecutor(2) as pool:
        list(pool.map(run, FIGURES))


def snakemake_figures() -> None:
    """The workflow's Figures 8-10 data, forced, on 2 cores (only the foundation data rules)."""
    rules = ["foundation_data", "foundation_data_a0"]
    subprocess.run(
        [PYTHON, "-m", "snakemake", "--cores", "2", *[f"results/{n}.csv" for n in FIGURES],
         "--allowed-rules", *rules, "--forcerun", *rules],
        check=True, capture_output=True,
        env={**os.environ, "PATH": f"{os.path.dirname(PYTHON)}{os.pathsep}{os.environ['PATH']}"},
    )  # fmt: skip


def main(argv=None) -> int:
    parser = Parser(description=__doc__)
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--out", required=True)
    parser.add_argument("--repeats", type=arguments.at_least(1), default=3)
    parser.add_argument("--figure-repeats", type=arguments.at_least(1), default=1)
    parser.add_argument("--regression-repeats", type=arguments.at_least(0), default=3)
    parser.add_argument("--separate-repeats", type=arguments.at_least(0), default=3)
    parser.add_argument("--workflow-repeats", type=arguments.at_least(0), default=3)
    parser.add_argument("--skip-solver", action="store_true", help="only the process timings")
    args = parser.parse_args(argv)
    cfg = arguments.config(parser, args.config, "foundation")
    arguments.out(parser, args.out)
    num = numerics(cfg)
    rows = []

    def row(case, shape, stats, repeats):
        median, lo, hi = stats
        rows.append(
            {
                "case": case,
                "shape": "x".join(map(str, shape)),
                "repeats": repeats,
                "median_s": median,
                "min_s": lo,
                "max_s": hi,
                "openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "default"),
                "machine": blas.machine(),
                "blas_kernel": blas.kernel(),
            }
        )
        print(f"{case:55s} {str(shape):16s} median {median:8.2f} s", file=sys.stderr)

    base = scenes(cfg, "figure8")[0][1]
    shape = numerics_shape(base, num)
    if not args.skip_solver:
        small = num.but(x_symmetric=False, band_fraction=0.25, n_r=None,
                        foundation_stretch=(4.0, 8.0))  # fmt: skip
        if num.theta_width is not None:  # a clustering these few nodes can resolve
            small = small.but(theta_width=0.01)
        for n_x, n_theta in ((4, 12), (8, 24)):
            grid = small.but(n_x_contact=n_x, n_theta_contact=n_theta)
            shape = numerics_shape(base, grid)
            if n_x == 4:  # the monolithic 3-D solve grows fast with the grid (13 s at 9x48x7)
                limiting = contact.ContactSolver(base, grid).solve().limiting
                row("monolithic sparse Newton (paper scene)", shape,
                    timed(lambda g=grid, m=limiting: monolithic_solve(base, g, m),
                          args.repeats), args.repeats)  # fmt: skip
            row("reduced solve, full (paper scene)", shape,
                timed(lambda g=grid: contact.ContactSolver(base, g).solve(), args.repeats),
                args.repeats)  # fmt: skip
            row("reduced solve, x-symmetric (paper scene)", shape,
                timed(lambda g=grid: contact.ContactSolver(base, g.but(x_symmetric=True))
                      .solve(), args.repeats), args.repeats)  # fmt: skip
        shape = numerics_shape(base, num)
        row(
            "one scene, figure grid (cold)",
            shape,
            timed(lambda: contact.ContactSolver(base, num).solve(), args.repeats),
            args.repeats,
        )

        def figures():
            for name in ("figure8", "figure9", "figure10"):
                compute(name, cfg)

        row(
            "Figures 8-10 (21 scenes) in one process (cold)",
            shape,
            timed(figures, args.figure_repeats),
            args.figure_repeats,
        )

    runs = [regression_durations() for _ in range(args.regression_repeats)]
    for name in FIGURES if runs else ():
        t = [r[name] for r in runs]
        row(f"regression test, {name} (pytest --durations)", shape,
            (statistics.median(t), min(t), max(t)), len(runs))  # fmt: skip
    if runs:
        t = [sum(r.values()) for r in runs]
        row("regression test, figures 8-10", shape, (statistics.median(t), min(t), max(t)),
            len(runs))  # fmt: skip
    if args.separate_repeats:
        cfg_json = json.dumps({"foundation": cfg["foundation"]})
        with tempfile.TemporaryDirectory() as tmp:
            row("workflow data, one process per figure, 2 at a time", shape,
                timed(lambda: separate_processes(cfg_json, tmp), args.separate_repeats),
                args.separate_repeats)  # fmt: skip
    if args.workflow_repeats:
        row("workflow data, snakemake --cores 2 (Figures 9+10 one rule)", shape,
            timed(snakemake_figures, args.workflow_repeats), args.workflow_repeats)  # fmt: skip
    write_csv(pd.DataFrame(rows), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
