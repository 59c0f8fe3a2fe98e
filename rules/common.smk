# Functions shared by every rules file; the code lists of the rules are in rules/code.py.

import sys
from pathlib import Path, PurePosixPath

import psutil

from model.core.files import write_text
from model.core.products import PRODUCTS
from rules.code import CLI as CLI_CODE
from rules.code import INPUT_CHECKS, SECTION_CODE, Drawing, figure_code, package_code


# Job priorities (Snakemake starts the ready job of highest priority first): the paper's Figures
# 3-10 and their data first (priority 0, the default), then the grid study whose errors
# Figures 8-10 draw (its longest job first: foundation.smk), then the variants, then the
# rest (forensic, stress, chart, notebooks), of which first the foundation's forensic study,
# which waits for the grid study and which a notebook waits for. In a fresh reproduction on 2
# cores, Figures 8-10 waited for the grid study behind the forensic and stress jobs when these
# came first; and with the foundation's forensic study among the rest, it started last and
# the run ended with it and that notebook on one core.
PRIORITY = {"paper": 0, "grid_study": -1, "variants": -5, "chain": -9, "after": -10}


def product_job(job, products, values=None):
    """Register ``job``'s configuration: what the ``products`` it computes read of ``values``
    (default: the config). Returns the path of its file (rule job_config)."""
    values = config if values is None else values
    cfg = {}
    for name in products:
        for section, entries in PRODUCTS[name].config(values).items():
            cfg.setdefault(section, {}).update(entries)
    JOB_CONFIGS[job] = cfg
    return f"results/config/{job}.json"


def end_jobs_on_interrupt(signum, frame):
    """SIGINT to Snakemake alone (not to its process group, as a terminal's Ctrl-C is) would
    leave its running jobs to finish: end them, then interrupt as usual (Snakemake removes
    their incomplete outputs)."""
    for child in psutil.Process().children(recursive=True):
        try:
            child.terminate()
        except psutil.NoSuchProcess:  # it ended since it was listed
            pass
    raise KeyboardInterrupt


def drawing_config(drawing):
    """The configuration file of the data job whose scene a drawing's title states."""
    return f"results/config/{drawing.config}.json"


def drawing_entry(job):
    """What `python -m figures` draws for ``job``: [script, data, outputs, configuration,
    further tables as [keyword, path] pairs]."""
    d = FIGURE_JOBS[job]
    return [d.script, f"results/{job}.csv", [f"results/{job}.png", f"results/{job}.pdf"],
            drawing_config(d) if d.config else None, [list(t) for t in d.tables]]


def drawing_caption(job):
    """The report's caption of a drawing: rules/report/figures/<figure>.rst."""
    parts = PurePosixPath(job).parts
    name = parts[-1] if parts[0] == "variants" else "_".join(parts)
    return f"rules/report/figures/{name}.rst"


def report_labels(name, kind="table"):
    """report(labels=...) of a results/ entry: its name in words and its kind, so that the
    Snakemake report lists entries by what they are, not by path. ``name``: the path under
    results/ without suffix, with the rule's wildcards in braces."""
    import re

    def labels(wildcards):
        *where, last = name.format(**dict(wildcards.items())).split("/")
        words = re.sub(r"^(figure|table|arc)(\d[\d.]*)", lambda m: f"{m[1].title()} {m[2]}",
                       last).replace("_", " ")  # fmt: skip
        if where[:1] == ["variants"]:
            words += f" (variant {where[1]})"
        elif where:
            words = f"{where[0].replace('_', ' ')}: {words}"
        return {"result": words, "kind": kind}

    return labels


def job_config_text(cfg):
    """The text of a job's configuration file (rule job_config writes it and a newline)."""
    return json.dumps(cfg, indent=1, sort_keys=True)


def workflow_config_text(cfg):
    """The text of results/config.json (rule workflow_config)."""
    return json.dumps(cfg, sort_keys=True)


# options of a Snakemake invocation that executes no job (Snakemake decides that after the
# Snakefile is read, so the Snakefile reads it from the command line)
NO_EXECUTION = {"-n", "--dry-run", "--dryrun", "--lint", "--rulegraph", "--dag", "--d3dag",
                "--filegraph", "--list", "-l", "--list-rules", "--list-target-rules", "--summary",
                "-S", "--detailed-summary", "-D", "--list-changes", "--list-params-changes",
                "--list-code-changes", "--list-input-changes", "--report", "--unlock",
                "--cleanup-metadata", "--touch", "-t", "--delete-all-output",
                "--delete-temp-output", "--archive", "--containerize", "--print-compilation",
                "--list-untracked", "--lu", "--generate-unit-tests"}


def executes(argv):
    """Whether this Snakemake process may execute jobs: the main process, and none of
    `NO_EXECUTION` (nor a short-option cluster such as -np) on its command line."""
    if not workflow.is_main_process:
        return False
    for arg in argv[1:]:
        if arg.split("=")[0] in NO_EXECUTION:
            return False
        if arg[:1] == "-" and arg[1:2] != "-" and arg[1:].isalpha() and "n" in arg[1:]:
            return False
    return True


def refresh_job_configs(job_configs, cfg):
    """Rewrite every results/config/<job>.json (and results/config.json) that exists but holds
    another configuration than the job would read now, when this invocation executes jobs
    (`executes`): its jobs then rerun on its newer date, whether or not .snakemake/metadata
    remembers the parameters it was written with (a checkout holding results/ without it, a
    metadata folder removed). A dry run writes nothing, and names those files on standard
    error, since its plan cannot show the reruns they will cause."""
    files = {f"results/config/{job}.json": job_config_text(c) for job, c in job_configs.items()}
    files["results/config.json"] = workflow_config_text(cfg)
    stale = [path for path, text in files.items()
             if Path(path).is_file() and Path(path).read_text() != text + "\n"]
    if not executes(sys.argv):
        for path in stale if workflow.is_main_process else ():
            print(f"{path} holds another configuration than its jobs read now: a run rewrites "
                  "it and reruns them", file=sys.stderr)
        return
    for path in stale:
        write_text(files[path] + "\n", path)
