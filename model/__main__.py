"""Command line: compute products of model.core.products and write them as CSV.

    python -m model run NAME [NAME ...] --out results/NAME.csv [--out ...]
        [--config FILE | --config-json JSON]

    python -m model chart-chunk ARC_DEG INDEX --config FILE --out CHUNK.csv
    python -m model chart-merge ARC_DEG CHUNK.csv [CHUNK.csv ...] --config FILE --out ARC.csv
    python -m model chart-error ARC.csv [ARC.csv ...] --config FILE --out ERROR.csv

Several products in one process (one ``--out`` per NAME, in order) share what they compute
in common (e.g. Figures 9 and 10 solve the same scenes;
`model.foundation.contact.solve_scene` memoises them). Every product is computed before any
file is written. ``python -m model list`` names every product and the config entries it reads;
``python -m model json IN.csv OUT.json`` rewrites a product's CSV as one JSON object keyed by
its first column (results/values.json). The ``chart-*`` commands make the correction chart
(`model.membrane.chart`) in chunks, one workflow job each: the product ``chart/nodes`` is
their merged tables in one piece, ``chart/interpolation_error`` the error table on them.

The configuration is checked against config/schema.yaml before any work (`model.core.config`).
Exit status, with one line on standard error and nothing written: 2 for bad input (a
parameter outside its range, a missing or misspelt key, an unreadable data file), 3 for a
scene the model does not admit (e.g. negative friction), 4 for a solve that did not converge.
Progress: one timestamped line per scene or grid solved (logging, to standard error).
"""

import argparse
import logging
import sys
import time

import pandas as pd

from model.core import config as configuration
from model.core.errors import ConvergenceError, InadmissibleScene, ParameterError
from model.core.products import PRODUCTS, compute, write_csv, write_json

EXIT = {ParameterError: 2, InadmissibleScene: 3, ConvergenceError: 4}
log = logging.getLogger("model")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m model", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="name every product")
    to_json = sub.add_parser("json", help="rewrite a product CSV as JSON keyed by its first column")
    to_json.add_argument("source")
    to_json.add_argument("target")
    run = sub.add_parser("run", help="compute products and write them as CSV")
    run.add_argument("name", nargs="+", choices=sorted(PRODUCTS))
    run.add_argument(
        "--out", required=True, action="append", help="CSV file to write (one per NAME)"
    )
    source = run.add_mutually_exclusive_group()
    source.add_argument("--config", default="config/config.yaml",
                        help="YAML or JSON configuration (default %(default)s)")
    source.add_argument("--config-json", help="configuration sections as JSON text")
    chart_parsers = {
        "chart-chunk": sub.add_parser("chart-chunk", help="compute one chunk of an arc's chart"),
        "chart-merge": sub.add_parser("chart-merge", help="merge an arc's chunks"),
        "chart-error": sub.add_parser("chart-error", help="the charts' interpolation error"),
    }
    chart_parsers["chart-chunk"].add_argument("arc_deg", type=float)
    chart_parsers["chart-chunk"].add_argument("index", type=int)
    chart_parsers["chart-merge"].add_argument("arc_deg", type=float)
    chart_parsers["chart-merge"].add_argument("tables", nargs="+", help="its chunks")
    chart_parsers["chart-error"].add_argument("tables", nargs="+", help="one chart per arc")
    for p in chart_parsers.values():
        p.add_argument("--config", required=True, help="YAML or JSON configuration")
        p.add_argument("--out", required=True, help="CSV file to write")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(name)s: %(message)s", datefmt="%H:%M:%S")

    if args.command == "list":
        for name, product in sorted(PRODUCTS.items()):
            print(f"{name}\t{product.compute}\treads: {', '.join(product.reads)}")
        return 0
    if args.command == "json":
        write_json(pd.read_csv(args.source), args.target)
        return 0

    if args.command in chart_parsers:
        return _guarded(lambda: write_csv(chart_table(args, configuration.load(args.config)),
                                          args.out))
    if len(args.out) != len(args.name):
        parser.error(f"{len(args.name)} products but {len(args.out)} --out files")
    tables = []

    def compute_all():
        if args.config_json is not None:
            config = configuration.load(text=args.config_json)
        else:
            config = configuration.load(args.config)
        for name in args.name:
            start = time.perf_counter()
            log.info("computing %s", name)
            tables.append(compute(name, config))
            log.info("computed %s in %.2f s", name, time.perf_counter() - start)

    status = _guarded(compute_all)
    if status:
        return status
    for out, table in zip(args.out, tables, strict=True):
        write_csv(table, out)
        log.info("wrote %s (%d rows)", out, len(table))
    return 0


def _guarded(work) -> int:
    """Run ``work``; 0, or the exit status of the model error it raised (one line on standard
    error)."""
    try:
        work()
    except (ParameterError, InadmissibleScene, ConvergenceError) as err:
        print(f"[model] error: {err}", file=sys.stderr)
        return next(code for cls, code in EXIT.items() if isinstance(err, cls))
    return 0


def chart_table(args, config: dict) -> pd.DataFrame:
    """The table of a ``chart-*`` command (the chart module imported only here, as the products'
    modules are: a job imports the code of its own section only)."""
    from model.membrane import chart

    if args.command == "chart-chunk":
        return chart.chunk(config, args.arc_deg, args.index)
    tables = [chart.read(path) for path in args.tables]
    if args.command == "chart-merge":
        return chart.merge(config, args.arc_deg, tables)
    return chart.interpolation_error(config, {float(t["arc_deg"].iloc[0]): t for t in tables})


if __name__ == "__main__":
    sys.exit(main())
