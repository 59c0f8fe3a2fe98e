# The notebooks of paper/NN_*.py, each executed into results/notebooks/executed/NN_*.ipynb,
# which the documentation site (rules/docs.smk) renders with the values of the results it is
# built from; rules/docs.smk fills those values into the reader's copy,
# results/notebooks/NN_*.ipynb, for any notebook viewer. NOTEBOOK_INPUTS[name] lists the code, data and
# results a notebook reads (default: all of the project's code), NOTEBOOK_SECTIONS[name] the
# config sections it reads and runs with (results/config/notebooks/<name>.json): so a notebook
# reruns when, and only when, those change.

NOTEBOOK_SECTIONS["01_capstan_experiment"] = ("experiment",)
NOTEBOOK_INPUTS["01_capstan_experiment"] = [
    config["experiment"]["raw_data"],
    *SECTION_CODE["experiment_extended"],
    *figure_code("figure3"),
    *figure_code("table1_extended"),
]
NOTEBOOK_INPUTS["02_derivation_membrane"] = [
    f"derivations/{m}.py" for m in ("surface", "membrane", "belt", "jet")
]
NOTEBOOK_INPUTS["03_derivation_foundation"] = [
    f"derivations/{m}.py" for m in ("space", "foundation", "shell", "surface", "jet", "elasticity")
]

NOTEBOOKS = sorted(glob_wildcards("paper/{name,[0-9][0-9]_[A-Za-z0-9_]+}.py").name)
for _name in NOTEBOOKS:
    JOB_CONFIGS[f"notebooks/{_name}"] = {k: config[k] for k in NOTEBOOK_SECTIONS.get(_name, ())}


rule notebook:
    input:
        notebook="paper/{name}.py",
        runner=["scripts/run_notebook.py", "docs/notebook.py", *INPUT_CHECKS],
        reads=lambda w: NOTEBOOK_INPUTS.get(
            w.name, package_code("model") + package_code("figures") + package_code("derivations")
        ),
        cfg="results/config/notebooks/{name}.json",
    output:
        "results/notebooks/executed/{name}.ipynb",
    log:
        "logs/notebooks/{name}.log",
    benchmark:
        "logs/benchmarks/notebook/notebooks/{name}.tsv"
    wildcard_constraints:
        name="[0-9][0-9]_[A-Za-z0-9_]+",
    priority: PRIORITY["after"]
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=4000,
    shell:
        "python scripts/run_notebook.py {input.notebook:q} --config {input.cfg:q} "
        "--out {output:q} 2> {log:q}"


