"""The site's Performance page, written from data when the site is built (`page`):

- the work–precision figures: from the committed benchmark tables
  benchmarks/results/work_precision/{membrane,foundation}.csv (a named machine) and from
  results/work_precision/*.csv of this run, whichever exist;
- the job times of the last run: each job's wall time and peak memory from its Snakemake
  benchmark file, logs/benchmarks/<rule>/…tsv, the longest as a bar chart;
- the history of the fresh-clone benchmark (benchmarks/fresh_clone.py), one row per run in
  benchmarks/history/fresh_clone.csv, drawn against its aims;
- what each scene skips: the table benchmarks/skips.py writes (``--out``), committed as
  benchmarks/results/skips.csv;
- the stability stress suite's outcomes per sweep, from results/stress/*.csv.

Each part says what it read, and what is missing when a file is absent, so that the page
builds from a fresh clone too. Every file is read as it stands when the site is built.
"""

import importlib.util
from pathlib import Path

import pandas as pd

from model.core.inputs import read_table
from model.core.results import read_results_table

ROOT = Path(__file__).resolve().parents[1]
STUDIES = ("membrane", "foundation")
LONGEST = 12  # jobs in the bar chart and the table
HISTORY = ("reproduce_s", "test_s", "tier_s")
HISTORY_LABELS = {"reproduce_s": "bash scripts/reproduce", "test_s": "bash scripts/test (pytest)",
                  "tier_s": 'the edit–test tier (-m "not slow")'}  # fmt: skip


def committed(*parts: str) -> Path:
    return ROOT.joinpath("benchmarks", *parts)


def markdown_table(table: pd.DataFrame) -> str:
    """``table`` as a Markdown table (its cells as text, ``|`` escaped)."""
    cells = table.astype(str).map(lambda s: s.replace("|", "\\|"))
    head = "| " + " | ".join(map(str, table.columns)) + " |"
    rule = "|" + "---|" * len(table.columns)
    return "\n".join([head, rule, *("| " + " | ".join(row) + " |" for row in cells.to_numpy())])


def save(fig, folder: Path, name: str) -> str:
    """Write ``fig`` as folder/performance/<name>.png; the page's path to it."""
    import matplotlib.pyplot as plt

    (folder / "performance").mkdir(exist_ok=True)
    fig.savefig(folder / "performance" / f"{name}.png", dpi=100, bbox_inches="tight")
    plt.close(fig)
    return f"performance/{name}.png"


DRAWN = ("scene", "method", "seconds", "error", "resolved", "operating_point", "reference_error",
         "platform", "cpus", "blas_threads")  # what figures.work_precision.draw reads


def work_precision(results: Path, folder: Path) -> list[str]:
    from figures.work_precision import draw

    lines = ["## Work against precision", "",
             "Run time of one solve against its error, per method, for representative scenes "
             "(`benchmarks/work_precision.py`; the method of the figures is starred)."]  # fmt: skip
    for study in STUDIES:
        sources = [("the committed benchmark", f"benchmarks/results/work_precision/{study}.csv",
                    committed("results", "work_precision", f"{study}.csv")),
                   ("this run", f"results/work_precision/{study}.csv",
                    results / "work_precision" / f"{study}.csv")]  # fmt: skip
        found = [source for source in sources if source[2].is_file()]
        lines += ["", f"### {study.capitalize()}", ""]
        if not found:
            lines.append(f"No work–precision table for the {study}: neither "
                         f"`benchmarks/results/work_precision/{study}.csv` (committed) nor "
                         f"`results/work_precision/{study}.csv` (`snakemake --cores 2 "
                         f"work_precision`) exists.")  # fmt: skip
        for label, name, path in found:
            data = read_results_table(path, f"work_precision/{study}", columns=DRAWN)
            image = save(draw(data), folder, f"work_precision_{study}_{len(lines)}")
            lines += [f"![work against precision, {study}, {label}]({image})", "",
                      f"*{label.capitalize()}: `{name}`, {machine(data)}.*", ""]  # fmt: skip
    return lines


def machine(data: pd.DataFrame) -> str:
    """Where a work–precision table was measured, as its columns record it."""
    first = data.iloc[0]
    parts = [str(first[c]) for c in ("machine", "platform") if c in data and pd.notna(first[c])]
    if "cpus" in data:
        parts.append(f"{first['cpus']} CPUs")
    if "blas_kernel" in data:
        parts.append(f"BLAS kernel {first['blas_kernel']}")
    return ", ".join(parts) or "machine not recorded"


