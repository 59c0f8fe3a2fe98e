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

from snakemake.utils import validate

from model.core.config import check_finite

configfile: "config/config.yaml"


validate(config, "config/schema.yaml")
check_finite(config)


report: "rules/report/workflow.rst"


PAPER_OUTPUTS = []
NOTEBOOK_INPUTS = {}  # notebook name -> data and results files it reads
NOTEBOOK_SECTIONS = {}  # notebook name -> config sections it reads
JOB_CONFIGS = {}  # job -> the configuration it reads (results/config/<job>.json)
FIGURE_JOBS = {}  # job -> how rule figure draws results/<job>.csv (Drawing, rules/common.smk)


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


rule all:
    input:
        PAPER_OUTPUTS,
    default_target: True


localrules:  # a file of configuration, and the drawings: seconds each, on the submitting node
    job_config,
    figure,


rule job_config:
    # the configuration of one data job, as a file (see the header)
    output:
        "results/config/{job}.json",
    params:
        cfg=lambda w: json.dumps(JOB_CONFIGS[w.job], indent=1, sort_keys=True),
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


rule figure:
    # results/<job>.png and .pdf from results/<job>.csv by figures/<script>.py (FIGURE_JOBS),
    # the title's scene from the data job's configuration file
    input:
        data="results/{job}.csv",
        code=lambda w: figure_code(FIGURE_JOBS[w.job].script),
        cfg=lambda w: [drawing_config(FIGURE_JOBS[w.job])] if FIGURE_JOBS[w.job].config else [],
        tables=lambda w: [path for _, path in FIGURE_JOBS[w.job].tables],
    params:
        script=lambda w: FIGURE_JOBS[w.job].script,
        config=lambda w: shlex.join(["--config", drawing_config(FIGURE_JOBS[w.job])])
        if FIGURE_JOBS[w.job].config else "",
        tables=lambda w: shlex.join(f"--table={k}={p}" for k, p in FIGURE_JOBS[w.job].tables),
    output:
        png=report("results/{job}.png", caption="rules/report/figure.rst",
                   category=lambda w: FIGURE_JOBS[w.job].section, subcategory="figures",
                   labels=report_labels("{job}", "figure")),
        pdf="results/{job}.pdf",
    wildcard_constraints:
        job="|".join(sorted(FIGURE_JOBS)),
    log:
        "logs/{job}_figure.log",
    benchmark:
        "logs/benchmarks/figure/{job}_figure.tsv"
    conda:
        "envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=1000,
    shell:
        "python -m figures.{params.script} {input.data:q} {output.png:q} {output.pdf:q} "
        "{params.config} {params.tables} 2> {log:q}"
