"""The README's two commands timed in a fresh clone, against the project's aims for them: the
whole reproduction (`bash scripts/reproduce`) and the whole test suite (`bash scripts/test`)
each under 3 minutes on this 2-core machine, the edit–test tier (``-m "not slow"``) under
60 s, and the foundation's figure grid within 0.25 % of the next finer grid (the grid study
of that reproduction, `results/foundation_grid_study.csv`).

    python benchmarks/fresh_clone.py [--commit HEAD] [--baseline COMMIT] [--no-tier] [--keep]
        [--out CSV] [--history benchmarks/history/fresh_clone.csv]

It clones the repository at ``--commit`` (committed work only) into a temporary directory and
runs there, in turn, as CI does: `bash scripts/install-system-packages` (graphviz, chromium:
nothing when they are there), `bash scripts/setup-env` (the environment, timed on its own),
`bash scripts/reproduce`, ``snakemake -n`` (which must have nothing left to do), `bash
scripts/test --durations=10` and, unless ``--no-tier``, `bash scripts/test -m "not slow"`.
With ``--baseline``, a clone of that commit is measured beside it, step by step in turn
(its setup, then the other's; its reproduction, then the other's; ...), so that both see the
same machine, and each measure's ratio to the baseline's is printed. Prints one line per
measure; ``--out`` writes them as a CSV (clone, measure, value, unit, aim, met, how);
``--history`` appends one row per clone (date, commit, machine, blas_kernel, reproduce_s,
test_s, tier_s). A failing command ends the run and keeps the clones, naming its log. One
run: quote a median of several for a claim.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import arguments  # benchmarks/arguments.py (this directory is on sys.path)
import pandas as pd

from model.core.command_line import Parser
from model.core.files import write_csv

ROOT = Path(__file__).resolve().parents[1]
FIGURES = [f"results/figure{n}.png" for n in range(3, 11)]
FIGURE_GRID_CHANGE = "displacement_l2_change"  # relative change of ‖u‖ to the next finer grid
AIMS = {"reproduce_s": 180.0, "test_s": 180.0, "not_slow_s": 60.0, "grid_change": 0.0025}


def clean_environment() -> dict:
    """This process's environment without the calling repository's virtual environment, so the
    clone's scripts install and use their own."""
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH")}
    venv = os.environ.get("VIRTUAL_ENV") or str(ROOT / ".venv")
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep)
                                  if not p.startswith(venv))  # fmt: skip
    return env


class Failed(Exception):
    """A command of the run failed."""


