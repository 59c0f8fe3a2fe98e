"""Command line: compute products of model.core.products and write them as CSV.

    python -m model run NAME [NAME ...] --out results/NAME.csv [--out ...]
        [--config FILE | --config-json JSON]
    python -m model chart-chunk ARC_DEG INDEX --config FILE --out CHUNK.csv
    python -m model chart-merge ARC_DEG CHUNK.csv [CHUNK.csv ...] --config FILE --out ARC.csv
    python -m model chart-error ARC.csv [ARC.csv ...] --config FILE --out ERROR.csv

Several products in one process (one ``--out`` per NAME, in order) share what they compute
in common (e.g. Figures 9 and 10 solve the same scenes;
`model.foundation.contact.solve_scene` memoises them). Every product is computed before any
file is written. ``python -m model list`` names every product, in paper order, with one line
on what it is (`model.core.products.DESCRIPTIONS`);
``python -m model json IN.csv OUT.json`` rewrites a product's CSV as one JSON object keyed by
its first column (results/values.json). ``python -m model infer ...`` gives the coefficient of
friction one rig measurement implies (`model.experiment.inference`; ``python -m model infer -h``).
The ``chart-*`` commands make the correction chart (`model.membrane.chart`) in chunks, one
workflow job each: the product ``chart/nodes`` is their merged tables in one piece,
``chart/interpolation_error`` the error table on them.

The configuration is the one the package ships (config/config.yaml of the repository) unless
``--config`` names another; it is checked against config/schema.yaml before any work
(`model.core.config`).
Exit status, with one line on standard error and nothing written: 2 for bad input (a
parameter outside its range, a missing or misspelt key, an unreadable data file), 3 for a
scene the model does not admit (e.g. negative friction), 4 for a solve that did not converge;
141 when standard output is a pipe closed early (``python -m model list | head -1``), quietly.
Progress: one timestamped line per scene or grid solved, with "scene k of N" and the time left
for the scans (logging, to standard error). Installed, the command is also ``skin-friction``.
"""

import argparse
import logging
import math
import os
import sys
import time
from pathlib import Path

from model.core import config as configuration
from model.core.command_line import Parser
from model.core.errors import ConvergenceError, InadmissibleScene, ParameterError
from model.core.files import csv_writer, writable, write_all, write_csv, write_json
from model.core.inputs import read_table
from model.core.preflight import require_memory
from model.core.products import DESCRIPTIONS, compute

EXIT = {ParameterError: 2, InadmissibleScene: 3, ConvergenceError: 4}
log = logging.getLogger("model")


PIPE_CLOSED = 141  # 128 + SIGPIPE, as a shell reports a command whose reader stopped


def main(argv: list[str] | None = None) -> int:
    """The command line (module docstring); the exit status."""
    try:
        status = commands(argv)
        sys.stdout.flush()  # here, so that a reader that stopped is met inside the try
        return status
    except BrokenPipeError:  # e.g. `python -m model list | head -1`: end quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # the exit's flush
        return PIPE_CLOSED


def commands(argv: list[str] | None) -> int:
    parser = Parser(prog="python -m model", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="name every product, in paper order, with what it is")
    to_json = sub.add_parser("json", help="rewrite a product CSV as JSON keyed by its first column")
    to_json.add_argument("source")
    to_json.add_argument("target")
    run = sub.add_parser("run", help="compute products and write them as CSV")
    run.add_argument("name", nargs="+", choices=list(DESCRIPTIONS), metavar="NAME",
                     help="a product (python -m model list names them)")
    run.add_argument(
        "--out", required=True, action="append", help="CSV file to write (one per NAME)"
    )
    source = run.add_mutually_exclusive_group()
    source.add_argument("--config", help="YAML or JSON configuration (default: the one the "
                        "package ships, config/config.yaml of the repository)")
    source.add_argument("--config-json", help="configuration sections as JSON text")
    add_infer_parser(sub)
    add_chart_parsers(sub)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(name)s: %(message)s", datefmt="%H:%M:%S")

    if args.command == "list":
        width = max(map(len, DESCRIPTIONS))
        for name, text in DESCRIPTIONS.items():
            print(f"{name:<{width}}  {text}")
        return 0
    if args.command == "json":
        return guarded(run_json, args)

    if args.command == "infer":
        return guarded(run_infer, args)
    if args.command.startswith("chart-"):
        return guarded(run_chart, args)
    if len(args.out) != len(args.name):
        parser.error(f"{len(args.name)} products but {len(args.out)} --out files")
    named = [os.path.realpath(out) for out in args.out]
    if len(set(named)) < len(named):
        twice = next(out for out, real in zip(args.out, named, strict=True)
                     if named.count(real) > 1)  # fmt: skip
        parser.error(f"--out = {twice!r}: the same file for two products")
    return guarded(compute_all, args)


def guarded(function, *args) -> int:
    """``function(*args)``'s status, or the EXIT status of the model error it raised, with
    one line on standard error."""
    try:
        return function(*args)
    except (ParameterError, InadmissibleScene, ConvergenceError) as err:
        print(f"[model] error: {err}", file=sys.stderr)
        return next(code for cls, code in EXIT.items() if isinstance(err, cls))


