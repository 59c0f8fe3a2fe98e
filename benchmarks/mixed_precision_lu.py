"""The foundation's Newton systems by a float32 LU refined in float64 (`model.core.refined_lu`,
``foundation.numerics.mixed_precision_n``) against the float64 LU, on this machine in one run,
for Figure 9's scene (a₀ = 0.25, the grid study's) on the grid study's coarsest θ-grid, the
figure grid, the middle grid of the grid study's x sequence and the finest grid of its θ, x and
x_edge sequences (``foundation.grid_study.figure9``):

- ``mixed_precision_lu.csv``: the LU and solve of K δy = −R alone, at the bonded step (K_b)
  and at the converged limiting map (K of the solution), float64 against mixed, medians of
  ``--lu-repeats`` (the two alternating), with the componentwise backward error
  max |K δy + R|_i / (|K| |δy| + |R|)_i each leaves (in float64) and the corrections taken;
- ``mixed_precision_solves.csv``: the whole solve (`ContactSolver` from cold caches: mode
  responses, reduction, friction iteration; what a grid-study job pays per grid), medians of
  ``--repeats`` (alternating), the time in the linear solves, the Newton steps, the
  corrections and fallbacks, and whether the limiting sets are equal;
- ``mixed_precision_measures.csv``: every measure of `model.foundation.products.measures`
  both ways, its absolute and relative change, the regression tolerance of Figure 9's column
  (tests/reference/tolerances.yaml: rtol, atol) and the change as a share of it.

Every row names the ``machine`` and its ``blas_kernel``.

    OPENBLAS_NUM_THREADS=1 python benchmarks/mixed_precision_lu.py [--repeats 3]
        [--lu-repeats 5] [--out-dir benchmarks/results]
"""

from __future__ import annotations

import contextlib
import statistics
import sys
import time
from pathlib import Path

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import numpy as np
import pandas as pd
import yaml
from work_precision import machine

from model.core.command_line import Parser
from model.core.files import write_csv
from model.core.refined_lu import RefinedLU, componentwise_backward_error, double_solve
from model.foundation import reduction
from model.foundation.contact import ContactSolver
from model.foundation.mode_responses import TruncatedModeSolver
from model.foundation.products import measures, numerics, scenes, study_grid
from model.foundation.responses import _unit_responses

TOLERANCES = Path(__file__).parents[1] / "tests" / "reference" / "tolerances.yaml"
OUTPUTS = ("mixed_precision_lu.csv", "mixed_precision_solves.csv",
           "mixed_precision_measures.csv")  # fmt: skip


def grids(cfg: dict) -> list[tuple[str, dict]]:
    """(name, numerics overrides): the grid study's (Figure 9) coarsest θ-grid, the figure
    grid, the x sequence's middle grid and the θ, x and x_edge sequences' finest."""
    study = cfg["foundation"]["grid_study"]["figure9"]
    return [("theta coarsest", study_grid(study["theta"][0])), ("figure grid", {}),
            ("x 2/3", study_grid(study["x"][1])),
            ("theta finest", study_grid(study["theta"][-1])),
            ("x finest", study_grid(study["x"][-1])),
            ("x_edge finest", study_grid(study["x_edge"][-1]))]  # fmt: skip


@contextlib.contextmanager
def linear_solve_clock(spent: list):
    """Adds to ``spent[0]`` the time in the Newton steps' linear solves (both kinds)."""
    plain, refined = reduction.double_solve, RefinedLU.solve

    def timed(function):
        def run(*args):
            start = time.perf_counter()
            try:
                return function(*args)
            finally:
                spent[0] += time.perf_counter() - start

        return run

    reduction.double_solve, RefinedLU.solve = timed(plain), timed(refined)
    try:
        yield
    finally:
        reduction.double_solve, RefinedLU.solve = plain, refined


def cold_solve(scene, num):
    """(seconds, seconds in the linear solves, solver, solution) from cold caches."""
    _unit_responses.cache_clear()
    TruncatedModeSolver.clear_orderings()
    spent = [0.0]
    with linear_solve_clock(spent):
        start = time.perf_counter()
        solver = ContactSolver(scene, num)
        sol = solver.solve()
        seconds = time.perf_counter() - start
    return seconds, spent[0], solver, sol


