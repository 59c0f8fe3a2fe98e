"""The foundation's per-mode sparse solves (`model.foundation.mode_responses`) by three direct
solvers, in one run: SuperLU (SciPy, as the solver calls it: its fill-reducing order, diagonal
pivots), PARDISO (MKL, through pypardiso; its own METIS order, analysed per matrix, or once per
sparsity pattern) and MUMPS (pymumps, on Debian's sequential
libmumps), where installed.

    OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 python benchmarks/mode_solvers.py \
        [--config config/config.yaml] [--grids figure,theta,x,r] \
        [--solvers superlu,pardiso_pattern,mumps] [--repeats 3] [--out CSV]

The matrices and right-hand sides are the ones a response computation of the foundation
factors and solves (`TruncatedModeSolver.solve` recorded: per θ-mode its r-truncated system, in
the solver's order, and the real columns of the loads): Ē = 1, the paper's scene, on the
figure grid and on the finest grid of the grid study's θ, x and r sequences (Figure 8's).
Each solver factors every matrix and solves for all columns; its time is the sum over the
modes, the median of ``--repeats`` runs taken in turn (SuperLU, PARDISO, ..., SuperLU, ...),
against SuperLU's median (the ratio), with the largest difference of its solutions from
SuperLU's relative to their size. On the machine and BLAS kernels of every row.
"""

from __future__ import annotations

import math
import os
import statistics
import sys
import time

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import numpy as np
import pandas as pd

from model.core import blas
from model.core.command_line import Parser
from model.core.theta_grid import theta_grid
from model.foundation import mode_responses
from model.foundation.contact_grid import SHELL_LAYERS, ContactGrid
from model.foundation.grid import numerics_shape
from model.foundation.modes import ModeSolver
from model.foundation.products import base_scene, numerics, study_grid
from model.foundation.reduction import load_sources
from model.foundation.responses import contact_loads, layer_rows


def recorded_systems(scene, num) -> tuple[tuple, list]:
    """(shape, [(A, B), ...]): the systems one response computation solves (module
    docstring), from cold orderings."""
    shape = numerics_shape(scene, num)
    theta = theta_grid(shape[1], num.theta_width)
    grid = ContactGrid(scene, shape, num.foundation_stretch, theta)
    ms = ModeSolver(scene, shape, num.foundation_stretch)
    rhs = contact_loads(ms, grid, load_sources(grid.ix.size, num.x_symmetric))
    rows = layer_rows(ms, grid.ix, np.arange(shape[2] - SHELL_LAYERS, shape[2]))
    c, s = theta.modes().stencil(2 * math.pi / shape[1])
    systems, factor = [], mode_responses._Truncated.factor

    def recording(T, c_k, s_k, pivot):
        lu, A = factor(T, c_k, s_k, pivot), T.matrix(c_k, s_k)

        class Recorded:  # the factorization, recording what it solves
            L, U = lu.L, lu.U

            def solve(self, B):
                systems.append((A, np.array(B)))
                return lu.solve(B)

        return Recorded()

    mode_responses.TruncatedModeSolver.clear_orderings()
    mode_responses._Truncated.factor = recording
    try:
        mode_responses.TruncatedModeSolver(ms).solve(c, s, rhs, rows)
    finally:
        mode_responses._Truncated.factor = factor
    return shape, systems


def superlu(systems):
    return [mode_responses._splu(A, "NATURAL", mode_responses.TruncatedModeSolver.PIVOT)
            .solve(B) for A, B in systems]  # fmt: skip


def pardiso_each(systems):
    """PARDISO, analysis and factorization of every matrix (pypardiso's factorize, solve)."""
    import pypardiso

    out = []
    for A, B in systems:
        solver = pypardiso.PyPardisoSolver(mtype=11)
        A = A.tocsr()
        solver.factorize(A)
        out.append(solver.solve(A, B))
        solver.free_memory(everything=True)
    return out


def pardiso_pattern(systems):
    """PARDISO, its analysis (phase 11) once per sparsity pattern, then per mode the numeric
    factorization and the solve (phases 22, 33)."""
    import pypardiso

    out, solver, pattern = [], None, None
    for A, B in systems:
        A = A.tocsr()
        key = (A.shape, A.indptr.tobytes(), A.indices.tobytes())
        if key != pattern:
            if solver is not None:
                solver.free_memory(everything=True)
            solver = pypardiso.PyPardisoSolver(mtype=11)
            solver._check_A(A)
            solver.set_phase(11)
            solver._call_pardiso(A, np.zeros((A.shape[0], 1)))
            pattern = key
        solver.set_phase(22)
        solver._call_pardiso(A, np.zeros((A.shape[0], 1)))
        solver.set_phase(33)
        out.append(solver._call_pardiso(A, solver._check_b(A, B)))
    if solver is not None:
        solver.free_memory(everything=True)
    return out


