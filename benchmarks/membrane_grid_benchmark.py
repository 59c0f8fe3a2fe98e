"""Run time against error for the membrane grid sequence (baseline scene, both friction
readings): median of REPEATS runs per grid, the ν_F there and its Richardson error from the
grid before. Writes a Markdown table to stdout.

    python benchmarks/membrane_grid_benchmark.py
"""

import statistics
import time
import warnings

from model.membrane import Numerics, Scene, solve
from model.membrane_products import richardson

warnings.filterwarnings("ignore", category=RuntimeWarning)
GRIDS = [(9, 13), (17, 25), (33, 49), (65, 97)]
REPEATS = 3


def main():
    print("| friction | grid | median time (s) | nu_F | error estimate | observed order |")
    print("|---|---|---|---|---|---|")
    for friction in ("law8", "kinetic"):
        values = []
        for n1, n2 in GRIDS:
            times = []
            for _ in range(REPEATS):
                start = time.perf_counter()
                sol = solve(Scene(), Numerics(n1=n1, n2=n2, friction=friction))
                times.append(time.perf_counter() - start)
            values.append(sol.nu_F)
            err, p = richardson(values) if len(values) > 1 else (float("nan"), float("nan"))
            print(f"| {friction} | {n1}x{n2} | {statistics.median(times):.3f} | "
                  f"{sol.nu_F:.6f} | {err:.1e} | {p:.2f} |")


if __name__ == "__main__":
    main()
