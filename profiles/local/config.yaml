# Local runs: snakemake --profile profiles/local (scripts/reproduce uses it).
cores: 2
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
default-resources:
  mem_mb: 1000
resources:
  mem_mb: 20000
