# Reproduction workflow for Jayawardana, Ovenden & Cottenden (2017).
#
#   snakemake --cores 2                 # everything (rule all)
#   snakemake --cores 2 results/figure3.png
#
# Science parameters live in config/config.yaml; machine settings in profiles/.
# Each rules/*.smk file adds its outputs to PAPER_OUTPUTS, which rule `all` requests.

import json

configfile: "config/config.yaml"


PAPER_OUTPUTS = []

# Package code is listed as rule input, because Snakemake does not track imports.
MODEL_CODE = sorted(glob_wildcards("model/{path}.py").path)
MODEL_CODE = [f"model/{p}.py" for p in MODEL_CODE]
FIGURES_CODE = [f"figures/{p}.py" for p in sorted(glob_wildcards("figures/{path}.py").path)]
DERIVATIONS_CODE = [
    f"derivations/{p}.py" for p in sorted(glob_wildcards("derivations/{path}.py").path)
]


def section_json(*keys):
    """The named config sections as one JSON string: a rule's params, so that a change
    to exactly these parameters (and no others) reruns the rule."""
    return json.dumps({k: config[k] for k in keys}, sort_keys=True)


include: "rules/experiment.smk"
include: "rules/notebooks.smk"


rule all:
    input:
        PAPER_OUTPUTS,
    default_target: True
