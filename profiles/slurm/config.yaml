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
  chart_chunk: {runtime: 5, mem_mb: 600}  # measured: 12 jobs, longest 3.1 s, max_rss 212 MB
  chart_error: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 2.9 s, max_rss 228 MB
  chart_figure: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 4.3 s, max_rss 199 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.2 s, max_rss 134 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.1 s, max_rss 130 MB
  figure: {runtime: 5, mem_mb: 600}  # measured: 23 jobs, longest 10.7 s, max_rss 233 MB
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 5, mem_mb: 1700}  # measured: 2 jobs, longest 87.0 s, max_rss 657 MB
  foundation_data: {runtime: 5, mem_mb: 1200}  # measured: 1 jobs, longest 19.6 s, max_rss 460 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1200}  # measured: 1 jobs, longest 33.3 s, max_rss 471 MB
  foundation_grid_study: {runtime: 9, mem_mb: 3100}  # measured: 1 jobs, longest 175.7 s, max_rss 1228 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 33 jobs, longest 0.5 s, max_rss 10 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 7.4 s, max_rss 215 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 9.9 s, max_rss 148 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 7.8 s, max_rss 226 MB
  membrane_data: {runtime: 5, mem_mb: 800}  # measured: 10 jobs, longest 6.4 s, max_rss 316 MB
  notebook: {runtime: 5, mem_mb: 1300}  # measured: 5 jobs, longest 15.2 s, max_rss 506 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 2200}  # measured: 2 jobs, longest 48.4 s, max_rss 842 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.5 s, max_rss 3 MB
  work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  work_precision_data: {runtime: 8, mem_mb: 2700}  # measured: 2 jobs, longest 140.5 s, max_rss 1049 MB
  workflow_config: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
