"""Work against precision: the run time of a solve against its error, per method, for the
representative scenes of ``work_precision`` in the configuration (Sections 2.3 and 3.3).

    python benchmarks/work_precision.py membrane|foundation [--config FILE] --out CSV

Membrane (ν_F): per scene and method (finite differences of accuracy 2 or 4 on uniform or
graded nodes, or Chebyshev collocation, `model.core.fd`), every grid of the method's sequence
is solved from the default initial guess ``repeats`` times; the time is the median, the error
|ν_F − ν*|. The ``<method>+richardson`` rows (finite differences) combine three consecutive
grids: the Richardson value of `model.membrane.estimates.richardson` (observed order, clamped),
at the cost of the three solves; the ``<method>+sequence`` rows (collocation) are the finest
of three consecutive grids at the cost of the three, what the products pay for a value with
its estimate. ν* is the Richardson limit (finite differences) or the finest value
(collocation, or a sequence that is not monotone) of the ``reference`` sequence, with its own
error estimate, and the CSV says which (a scene may name its
own ``reference`` and its ``methods``; the rows whose error is below 3× the reference's are not
resolved by it: ``resolved`` false). A reference grid that a method has timed, with the same
numerics, takes that solve's value instead of being solved again; the reference's finest grid
is not timed as a method's (its error would be measured against itself: 0 where the reference
is that finest value), only solved once. The operating point is the
configured finest grid with the configured scheme: the value the products report (they pay
for the coarser grids too).

Foundation (‖u‖_L²(ω) and the shear resultant): per scene and θ-grid (the clustered spectral
grid of the figures, the uniform finite-difference grid), the solves of its sequence of
(n_x_contact, n_theta_contact) grids; the reference is the Richardson limit in θ of the
``reference`` sequence of the clustered grid.

Timings are of this machine (``platform``, ``machine``, CPU count, BLAS kernels and threads
in every row); they are
benchmarks, not regression data. Every row marks whether it is the configured operating point.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
import os
import platform
import statistics
import sys
import time

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import numpy as np
import pandas as pd

from model.core import blas
from model.core.command_line import Parser
from model.core.convergence import observed_order, richardson_error, richardson_limit
from model.core.fd import SPECTRAL
from model.core.files import write_csv
from model.membrane.estimates import error_order, richardson
from model.membrane.grid_sequence import scene_from
from model.membrane.scene import Numerics
from model.membrane.solver import solve

log = logging.getLogger("work_precision")
RESOLVED = 3.0  # an error below this many reference errors is not resolved by the reference


def machine() -> dict:
    """The machine, its BLAS kernels and threads, for every row (`model.core.blas`)."""
    return {"platform": platform.platform(), "cpus": os.cpu_count(),
            "blas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "default"),
            "machine": blas.machine(), "blas_kernel": blas.kernel()}  # fmt: skip


def timed(fn, repeats: int):
    """(median seconds, last result) of ``repeats`` calls."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def extrapolate(values, method: dict, grids=None):
    """(limit, error estimate, what the limit is) of the last three values of a sequence: the
    Richardson limit of a halving finite-difference sequence; the finest value of a
    collocation sequence or of one that is not monotone (with `richardson`'s estimate)."""
    accuracy = method["accuracy"]
    order = error_order(Numerics(accuracy=accuracy, grading=method.get("grading", (0.0, 0.0))))
    err, p = richardson(values, accuracy, grids, order)
    if accuracy == SPECTRAL or p == 0.0:  # collocation, or not monotone: no extrapolation
        return float(values[-1]), err, "finest value"
    return (richardson_limit((2.0, 1.0), values[-2:], p),
            richardson_error((2.0, 1.0), values[-2:], p), "Richardson limit")  # fmt: skip


def membrane_numerics(cfg: dict, scene_spec: dict, method: dict, grid) -> Numerics:
    """The configured numerics with the scene's friction and the method's scheme (accuracy,
    grading) on one grid."""
    base = {k: v for k, v in cfg["membrane"]["numerics"].items()
            if k in {f.name for f in dataclasses.fields(Numerics)}}  # fmt: skip
    base.update({k: v for k, v in scene_spec.items() if k in base})
    return Numerics(**{**base, "accuracy": method["accuracy"],
                       "grading": method.get("grading", (0.0, 0.0)),
                       "n1": grid[0], "n2": grid[1]}).check()  # fmt: skip


def grid_label(grids) -> str:
    return " -> ".join(f"{a}x{b}" for a, b in grids)


