"""What each product skips or reuses, and what that saves: each shortcut timed against the
work it avoids, on the configured scenes (medians of ``--repeats`` single-threaded runs in one
process, the two sides of each row measured back to back).

    OPENBLAS_NUM_THREADS=1 python benchmarks/skips.py [--repeats 3] [--out CSV]

A Markdown table goes to stdout (the README's "What each scene skips").
"""

from __future__ import annotations

import dataclasses
import statistics
import sys
import time

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import pandas as pd

from model.core import blas
from model.core.command_line import Parser
from model.core.files import write_csv
from model.foundation.contact import ContactSolver
from model.foundation.forensics import surface_displacement
from model.foundation.mode_responses import TruncatedModeSolver
from model.foundation.products import measures, numerics, scenes
from model.foundation.responses import _unit_responses
from model.membrane.grid_sequence import nu_F_estimate, nu_F_on_grids, plan_from, scene_from


def config_and_repeats(description: str, argv, repeats: int, *sections: str,
                       out: bool = False):
    """(the configuration of ``--config`` holding ``sections``, ``--repeats``) of a benchmark's
    command line, and ``--out`` if ``out``; bad input exits 2 naming it (`arguments`)."""
    parser = Parser(description=description)
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--repeats", type=arguments.at_least(1), default=repeats)
    if out:
        parser.add_argument("--out")
    args = parser.parse_args(argv)
    cfg = arguments.config(parser, args.config, *sections)
    if out:
        return cfg, args.repeats, arguments.out(parser, args.out)
    return cfg, args.repeats


