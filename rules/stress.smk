# The stability stress suite: results/stress/{membrane,foundation}.csv, one data job per
# section (model/membrane/stress.py, model/foundation/stress.py), every parameter swept to its
# extremes (config `stress`). Part of rule all, after the paper's outputs (priority), and
# `snakemake --cores 2 stress` alone. OPENBLAS_NUM_THREADS = threads, as in foundation.smk.

STRESS_SECTIONS = ["membrane", "foundation"]
for _section in STRESS_SECTIONS:
    product_job(f"stress/{_section}", [f"stress/{_section}"])


rule stress_data:
    input:
        code=lambda w: SECTION_CODE[w.section],
        cfg="results/config/stress/{section}.json",
    output:
        report("results/stress/{section}.csv", caption="report/stress.rst",
               category="Stability stress suite", subcategory="data",
               labels=report_labels("stress/{section}")),
    wildcard_constraints:
        section="|".join(STRESS_SECTIONS),
    log:
        "logs/stress/{section}.log",
    benchmark:
        "logs/benchmarks/stress_data/stress/{section}.tsv"
    conda:
        "../envs/paper.yaml"
    priority: PRIORITY["after"]
    threads: 1
    resources:
        mem_mb=2000,  # measured max RSS: 1.24 GB (membrane), 0.69 GB (foundation), 2026-12-22
    shell:
        "OPENBLAS_NUM_THREADS={threads} python -m model run stress/{wildcards.section} "
        "--config {input.cfg:q} --out {output:q} 2> {log:q}"


rule stress:
    input:
        expand("results/stress/{section}.csv", section=STRESS_SECTIONS),


localrules:
    stress,


PAPER_OUTPUTS += rules.stress.input
NOTEBOOK_INPUTS["04_membrane_results"].append("results/stress/membrane.csv")
NOTEBOOK_INPUTS["05_foundation_results"].append("results/stress/foundation.csv")
