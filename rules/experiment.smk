# Section 2.1: Table 1 and Figure 3, from the raw tensometer readings.

EXPERIMENT_CODE = SECTION_CODE["experiment"]
SECTION_2_1 = "Section 2.1: Table 1 and Figure 3"
EXPERIMENT_PRODUCTS = ["table1", "figure3"]
for _name in EXPERIMENT_PRODUCTS:
    product_job(_name, [_name])


rule experiment_data:
    input:
        raw=config["experiment"]["raw_data"],
        code=EXPERIMENT_CODE,
        cfg="results/config/{name}.json",
    output:
        report("results/{name}.csv", caption="report/experiment.rst", category=SECTION_2_1,
               subcategory="data"),
    wildcard_constraints:
        name="|".join(EXPERIMENT_PRODUCTS),
    log:
        "logs/{name}.log",
    benchmark:
        "logs/benchmarks/experiment_data/{name}.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=500,
    shell:
        "python -m model run {wildcards.name} --config {input.cfg:q} --out {output:q} 2> {log:q}"


FIGURE_JOBS["figure3"] = Drawing("figure3", SECTION_2_1, None)

PAPER_OUTPUTS += [f"results/{n}.csv" for n in EXPERIMENT_PRODUCTS]
PAPER_OUTPUTS += ["results/figure3.png", "results/figure3.pdf"]