def median_time(fn, repeats: int, before=None) -> float:
    times = []
    for _ in range(repeats):
        if before:
            before()
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv=None) -> int:
    cfg, r, out = config_and_repeats(__doc__, argv, 3, "membrane", "foundation", "stress",
                                     out=True)  # fmt: skip
    rows = []

    def row(product, naive, shortcut, fast, slow):
        rows.append({"product": product, "done naively": naive, "skips or reuses": shortcut,
                     "naive_s": slow, "with_s": fast, "saving": slow / fast})  # fmt: skip
        print(f"{product}: {shortcut}: {slow:.3f} s -> {fast:.3f} s", file=sys.stderr)

    plan = plan_from(cfg)
    base = scene_from(cfg)
    two_d = dataclasses.replace(plan, belt_at_c0=False)
    row("Figures 4, 5, sensitivity (c = 0)", "the 2-D solve on the grid sequence",
        "the belt equation (exact at c = 0)",
        median_time(lambda: nu_F_estimate(base, plan), r),
        median_time(lambda: nu_F_estimate(base, two_d), r))
    barrel = scene_from(cfg, tau_max=2.0, c=0.1)
    full = dataclasses.replace(plan, numerics=dataclasses.replace(plan.numerics, symmetric=False))
    row("Figures 6, 7", "the full width", "half the width by the symmetry x1 -> l - x1",
        median_time(lambda: nu_F_on_grids(barrel, plan), r),
        median_time(lambda: nu_F_on_grids(barrel, full), r))
    no_chord = dataclasses.replace(
        plan, numerics=dataclasses.replace(plan.numerics, reuse_factorisation=False))
    row("Figures 4-7", "a new LU at every Newton step", "chord steps with the stored LU",
        median_time(lambda: nu_F_on_grids(barrel, plan), r),
        median_time(lambda: nu_F_on_grids(barrel, no_chord), r))
    scan = [scene_from(cfg, tau_max=2.0, c=k / 40) for k in (1, 2, 3, 4)]

    def warm():
        seeds = ()
        for sc in scan:
            seeds = nu_F_on_grids(sc, plan, seeds).solutions

    row("Figures 6, 7 (a c-scan)", "every scene from the default guess",
        "the previous scene's solution as the first guess",
        median_time(warm, r), median_time(lambda: [nu_F_on_grids(sc, plan) for sc in scan], r))

    num = numerics(cfg)
    fig8 = [sc for _, sc in scenes(cfg, "figure8")[:3]]

    def clear():  # cold: the θ-mode responses and their orderings
        _unit_responses.cache_clear()
        TruncatedModeSolver.clear_orderings()

    def scan8():
        for sc in fig8:
            ContactSolver(sc, num).solve()

    def scan8_cold():
        for sc in fig8:
            clear()
            ContactSolver(sc, num).solve()

    row("Figure 8 (3 values of E_bar)", "the foundation's mode responses per scene",
        "one response for E_bar = 1, scaled by 1/E_bar", median_time(scan8, r, clear),
        median_time(scan8_cold, r))
    fig8_scan = [sc for _, sc in scenes(cfg, "figure8")[:4]]  # the multiplicity shows at Ē = 30

    def scan8_warm():
        start = None
        for sc in fig8_scan:
            start = ContactSolver(sc, num).solve(start=start)

    cold = [measures(ContactSolver(sc, num).solve()) for sc in fig8_scan]
    start, moved = None, 0.0
    for sc, c in zip(fig8_scan, cold, strict=True):
        start = ContactSolver(sc, num).solve(start=start)
        moved = max(moved, abs(measures(start)["displacement_l2"] / c["displacement_l2"] - 1))
    row(f"Figure 8 ({len(fig8_scan)} values of E_bar), not adopted",
        "every scene from the bonded solve",
        f"the previous scene's load and limiting map: another discrete KKT point, ‖u‖ moved by "
        f"up to {moved:.1e} (paper/errata.md)", median_time(scan8_warm, r),
        median_time(lambda: [ContactSolver(sc, num).solve() for sc in fig8_scan], r))
    sc9 = scenes(cfg, "figure9")[0][1]
    row("Figures 8-10 (one scene)", "both x-halves of the loads",
        "the x -> -x symmetric loads only (x_symmetric)",
        median_time(lambda: ContactSolver(sc9, num).solve(), r, clear),
        median_time(lambda: ContactSolver(sc9, num.but(x_symmetric=False)).solve(), r, clear))
    swept = cfg["stress"]["foundation"]["sweeps"]["nu_F"][2:5]
    nu_F = [dataclasses.replace(sc9, nu_F=v) for v in swept]

    def sweep(shared):
        def run():
            for sc in nu_F:
                if not shared:
                    clear()
                ContactSolver(sc, num).solve()

        return run

    row(f"foundation stress suite ({len(nu_F)} values of nu_F)", "the mode responses per scene",
        "one response per foundation (nu_bar, a0, a, L, ell), whatever the shell's parameters",
        median_time(sweep(True), r, clear), median_time(sweep(False), r, clear))
    fig9 = [sc for _, sc in scenes(cfg, "figure9")[:3]]

    def scan9(keep):
        def run():
            for sc in fig9:
                if not keep:
                    TruncatedModeSolver.clear_orderings()
                ContactSolver(sc, num).solve()

        return run

    row(f"Figures 9, 10 ({len(fig9)} values of a0)", "the fill-reducing order of each "
        "truncation depth chosen per scene (three trial factorizations)",
        "chosen once per sparsity pattern, kept for the scan", median_time(scan9(True), r, clear),
        median_time(scan9(False), r, clear))  # fmt: skip

    def forensic(shared):
        def run():
            for sc in fig9:
                sol = ContactSolver(sc, num).solve()
                if not shared:
                    _unit_responses.cache_clear()
                surface_displacement(sol, num)

        return run

    row(f"forensic whole-surface reading ({len(fig9)} values of a0)",
        "the mode responses solved again for the rows of all of r = a",
        "the solve's own mode solve, which keeps those rows too",
        median_time(forensic(True), r, clear), median_time(forensic(False), r, clear))
    bonded = dataclasses.replace(sc9, nu_F=1e4, tau_max=sc9.tau0)
    solver = ContactSolver(bonded, num)
    sol = solver.solve()
    row("nu_F = 1e4, tau_max = tau0 (bonded scene)", "the iteration of a limiting scene",
        f"the active set: {sol.newton_iterations} linear solves, "
        f"{100 * sol.limiting_fraction:.1f} % of omega limiting",
        median_time(lambda: ContactSolver(bonded, num).solve(), r),
        median_time(lambda: ContactSolver(sc9, num).solve(), r))
    f6, f7 = cfg["membrane"]["figure6"], cfg["membrane"]["figure7"]
    shared = [(t, k) for t in f6["tau_max"] for k in f6["c_over_40"] if k != 0
              and t in f7["tau_max"] and k in f7["c_over_40"]]  # fmt: skip
    n7 = sum(k != 0 for k in f7["c_over_40"]) * len(f7["tau_max"])
    rows.append({"product": "Figures 6 and 7", "done naively": "Figure 6's c-scan solved again",
                 "skips or reuses": f"one job: Figure 6's {len(shared)} 2-D scenes are Figure "
                 f"7's {n7}, each solved once", "naive_s": float("nan"),
                 "with_s": float("nan"), "saving": (n7 + len(shared)) / n7})  # fmt: skip
    n9 = len(cfg["foundation"]["figure9"]["a0"])  # counted, not timed: the same solves twice
    rows.append({"product": "Figures 9 and 10", "done naively": "the a0 scan solved twice",
                 "skips or reuses": f"one job: {n9} scenes solved once for both figures",
                 "naive_s": float("nan"), "with_s": float("nan"), "saving": 2.0})  # fmt: skip
    table = pd.DataFrame(rows).assign(machine=blas.machine(), blas_kernel=blas.kernel())
    if out:
        write_csv(table, out)
    print("| product | done naively | skips or reuses | naive (s) | with it (s) | saving |")
    print("|---|---|---|---|---|---|")
    for t in rows:
        times = ("—", "—") if t["naive_s"] != t["naive_s"] else (f"{t['naive_s']:.3g}",
                                                                   f"{t['with_s']:.3g}")
        print(f"| {t['product']} | {t['done naively']} | {t['skips or reuses']} | "
              f"{times[0]} | {times[1]} | {t['saving']:.3g}× |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
