"""Write the job's ``params.cfg`` (a JSON text) and a newline to its output (rules job_config
and workflow_config: a script job, not run:, which re-reads the Snakefile per job), atomically."""

from model.core.files import write_text

write_text(snakemake.params.cfg + "\n", snakemake.output[0])  # noqa: F821 (Snakemake's object)
