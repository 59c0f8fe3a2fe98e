"""Timings of the Section 3.3 solver (a plain script writing a table; medians of repeats):

- small grids: the monolithic sparse Newton solve of the 3-D system against the reduced
  θ-DFT solve (same discrete solution, tests/test_contact.py);
- one scene on the figure grid (Figure 8's first), from cold caches;
- Figures 8, 9 and 10 in one process (as the regression test computes them; Figure 10
  reuses Figure 9's scenes), from cold caches.

    OPENBLAS_NUM_THREADS=1 python benchmarks/foundation_benchmark.py \
        --out results/foundation_benchmark.csv [--repeats 3] [--figure-repeats 1]
"""

import argparse
import os
import statistics
import sys
import time

import pandas as pd
import yaml

import model.contact as contact
from model.foundation import grid_shape
from model.foundation_results import numerics, scenes
from model.products import compute, write_csv


def clear_caches():
    contact.responses.cache_clear()
    contact._solve_cached.cache_clear()


def timed(fn, repeats):
    times = []
    for _ in range(repeats):
        clear_caches()
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times), max(times)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--out", required=True)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--figure-repeats", type=int, default=1)
    args = parser.parse_args(argv)
    with open(args.config) as f:
        cfg = yaml.safe_load(f)
    solver, grid = numerics(cfg)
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
            }
        )
        print(f"{case:55s} {str(shape):16s} median {median:8.2f} s", file=sys.stderr)

    base = scenes(cfg, "figure8")[0][1]
    small = {**solver, "x_symmetric": False, "band_fraction": 0.25}
    for n_x, n_theta in ((4, 12), (8, 24)):
        shape = grid_shape(base, n_x, n_theta)
        if n_x == 4:  # the monolithic 3-D solve grows fast with the grid (13 s at 9x48x7)
            limiting = contact.ContactSolver(base, shape, small).solve().limiting
            row("monolithic sparse Newton (paper scene)", shape,
                timed(lambda s=shape, m=limiting: contact.monolithic_solve(base, s, small, m),
                      args.repeats), args.repeats)  # fmt: skip
        row("reduced theta-DFT solve, full (paper scene)", shape,
            timed(lambda s=shape: contact.ContactSolver(base, s, small).solve(), args.repeats),
            args.repeats)  # fmt: skip
        row("reduced theta-DFT solve, x-symmetric (paper scene)", shape,
            timed(lambda s=shape: contact.ContactSolver(base, s, {**small, "x_symmetric": True})
                  .solve(), args.repeats), args.repeats)  # fmt: skip
    shape = grid_shape(base, *grid)
    row(
        "one scene, figure grid (cold)",
        shape,
        timed(lambda: contact.ContactSolver(base, shape, solver).solve(), args.repeats),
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
    write_csv(pd.DataFrame(rows), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
