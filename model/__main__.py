"""Command line: compute one product of model.products and write it as CSV.

    python -m model run NAME --out results/NAME.csv [--config FILE | --config-json JSON]

``python -m model list`` names every product. Bad parameters exit with status 2 and a
message naming the parameter; nothing is written then.
"""

import argparse
import json
import sys
import time

import yaml

from model.products import PRODUCTS, compute, write_csv
from model.validation import ParameterError


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m model", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="name every product")
    run = sub.add_parser("run", help="compute one product and write it as CSV")
    run.add_argument("name", choices=sorted(PRODUCTS))
    run.add_argument("--out", required=True, help="CSV file to write")
    source = run.add_mutually_exclusive_group()
    source.add_argument("--config", default="config/config.yaml", help="YAML configuration")
    source.add_argument("--config-json", help="configuration sections as JSON (from Snakemake)")
    args = parser.parse_args(argv)

    if args.command == "list":
        for name, product in sorted(PRODUCTS.items()):
            print(f"{name}\t{product.compute}\tsections: {', '.join(product.sections)}")
        return 0

    if args.config_json is not None:
        config = json.loads(args.config_json)
    else:
        with open(args.config) as f:
            config = yaml.safe_load(f)
    start = time.perf_counter()
    print(f"[model] computing {args.name} ...", file=sys.stderr, flush=True)
    try:
        table = compute(args.name, config)
    except ParameterError as err:
        print(f"[model] error: {err}", file=sys.stderr)
        return 2
    write_csv(table, args.out)
    elapsed = time.perf_counter() - start
    print(f"[model] wrote {args.out} ({len(table)} rows) in {elapsed:.2f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
