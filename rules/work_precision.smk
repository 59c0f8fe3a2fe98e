# Run time against error (Sections 2.3 and 3.3): benchmarks/work_precision.py, one job per
# section, single-threaded, drawn with the other drawings. Timings of the machine, so
# benchmark data, outside the default run: `snakemake --cores 2 benchmarks`. The tables of
# its latest run on this project's machine are committed (benchmarks/results/work_precision/,
# with the machine and the BLAS kernels in every row); the notebooks read them, or a fresh
# run's results/work_precision/ where there is one. Its error columns are regressed on the
# small configuration (tests/test_work_precision.py).

WORK_PRECISION = ["membrane", "foundation"]
for _section in WORK_PRECISION:
    JOB_CONFIGS[f"work_precision/{_section}"] = {
        _section: config[_section],
        "work_precision": config["work_precision"],
    }
    FIGURE_JOBS[f"work_precision/{_section}"] = Drawing(
        "work_precision", "Work against precision", None
    )
    DRAWING_RULES[f"work_precision/{_section}"] = "figures_work_precision"


rule work_precision_data:
    input:
        code=lambda w: SECTION_CODE[w.section] + ["benchmarks/work_precision.py"],
        cfg="results/config/work_precision/{section}.json",
    output:
        report("results/work_precision/{section}.csv", caption="report/work_precision.rst",
               category="Work against precision", subcategory="data",
               labels=report_labels("work_precision/{section}")),
    wildcard_constraints:
        section="|".join(WORK_PRECISION),
    log:
        "logs/work_precision/{section}.log",
    benchmark:
        "logs/benchmarks/work_precision_data/work_precision/{section}.tsv"
    priority: PRIORITY["after"]
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=4000,
    shell:
        "OPENBLAS_NUM_THREADS=1 python benchmarks/work_precision.py {wildcards.section} "
        "--config {input.cfg:q} --out {output:q} 2> {log:q}"


rule benchmarks:
    input:
        [f"results/work_precision/{s}.{ext}" for s in WORK_PRECISION for ext in ("csv", "png", "pdf")],


localrules:
    benchmarks,


NOTEBOOK_INPUTS["04_membrane_results"] += ["figures/work_precision.py",
                                           "benchmarks/results/work_precision/membrane.csv"]
NOTEBOOK_INPUTS["05_foundation_results"] += ["figures/work_precision.py",
                                             "benchmarks/results/work_precision/foundation.csv"]
