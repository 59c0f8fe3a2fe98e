# Section 2.3: the membrane on a rigid surface of revolution, Figures 4-7, the quoted values
# and the sensitivity study: one data job per product, and the same for each variant of
# membrane.variants (the numerics overrides merged by model.membrane.products.variant_config)
# into results/variants/<v>/; each figure drawn by rule figure.

from model.membrane.products import variant_config as membrane_variant_config

MEMBRANE_PRODUCTS = ["figure4", "figure5", "figure6", "figure7", "values", "sensitivity"]
MEMBRANE_FIGURES = ["figure4", "figure5", "figure6", "figure7", "sensitivity"]
MEMBRANE_VARIANTS = sorted(config["membrane"]["variants"])
MEMBRANE_CODE = SECTION_CODE["membrane"]
SECTION_2_3 = "Section 2.3: the membrane on a rigid surface (Figures 4-7)"
MEMBRANE_JOBS = {}  # job -> product
for _name in MEMBRANE_PRODUCTS:
    MEMBRANE_JOBS[_name] = _name
    product_job(_name, [_name])
for _variant in MEMBRANE_VARIANTS:
    for _name in MEMBRANE_FIGURES:
        _job = f"variants/{_variant}/{_name}"
        MEMBRANE_JOBS[_job] = _name
        product_job(_job, [_name], membrane_variant_config(config, _variant))
FIGURE_JOBS.update({job: Drawing(name, SECTION_2_3, job) for job, name in MEMBRANE_JOBS.items()
                    if name != "values"})  # fmt: skip


rule membrane_data:
    input:
        code=MEMBRANE_CODE,
        cfg="results/config/{job}.json",
    params:
        product=lambda w: MEMBRANE_JOBS[w.job],
    output:
        report("results/{job}.csv", caption="report/membrane.rst", category=SECTION_2_3,
               subcategory=lambda w: "data" if w.job in MEMBRANE_PRODUCTS else "variants"),
    wildcard_constraints:
        job="|".join(sorted(MEMBRANE_JOBS)),
    log:
        "logs/{job}.log",
    benchmark:
        "logs/benchmarks/membrane_data/{job}.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    shell:
        "python -m model run {params.product} --config {input.cfg:q} --out {output:q} "
        "2> {log:q}"


rule values_json:
    input:
        data="results/values.csv",
        code=CLI_CODE,
    output:
        "results/values.json",
    log:
        "logs/values_json.log",
    benchmark:
        "logs/benchmarks/values_json/values_json.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=500,
    shell:
        "python -m model json {input.data:q} {output:q} 2> {log:q}"


PAPER_OUTPUTS += [f"results/{n}.csv" for n in MEMBRANE_PRODUCTS] + rules.values_json.output
PAPER_OUTPUTS += [
    f"results/{job}.{ext}"
    for job, name in MEMBRANE_JOBS.items()
    if name != "values"
    for ext in ("csv", "png", "pdf")
]

NOTEBOOK_SECTIONS["04_membrane_results"] = ("membrane",)
NOTEBOOK_INPUTS["04_membrane_results"] = [
    *MEMBRANE_CODE,
    "figures/common.py",
    *[f"figures/{n}.py" for n in MEMBRANE_FIGURES],
    *[f"results/{job}.csv" for job in MEMBRANE_JOBS],
]
