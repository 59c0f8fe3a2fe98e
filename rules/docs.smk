# The documentation site: `snakemake --cores 2 docs` -> results/site/index.html (Sphinx with
# MyST-NB, docs/). The front page judges each claim of the paper against results/; one page
# per executed notebook (rules/notebooks.smk), the errata, the design decisions, the
# performance page drawn from benchmark data, the guides of docs/pages/ and the workflow's
# rule graph. Every page states the commit, the configuration hash and the date of the results
# it reads. Rule notebook_reader_copy fills the site's values into each executed notebook for
# any notebook viewer (results/notebooks/NN_*.ipynb).

import glob

SITE_CODE = [
    *package_code("docs"),
    *INPUT_CHECKS,
    *SECTION_CODE["experiment_extended"], *SECTION_CODE["foundation"],  # the API page's docstrings
    "model/core/grid_error.py",  # the claims' grid errors
    "figures/__init__.py",
    "figures/reading_names.py",  # the claims' readings in words
    *sorted(glob.glob("docs/pages/*.md")),
    "docs/_static/site.css",
    "docs/decisions.yaml",
    "paper/errata.md",
    *sorted(glob.glob("paper/errata.d/*.md")),
    "figures/work_precision.py",
    "benchmarks/fresh_clone.py",
    # the performance page's committed benchmark data, where it exists
    *sorted(glob.glob("benchmarks/history/*.csv")),
    *sorted(glob.glob("benchmarks/results/**/*.csv", recursive=True)),
]
FRONT_PAGE_READS = [
    "results/values.json",
    "results/table1.csv",
    "results/table1_extended.csv",
    *[f"results/{n}.csv" for n in ("figure3", *MEMBRANE_FIGURES, *FOUNDATION_FIGURES)],
    *[f"results/variants/{v}/{n}.csv" for v in MEMBRANE_VARIANTS for n in MEMBRANE_FIGURES],
    "results/foundation_grid_study.csv",
    "results/forensics/membrane_summary.csv",  # the readings behind Figures 6-7's verdicts
    "results/forensics/foundation_summary.csv",  # the robustness of Section 3.3's trends
]
# what the errata's and the performance page's numbers are read from, besides the front page's
# (the performance page also draws results/work_precision/ where a `snakemake benchmarks` run
# left it: benchmark data, outside the default run, so not an input)
ERRATA_READS = [
    *[f"results/forensics/{n}.csv" for n in ("membrane", "membrane_summary", "foundation",
                                              "foundation_summary")],
    *[f"results/stress/{n}.csv" for n in ("membrane", "foundation")],
]
SITE_READS = sorted(set(FRONT_PAGE_READS + ERRATA_READS))
FIGURES_PNG = [f"results/{n}.png" for n in ("figure3", "table1_extended", *MEMBRANE_FIGURES,
                                            *FOUNDATION_FIGURES)] + [
               "results/forensics/membrane.png"]  # linked from the claims (docs.build copies it)


# page name -> the results files it shows (for its provenance line)
SITE_PAGES = {
    "index": FRONT_PAGE_READS,
    "workflow": ["results/rulegraph.svg"],
    "errata": SITE_READS,
    "api": [],
    "design": [],
    "performance": [*(f"results/stress/{n}.csv" for n in ("membrane", "foundation")),
                    *sorted(glob.glob("benchmarks/results/work_precision/*.csv"))],
    **{
        name: [*(p for p in NOTEBOOK_INPUTS.get(name, []) if p.startswith("results/")),
               f"results/notebooks/executed/{name}.ipynb"]
        for name in NOTEBOOKS
    },
}  # fmt: skip


rule workflow_config:
    # the configuration the workflow ran with, for the notebooks' pages and the site
    params:
        cfg=workflow_config_text(config),
    output:
        "results/config.json",
    log:
        "logs/workflow_config.log",
    benchmark:
        "logs/benchmarks/workflow_config/workflow_config.tsv"
    threads: 1
    resources:
        mem_mb=200,
    conda:
        "../envs/paper.yaml"
    script:
        "scripts/write_params.py"


rule rulegraph:
    input:
        workflow=["Snakefile", *sorted(glob.glob("rules/*.smk"))],
        config="results/config.json",
    output:
        "results/rulegraph.svg",
    log:
        "logs/rulegraph.log",
    benchmark:
        "logs/benchmarks/rulegraph/rulegraph.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=1000,
    shell:
        "command -v dot > /dev/null || {{ echo 'graphviz (dot) is missing: "
        "bash scripts/install-system-packages' > {log}; exit 1; }}; "
        "snakemake all docs --nolock --rulegraph dot --configfile {input.config} 2> {log} "
        "| dot -Tsvg > {output} 2>> {log}"


rule docs:
    input:
        notebooks=expand("results/notebooks/executed/{name}.ipynb", name=NOTEBOOKS),
        reads=SITE_READS,
        figures=FIGURES_PNG,
        rulegraph="results/rulegraph.svg",
        config="results/config.json",
        code=SITE_CODE,
    params:
        pages=json.dumps(SITE_PAGES, sort_keys=True),
    output:
        directory("results/site"),
    log:
        "logs/docs.log",
    benchmark:
        "logs/benchmarks/docs/docs.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    shell:
        "python -m docs.build --results results --notebooks results/notebooks/executed "
        "--logs logs --rulegraph {input.rulegraph} --config {input.config} "
        "--pages-json {params.pages:q} --out {output} > {log} 2>&1"


rule notebook_reader_copy:
    # the executed notebook with the site's values filled into its markdown (docs/reader_copy.py)
    input:
        notebook="results/notebooks/executed/{name}.ipynb",
        reads=SITE_READS,
        config="results/config.json",
        code=[*package_code("docs"), *INPUT_CHECKS],
    output:
        "results/notebooks/{name}.ipynb",
    log:
        "logs/notebooks/{name}_reader_copy.log",
    benchmark:
        "logs/benchmarks/notebook_reader_copy/{name}.tsv"
    wildcard_constraints:
        name="[0-9][0-9]_[A-Za-z0-9_]+",
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=1000,
    shell:
        "python -m docs.reader_copy {input.notebook:q} --results results "
        "--config {input.config:q} --out {output:q} 2> {log:q}"


PAPER_OUTPUTS += expand("results/notebooks/{name}.ipynb", name=NOTEBOOKS)