def job_times(logs: Path) -> pd.DataFrame:
    """One row per job of the last run: its benchmark file's last row (wall time ``s``, peak
    memory ``max_rss`` in MB), longest first."""
    rows = []
    for path in sorted((logs / "benchmarks").rglob("*.tsv")):
        table = pd.read_csv(path, sep="\t")
        if len(table) and "s" in table:
            last = table.iloc[-1]
            rule, *rest = path.relative_to(logs / "benchmarks").with_suffix("").parts
            job = rule if rest == [rule] else f"{rule}: {'/'.join(rest)}"
            rows.append({"job": job, "rule": rule,
                         "s": float(last["s"]),
                         "max_rss": float(last.get("max_rss", float("nan")))})  # fmt: skip
    columns = ["job", "rule", "s", "max_rss"]
    return pd.DataFrame(rows, columns=columns).sort_values("s", ascending=False, kind="stable")


def jobs_section(logs: Path, folder: Path) -> list[str]:
    import matplotlib.pyplot as plt

    lines = ["## Job times of the last run", ""]
    jobs = job_times(logs)
    if jobs.empty:
        return lines + ["No job times: `logs/benchmarks/` holds no benchmark file (every rule "
                        "writes one when it runs; `bash scripts/reproduce`)."]  # fmt: skip
    top = jobs.head(LONGEST).iloc[::-1]
    fig, ax = plt.subplots(figsize=(8, 0.35 * len(top) + 1.2), layout="constrained")
    ax.barh(top["job"], top["s"], color="C0")
    ax.set_xlabel("wall time of the job [s]")
    ax.set_title(f"The {len(top)} longest of {len(jobs)} jobs (sum {jobs['s'].sum():.0f} s)",
                 fontsize="medium")  # fmt: skip
    image = save(fig, folder, "jobs")
    shown = jobs.head(LONGEST).assign(s=lambda t: t["s"].map("{:.1f}".format),
                                      max_rss=lambda t: t["max_rss"].map("{:.0f}".format))
    shown = shown.rename(columns={"s": "wall time (s)", "max_rss": "peak memory (MB)"})
    return lines + [
        f"Each job's last run as its Snakemake benchmark file records it "
        f"(`logs/benchmarks/<rule>/`, read when this page was built): {len(jobs)} jobs whose "
        f"wall times sum to {jobs['s'].sum():.0f} s. With two cores the workflow takes at least "
        f"half that sum, and at least its longest job. The SLURM profile's runtimes and memory "
        f"are written from the same files (`python benchmarks/slurm_resources.py`).", "",
        f"![the longest jobs]({image})", "",
        markdown_table(shown.drop(columns="rule")), ""]  # fmt: skip


def aims() -> dict[str, float]:
    """The fresh-clone benchmark's aims (benchmarks/fresh_clone.py ``AIMS``)."""
    import sys

    sys.path.insert(0, str(ROOT / "benchmarks"))  # it imports its neighbour `arguments`
    try:
        spec = importlib.util.spec_from_file_location("fresh_clone", committed("fresh_clone.py"))
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    return {"reproduce_s": module.AIMS["reproduce_s"], "test_s": module.AIMS["test_s"],
            "tier_s": module.AIMS["not_slow_s"]}  # fmt: skip


def history_section(folder: Path) -> list[str]:
    import matplotlib.pyplot as plt

    path = committed("history", "fresh_clone.csv")
    lines = ["## The fresh-clone benchmark over time", ""]
    if not path.is_file():
        return lines + ["No history: `benchmarks/history/fresh_clone.csv` does not exist."]
    history = read_table(path, "fresh_clone history", columns=("date", "commit", *HISTORY))
    goals = aims()
    fig, ax = plt.subplots(figsize=(8, 3.6), layout="constrained")
    runs = range(len(history))
    for i, column in enumerate(HISTORY):
        ax.plot(runs, history[column], "o-", color=f"C{i}", label=HISTORY_LABELS[column])
        ax.axhline(goals[column], color=f"C{i}", ls=":", lw=1)
    ax.set_xticks(list(runs), [f"{d}\n{c}" for d, c in zip(history["date"], history["commit"],
                                                           strict=True)], fontsize="small")
    ax.set_ylabel("wall time [s]")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1, 1))
    ax.set_title("One fresh clone per run; dotted: the aim of each", fontsize="medium")
    image = save(fig, folder, "fresh_clone")
    return lines + [
        "`python benchmarks/fresh_clone.py` clones the repository at a commit and times the "
        "two commands there as CI runs them, after installing the environment. Each row of "
        "`benchmarks/history/fresh_clone.csv` is one such run, measured when it was made (the "
        "machine as recorded). Runs on a shared machine vary from hour to hour: compare runs "
        "of one hour, or medians.", "",
        f"![the fresh-clone benchmark over time]({image})", "",
        markdown_table(history), ""]  # fmt: skip