def mumps_each(systems):
    """MUMPS (sequential), analysis and factorization of every matrix, one solve for all
    columns."""
    import mumps

    out = []
    for A, B in systems:
        with mumps.DMumpsContext(par=1, sym=0) as ctx:
            ctx.set_silent()
            ctx.set_centralized_sparse(A.tocoo())
            ctx.run(job=4)  # analysis and factorization
            x = np.array(B, dtype=float, order="F")
            ctx._refs.update(rhs=x)  # every column at once (set_rhs takes one)
            ctx.id.rhs = ctx.cast_array(x.reshape(-1, order="F"))
            ctx.id.nrhs, ctx.id.lrhs = B.shape[1], B.shape[0]
            ctx.run(job=3)
            out.append(x)
    return out


SOLVERS = {"superlu": ("SuperLU", superlu, None), "pardiso": ("PARDISO", pardiso_each, "pypardiso"),
           "pardiso_pattern": ("PARDISO, one analysis per pattern", pardiso_pattern, "pypardiso"),
           "mumps": ("MUMPS", mumps_each, "mumps")}  # fmt: skip


def available(keys: list[str]) -> dict:
    """{name: function} of the solvers ``keys`` whose package is installed (SuperLU first)."""
    import importlib.util

    solvers = {}
    for key in ["superlu", *(k for k in keys if k != "superlu")]:
        name, function, package = SOLVERS[key]
        if package is None or importlib.util.find_spec(package) is not None:
            solvers[name] = function
        else:
            print(f"{package} not installed: {name} not measured", file=sys.stderr)
    return solvers


GRIDS = {"figure": None, "theta": "theta", "x": "x", "r": "r"}  # Figure 8's sequences


def main(argv=None) -> int:
    parser = Parser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--grids", default="figure,theta,x,r",
                        help="the figure grid and the finest of grid-study sequences")
    parser.add_argument("--solvers", default="superlu,pardiso_pattern,mumps",
                        help=f"of {', '.join(SOLVERS)} (pardiso: minutes a grid)")
    parser.add_argument("--repeats", type=arguments.at_least(1), default=3)
    parser.add_argument("--out", help="CSV of the table (default: printed only)")
    args = parser.parse_args(argv)
    cfg = arguments.config(parser, args.config, "foundation")
    arguments.out(parser, args.out)
    names = args.grids.split(",")
    if not set(names) <= set(GRIDS):
        parser.error(f"--grids = {args.grids!r}: each of {', '.join(GRIDS)}")
    keys = args.solvers.split(",")
    if not set(keys) <= set(SOLVERS):
        parser.error(f"--solvers = {args.solvers!r}: each of {', '.join(SOLVERS)}")
    from dataclasses import replace

    scene = replace(base_scene(cfg), E_bar=1.0)
    solvers, rows = available(keys), []
    for name in names:
        sequence = GRIDS[name]
        overrides = ({} if sequence is None else
                     study_grid(cfg["foundation"]["grid_study"]["figure8"][sequence][-1]))
        shape, systems = recorded_systems(scene, numerics(cfg, "figure8", **overrides))
        times = {s: [] for s in solvers}
        results = {}
        for _ in range(args.repeats):
            for solver, function in solvers.items():
                start = time.perf_counter()
                results[solver] = function(systems)
                times[solver].append(time.perf_counter() - start)
        reference = results["SuperLU"]
        base = statistics.median(times["SuperLU"])
        for solver, seconds in times.items():
            diff = max(float(np.abs(x - r).max() / np.abs(r).max())
                       for x, r in zip(results[solver], reference, strict=True))  # fmt: skip
            rows.append({"grid": name, "shape": "x".join(map(str, shape)),
                         "systems": len(systems),
                         "largest_n": max(A.shape[0] for A, _ in systems),
                         "columns": max(B.shape[1] for _, B in systems), "solver": solver,
                         "repeats": args.repeats, "median_s": statistics.median(seconds),
                         "min_s": min(seconds), "max_s": max(seconds),
                         "ratio_to_superlu": statistics.median(seconds) / base,
                         "max_rel_difference": diff,
                         "threads": os.environ.get("OPENBLAS_NUM_THREADS", "default"),
                         "machine": blas.machine(), "blas_kernel": blas.kernel()})  # fmt: skip
            print(f"{name:7s} {solver:34s} {statistics.median(seconds):7.2f} s "
                  f"({rows[-1]['ratio_to_superlu']:.2f} of SuperLU), max rel. difference "
                  f"{diff:.1e}", file=sys.stderr, flush=True)  # fmt: skip
    table = pd.DataFrame(rows)
    print(table.to_string(index=False))
    if args.out:
        table.to_csv(args.out, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
