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
  chart_chunk: {runtime: 5, mem_mb: 600}  # measured: 12 jobs, longest 3.3 s, max_rss 217 MB
  chart_error: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 2.8 s, max_rss 229 MB
  chart_figure: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 4.8 s, max_rss 198 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.2 s, max_rss 134 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.1 s, max_rss 130 MB
  figure: {runtime: 5, mem_mb: 600}  # measured: 23 jobs, longest 14.0 s, max_rss 233 MB
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 5, mem_mb: 1800}  # measured: 2 jobs, longest 86.2 s, max_rss 680 MB
  foundation_data: {runtime: 5, mem_mb: 1000}  # measured: 1 jobs, longest 21.1 s, max_rss 386 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1000}  # measured: 1 jobs, longest 37.7 s, max_rss 394 MB
  foundation_grid_study: {runtime: 10, mem_mb: 4100}  # measured: 1 jobs, longest 197.9 s, max_rss 1603 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 33 jobs, longest 0.2 s, max_rss 9 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 7.1 s, max_rss 215 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 10.2 s, max_rss 143 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 8.1 s, max_rss 215 MB
  membrane_data: {runtime: 5, mem_mb: 800}  # measured: 10 jobs, longest 6.8 s, max_rss 298 MB
  notebook: {runtime: 5, mem_mb: 1500}  # measured: 5 jobs, longest 15.4 s, max_rss 566 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 1800}  # measured: 2 jobs, longest 49.5 s, max_rss 709 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.6 s, max_rss 84 MB
  work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  work_precision_data: {runtime: 8, mem_mb: 3600}  # measured: 2 jobs, longest 145.1 s, max_rss 1415 MB
  workflow_config: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
