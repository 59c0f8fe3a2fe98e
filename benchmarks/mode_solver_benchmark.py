"""Timings of the foundation's mode responses (`model.foundation.responses.mode_responses`):
unit loads on r = a at one θ, the response in every θ-mode on the rows the shell reads.

- plain: `model.foundation.reference.untruncated_mode_solve` (one sparse LU per mode on the
  whole (x, r) grid, complex data as two real solves);
- fast: `model.foundation.mode_responses.TruncatedModeSolver.solve` (real columns only, the
  x-fold, a fixed fill-reducing order per depth, r-truncated high modes).

Loads: the x-symmetric sources of `model.foundation.reduction.load_sources`; the paper's scene
with Ē = 1, the uniform foundation (no grading), the θ-grid of ``--theta-width`` (default:
uniform). Medians of ``--repeats`` runs in one process; the ratio plain/fast of the medians
and the largest |fast − plain| over the largest |plain|.

    OPENBLAS_NUM_THREADS=1 python benchmarks/mode_solver_benchmark.py \
        [--shapes 41x960x31,41x3840x31] [--theta-width W] [--repeats 3] [--out CSV]
"""

import math
import os
import statistics
import sys
import time
from dataclasses import replace

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import numpy as np
import pandas as pd

from model.core import blas
from model.core.command_line import Parser
from model.core.errors import ParameterError
from model.core.files import write_csv
from model.core.theta_grid import theta_grid
from model.foundation.contact_grid import SHELL_LAYERS, ContactGrid
from model.foundation.mode_responses import TruncatedModeSolver
from model.foundation.modes import ModeSolver
from model.foundation.reduction import load_sources
from model.foundation.reference import untruncated_mode_solve
from model.foundation.responses import contact_loads, layer_rows
from model.foundation.scene import Scene


def timed(fn, repeats):
    """(median, min, max) seconds over ``repeats`` calls, and the last call's result."""
    times, result = [], None
    for _ in range(repeats):
        result = None  # free the previous result first
        TruncatedModeSolver.clear_orderings()  # cold: the orderings chosen again
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return (statistics.median(times), min(times), max(times)), result


def grid_of(text: str, theta_width: float | None):
    """(shape, θ-grid) of ``--shapes`` entry ``text`` (n_x x n_θ x n_r); ParameterError."""
    try:
        shape = tuple(int(v) for v in text.split("x"))
    except ValueError:
        shape = ()
    if len(shape) != 3 or min(shape) < 2:
        raise ParameterError(f"--shapes entry {text!r}: expected n_x x n_theta x n_r, each "
                             "at least 2, e.g. 41x960x31")  # fmt: skip
    return shape, theta_grid(shape[1], theta_width)


def main(argv=None) -> int:
    parser = Parser(description=__doc__)
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--shapes", default="41x960x31,41x3840x31")
    parser.add_argument("--theta-width", type=float, default=None)
    parser.add_argument("--repeats", type=arguments.at_least(1), default=3)
    parser.add_argument("--out", help="CSV of the table (default: printed only)")
    args = parser.parse_args(argv)
    cfg = arguments.config(parser, args.config, "foundation.scene")
    arguments.out(parser, args.out)
    scene = replace(Scene.from_config(cfg["foundation"]["scene"]), E_bar=1.0)
    shapes = parser.checked(lambda: [(text, *grid_of(text, args.theta_width))
                                     for text in args.shapes.split(",")])  # fmt: skip
    table = []
    for text, shape, theta in shapes:
        grid = ContactGrid(scene, shape, (1.0, 1.0), theta)
        sources = load_sources(grid.ix.size, symmetric=True)
        c, s = theta.modes().stencil(2 * math.pi / shape[1])

        def plain(shape=shape, grid=grid, sources=sources, c=c, s=s):
            ms = ModeSolver(scene, shape)
            rhs = contact_loads(ms, grid, sources)
            rows = layer_rows(ms, grid.ix, range(shape[2] - SHELL_LAYERS, shape[2]))
            return untruncated_mode_solve(ms, c, s, rhs, rows), None

        def fast(shape=shape, grid=grid, sources=sources, c=c, s=s):
            ms = ModeSolver(scene, shape)
            rhs = contact_loads(ms, grid, sources)
            rows = layer_rows(ms, grid.ix, range(shape[2] - SHELL_LAYERS, shape[2]))
            solver = TruncatedModeSolver(ms)
            return solver.solve(c, s, rhs, rows), solver

        (t_plain, plain_lo, plain_hi), (U_plain, _) = timed(plain, args.repeats)
        (t_fast, fast_lo, fast_hi), (U_fast, solver) = timed(fast, args.repeats)
        rel = float(np.abs(U_fast - U_plain).max() / np.abs(U_plain).max())
        del U_plain, U_fast
        table.append({
            "shape": text, "theta_width": args.theta_width, "sources": len(sources),
            "modes": c.size, "repeats": args.repeats, "plain_median_s": t_plain,
            "plain_min_s": plain_lo, "plain_max_s": plain_hi, "fast_median_s": t_fast,
            "fast_min_s": fast_lo, "fast_max_s": fast_hi, "ratio": t_plain / t_fast,
            "max_rel_difference": rel, "median_layers": float(np.median(solver.depths)),
            "min_layers": int(solver.depths.min()), "r_layers": shape[2],
            "resolves": solver.resolves,
            "openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "default"),
            "machine": blas.machine(), "blas_kernel": blas.kernel(),
        })  # fmt: skip
        print(f"{text:12s} {len(sources)} sources: plain {t_plain:7.2f} s, fast {t_fast:6.2f} s"
              f" (medians of {args.repeats}), ratio {t_plain / t_fast:5.1f}, max relative "
              f"difference {rel:.2e}; layers solved per mode: median "
              f"{np.median(solver.depths):.0f}, min {solver.depths.min()} of {shape[2]}",
              file=sys.stderr)  # fmt: skip
    table = pd.DataFrame(table)
    print(table.to_string(index=False))
    if args.out:
        write_csv(table, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
