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
  chart_chunk: {runtime: 5, mem_mb: 600}  # measured: 12 jobs, longest 6.2 s, max_rss 216 MB
  chart_error: {runtime: 5, mem_mb: 700}  # measured: 1 jobs, longest 4.8 s, max_rss 256 MB
  chart_figure: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 5.4 s, max_rss 198 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.8 s, max_rss 133 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.1 s, max_rss 130 MB
  figure: {runtime: 5, mem_mb: 600}  # measured: 23 jobs, longest 14.5 s, max_rss 233 MB
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 11, mem_mb: 1900}  # measured: 2 jobs, longest 200.8 s, max_rss 747 MB
  foundation_data: {runtime: 5, mem_mb: 1300}  # measured: 1 jobs, longest 20.3 s, max_rss 495 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1500}  # measured: 1 jobs, longest 38.9 s, max_rss 594 MB
  foundation_grid_study: {runtime: 11, mem_mb: 2600}  # measured: 1 jobs, longest 209.9 s, max_rss 1023 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 33 jobs, longest 0.3 s, max_rss 8 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 8.9 s, max_rss 215 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 13.3 s, max_rss 148 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 9.4 s, max_rss 215 MB
  membrane_data: {runtime: 5, mem_mb: 800}  # measured: 10 jobs, longest 7.3 s, max_rss 296 MB
  notebook: {runtime: 5, mem_mb: 1600}  # measured: 5 jobs, longest 17.5 s, max_rss 635 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 2800}  # measured: 2 jobs, longest 54.1 s, max_rss 1109 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.5 s, max_rss 9 MB
  work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  work_precision_data: {runtime: 8, mem_mb: 2700}  # measured: 2 jobs, longest 156.0 s, max_rss 1056 MB
  workflow_config: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
