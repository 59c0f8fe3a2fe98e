# SLURM cluster: pip install -e '.[cluster]' (snakemake-executor-plugin-slurm), then
#   snakemake --profile profiles/slurm --workflow-profile none
#   (none: without the local memory cap of profiles/default)
# Set slurm_account (and the partition) to your site's. Every rule declares threads; its
# runtime (minutes) and mem_mb below are written by benchmarks/slurm_resources.py from the
# rules' benchmark files (logs/benchmarks/<rule>/): after a run, `python
# benchmarks/slurm_resources.py` rewrites set-resources. The local rules (job_config, the
# drawings figure and chart_figure, the aggregate targets) run on the submitting node.
executor: slurm
jobs: 50
latency-wait: 60
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
retries: 1
default-resources:
  slurm_account: "your_account"
  slurm_partition: "compute"
  runtime: 60
  mem_mb: 1000
set-resources:
  chart: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  chart_chunk: {runtime: 5, mem_mb: 500}  # measured: 12 jobs, longest 6.0 s, max_rss 174 MB
  chart_error: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 4.5 s, max_rss 176 MB
  chart_figure: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 4.0 s, max_rss 195 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.2 s, max_rss 132 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.3 s, max_rss 82 MB
  figure: {runtime: 5, mem_mb: 500}  # measured: 6 jobs, longest 4.2 s, max_rss 140 MB
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 60, mem_mb: 6000}  # not measured: the profile's value kept
  foundation_data: {runtime: 10, mem_mb: 3000}  # not measured: the profile's value kept
  foundation_data_a0: {runtime: 10, mem_mb: 3000}  # not measured: the profile's value kept
  foundation_grid_study: {runtime: 30, mem_mb: 12000}  # not measured: the profile's value kept
  job_config: {runtime: 5, mem_mb: 500}  # measured: 8 jobs, longest 0.0 s, max_rss 214 MB
  membrane_data: {runtime: 5, mem_mb: 500}  # measured: 6 jobs, longest 31.4 s, max_rss 318 MB
  notebook: {runtime: 5, mem_mb: 4000}  # not measured: the profile's value kept
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 10, mem_mb: 6000}  # not measured: the profile's value kept
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.4 s, max_rss 3 MB
  work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  work_precision_data: {runtime: 30, mem_mb: 4000}  # not measured: the profile's value kept
  workflow_config: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.0 s, max_rss 214 MB
