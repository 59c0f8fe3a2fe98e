# Section 2.1: Table 1 and Figure 3, from the raw tensometer readings; Table 1 under the belt
# equation with the fabric's weight (table1_extended, which imports the membrane code).

EXPERIMENT_CODE = SECTION_CODE["experiment"]
SECTION_2_1 = "Section 2.1: Table 1 and Figure 3"
EXPERIMENT_PRODUCTS = ["table1", "figure3", "table1_extended"]
EXPERIMENT_CODES = {"table1": EXPERIMENT_CODE, "figure3": EXPERIMENT_CODE,
                    "table1_extended": SECTION_CODE["experiment_extended"]}
for _name in EXPERIMENT_PRODUCTS:
    product_job(_name, [_name])


rule experiment_data:
    input:
        raw=config["experiment"]["raw_data"],
        code=lambda w: EXPERIMENT_CODES[w.name],
        cfg="results/config/{name}.json",
    output:
        report("results/{name}.csv", caption="report/experiment.rst", category=SECTION_2_1,
               subcategory="data", labels=report_labels("{name}")),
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
FIGURE_JOBS["table1_extended"] = Drawing("table1_extended", SECTION_2_1, None)
DRAWING_RULES.update(figure3="figures_2_1", table1_extended="figures_2_1")

PAPER_OUTPUTS += [f"results/{n}.csv" for n in EXPERIMENT_PRODUCTS]
PAPER_OUTPUTS += [f"results/{n}.{ext}" for n in ("figure3", "table1_extended")
                  for ext in ("png", "pdf")]
