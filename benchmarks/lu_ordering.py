"""What sharing the sparse LU's column ordering along a scan would save (measured, not adopted).

Second-order differences (law (8)'s variant; the forensic study's scans before collocation,
`forensic_numerics.SECOND_ORDER`) factorise the bordered Jacobian with SciPy's SuperLU, which
orders the columns (COLAMD) at every factorisation. Scenes of a c-scan on one grid share the
sparsity pattern, so the ordering of the first could serve the rest:
``splu(A[:, inverse(perm_c)], permc_spec="NATURAL")``, the same fill (SciPy's ``perm_c`` is
the inverse of the column selection: ``A[:, perm_c]`` itself has about 20x the fill). This
times both on the barrel scene (tau_max = 2, c = 0.1) at the study's grids, back to back, then
a forensic scan with each (alternating, medians of ``--repeats``) and the share of its time in the
factorisation. Measured 2026-12-22 (three runs, 5 to 7 repeats): 1.07-1.59x per factorisation
(1.17-1.24x in two of them), 44 % of a scan in it, 1.03-1.06x per scan, the same ν_F to the
bit; not adopted (a store of sparsity patterns for a few per cent of the second-order scans,
within the run-to-run spread of this machine).

    OPENBLAS_NUM_THREADS=1 python benchmarks/lu_ordering.py [--repeats 5]
"""

from __future__ import annotations

import dataclasses
import json
import statistics
import sys
import time

import numpy as np
import scipy.sparse.linalg as spla
from forensic_numerics import second_order  # benchmarks/ (this directory is on sys.path)
from skips import config_and_repeats, median_time

from model.membrane import forensics, grid, solver
from model.membrane.grid_sequence import plan_from, scene_from
from model.membrane.solver import MembraneProblem


def ordering_rows(cfg: dict, grids, repeats: int) -> list[str]:
    plan = plan_from(cfg)
    rows = []
    for n1, n2 in grids:
        num = dataclasses.replace(plan.numerics, accuracy=2, n1=n1, n2=n2, grading=(0.0, 0.0))
        problem = MembraneProblem(scene_from(cfg, tau_max=2.0, c=0.1), num)
        A = problem.full_jacobian(problem.initial_guess(0.3)).tocsc()
        order = np.argsort(spla.splu(A).perm_c)
        fresh = median_time(lambda: spla.splu(A), repeats)  # noqa: B023
        stored = median_time(lambda: OrderedLU(A, order), repeats)  # noqa: B023
        fill = [lu.L.nnz + lu.U.nnz for lu in (spla.splu(A), OrderedLU(A, order).lu)]
        rows.append(f"{n1}x{n2}: COLAMD each time {fresh:.4f} s, stored order {stored:.4f} s "
                    f"({fresh / stored:.2f}x); fill {fill[0]} and {fill[1]}")  # fmt: skip
    return rows


class OrderedLU:
    """SuperLU of ``A[:, order]`` with the natural order; x[order] = y for the y it solves."""

    def __init__(self, A, order):
        self.lu, self.order = spla.splu(A[:, order], permc_spec="NATURAL"), order

    def solve(self, b):
        x = np.empty_like(b)
        x[self.order] = self.lu.solve(b)
        return x


def shared_order_factorise():
    """`model.membrane.grid.factorise` with the column order computed once per sparsity
    pattern."""
    orders = {}

    def factorise(A, dense):
        if dense:
            return grid.factorise(A, dense)
        A = A.tocsc()
        key = (A.shape, A.indptr.tobytes(), A.indices.tobytes())
        if key in orders:
            return OrderedLU(A, orders[key])
        lu = spla.splu(A)
        orders[key] = np.argsort(lu.perm_c)
        return lu

    return factorise


def scan_rows(cfg: dict, repeats: int) -> list[str]:
    """One forensic scan (derived reading and balance, τ_max = 2, Figure 7's c ≠ 0, on
    `forensic_numerics.SECOND_ORDER`) with each factorisation, alternating, and the time in
    ``splu`` of the present one."""
    cs = tuple(k / 40 for k in cfg["membrane"]["figure7"]["c_over_40"] if k != 0)
    cfg_json = json.dumps(second_order(cfg), sort_keys=True)
    spent = [0.0]

    def present(A, dense):
        start = time.perf_counter()
        try:
            return grid.factorise(A, dense)
        finally:
            spent[0] += time.perf_counter() - start

    times, values, shares = {"present": [], "shared order": []}, {}, []
    for i in range(repeats):
        sides = [("present", present), ("shared order", shared_order_factorise())]
        for name, factorise in sides[:: 1 if i % 2 else -1]:
            solver.factorise = factorise
            spent[0] = 0.0
            start = time.perf_counter()
            rows = forensics._scan_task(cfg_json, "derived", "derived_balance", 2.0, cs)
            times[name].append(time.perf_counter() - start)
            values[name] = np.array([r["nu_F"] for r in rows])
            if name == "present":
                shares.append(spent[0] / times[name][-1])
    solver.factorise = grid.factorise
    a, b = (statistics.median(times[k]) for k in ("present", "shared order"))
    lu_share = statistics.median(shares)
    diff = np.max(np.abs(values["present"] - values["shared order"]))
    return [f"forensic scan ({len(cs)} scenes): present {a:.2f} s ({100 * lu_share:.0f} % in "
            f"splu), shared order {b:.2f} s ({a / b:.2f}x); largest nu_F difference {diff:.1e}"]


def main(argv=None) -> int:
    cfg, repeats = config_and_repeats(__doc__, argv, 5, "membrane")
    for row in ordering_rows(cfg, [(129, 25), (257, 49)], repeats) + scan_rows(cfg, repeats):
        print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main())
