# Section 3.3: the shell-membrane on the elastic foundation with static friction, Figures 8-10
# and the grid-refinement study. Data: one job for Figure 8, one for Figures 9 and 10 together
# (the same scenes, solved once); the figures drawn in one job (figures_3_3).
# OPENBLAS_NUM_THREADS = threads: the dense LU of the reduced system must not oversubscribe
# the cores when two jobs run at once.

from model.foundation.job_layout import grid_study_jobs
from model.foundation.job_layout import job_name as grid_study_job_name

FOUNDATION_FIGURES = ["figure8", "figure9", "figure10"]
FOUNDATION_CODE = SECTION_CODE["foundation"]
SECTION_3_3 = "Section 3.3: the shell-membrane on an elastic foundation (Figures 8-10)"
# the per-scene fields go to results/fields/<figure>/ ("{figure}": the figure's name)
FOUNDATION_VALUES = {**config, "foundation": {**config["foundation"],
                                              "fields_dir": "results/fields/{figure}"}}  # fmt: skip
product_job("figure8", ["figure8"], FOUNDATION_VALUES)
product_job("figure9_figure10", ["figure9", "figure10"], FOUNDATION_VALUES)
JOB_CONFIGS["foundation_grid_study"] = {"foundation": config["foundation"]}
FIGURE_JOBS.update({name: Drawing(name, SECTION_3_3, "figure8" if name == "figure8"
                                   else "figure9_figure10",
                                   (("grid_study", "results/foundation_grid_study.csv"),))
                    for name in FOUNDATION_FIGURES})  # the grid errors they draw
DRAWING_RULES.update({name: "figures_3_3" for name in FOUNDATION_FIGURES})


rule foundation_data:
    # Figure 8 (the Ē scan)
    input:
        code=FOUNDATION_CODE,
        cfg="results/config/figure8.json",
    output:
        csv=report("results/figure8.csv", caption="report/foundation.rst", category=SECTION_3_3,
                   subcategory="data", labels=report_labels("figure8")),
        fields=directory("results/fields/figure8"),
    log:
        "logs/figure8.log",
    benchmark:
        "logs/benchmarks/foundation_data/figure8.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=3000,
    shell:
        "OPENBLAS_NUM_THREADS={threads} python -m model run figure8 --config {input.cfg:q} "
        "--out {output.csv:q} 2> {log:q}"


rule foundation_data_a0:
    # Figures 9 and 10 (the a0 scans) in one process: their scenes coincide, and each scene
    # is solved once (model.foundation.contact.solve_scene memoises it).
    input:
        code=FOUNDATION_CODE,
        cfg="results/config/figure9_figure10.json",
    output:
        csv9=report("results/figure9.csv", caption="report/foundation.rst",
                    category=SECTION_3_3, subcategory="data", labels=report_labels("figure9")),
        csv10=report("results/figure10.csv", caption="report/foundation.rst",
                     category=SECTION_3_3, subcategory="data", labels=report_labels("figure10")),
        fields9=directory("results/fields/figure9"),
        fields10=directory("results/fields/figure10"),
    log:
        "logs/figure9_figure10.log",
    benchmark:
        "logs/benchmarks/foundation_data_a0/figure9_figure10.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=3000,
    shell:
        "OPENBLAS_NUM_THREADS={threads} python -m model run figure9 figure10 "
        "--config {input.cfg:q} --out {output.csv9:q} --out {output.csv10:q} 2> {log:q}"


# The grid study: one job per run of figures whose study scenes share the foundation (their mode
# responses computed once: model.foundation.job_layout), the jobs side by side, the longest
# first, their tables joined in the configuration's order
GRID_STUDY_JOBS = {grid_study_job_name(f): f for f in grid_study_jobs(config["foundation"])}
_SOLVES = {job: sum(len(g) for f in figures for g in config["foundation"]["grid_study"][f].values())
           for job, figures in GRID_STUDY_JOBS.items()}  # fmt: skip
# PRIORITY["grid_study"] for the job with the most solves, one less for each next (at most
# three figures, config/schema.yaml: still above the variants): the longest first
GRID_STUDY_PRIORITY = {job: PRIORITY["grid_study"] - i for i, job in enumerate(
    sorted(GRID_STUDY_JOBS, key=lambda job: -_SOLVES[job]))}  # fmt: skip
for _job, _figures in GRID_STUDY_JOBS.items():
    JOB_CONFIGS[f"grid_study/{_job}"] = {"foundation": {**config["foundation"], "grid_study": {
        f: config["foundation"]["grid_study"][f] for f in _figures}}}  # fmt: skip


rule foundation_grid_study_part:
    input:
        code=FOUNDATION_CODE + ["benchmarks/foundation_grid_study.py"],
        cfg="results/config/grid_study/{part}.json",
    params:
        figures=lambda w: ",".join(GRID_STUDY_JOBS[w.part]),
    output:
        temp("results/grid_study/{part}.csv"),
    wildcard_constraints:
        part="|".join(GRID_STUDY_JOBS),
    log:
        "logs/grid_study/{part}.log",
    benchmark:
        "logs/benchmarks/foundation_grid_study_part/{part}.tsv"
    priority: lambda w: GRID_STUDY_PRIORITY[w.part]
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=3000,  # measured max RSS of the whole study on one job: 2.2 GB (x to n_x = 32)
    shell:
        "OPENBLAS_NUM_THREADS={threads} python benchmarks/foundation_grid_study.py "
        "--config {input.cfg:q} --figures {params.figures:q} --out {output:q} 2> {log:q}"


rule foundation_grid_study:
    input:
        parts=[f"results/grid_study/{job}.csv" for job in GRID_STUDY_JOBS],
        code=[*CLI_CODE, "benchmarks/foundation_grid_study.py"],
    output:
        report("results/foundation_grid_study.csv", caption="report/grid_study.rst",
               category=SECTION_3_3, subcategory="grid study",
               labels=report_labels("foundation_grid_study")),
    log:
        "logs/foundation_grid_study.log",
    benchmark:
        "logs/benchmarks/foundation_grid_study/foundation_grid_study.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=1000,
    shell:
        "python benchmarks/foundation_grid_study.py --merge {input.parts:q} --out {output:q} "
        "2> {log:q}"


PAPER_OUTPUTS += [
    f"results/{name}.{ext}" for name in FOUNDATION_FIGURES for ext in ("csv", "png", "pdf")
] + ["results/foundation_grid_study.csv"]

NOTEBOOK_SECTIONS["05_foundation_results"] = ("foundation",)
NOTEBOOK_INPUTS["05_foundation_results"] = [
    *FOUNDATION_CODE,
    *[f"figures/{name}.py" for name in FOUNDATION_FIGURES],
    "figures/common.py",
    *[f"results/{name}.csv" for name in FOUNDATION_FIGURES],
    "results/fields/figure8",
    "results/foundation_grid_study.csv",
]
