# The correction chart nu_F / mu_capstan (results/chart/; model/membrane/chart.py): per arc of
# contact (config chart.arcs_deg), the nodes of chart.level cut into chunks of chunk_size
# nodes, one job each (chart_chunk), merged per arc (chart_merge); the interpolation error
# measured at the holdouts (chart_error) and the picture (chart_figure, drawn locally).
# `snakemake --cores 2 chart` makes it all; in rule all after the paper's outputs (priority).

import re

from model.membrane.job_layout import arc_name, chart_config, chunk_count

CHART_ARCS = {arc_name(a): a for a in config["chart"]["arcs_deg"]}  # file name -> degrees
CHART_CHUNKS = chunk_count(config)  # per arc
CHART_CODE = SECTION_CODE["membrane"]
SECTION_CHART = "Correction chart: nu_F / mu_capstan of the membrane model"
for _name, _arc in CHART_ARCS.items():
    product_job(f"chart/arc{_name}", ["chart/nodes"], chart_config(config, [_arc]))
product_job("chart/interpolation_error", ["chart/interpolation_error"],
            chart_config(config, config["chart"]["arcs_deg"]))
CHART_TABLES = [f"results/chart/arc{name}.csv" for name in CHART_ARCS]
CHART_DEG = "|".join(re.escape(name) for name in CHART_ARCS)


rule chart_chunk:
    input:
        code=CHART_CODE,
        cfg="results/config/chart/arc{deg}.json",
    output:
        "results/chart/chunks/arc{deg}_{i}.csv",
    wildcard_constraints:
        deg=CHART_DEG,
        i=r"\d+",
    log:
        "logs/chart/chunks/arc{deg}_{i}.log",
    benchmark:
        "logs/benchmarks/chart_chunk/arc{deg}_{i}.tsv"
    conda:
        "../envs/paper.yaml"
    priority: PRIORITY["after"]
    threads: 1
    resources:
        mem_mb=2000,
    shell:
        "OPENBLAS_NUM_THREADS={threads} python -m model chart-chunk {wildcards.deg:q} "
        "{wildcards.i:q} --config {input.cfg:q} --out {output:q} 2> {log:q}"


rule chart_merge:
    input:
        code=CHART_CODE,
        cfg="results/config/chart/arc{deg}.json",
        chunks=expand("results/chart/chunks/arc{{deg}}_{i}.csv", i=range(CHART_CHUNKS)),
    output:
        report("results/chart/arc{deg}.csv", caption="report/chart.rst",
               category=SECTION_CHART, subcategory="data",
               labels=report_labels("chart/arc{deg}")),
    wildcard_constraints:
        deg=CHART_DEG,
    log:
        "logs/chart/arc{deg}.log",
    benchmark:
        "logs/benchmarks/chart_merge/arc{deg}.tsv"
    conda:
        "../envs/paper.yaml"
    priority: PRIORITY["after"]
    threads: 1
    resources:
        mem_mb=1000,
    shell:
        "python -m model chart-merge {wildcards.deg:q} {input.chunks:q} --config {input.cfg:q} "
        "--out {output:q} 2> {log:q}"


rule chart_error:
    input:
        code=CHART_CODE,
        cfg="results/config/chart/interpolation_error.json",
        charts=CHART_TABLES,
    output:
        report("results/chart/interpolation_error.csv", caption="report/chart.rst",
               category=SECTION_CHART, subcategory="data",
               labels=report_labels("chart/interpolation_error")),
    log:
        "logs/chart/interpolation_error.log",
    benchmark:
        "logs/benchmarks/chart_error/interpolation_error.tsv"
    conda:
        "../envs/paper.yaml"
    priority: PRIORITY["after"]
    threads: 1
    resources:
        mem_mb=2000,
    shell:
        "OPENBLAS_NUM_THREADS={threads} python -m model chart-error {input.charts:q} "
        "--config {input.cfg:q} --out {output:q} 2> {log:q}"


rule chart_figure:
    input:
        error="results/chart/interpolation_error.csv",
        charts=CHART_TABLES,
        code=[*figure_code("chart"), *CHART_CODE],
    output:
        png=report("results/chart/chart.png", caption="report/chart.rst",
                   category=SECTION_CHART, subcategory="figures",
                   labels=report_labels("chart/chart", "figure")),
        pdf="results/chart/chart.pdf",
    log:
        "logs/chart/chart_figure.log",
    benchmark:
        "logs/benchmarks/chart_figure/chart.tsv"
    conda:
        "../envs/paper.yaml"
    priority: PRIORITY["after"]
    threads: 1
    resources:
        mem_mb=1000,
    shell:
        "python -m figures.chart {input.error:q} {input.charts:q} "
        "--out {output.png:q} {output.pdf:q} 2> {log:q}"


rule chart:
    input:
        CHART_TABLES,
        "results/chart/interpolation_error.csv",
        "results/chart/chart.png",
        "results/chart/chart.pdf",


localrules:
    chart,
    chart_figure,


PAPER_OUTPUTS += rules.chart.input
NOTEBOOK_INPUTS["04_membrane_results"] += [*rules.chart.input, *figure_code("chart")]
