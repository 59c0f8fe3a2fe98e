"""Grid-refinement study of Section 3.3: one scene of each of Figures 8-10 on the grid
sequences of ``foundation.grid_study[figure]`` (each refining θ or x through the figure grid,
with that figure's numerics). Every measure of the figure tables, its relative change to the
next finer grid of its sequence, the observed order of every three consecutive grids (on the
row of the finest), the Richardson limit from the three finest grids and each grid's relative
error against it (NaN where the three grids do not converge monotonically), and the time per
solve, on the ``machine`` with the ``blas_kernel`` of every row.

    python benchmarks/foundation_grid_study.py [--config config/config.yaml]
        [--grids 10x60,10x120,...] [--figures figure8,figure9] --out STUDY.csv
    python benchmarks/foundation_grid_study.py --merge PART.csv... --out STUDY.csv

``--grids`` replaces every figure's ``foundation.grid_study`` by one sequence "custom"
(n_x_contact x n_theta_contact, comma-separated; its order is taken in h_θ). ``--figures``
studies those figures alone, in one process (comma-separated; the workflow's jobs,
`model.foundation.job_layout.grid_study_jobs`): every column is computed per figure and
sequence, so the tables of jobs made side by side, joined by ``--merge`` in the order given,
are the whole study's table.
"""

import logging
import sys
import time

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import numpy as np
import pandas as pd

from model.__main__ import guarded
from model.core import blas
from model.core import config as configuration
from model.core.command_line import Parser
from model.core.convergence import observed_order, richardson_limit
from model.core.errors import ParameterError
from model.core.files import write_csv
from model.core.inputs import read_table
from model.foundation.products import grid_study

ORDER_OF = ("displacement_l2", "shear_l2", "stress_l2", "displacement_l2_band", "shear_l2_band",
            "stress_l2_band", "shear_resultant", "normal_l2", "normal_l2_band",
            "normal_resultant")  # fmt: skip


def add_orders(table) -> None:
    """Observed order, Richardson limit and error estimate of every measure, per figure and
    grid sequence, in the refined spacing ``h``."""
    for col in ORDER_OF:
        for suffix in ("order", "extrapolated", "error_estimate"):
            table[f"{col}_{suffix}"] = np.nan
        for _, group in table.groupby(["figure", "sequence"]):
            h_all, v_all = group["h"].to_numpy(), group[col].to_numpy()
            for k in range(2, len(group)):  # the order of every three consecutive grids
                table.loc[group.index[k], f"{col}_order"] = observed_order(
                    h_all[k - 2 : k + 1], v_all[k - 2 : k + 1]
                )
            if len(group) >= 3:
                # Richardson from the three finest: v(h) = v* + C h^p; every grid against v*
                p = table.loc[group.index[-1], f"{col}_order"]
                extrapolated = richardson_limit(h_all[-2:], v_all[-2:], p)
                table.loc[group.index, f"{col}_extrapolated"] = extrapolated
                table.loc[group.index, f"{col}_error_estimate"] = np.abs(
                    (v_all - extrapolated) / extrapolated
                )


def main(argv=None) -> int:
    parser = Parser(description=__doc__)
    parser.add_argument("--config", default="config/config.yaml", help="YAML or JSON")
    parser.add_argument("--grids", help="grids replacing foundation.grid_study: 10x30,20x60,...")
    parser.add_argument("--figures", help="the study of these figures alone: figure8,figure9")
    parser.add_argument("--merge", nargs="+", metavar="PART.csv",
                        help="join the tables of --figures runs (no solve)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    arguments.out(parser, args.out)
    if args.merge:
        if args.figures or args.grids:
            parser.error("--merge: joins finished tables, without --figures or --grids")
        return parser.checked(merge, args.merge, args.out)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(name)s: %(message)s", datefmt="%H:%M:%S")
    return guarded(study, args)  # a model error: one line, the CLI's exit status


def study(args) -> int:
    cfg = configuration.load(args.config)
    configuration.entry(cfg, "foundation.grid_study")
    if args.grids is not None:
        try:
            grids = [[int(n) for n in g.split("x", 1)] for g in args.grids.split(",")]
            if any(len(g) != 2 for g in grids):
                raise ValueError
        except ValueError:
            raise ParameterError(f"--grids {args.grids!r}: expected n_x x n_theta pairs, "
                                 "comma-separated, e.g. 10x60,20x60") from None  # fmt: skip
        custom = {figure: {"custom": grids} for figure in cfg["foundation"]["grid_study"]}
        cfg = {**cfg, "foundation": {**cfg["foundation"], "grid_study": custom}}
    if args.figures is not None:
        studied = cfg["foundation"]["grid_study"]
        names = args.figures.split(",")
        unknown = [f for f in names if f not in studied]
        if unknown:
            raise ParameterError(f"--figures {args.figures!r}: foundation.grid_study has "
                                 f"{', '.join(studied)}")  # fmt: skip
        only = {f: studied[f] for f in studied if f in names}
        cfg = {**cfg, "foundation": {**cfg["foundation"], "grid_study": only}}
    start = time.perf_counter()
    table = grid_study(cfg)
    add_orders(table)
    write_csv(table.assign(machine=blas.machine(), blas_kernel=blas.kernel()), args.out)
    print(f"grid study written to {args.out} in {time.perf_counter() - start:.1f} s",
          file=sys.stderr)  # fmt: skip
    return 0


def merge(parts: list[str], out: str) -> int:
    """The tables of ``parts`` (one figure each) joined in that order into ``out``."""
    tables = [read_table(p, "--merge") for p in parts]
    if any(list(t.columns) != list(tables[0].columns) for t in tables):
        raise ParameterError("--merge: the tables' columns differ (not one study's parts)")
    write_csv(pd.concat(tables, ignore_index=True), out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