def skips_section() -> list[str]:
    path = committed("results", "skips.csv")
    lines = ["## What each scene skips", ""]
    if not path.is_file():
        return lines + ["No table: `benchmarks/results/skips.csv` does not exist (`"
                        "OPENBLAS_NUM_THREADS=1 python benchmarks/skips.py --out "
                        "benchmarks/results/skips.csv`)."]  # fmt: skip
    table = read_table(path, "skips", columns=("product", "naive_s", "with_s", "saving"))
    shown = table.assign(
        naive_s=table["naive_s"].map(lambda v: "—" if pd.isna(v) else f"{v:.3g}"),
        with_s=table["with_s"].map(lambda v: "—" if pd.isna(v) else f"{v:.3g}"),
        saving=table["saving"].map(lambda v: f"{v:.3g}×"),
    ).rename(columns={"naive_s": "naive (s)", "with_s": "with it (s)"})
    where = [c for c in ("machine", "blas_kernel", "date", "commit", "recorded") if c in table]
    recorded = ", ".join(str(table.iloc[0][c]) for c in where) or "machine not recorded"
    return lines + [
        "Work a scene does not need, skipped or reused, each timed against the work it avoids "
        "on the configured scenes (`benchmarks/skips.py`: single-threaded medians, the two "
        "sides of a row back to back; a row without times is counted, not timed). A shortcut "
        "that was measured and not adopted is in the design decisions.", "",
        markdown_table(shown.drop(columns=where)), "",
        f"*`benchmarks/results/skips.csv`: {recorded}.*", ""]  # fmt: skip


def stress_section(results: Path) -> list[str]:
    lines = ["## Stability stress suite", ""]
    tables = {m: results / "stress" / f"{m}.csv" for m in STUDIES}
    if not any(p.is_file() for p in tables.values()):
        return lines + ["No stress tables: `results/stress/` is empty (`snakemake --cores 2 "
                        "stress`)."]  # fmt: skip
    lines += ["`snakemake --cores 2 stress` sweeps every parameter to its extremes, one at a "
              "time from the paper's scene (config `stress`), one row per scene in "
              "`results/stress/{membrane,foundation}.csv`. Each scene ends in a result that "
              "passed the consistency checks that apply to it, or in a named error saying what "
              "was reached (`tests/test_stress.py` holds that no scene ends any other way). "
              "Outcomes per sweep:", ""]  # fmt: skip
    for model, path in tables.items():
        if not path.is_file():
            lines += [f"No `results/stress/{model}.csv`.", ""]
            continue
        table = read_results_table(path, f"stress/{model}", columns=("sweep", "outcome", "value"))
        counts = table.groupby(["sweep", "outcome"]).size().unstack(fill_value=0)
        values = table.groupby("sweep")["value"].agg(lambda v: ", ".join(dict.fromkeys(v)))
        summary = pd.concat([values.rename("values"), counts.sum(axis=1).rename("scenes"),
                             counts], axis=1).reset_index()  # fmt: skip
        lines += [f"**{model.capitalize()}**", "", markdown_table(summary), ""]
        errors = table[table["outcome"] != "result"]
        if len(errors):
            shown = errors[[c for c in ("sweep", "path", "value", "outcome", "message")
                            if c in errors]]  # fmt: skip
            shown = shown.assign(message=shown["message"].str.slice(0, 180))
            lines += [f"What the {model}'s errors reached:", "", markdown_table(shown), ""]
    return lines


def page(results: Path, logs: Path, folder: Path) -> str:
    """The Performance page's Markdown, its figures written under ``folder``/performance/."""
    lines = ["(performance)=", "# Performance", "",
             "How long the pipeline takes and what its speed buys, drawn from benchmark data "
             "when this site was built: timings are of the machine they were measured on, "
             "benchmarks rather than regression data. Performance claims come from the "
             "scripts under `benchmarks/`, Snakemake's `benchmark:` files and the "
             "work–precision studies, as medians of several runs or ratios against a "
             "baseline measured in the same run.", ""]  # fmt: skip
    lines += work_precision(results, folder) + [""]
    lines += jobs_section(logs, folder) + [""]
    lines += history_section(folder) + [""]
    lines += skips_section() + [""]
    lines += stress_section(results)
    return "\n".join(lines) + "\n"
