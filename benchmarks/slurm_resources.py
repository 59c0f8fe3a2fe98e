"""The SLURM resources of every rule (profiles/slurm/config.yaml, ``set-resources``) from the
rules' benchmark files.

    python benchmarks/slurm_resources.py [--benchmarks logs/benchmarks]
        [--profile profiles/slurm/config.yaml]

Every rule has a ``benchmark:`` directive writing logs/benchmarks/<rule>/<job>.tsv (Snakemake:
wall time ``s`` in seconds, peak memory ``max_rss`` in MB), so a run of the workflow, or of
part of it, measures its jobs; then this script rewrites ``set-resources``. A rule's runtime
(minutes) is RUNTIME_MARGIN × its longest job's wall time, rounded up, at least MIN_RUNTIME; its
mem_mb MEMORY_MARGIN × its largest max_rss, rounded up to 100 MB, at least MIN_MEM_MB. A rule
without benchmark files keeps the values the profile had for it, marked "not measured" (a new
rule gets the profile's default-resources). The rules are those ``snakemake --list-rules``
names; the profile above ``set-resources`` is kept as it is.
"""

from __future__ import annotations

import argparse
import math
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import yaml

from model.core.command_line import Parser
from model.core.files import write_text

RUNTIME_MARGIN = 3.0  # a cluster node may be slower than the machine measured, and shared
MEMORY_MARGIN = 2.5  # Snakemake samples max_rss and misses short peaks: the grid study's
# sampled 1.0-1.2 GB against a 2.2 GB peak (/usr/bin/time), the membrane stress suite's
# 0.68-1.1 GB against 1.24 GB (2026-12-22)
MIN_RUNTIME = 5  # minutes: below it the queue's granularity
MIN_MEM_MB = 500
SECTION = "set-resources:"


def rules() -> list[str]:
    """Every rule of the workflow but ``all`` (which runs nothing)."""
    out = subprocess.run([sys.executable, "-m", "snakemake", "--list-rules"],
                         capture_output=True, text=True, check=True).stdout  # fmt: skip
    return sorted({line.strip() for line in out.splitlines()
                   if re.fullmatch(r"[a-z][a-z0-9_]*", line.strip())} - {"all"})  # fmt: skip


def measured(directory: Path, rule: str) -> tuple[dict, str] | None:
    """({runtime, mem_mb}, a note) from the rule's benchmark files, or None if it has none."""
    files = sorted((directory / rule).rglob("*.tsv"))
    if not files:
        return None
    table = pd.concat([pd.read_csv(f, sep="\t") for f in files], ignore_index=True)
    seconds, rss = float(table["s"].max()), float(pd.to_numeric(table["max_rss"],
                                                                errors="coerce").max())
    resources = {
        "runtime": max(MIN_RUNTIME, math.ceil(RUNTIME_MARGIN * seconds / 60)),
        "mem_mb": max(MIN_MEM_MB, 100 * math.ceil(MEMORY_MARGIN * rss / 100)),
    }
    return resources, f"measured: {len(files)} jobs, longest {seconds:.1f} s, max_rss {rss:.0f} MB"


def main(argv: list[str] | None = None) -> int:
    parser = Parser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--benchmarks", type=Path, default=Path("logs/benchmarks"))
    parser.add_argument("--profile", type=Path, default=Path("profiles/slurm/config.yaml"))
    args = parser.parse_args(argv)
    if not args.benchmarks.is_dir():
        parser.error(f"--benchmarks = '{args.benchmarks}': not a folder (a workflow run's "
                     "logs/benchmarks)")  # fmt: skip
    try:
        text = args.profile.read_text()
        profile = yaml.safe_load(text)
        default = {k: profile["default-resources"][k] for k in ("runtime", "mem_mb")}
    except (OSError, UnicodeDecodeError, yaml.YAMLError, TypeError, KeyError) as err:
        parser.error(f"--profile = '{args.profile}': not a Snakemake profile with "
                     f"default-resources runtime and mem_mb ({type(err).__name__})")  # fmt: skip
    head = text.split(f"\n{SECTION}")[0].rstrip("\n")
    before = profile.get("set-resources") or {}
    lines = [head, SECTION]
    for rule in rules():
        got = measured(args.benchmarks, rule)
        if got is None:
            kept = {k: before.get(rule, {}).get(k, default[k]) for k in ("runtime", "mem_mb")}
            got = kept, "not measured: the profile's value kept"
            print(f"{rule}: no benchmark file under {args.benchmarks}/{rule}/", file=sys.stderr)
        resources, note = got
        lines.append(f"  {rule}: {{runtime: {resources['runtime']}, mem_mb: "
                     f"{resources['mem_mb']}}}  # {note}")  # fmt: skip
    write_text("\n".join(lines) + "\n", args.profile)
    return 0


if __name__ == "__main__":
    sys.exit(main())