def timed(command: list[str], where: Path, env: dict, log: Path) -> tuple[float, str]:
    """Run ``command`` in ``where`` (output to ``log``); its wall time and output."""
    start = time.perf_counter()
    done = subprocess.run(command, cwd=where, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    log.write_text(done.stdout + done.stderr)
    if done.returncode:
        raise Failed(f"{' '.join(command)} failed (exit {done.returncode}); see {log}")
    return seconds, done.stdout + done.stderr


def job_times(where: Path) -> pd.Series:
    """Wall seconds of every job, from its Snakemake benchmark file (logs/benchmarks/), by
    the file's path without the suffix, longest first."""
    root = where / "logs" / "benchmarks"
    times = {str(p.relative_to(root).with_suffix("")): float(pd.read_csv(p, sep="\t")["s"].iloc[-1])
             for p in sorted(root.rglob("*.tsv"))}  # fmt: skip
    return pd.Series(times, dtype=float).sort_values(ascending=False)


def pytest_summary(output: str) -> dict:
    """The counts (passed, failed, skipped, ...) and seconds of pytest's last summary line."""
    lines = [line for line in output.splitlines() if re.search(r" in [\d.]+s", line)]
    if not lines:
        raise ValueError("no pytest summary line in the output")
    line = lines[-1]
    counts = {kind: int(n) for n, kind in re.findall(r"(\d+) ([a-z]+)", line)}
    counts["seconds"] = float(re.search(r" in ([\d.]+)s", line).group(1))
    return counts


def slowest_tests(output: str, count: int = 10) -> list[tuple[float, str]]:
    """The (seconds, phase and test id) lines of pytest's ``--durations`` report."""
    found = re.findall(r"^([\d.]+)s (call|setup|teardown)\s+(\S+)", output, re.M)
    return [(float(s), f"{phase} {test}") for s, phase, test in found][:count]


def figure_grid_changes(table: pd.DataFrame) -> pd.DataFrame:
    """Per grid-study figure and sequence, the relative change of ‖u‖ from the figure grid
    (the grid every sequence of that figure shares) to the next finer grid of the sequence."""
    keys = ["n_x_contact", "n_theta_contact", "theta_width", "stretch_x", "n_r"]
    rows = []
    for figure, part in table.groupby("figure", sort=False):
        grids = [set(map(tuple, seq[keys].to_numpy())) for _, seq in part.groupby("sequence")]
        shared = set.intersection(*grids)
        if len(shared) != 1:
            raise ValueError(f"{figure}: the sequences share {len(shared)} grids, not one")
        figure_grid = shared.pop()
        at = part[(part[keys].to_numpy() == figure_grid).all(axis=1)]
        for _, row in at.iterrows():
            if pd.notna(row[FIGURE_GRID_CHANGE]):
                rows.append({"figure": figure, "sequence": row["sequence"],
                             "change": abs(float(row[FIGURE_GRID_CHANGE]))})  # fmt: skip
    return pd.DataFrame(rows)


def row(measure: str, value: float, unit: str, how: str, aim: float | None = None) -> dict:
    """One measure, printed as it is taken."""
    met = None if aim is None else bool(value <= aim)
    verdict = "" if aim is None else f" (aim {aim:g}: {'met' if met else 'not met'})"
    print(f"{measure}: {value:.4g} {unit}{verdict}  [{how}]", flush=True)
    return {"measure": measure, "value": value, "unit": unit, "aim": aim, "met": met, "how": how}


# the kernel OpenBLAS runs in a clone's environment (any commit: model.core.blas may be absent)
KERNEL = """import ctypes, numpy, scipy.linalg
names = []
for path in sorted({l.split()[-1] for l in open('/proc/self/maps') if 'openblas' in l.lower()}):
    for symbol in ('scipy_openblas_get_corename64_', 'scipy_openblas_get_corename'):
        f = getattr(ctypes.CDLL(path), symbol, None)
        if f is not None:
            f.restype = ctypes.c_char_p
            names.append(f().decode())
            break
print('/'.join(dict.fromkeys(names)) or 'unknown')"""


def setup(where: Path, env: dict, logs: Path) -> list[dict]:
    rows = []
    seconds, _ = timed(["bash", "scripts/install-system-packages"], where, env,
                       logs / "system-packages.log")  # fmt: skip
    rows.append(row("system_packages_s", seconds, "s", "bash scripts/install-system-packages"))
    seconds, _ = timed(["bash", "scripts/setup-env"], where, env, logs / "setup-env.log")
    rows.append(row("environment_s", seconds, "s", "bash scripts/setup-env in the fresh clone"))
    _, out = timed(["bash", "-c", "source scripts/setup-env >/dev/null && python -c "
                    + shlex.quote(KERNEL)], where, env, logs / "kernel.log")  # fmt: skip
    print(f"BLAS kernels: {out.strip()}", flush=True)
    return rows + [{"measure": "blas_kernel", "value": out.strip(), "unit": "", "aim": None,
                    "met": None, "how": "OpenBLAS's core name after scripts/setup-env"}]


def reproduce(where: Path, env: dict, logs: Path) -> list[dict]:
    rows = []
    start = time.time()
    seconds, _ = timed(["bash", "scripts/reproduce"], where, env, logs / "reproduce.log")
    rows.append(row("reproduce_s", seconds, "s", "bash scripts/reproduce, after the environment",
                    AIMS["reproduce_s"]))  # fmt: skip
    jobs = job_times(where)
    rows.append(row("jobs", len(jobs), "jobs", "files in logs/benchmarks/"))
    rows.append(row("job_time_s", float(jobs.sum()), "s", "sum of the jobs' wall times"))
    for name, s in jobs.head(8).items():
        rows.append(row(f"job {name}", s, "s", "its logs/benchmarks/ file"))
    written = max((where / f).stat().st_mtime for f in FIGURES) - start
    rows.append(row("figures_3_10_written_s", written, "s", "the last of Figures 3-10 written"))
    _, out = timed(["bash", "scripts/reproduce", "-n"], where, env, logs / "dry-run.log")
    rows.append(row("left_to_do", 0 if "Nothing to be done" in out else 1, "", "snakemake -n"))
    changes = figure_grid_changes(pd.read_csv(where / "results" / "foundation_grid_study.csv"))
    for _, c in changes.iterrows():
        rows.append(row(f"grid {c['figure']} {c['sequence']}", c["change"], "",
                        f"|{FIGURE_GRID_CHANGE}| of the figure grid", AIMS["grid_change"]))
    for job in ("foundation_data/figure8", "foundation_data_a0/figure9_figure10"):
        rows.append(row(f"job {job}", float(jobs[job]), "s", "Figures 8-10's data jobs"))
    return rows


def suite(where: Path, env: dict, logs: Path) -> list[dict]:
    rows = []
    seconds, out = timed(["bash", "scripts/test", "--durations=10"], where, env, logs / "test.log")
    summary = pytest_summary(out)
    rows.append(row("test_command_s", seconds, "s", "bash scripts/test, ruff included"))
    rows.append(row("test_s", summary["seconds"], "s", "pytest's time in bash scripts/test",
                    AIMS["test_s"]))  # fmt: skip
    for kind in ("passed", "failed", "skipped"):
        rows.append(row(f"tests_{kind}", summary.get(kind, 0), "tests", "bash scripts/test"))
    for s, name in slowest_tests(out):
        rows.append(row(f"test {name}", s, "s", "pytest --durations"))
    return rows


def tier(where: Path, env: dict, logs: Path) -> list[dict]:
    _, out = timed(["bash", "scripts/test", "-m", "not slow"], where, env, logs / "tier.log")
    summary = pytest_summary(out)
    return [row("not_slow_s", summary["seconds"], "s", 'bash scripts/test -m "not slow"',
                AIMS["not_slow_s"])]  # fmt: skip


def measure(clones: dict[str, Path], env: dict, with_tier: bool) -> dict[str, list[dict]]:
    """{label: rows} of every clone, each step run on every clone in turn."""
    rows = {label: [] for label in clones}
    for step in (setup, reproduce, suite, *([tier] if with_tier else [])):
        for label, where in clones.items():
            print(f"-- {label}: {step.__name__}", flush=True)
            logs = where / "fresh_clone_logs"
            logs.mkdir(exist_ok=True)
            rows[label] += step(where, env, logs)
    return rows


def ratios(rows: dict[str, list[dict]]) -> None:
    """Each timed measure of the measured clone over the baseline's."""
    base = {r["measure"]: r["value"] for r in rows["baseline"] if r["unit"] == "s"}
    for r in rows["measured"]:
        if r["unit"] == "s" and base.get(r["measure"]):
            print(f"{r['measure']}: {r['value']:.4g} s against {base[r['measure']]:.4g} s, "
                  f"ratio {r['value'] / base[r['measure']]:.2f}", flush=True)


HISTORY = ["date", "commit", "machine", "blas_kernel", "reproduce_s", "test_s", "tier_s"]


def history_row(commit: str, rows: list[dict]) -> dict:
    """The row of benchmarks/history/fresh_clone.csv of one clone's measures."""
    values = {r["measure"]: r["value"] for r in rows}
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text()
                .splitlines() if line.startswith("model name")), "unknown CPU")  # fmt: skip
    return {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "commit": commit[:12],
            "machine": f"{cpu}, {os.cpu_count()} CPUs", "blas_kernel": values["blas_kernel"],
            "reproduce_s": round(values["reproduce_s"], 1), "test_s": values["test_s"],
            "tier_s": values.get("not_slow_s")}  # fmt: skip


