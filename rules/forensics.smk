# Which computation gives the paper's Figures 6, 7 and 10 (results/forensics/): Figure 7's
# scenes with every reading of the tangential operator and each closure (Section 2.3), and the
# readings of the Section 3.3 surface measures and grid over Figure 9's a0 sweep. Each data
# job runs its independent solves on MODEL_WORKERS = threads processes, one BLAS thread each:
# one by default (`--set-threads forensics_data=N` for more). With two on 2 cores the membrane
# job used 1.55 cores and the foundation job 1.07, and neither could start until both cores
# were free while single-threaded jobs kept one busy: a fresh reproduction's Snakemake took
# 738 s, 423 s of them with one job running; single-threaded, and the grid study too, 633 s
# (2026-12-22). `snakemake --cores 2 forensics` makes them all.

SECTION_FORENSICS = "Which computation gives the paper's Figures 6, 7 and 10"
FORENSICS = {"membrane": ["forensics/membrane", "forensics/membrane_summary"],
             "foundation": ["forensics/foundation", "forensics/foundation_summary"]}  # fmt: skip
# the foundation's reads Figure 9's solves from the fields of the Figures 9-10 job
# (model.foundation.forensics.figure_solve), and those of the sweep's ends on the grid study's
# grids from the grid study's table (grid_study_solves), instead of solving them again
_FOUNDATION_READINGS = {**config["forensics"]["foundation"],
                        "grid_study_table": "results/foundation_grid_study.csv"}
FORENSICS_VALUES = {"membrane": config, "foundation": {
    **FOUNDATION_VALUES, "forensics": {**config["forensics"], "foundation": _FOUNDATION_READINGS}}}
FORENSICS_INPUTS = {"membrane": [], "foundation": ["results/fields/figure9",
                                                   "results/foundation_grid_study.csv"]}
for _section, _products in FORENSICS.items():
    product_job(f"forensics/{_section}", _products, FORENSICS_VALUES[_section])
FIGURE_JOBS["forensics/membrane"] = Drawing(  # the readings that reproduce, the paper's criteria
    "forensics_membrane", SECTION_FORENSICS, None,
    (("summary", "results/forensics/membrane_summary.csv"),
     ("job", "results/config/forensics/membrane.json")))  # fmt: skip
DRAWING_RULES["forensics/membrane"] = "figures_forensics"


rule forensics_data:
    input:
        code=lambda w: SECTION_CODE[f"forensics_{w.section}"],
        cfg="results/config/forensics/{section}.json",
        solves=lambda w: FORENSICS_INPUTS[w.section],
    params:
        products=lambda w: " ".join(FORENSICS[w.section]),
    output:
        table=report("results/forensics/{section}.csv", caption="report/forensics.rst",
                     category=SECTION_FORENSICS, subcategory="data",
                     labels=report_labels("forensics/{section}")),
        summary=report("results/forensics/{section}_summary.csv",
                       caption="report/forensics.rst", category=SECTION_FORENSICS,
                       subcategory="summaries",
                       labels=report_labels("forensics/{section}_summary")),
    wildcard_constraints:
        section="|".join(FORENSICS),
    log:
        "logs/forensics/{section}.log",
    benchmark:
        "logs/benchmarks/forensics_data/forensics/{section}.tsv"
    priority: lambda w: PRIORITY["chain" if w.section == "foundation" else "after"]
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=lambda w: 3000 if w.section == "membrane" else 6000,
    shell:
        "OPENBLAS_NUM_THREADS=1 MODEL_WORKERS={threads} python -m model run {params.products} "
        "--config {input.cfg:q} --out {output.table:q} --out {output.summary:q} 2> {log:q}"


FORENSICS_OUTPUTS = [
    *[f"results/forensics/{s}{tail}.csv" for s in FORENSICS for tail in ("", "_summary")],
    "results/forensics/membrane.png",
    "results/forensics/membrane.pdf",
]


rule forensics:
    input:
        FORENSICS_OUTPUTS,


PAPER_OUTPUTS += FORENSICS_OUTPUTS
NOTEBOOK_INPUTS["04_membrane_results"] += ["results/forensics/membrane.csv",
                                           "results/forensics/membrane_summary.csv",
                                           "figures/forensics_membrane.py"]  # fmt: skip
NOTEBOOK_INPUTS["05_foundation_results"] += ["results/forensics/foundation.csv",
                                             "results/forensics/foundation_summary.csv"]