def lu_rows(name, solver, sol, repeats) -> list[dict]:
    """The LU and solve alone on the bonded matrix and on the solution's (module
    docstring)."""
    R, K = solver.residual(sol.load, sol.limiting)
    systems = {"bonded K_b": (solver.K_b.copy(order="F"), -solver.R_b0),
               "converged map": (K.copy(order="F"), -R)}  # fmt: skip
    rows = []
    for matrix, (A, b) in systems.items():
        work, mixed = np.empty_like(A, order="F"), RefinedLU(A.shape[0])
        times, x = {"double": [], "mixed": []}, {}
        for i in range(repeats):
            for kind in ("double", "mixed")[:: 1 if i % 2 else -1]:
                np.copyto(work, A)
                start = time.perf_counter()
                x[kind] = (double_solve if kind == "double" else mixed.solve)(work, b)
                times[kind].append(time.perf_counter() - start)
        t64, t_mixed = (statistics.median(times[k]) for k in ("double", "mixed"))
        rows.append({"grid": name, "n": A.shape[0], "matrix": matrix, "repeats": repeats,
                     "double_s": t64, "mixed_s": t_mixed, "speedup": t64 / t_mixed,
                     "double_backward_error": componentwise_backward_error(A, x["double"], b),
                     "mixed_backward_error": componentwise_backward_error(A, x["mixed"], b),
                     "corrections": len(mixed.last_omega),
                     "fallbacks": mixed.counts["fallback"],
                     "solution_difference": float(np.linalg.norm(x["mixed"] - x["double"])
                                                  / np.linalg.norm(x["double"]))})  # fmt: skip
        print(f"{name} n = {A.shape[0]} {matrix}: LU + solve {t64:.3f} s -> {t_mixed:.3f} s "
              f"({t64 / t_mixed:.2f}x)", file=sys.stderr)  # fmt: skip
    return rows


def tolerance(column: str) -> dict:
    """Figure 9's regression tolerance of ``column`` (tests/reference/tolerances.yaml)."""
    figure9 = yaml.safe_load(TOLERANCES.read_text())["figure9"]
    tol = figure9.get("columns", {}).get(column, figure9["default"])
    return {"rtol": tol["rtol"], "atol": tol["atol"]}


def study(cfg: dict, repeats: int, lu_repeats: int):
    scene = scenes(cfg, "figure9")[0][1]
    lu, solves, changes = [], [], []
    for name, overrides in grids(cfg):
        kinds = {"double": numerics(cfg, "figure9", **overrides, mixed_precision_n=None),
                 "mixed": numerics(cfg, "figure9", **overrides, mixed_precision_n=1)}
        runs, solvers = {k: [] for k in kinds}, {}
        for i in range(repeats):
            for kind in tuple(kinds)[:: 1 if i % 2 else -1]:
                solvers.pop(kind, None)  # one solver of each kind in memory (1.5 GiB at n 3146)
                seconds, linear, solvers[kind], sol = cold_solve(scene, kinds[kind])
                runs[kind].append((seconds, linear, sol))
        sols = {k: v[-1][2] for k, v in runs.items()}
        counts = solvers["mixed"].mixed_lu.counts
        t64, t_mixed = (statistics.median(r[0] for r in runs[k]) for k in kinds)
        solves.append({"grid": name, "n": solvers["double"].K_b.shape[0],
                       "repeats": repeats, "double_s": t64, "mixed_s": t_mixed,
                       "speedup": t64 / t_mixed,
                       "double_linear_s": statistics.median(r[1] for r in runs["double"]),
                       "mixed_linear_s": statistics.median(r[1] for r in runs["mixed"]),
                       "newton_steps_double": sols["double"].newton_iterations,
                       "newton_steps_mixed": sols["mixed"].newton_iterations,
                       "corrections": counts["corrections"], "fallbacks": counts["fallback"],
                       "limiting_equal": bool(np.array_equal(sols["double"].limiting,
                                                             sols["mixed"].limiting))})  # fmt: skip
        print(f"{name}: whole solve {t64:.2f} s -> {t_mixed:.2f} s ({t64 / t_mixed:.2f}x)",
              file=sys.stderr)  # fmt: skip
        m64, m_mixed = measures(sols["double"]), measures(sols["mixed"])
        for col, value in m64.items():
            tol, diff = tolerance(col), abs(m_mixed[col] - value)
            changes.append({"grid": name, "measure": col, "double": value,
                            "mixed": m_mixed[col], "absolute_change": diff,
                            "relative_change": diff / abs(value) if value else np.nan, **tol,
                            "share_of_tolerance": diff / (tol["atol"] + tol["rtol"] * abs(value))
                            if diff else 0.0})  # fmt: skip
        del solvers["mixed"]
        lu += lu_rows(name, solvers.pop("double"), sols["double"], lu_repeats)
    return [pd.DataFrame(t).assign(**machine()) for t in (lu, solves, changes)]


def main(argv=None) -> int:
    parser = Parser(description=__doc__)
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--repeats", type=arguments.at_least(1), default=3)
    parser.add_argument("--lu-repeats", type=arguments.at_least(1), default=5)
    parser.add_argument("--out-dir", default="benchmarks/results")
    args = parser.parse_args(argv)
    cfg = arguments.config(parser, args.config, "foundation.grid_study.figure9")
    paths = [arguments.out(parser, str(Path(args.out_dir) / f), "--out-dir") for f in OUTPUTS]
    for table, path in zip(study(cfg, args.repeats, args.lu_repeats), paths, strict=True):
        write_csv(table, path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