def main(argv=None) -> int:
    parser = Parser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--commit", default="HEAD")
    parser.add_argument("--baseline", help="a commit measured beside it, step by step in turn")
    parser.add_argument("--no-tier", dest="tier", action="store_false",
                        help='leave out the timing of bash scripts/test -m "not slow"')
    parser.add_argument("--keep", action="store_true", help="keep the clone (its path is printed)")
    parser.add_argument("--out", type=Path, help="write the measures as a CSV")
    parser.add_argument("--history", type=Path, help="append one row per clone to this CSV")
    args = parser.parse_args(argv)
    arguments.out(parser, args.out)
    commits = {"measured": args.commit, **({"baseline": args.baseline} if args.baseline else {})}
    for label, commit in commits.items():
        found = subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{commit}^{{commit}}"],
                               cwd=ROOT, capture_output=True, text=True)  # fmt: skip
        if not commit or found.returncode != 0:
            flag = "--commit" if label == "measured" else "--baseline"
            parser.error(f"{flag} = {commit!r}: not a commit of this repository")
    parent = Path(tempfile.mkdtemp(prefix="fresh_clone_"))
    clones, shas = {}, {}
    for label, commit in commits.items():
        where = parent / label
        subprocess.run(["git", "clone", "--quiet", "--no-hardlinks", str(ROOT), str(where)],
                       check=True)  # fmt: skip
        subprocess.run(["git", "checkout", "--quiet", commit], cwd=where, check=True)
        shas[label] = subprocess.run(["git", "rev-parse", "HEAD"], cwd=where, check=True,
                                     capture_output=True, text=True).stdout.strip()  # fmt: skip
        clones[label] = where
        print(f"fresh clone ({label}) of {shas[label]} in {where}", flush=True)
    try:
        rows = measure(clones, clean_environment(), args.tier)
    except Failed as failure:
        print(f"error: {failure}", file=sys.stderr)
        return 1
    if "baseline" in rows:
        ratios(rows)
    if not args.keep:
        shutil.rmtree(parent, ignore_errors=True)
    if args.out:
        write_csv(pd.DataFrame([{"clone": label, **r} for label, part in rows.items()
                                for r in part]), args.out)  # fmt: skip
    if args.history:
        new = pd.DataFrame([history_row(shas[label], part) for label, part in rows.items()],
                           columns=HISTORY)  # fmt: skip
        old = pd.read_csv(args.history) if args.history.is_file() else None
        write_csv(new if old is None else pd.concat([old, new]), args.history)
    return 0


if __name__ == "__main__":
    sys.exit(main())
