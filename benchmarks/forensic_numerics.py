"""The membrane forensic study (Section 2.3, `model.membrane.forensics`) with its configured
numerics against the second-order differences it was first made with (`SECOND_ORDER`):
the study's time (single-threaded, medians of ``--repeats``, the two sides alternating in one
process), its largest error estimate, and how far the second-order ν_F lie from the configured
ones against their own estimates, and whether any criterion of the summary differs.

    OPENBLAS_NUM_THREADS=1 python benchmarks/forensic_numerics.py [--repeats 3]

Measured 2026-12-22 (paper/errata.md, "Figures 6–7: which reading"): see the README's
"What each scene skips".
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np
from skips import config_and_repeats  # benchmarks/skips.py (this directory is on sys.path)

from model.membrane import forensics

# forensics.membrane.numerics before collocation: second-order differences one halving
# coarser than the figures' grids then, refined once where the Richardson error exceeded 1e-4
SECOND_ORDER = {"accuracy": 2, "grids": [[33, 7], [65, 13], [129, 25]], "target_error": 1e-4,
                "max_refinements": 1}  # fmt: skip
SECOND_ORDER_GAUGE_GRID = [65, 13]


def second_order(cfg: dict) -> dict:
    """``cfg`` with the forensic study on `SECOND_ORDER` (and its gauge grid)."""
    f = cfg["forensics"]["membrane"]
    f = {**f, "numerics": SECOND_ORDER, "gauge": {**f["gauge"], "grid": SECOND_ORDER_GAUGE_GRID}}
    return {**cfg, "forensics": {**cfg["forensics"], "membrane": f}}


def study(cfg: dict):
    """(table, summary) of the membrane study, computed afresh (not from the process cache)."""
    forensics._study.cache_clear()
    return forensics.membrane_table(cfg), forensics.membrane_summary(cfg)


def main(argv=None) -> int:
    cfg, repeats = config_and_repeats(__doc__, argv, 3, "membrane", "forensics")
    sides = {"configured": cfg, "second order": second_order(cfg)}
    times, out = {k: [] for k in sides}, {}
    for i in range(repeats):
        for name in list(sides)[:: 1 if i % 2 else -1]:
            start = time.perf_counter()
            out[name] = study(sides[name])
            times[name].append(time.perf_counter() - start)
            print(f"{name}: {times[name][-1]:.1f} s", file=sys.stderr)
    (new, new_summary), (old, old_summary) = out["configured"], out["second order"]
    a, b = (statistics.median(times[k]) for k in ("configured", "second order"))
    num = cfg["forensics"]["membrane"]["numerics"]
    print(f"configured ({num['accuracy']}, {num['grids']}): {a:.1f} s, largest error "
          f"{new['nu_F_error'].max():.1e}")
    print(f"second order ({SECOND_ORDER['grids']}): {b:.1f} s, largest error "
          f"{old['nu_F_error'].max():.1e}; {b / a:.2f}x the configured time")
    diff = np.abs(new["nu_F"].to_numpy() - old["nu_F"].to_numpy())
    beyond = diff > old["nu_F_error"].to_numpy()
    print(f"{len(new)} rows: largest |nu_F difference| {diff.max():.1e}; {beyond.sum()} beyond "
          f"the second-order estimate (at most {np.max(diff / old['nu_F_error']):.0f}x it), "
          f"{int(old['asymptotic'][beyond].sum())} of them in rows called asymptotic")
    verdicts = [c for c in new_summary.columns if new_summary[c].dtype == bool or
                c.startswith("c_at_min_tau_")]  # fmt: skip
    changed = [c for c in verdicts if (new_summary[c] != old_summary[c]).any()]
    print(f"summary: {'no criterion or minimum differs' if not changed else changed}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
