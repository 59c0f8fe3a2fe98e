# Reproduction workflow for Jayawardana, Ovenden & Cottenden (2017).
#
#   snakemake --cores 2                       # everything (rule all)
#   snakemake --cores 2 results/figure3.png   # one figure and what it needs
#
# Science parameters live in config/config.yaml, checked against config/schema.yaml here,
# before any job; machine settings in profiles/. Each rules/*.smk file appends its final
# outputs to PAPER_OUTPUTS, which rule `all` requests. Each data job reads its configuration
# from a file results/config/<job>.json holding exactly the config entries it reads (rule
# job_config: its params), and lists the project modules it imports as input (rules/code.py),
# because Snakemake does not track imports: so a job reruns when, and only when, its code,
# inputs or parameters change, and no configuration value is ever pasted into a shell command
# (job_config writes each file from its params by a script).

import json
import shlex
import signal

from snakemake.exceptions import WorkflowError

from model.core.config import workflow_config
from model.core.errors import ParameterError

# The configuration is read as `python -m model run --config FILE` reads it
# (model.core.config.workflow_config): the one --configfile, else config/config.yaml, whole and
# alone (never merged into the other), --config KEY=VALUE entries set on top, and checked
# against config/schema.yaml (model.core.config.validate).
try:
    read_config = workflow_config(workflow.config_settings.configfiles,
                                  workflow.config_settings.config, "config/config.yaml")
except ParameterError as err:  # Snakemake's one-line error, without the traceback
    raise WorkflowError(str(err)) from None
config.clear()
config.update(read_config)


report: "rules/report/workflow.rst"


PAPER_OUTPUTS = []
NOTEBOOK_INPUTS = {}  # notebook name -> data and results files it reads
NOTEBOOK_SECTIONS = {}  # notebook name -> config sections it reads
JOB_CONFIGS = {}  # job -> the configuration it reads (results/config/<job>.json)
FIGURE_JOBS = {}  # job -> how results/<job>.csv is drawn (Drawing, rules/common.smk)
DRAWING_RULES = {}  # job -> the rule drawing it: one per paper section (or its variants)


include: "rules/common.smk"


signal.signal(signal.SIGINT, end_jobs_on_interrupt)


include: "rules/codegen.smk"
include: "rules/experiment.smk"
include: "rules/membrane.smk"
include: "rules/foundation.smk"
include: "rules/work_precision.smk"
include: "rules/forensics.smk"
include: "rules/stress.smk"
include: "rules/chart.smk"
include: "rules/notebooks.smk"
include: "rules/docs.smk"


refresh_job_configs(JOB_CONFIGS, config)


rule all:
    input:
        PAPER_OUTPUTS,
    default_target: True


localrules:  # a file of configuration: a fraction of a second, on the submitting node
    job_config,


rule job_config:
    # the configuration of one data job, as a file (see the header)
    output:
        "results/config/{job}.json",
    params:
        cfg=lambda w: job_config_text(JOB_CONFIGS[w.job]),
    wildcard_constraints:
        job="|".join(sorted(JOB_CONFIGS)),
    log:
        "logs/config/{job}.log",
    benchmark:
        "logs/benchmarks/job_config/config/{job}.tsv"
    threads: 1
    conda:
        "envs/paper.yaml"
    script:  # not run: (Snakemake re-reads the whole Snakefile for each run: job, ~4 s; a
        # script job ~1 s, measured), and not shell: (no configuration value in a shell command)
        "rules/scripts/write_params.py"


# The drawings: one job per group of DRAWING_RULES (a paper section, or its variants), each
# drawing results/<job>.png and .pdf from results/<job>.csv by figures/<script>.py
# (FIGURE_JOBS), the title's scene from the data job's configuration file, all in one process
# (python -m figures: a process costs ~1.5 s of start-up, a drawing a fraction of that);
# drawing_entry and drawing_caption: rules/common.smk.
DRAWINGS = {}  # rule -> the jobs it draws
for _job in sorted(FIGURE_JOBS):
    DRAWINGS.setdefault(DRAWING_RULES[_job], []).append(_job)

for _rule, _jobs in DRAWINGS.items():

    rule:
        name:
            _rule
        input:
            data=[f"results/{j}.csv" for j in _jobs],
            code=sorted({"figures/__main__.py",
                         *(c for j in _jobs for c in figure_code(FIGURE_JOBS[j].script))}),
            cfg=sorted({drawing_config(FIGURE_JOBS[j]) for j in _jobs if FIGURE_JOBS[j].config}),
            tables=sorted({p for j in _jobs for _, p in FIGURE_JOBS[j].tables}),
        params:
            drawings=json.dumps([drawing_entry(j) for j in _jobs]),
        output:
            png=[report(f"results/{j}.png", caption=drawing_caption(j),
                        category=FIGURE_JOBS[j].section,
                        subcategory="variants" if j.startswith("variants") else "figures",
                        labels=report_labels(j, "figure"))
                 for j in _jobs],
            pdf=[f"results/{j}.pdf" for j in _jobs],
        log:
            f"logs/figures/{_rule}.log",
        benchmark:
            f"logs/benchmarks/{_rule}/{_rule}.tsv"
        priority: PRIORITY["variants" if _rule.endswith("_variants") else "paper"]
        localrule: True  # seconds, on the submitting node
        conda:
            "envs/paper.yaml"
        threads: 1
        resources:
            mem_mb=1000,
        shell:
            "python -m figures {params.drawings:q} 2> {log:q}"
