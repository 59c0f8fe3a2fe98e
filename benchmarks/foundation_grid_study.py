"""Grid-refinement study of Section 3.3 (one scene of each of Figures 8-10 on the grids of
``foundation.grid_study``): every measure of the figure tables, its relative change to the next
finer grid, the observed order of convergence from the three finest grids, and the Richardson
estimate of each grid's relative error (NaN where the three grids do not converge
monotonically).

    python benchmarks/foundation_grid_study.py [--config config/config.yaml | --config-json J]
        --out results/foundation_grid_study.csv
"""

import argparse
import json
import sys
import time

import numpy as np
import yaml

from model.foundation_results import grid_study, observed_order
from model.products import write_csv

ORDER_OF = ("displacement_l2", "shear_l2", "stress_l2", "displacement_l2_band", "shear_l2_band",
            "stress_l2_band", "shear_resultant")  # fmt: skip


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    source = parser.add_mutually_exclusive_group()
    source.add_argument("--config", default="config/config.yaml")
    source.add_argument("--config-json")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    if args.config_json is not None:
        cfg = json.loads(args.config_json)
    else:
        with open(args.config) as f:
            cfg = yaml.safe_load(f)
    start = time.perf_counter()
    table = grid_study(cfg)
    for col in ORDER_OF:
        table[f"{col}_order"] = np.nan
        table[f"{col}_error_estimate"] = np.nan
        for _, group in table.groupby("figure"):
            tail = group.tail(3)
            if len(tail) == 3:
                h, v = tail["h_x"].to_numpy(), tail[col].to_numpy()
                p = observed_order(h, v)
                table.loc[tail.index, f"{col}_order"] = p
                # Richardson: v(h) = v* + C h^p; the relative error of every grid against v*
                extrapolated = v[2] + (v[2] - v[1]) / ((h[1] / h[2]) ** p - 1)
                table.loc[tail.index, f"{col}_error_estimate"] = np.abs(
                    (v - extrapolated) / extrapolated
                )
    write_csv(table, args.out)
    print(f"grid study written to {args.out} in {time.perf_counter() - start:.1f} s",
          file=sys.stderr)  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
