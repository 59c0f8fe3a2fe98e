# Section 2.3: the membrane on a rigid surface of revolution, Figures 4-7, the quoted values
# and the sensitivity study: one data job per product, and the same for each variant of
# membrane.variants (the numerics overrides merged by model.membrane.job_layout.variant_config)
# into results/variants/<v>/; the figures drawn in one job, the variants' in another.

from model.membrane.job_layout import variant_config as membrane_variant_config

MEMBRANE_PRODUCTS = ["figure4", "figure5", "figure6", "figure7", "values", "sensitivity"]
MEMBRANE_FIGURES = ["figure4", "figure5", "figure6", "figure7", "sensitivity"]
MEMBRANE_VARIANTS = sorted(config["membrane"]["variants"])
MEMBRANE_CODE = SECTION_CODE["membrane"]
SECTION_2_3 = "Section 2.3: the membrane on a rigid surface (Figures 4-7)"
CURVATURE = ("figure7", "figure6")  # one job: Figure 6's scenes are Figure 7's, solved once
MEMBRANE_JOBS = {}  # job -> product (figure6, figure7: the data job "<prefix>figure6_figure7")
CURVATURE_JOBS = {}  # prefix ("" or "variants/<v>/") -> the rule computing its Figures 6, 7
for _prefix, _values, _rule in [
    ("", config, "membrane_curvature_data"),
    *[(f"variants/{_v}/", membrane_variant_config(config, _v), f"membrane_curvature_data_{_v}")
      for _v in MEMBRANE_VARIANTS],
]:
    for _name in MEMBRANE_PRODUCTS if not _prefix else MEMBRANE_FIGURES:
        MEMBRANE_JOBS[f"{_prefix}{_name}"] = _name
        if _name not in CURVATURE:
            product_job(f"{_prefix}{_name}", [_name], _values)
    product_job(f"{_prefix}figure6_figure7", list(CURVATURE), _values)
    CURVATURE_JOBS[_prefix] = _rule
FIGURE_JOBS.update({
    job: Drawing(name, SECTION_2_3, job.replace(name, "figure6_figure7") if name in CURVATURE
                 else job)
    for job, name in MEMBRANE_JOBS.items() if name != "values"})  # fmt: skip
DRAWING_RULES.update({job: "figures_2_3_variants" if job.startswith("variants/") else "figures_2_3"
                      for job in FIGURE_JOBS if job in MEMBRANE_JOBS})  # fmt: skip


rule membrane_data:
    input:
        code=MEMBRANE_CODE,
        cfg="results/config/{job}.json",
    params:
        product=lambda w: MEMBRANE_JOBS[w.job],
    output:
        report("results/{job}.csv", caption="report/membrane.rst", category=SECTION_2_3,
               subcategory=lambda w: "data" if w.job in MEMBRANE_PRODUCTS else "variants",
               labels=report_labels("{job}")),
    wildcard_constraints:
        job="|".join(sorted(j for j, n in MEMBRANE_JOBS.items() if n not in CURVATURE)),
    log:
        "logs/{job}.log",
    benchmark:
        "logs/benchmarks/membrane_data/{job}.tsv"
    priority: lambda w: PRIORITY["variants" if w.job.startswith("variants/") else "paper"]
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    shell:
        "python -m model run {params.product} --config {input.cfg:q} --out {output:q} "
        "2> {log:q}"


for _prefix, _rule in CURVATURE_JOBS.items():

    rule:
        # Figures 7 and 6 in one process: one scan (model.membrane.products.curvature_scan)
        name:
            _rule
        input:
            code=MEMBRANE_CODE,
            cfg=f"results/config/{_prefix}figure6_figure7.json",
        output:
            fig7=report(f"results/{_prefix}figure7.csv", caption="report/membrane_curvature.rst",
                        category=SECTION_2_3, subcategory="variants" if _prefix else "data",
                        labels=report_labels(f"{_prefix}figure7")),
            fig6=report(f"results/{_prefix}figure6.csv", caption="report/membrane_curvature.rst",
                        category=SECTION_2_3, subcategory="variants" if _prefix else "data",
                        labels=report_labels(f"{_prefix}figure6")),
        log:
            f"logs/{_prefix}figure6_figure7.log",
        benchmark:
            f"logs/benchmarks/{_rule}/figure6_figure7.tsv"
        priority: PRIORITY["variants" if _prefix else "paper"]
        conda:
            "../envs/paper.yaml"
        threads: 1
        resources:
            mem_mb=2000,
        shell:
            "python -m model run figure7 figure6 --config {input.cfg:q} --out {output.fig7:q} "
            "--out {output.fig6:q} 2> {log:q}"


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
