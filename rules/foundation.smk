# Section 3.3: the shell-membrane on the elastic foundation with static friction, Figures 8-10
# and the grid-refinement study (engineer S). One data rule and one drawing rule per figure.
# OPENBLAS_NUM_THREADS = threads: the dense LU of the reduced system must not oversubscribe
# the cores when two rules run at once.

FOUNDATION_FIGURES = ["figure8", "figure9", "figure10"]
FOUNDATION_CODE = [
    "model/__main__.py",
    "model/products.py",
    "model/validation.py",
    "model/fd.py",
    "model/operator.py",
    "model/foundation.py",
    "model/contact.py",
    "model/foundation_results.py",
    "derivations/jet.py",
    "model/generated/foundation.py",
    "model/generated/shell_bonded_derived.py",
    "model/generated/shell_limiting_derived.py",
]


rule foundation_data:
    input:
        code=FOUNDATION_CODE,
    params:
        # the foundation section, with the directory for the per-scene fields
        cfg=lambda w: json.dumps(
            {"foundation": {**config["foundation"], "fields_dir": f"results/fields/{w.name}"}},
            sort_keys=True,
        ),
    output:
        csv="results/{name}.csv",
        fields=directory("results/fields/{name}"),
    wildcard_constraints:
        name="|".join(FOUNDATION_FIGURES),
    log:
        "logs/{name}.log",
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=3000,
    shell:
        "OPENBLAS_NUM_THREADS={threads} python -m model run {wildcards.name} "
        "--config-json '{params.cfg}' --out {output.csv} 2> {log}"


rule foundation_figure:
    input:
        data="results/{name}.csv",
        code=["figures/{name}.py", "figures/figure8.py", "figures/style.py"],
    output:
        png="results/{name}.png",
        pdf="results/{name}.pdf",
    wildcard_constraints:
        name="|".join(FOUNDATION_FIGURES),
    log:
        "logs/{name}_figure.log",
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=1000,
    shell:
        "python -m figures.{wildcards.name} {input.data} {output.png} {output.pdf} 2> {log}"


rule foundation_grid_study:
    input:
        code=FOUNDATION_CODE + ["benchmarks/foundation_grid_study.py"],
    params:
        cfg=section_json("foundation"),
    output:
        "results/foundation_grid_study.csv",
    log:
        "logs/foundation_grid_study.log",
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=6000,
    shell:
        "OPENBLAS_NUM_THREADS={threads} python benchmarks/foundation_grid_study.py "
        "--config-json '{params.cfg}' --out {output} 2> {log}"


PAPER_OUTPUTS += [
    f"results/{name}.{ext}" for name in FOUNDATION_FIGURES for ext in ("csv", "png", "pdf")
] + ["results/foundation_grid_study.csv"]

NOTEBOOK_SECTIONS["05_foundation_results"] = ("foundation",)
NOTEBOOK_INPUTS["05_foundation_results"] = [
    *FOUNDATION_CODE,
    *[f"figures/{name}.py" for name in FOUNDATION_FIGURES],
    "figures/style.py",
    *[f"results/{name}.csv" for name in FOUNDATION_FIGURES],
    "results/fields/figure8",
    "results/foundation_grid_study.csv",
]