def membrane(cfg: dict) -> pd.DataFrame:
    """The membrane rows (module docstring): per scene, every method of its ``methods`` (default
    all), and the three-grid combinations: ``+richardson`` (finite differences, the Richardson
    value) or ``+sequence`` (collocation, the finest value with its estimate, what the products
    report)."""
    wp = cfg["work_precision"]
    repeats = int(wp["repeats"])
    numerics = cfg["membrane"]["numerics"]
    operating = (tuple(numerics["grids"][-1]), numerics["accuracy"],
                 tuple(numerics.get("grading", (0.0, 0.0))))
    rows = []
    for name, spec in wp["membrane"]["scenes"].items():
        ref_spec = spec.get("reference", wp["membrane"]["reference"])
        methods = spec.get("methods", list(wp["membrane"]["methods"]))
        spec = {k: v for k, v in spec.items() if k not in ("reference", "methods")}
        scene = scene_from(cfg, **{k: v for k, v in spec.items() if k != "friction"})
        label = f"{name} ({', '.join(f'{k} = {v:g}' for k, v in spec.items() if k != 'friction')})"
        ref_grids = [tuple(g) for g in ref_spec["grids"]]
        ref_nums = [membrane_numerics(cfg, spec, ref_spec, g) for g in ref_grids]
        solved = {}  # ν_F per Numerics: a reference grid that a method timed is not solved again
        for method in methods:
            m = wp["membrane"]["methods"][method]
            scheme = (m["accuracy"], tuple(m.get("grading", (0.0, 0.0))))
            grids = [tuple(g) for g in m["grids"]
                     if membrane_numerics(cfg, spec, m, g) != ref_nums[-1]]  # fmt: skip
            values, times = [], []
            for grid in grids:
                num = membrane_numerics(cfg, spec, m, grid)
                seconds, sol = timed(lambda num=num, sc=scene: solve(sc, num), repeats)
                values.append(sol.nu_F)
                times.append(seconds)
                solved[num] = sol.nu_F
                rows.append({"scene": label, "method": method, "grid": grid_label([grid]),
                             "seconds": seconds, "value": sol.nu_F,
                             "operating_point": (grid, *scheme) == operating})  # fmt: skip
                log.info("%s %s %s: %.3f s, nu_F = %.10f", name, method, rows[-1]["grid"],
                         seconds, sol.nu_F)  # fmt: skip
            combined = "sequence" if m["accuracy"] == SPECTRAL else "richardson"
            for k in range(2, len(values)):
                value, _, _ = extrapolate(values[k - 2 : k + 1], m, grids[k - 2 : k + 1])
                rows.append({"scene": label, "method": f"{method}+{combined}",
                             "grid": grid_label(grids[k - 2 : k + 1]),
                             "seconds": sum(times[k - 2 : k + 1]), "value": value,
                             "operating_point": False})  # fmt: skip
        ref_values = [solved[n] if n in solved else solve(scene, n).nu_F for n in ref_nums]
        reference, ref_error, kind = extrapolate(ref_values, ref_spec, ref_grids)
        log.info("%s: reference nu_F = %.10f ± %.1e", name, reference, ref_error)
        ref_text = f"{kind} of accuracy {ref_spec['accuracy']} on {grid_label(ref_grids)}"
        for row in rows:
            if row["scene"] == label:
                row.update(reference=reference, reference_error=ref_error,
                           reference_method=ref_text)
    table = pd.DataFrame(rows)
    table["error"] = (table["value"] - table["reference"]).abs()
    table["resolved"] = table["error"] > RESOLVED * table["reference_error"]
    return table.assign(**machine())


def cold_solve(scene, num):
    """One foundation solve from cold caches (the θ-mode responses and their orderings)."""
    from model.foundation.contact import ContactSolver
    from model.foundation.mode_responses import TruncatedModeSolver
    from model.foundation.responses import _unit_responses

    _unit_responses.cache_clear()
    TruncatedModeSolver.clear_orderings()
    return ContactSolver(scene, num).solve()


def foundation(cfg: dict) -> pd.DataFrame:
    from dataclasses import replace

    from model.foundation.contact import solve_scene
    from model.foundation.products import base_scene, measures, numerics

    wp = cfg["work_precision"]
    repeats = int(wp["repeats"])
    num0 = numerics(cfg)
    rows = []
    for figure, overrides in wp["foundation"]["scenes"].items():
        scene = replace(base_scene(cfg), **{k: float(v) for k, v in overrides.items()})
        (key, value), *_ = overrides.items()
        solved, timed_rows = {}, []  # measures per Numerics: reference grids reuse the timed
        for method, m in wp["foundation"]["methods"].items():
            for grid in m["grids"]:
                num = numerics(cfg, **{**m.get("numerics", {}), **grid})
                seconds, sol = timed(lambda num=num, sc=scene: cold_solve(sc, num), repeats)
                solved[num] = measures(sol)
                timed_rows.append((method, num, "x".join(map(str, sol.shape)), seconds))
                log.info("%s %s %s: %.2f s", figure, method, timed_rows[-1][2], seconds)
        ref_spec = wp["foundation"]["reference"]
        ref_nums = [numerics(cfg, **g) for g in ref_spec["grids"]]
        ref = [solved[n] if n in solved else measures(solve_scene(scene, n)) for n in ref_nums]
        h = [np.pi / 2 / g["n_theta_contact"] for g in ref_spec["grids"]]
        limits = {}
        for measure in ("displacement_l2", "shear_resultant"):
            v = [r[measure] for r in ref]
            p = observed_order(h, v)
            p = p if np.isfinite(p) and p > 0 else 1.0
            limits[measure] = (richardson_limit(h[-2:], v[-2:], p),
                               richardson_error(h[-2:], v[-2:], p))  # fmt: skip
        for method, num, grid, seconds in timed_rows:
            for measure, (limit, error) in limits.items():
                rows.append({
                    "scene": f"{figure} ({key} = {value:g})", "measure": measure, "method": method,
                    "grid": grid, "seconds": seconds, "value": solved[num][measure],
                    "reference": limit, "reference_error": error,
                    "reference_method": "Richardson limit in theta of the clustered grid "
                    + " -> ".join(str(g["n_theta_contact"]) for g in ref_spec["grids"]),
                    "operating_point": num == num0,
                })  # fmt: skip
    table = pd.DataFrame(rows)
    table["error"] = ((table["value"] - table["reference"]) / table["reference"]).abs()
    table["reference_error"] = table["reference_error"] / table["reference"].abs()
    table["resolved"] = table["error"] > RESOLVED * table["reference_error"]
    return table.assign(**machine())


def main(argv=None) -> int:
    parser = Parser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("section", choices=["membrane", "foundation"])
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    cfg = arguments.config(parser, args.config, "work_precision", args.section)
    arguments.out(parser, args.out)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(name)s: %(message)s", datefmt="%H:%M:%S")
    table = {"membrane": membrane, "foundation": foundation}[args.section](cfg)
    write_csv(table, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