def output(path: str, flag: str, suffix: str = ".csv") -> None:
    """``path`` writable, with the suffix of what is written there (ParameterError otherwise:
    ``--out f3.png`` would be a CSV named .png)."""
    writable(path, flag)
    if Path(path).suffix.lower() != suffix:
        raise ParameterError(f"{flag} = {path!r}: writes {suffix[1:].upper()}, so its name must "
                             f"end in {suffix} (a figure: python -m figures.NAME)")  # fmt: skip


def run_json(args) -> int:
    output(args.target, "OUT.json", ".json")
    write_json(read_table(args.source, "IN.csv"), args.target)
    return 0


def compute_all(args) -> int:
    """Every product computed (its --out checked first) before any is written; the outputs
    renamed together (`model.core.files.write_all`)."""
    for out in args.out:
        output(out, "--out")
    if args.config_json is not None:
        config = configuration.load(text=args.config_json)
    else:
        config = configuration.load(args.config)
    require_memory(args.name, config)  # every product's grids, before any is computed
    tables = []
    for name in args.name:
        start = time.perf_counter()
        log.info("computing %s", name)
        tables.append(compute(name, config))
        log.info("computed %s in %.2f s", name, time.perf_counter() - start)
    write_all([(out, csv_writer(table)) for out, table in zip(args.out, tables, strict=True)])
    for out, table in zip(args.out, tables, strict=True):  # renamed together, or none
        log.info("wrote %s (%d rows)", out, len(table))
    return 0


CHART_COMMANDS = {"chart-chunk": "compute one chunk of an arc's chart",
                  "chart-merge": "merge an arc's chunks",
                  "chart-error": "the charts' interpolation error at the holdouts"}  # fmt: skip


def add_chart_parsers(sub) -> None:
    """``chart-chunk``, ``chart-merge``, ``chart-error`` (`CHART_COMMANDS`)."""
    parsers = {name: sub.add_parser(name, help=text) for name, text in CHART_COMMANDS.items()}
    parsers["chart-chunk"].add_argument("arc_deg", type=float)
    parsers["chart-chunk"].add_argument("index", type=int)
    parsers["chart-merge"].add_argument("arc_deg", type=float)
    parsers["chart-merge"].add_argument("tables", nargs="+", help="its chunks")
    parsers["chart-error"].add_argument("tables", nargs="+", help="one chart per arc")
    for p in parsers.values():
        p.add_argument("--config", required=True, help="YAML or JSON configuration")
        p.add_argument("--out", required=True, help="CSV file to write")


def run_chart(args) -> int:
    """A ``chart-*`` command (the chart module imported only here, as the products' modules
    are: a job imports the code of its own section only)."""
    from model.membrane import chart

    output(args.out, "--out")
    config = configuration.load(args.config)
    for section in ("chart", "membrane") if args.command != "chart-merge" else ("chart",):
        configuration.entry(config, section)
    if args.command == "chart-chunk":
        table = chart.chunk(config, args.arc_deg, args.index)
    else:
        tables = [read_table(path, "TABLE.csv", chart.read, chart.COLUMNS) for path in args.tables]
        table = (chart.merge(config, args.arc_deg, tables) if args.command == "chart-merge"
                 else chart.interpolation_error(config, {float(t["arc_deg"].iloc[0]): t
                                                         for t in tables}))  # fmt: skip
    write_csv(table, args.out)
    log.info("wrote %s (%d rows)", args.out, len(table))
    return 0


