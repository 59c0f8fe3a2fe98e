"""Write the job's ``params.cfg`` (a JSON text) and a newline to its output (rules job_config
and workflow_config: a script job, not run:, which re-reads the Snakefile per job)."""

with open(snakemake.output[0], "w") as f:  # noqa: F821 (Snakemake's script object)
    print(snakemake.params.cfg, file=f)  # noqa: F821
