# The software of every rule, for `snakemake --sdm conda` (the default runs use .venv, set up
# by scripts/setup-env from pyproject.toml, which keeps the Python packages' versions).
# Snakemake copies this file into its conda prefix (.snakemake/conda/<hash>.yaml) and conda
# runs pip from there, so the project is ../.. of that folder: installed editable, so that a
# job runs the working tree's code. Another --conda-prefix is not supported. Checked by
# tests/test_package.py.
channels:
  - conda-forge
dependencies:
  - python>=3.11,<3.14
  - pip>=24,<27
  - graphviz>=2.42,<15  # dot, for the workflow page's rule graph
  - pip:
      - -e ../..[workflow,docs]
