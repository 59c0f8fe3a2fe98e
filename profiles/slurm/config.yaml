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
  chart_chunk: {runtime: 5, mem_mb: 500}  # measured: 12 jobs, longest 5.7 s, max_rss 178 MB
  chart_error: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 5.1 s, max_rss 161 MB
  chart_figure: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 5.9 s, max_rss 198 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.1 s, max_rss 134 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.3 s, max_rss 127 MB
  figure: {runtime: 5, mem_mb: 500}  # measured: 23 jobs, longest 13.3 s, max_rss 233 MB
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 6, mem_mb: 1800}  # measured: 2 jobs, longest 109.4 s, max_rss 1149 MB
  foundation_data: {runtime: 5, mem_mb: 800}  # measured: 1 jobs, longest 20.4 s, max_rss 468 MB
  foundation_data_a0: {runtime: 5, mem_mb: 800}  # measured: 1 jobs, longest 45.0 s, max_rss 530 MB
  foundation_grid_study: {runtime: 11, mem_mb: 4500}  # measured: 1 jobs, longest 218.6 s, max_rss 2976 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 36 jobs, longest 0.0 s, max_rss 215 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 500}  # not measured: membrane_data's value
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # not measured: membrane_data's value
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 500}  # not measured: membrane_data's
  membrane_data: {runtime: 5, mem_mb: 500}  # measured: 16 jobs, longest 23.2 s, max_rss 319 MB
  notebook: {runtime: 5, mem_mb: 1000}  # measured: 5 jobs, longest 16.8 s, max_rss 629 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 9, mem_mb: 4300}  # measured: 2 jobs, longest 173.3 s, max_rss 2838 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.7 s, max_rss 80 MB
  work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  work_precision_data: {runtime: 11, mem_mb: 2600}  # measured: 2 jobs, longest 205.0 s, max_rss 1725 MB
  workflow_config: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