def add_infer_parser(sub) -> None:
    """``infer``: every number is read as text and checked by `model.experiment.rig`, so that
    bad input is one line naming the option (exit 2)."""
    p = sub.add_parser("infer", help="nu_F of one capstan-rig measurement (SI units)",
                       description=INFER_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    t0 = p.add_mutually_exclusive_group(required=True)
    t0.add_argument("--t0", help="hanging tension T0 (N)")
    t0.add_argument("--mass-g", help="applied mass (g): T0 = m g_n")
    tmax = p.add_mutually_exclusive_group(required=True)
    tmax.add_argument("--tmax", nargs="+", help="T_max of each repeat (N)")
    tmax.add_argument("--tmax-g", nargs="+", help="T_max of each repeat (gram-force)")
    p.add_argument("--arc-deg", default="90", help="arc of contact theta (deg, default 90)")
    p.add_argument("--width", required=True, help="strip width w (m; or 3cm, 30mm)")
    p.add_argument("--density-gsm", required=True, help="fabric areal density (g/m^2)")
    p.add_argument("--radius", required=True, help="cylinder radius r0 (m; or cm, mm)")
    p.add_argument("--curvature", default="0", help="lateral curvature c (m; or cm, mm; "
                   "default 0): phi = r0 - 16 c (x1/w - 1/2)^4; the membrane model if not 0")
    p.add_argument("--speed", default="0", help="pulling speed V (m/s, default 0)")
    p.add_argument("--2d", dest="force_2d", action="store_true",
                   help="the 2-D membrane model too (at c = 0 its 2-D solve, not the belt)")
    p.add_argument("--chart", help="the membrane model interpolated on the precomputed chart "
                   "in this folder (results/chart: snakemake --cores 2 chart), not solved")
    p.add_argument("--level", default="0.95", help="bootstrap interval level (default 0.95)")
    p.add_argument("--resamples", default="2000", help="bootstrap resamples (default 2000)")
    p.add_argument("--seed", default="0", help="bootstrap seed (default 0)")
    p.add_argument("--config", help="its membrane section: E, nu, g and numerics (default: "
                   "the configuration the package ships, config/config.yaml)")
    p.add_argument("--json", help="write the result as JSON to this file (- for stdout)")


INFER_HELP = """nu_F of one capstan-rig measurement by the capstan equation (1), the belt
equation with the fabric's weight, and (c != 0 or --2d) the 2-D membrane model (Section 2.3):
the mean over the T_max repeats, its standard error and a seeded bootstrap interval.

  python -m model infer --mass-g 10 --tmax-g 16 15 15 15 16 --arc-deg 63.5 \\
      --width 30mm --density-gsm 50 --radius 5cm
"""


def run_infer(args) -> int:
    """`infer_measurement`; a refused answer names the unit a length without one was read in
    ("--radius 5 read as 5 m")."""
    from model.experiment import rig

    lengths = {"--width": args.width, "--radius": args.radius, "--curvature": args.curvature}
    try:
        return infer_measurement(args)
    except (ParameterError, InadmissibleScene) as err:
        assumed = rig.assumed_units(lengths)
        other_option = str(err).startswith("--") and not str(err).startswith(tuple(lengths))
        if not assumed or other_option:
            raise
        raise type(err)(f"{err} ({'; '.join(assumed)})") from None


def infer_measurement(args) -> int:
    from model.core.files import json_text, write_text
    from model.core.validation import require_finite as number
    from model.core.validation import require_in_open_interval
    from model.experiment import inference as infer
    from model.experiment import rig

    def count(flag, text, least):
        if not (text.strip().isdigit() and int(text) >= least):
            raise ParameterError(f"{flag} = {text!r} must be an integer >= {least}")
        return int(text)

    if args.mass_g is not None:
        if not number("--mass-g", args.mass_g) > 0:
            raise ParameterError(f"--mass-g = {args.mass_g}: the applied mass must be positive")
        t0 = rig.gram_force(float(args.mass_g))
    else:
        t0 = number("--t0", args.t0)
    if args.tmax_g is not None:
        tmax = tuple(rig.gram_force(number("--tmax-g", t)) for t in args.tmax_g)
    else:
        tmax = tuple(number("--tmax", t) for t in args.tmax)
    measurement = rig.Measurement(
        t0=t0, tmax=tmax, arc=math.radians(number("--arc-deg", args.arc_deg)),
        width=rig.length("--width", args.width),
        density=number("--density-gsm", args.density_gsm) * 1e-3,
        r0=rig.length("--radius", args.radius), c=rig.length("--curvature", args.curvature),
        V=number("--speed", args.speed)).check()
    level = require_in_open_interval("--level", args.level, 0.0, 1.0)
    resamples, seed = count("--resamples", args.resamples, 1), count("--seed", args.seed, 0)
    if args.json not in (None, "-"):
        writable(args.json, "--json")
    if args.chart == "":
        raise ParameterError("--chart = '': an empty path (the chart's folder, results/chart)")
    methods = ["capstan", "belt"]
    material = plan = None
    chart_dir = Path(args.chart) if args.chart else None
    if args.force_2d or measurement.c != 0 or chart_dir:
        from model.membrane.grid_sequence import plan_from

        config = configuration.load(args.config)
        configuration.entry(config, "membrane.numerics")
        material, plan = configuration.entry(config, "membrane.scene"), plan_from(config)
        methods.append("membrane")
    estimates = infer.infer(measurement, methods, material, plan, args.force_2d, level,
                            resamples, seed, chart_dir)
    notes = infer.assumptions(methods, material, chart_dir)
    table = infer.report(measurement, estimates, level) + "".join(f"\nassumed: {a}" for a in notes)
    result = {"inputs": {"T0_N": t0, "T_max_N": list(tmax), "arc_rad": measurement.arc,
                         "width_m": measurement.width, "density_kg_m2": measurement.density,
                         "r0_m": measurement.r0, "c_m": measurement.c, "V_m_s": measurement.V},
              "nondimensional": infer.nondimensional(measurement), "assumptions": notes,
              "bootstrap": {"level": level, "resamples": resamples, "seed": seed},
              "methods": {k: e.as_dict() for k, e in estimates.items()}}
    text = json_text(result, f"--json = {args.json!r}") if args.json else None  # NaN: refused
    print(table, file=sys.stderr if args.json == "-" else sys.stdout)
    if args.json == "-":
        print(text, end="")
    elif args.json:
        write_text(text, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
