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
  chart_chunk: {runtime: 5, mem_mb: 600}  # measured: 12 jobs, longest 3.9 s, max_rss 216 MB
  chart_error: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 3.7 s, max_rss 237 MB
  chart_figure: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 6.0 s, max_rss 197 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.7 s, max_rss 133 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.5 s, max_rss 115 MB
  figure: {runtime: 5, mem_mb: 600}  # measured: 23 jobs, longest 11.3 s, max_rss 233 MB
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 6, mem_mb: 1400}  # measured: 2 jobs, longest 111.5 s, max_rss 522 MB
  foundation_data: {runtime: 5, mem_mb: 1300}  # measured: 1 jobs, longest 21.3 s, max_rss 489 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1100}  # measured: 1 jobs, longest 37.9 s, max_rss 424 MB
  foundation_grid_study: {runtime: 11, mem_mb: 3200}  # measured: 1 jobs, longest 206.0 s, max_rss 1275 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 33 jobs, longest 0.3 s, max_rss 8 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 9.2 s, max_rss 215 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 12.8 s, max_rss 147 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 9.2 s, max_rss 226 MB
  membrane_data: {runtime: 5, mem_mb: 800}  # measured: 10 jobs, longest 8.7 s, max_rss 318 MB
  notebook: {runtime: 5, mem_mb: 1600}  # measured: 5 jobs, longest 17.5 s, max_rss 622 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 2700}  # measured: 2 jobs, longest 56.6 s, max_rss 1068 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.7 s, max_rss 78 MB
  work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  work_precision_data: {runtime: 8, mem_mb: 3000}  # measured: 2 jobs, longest 152.7 s, max_rss 1166 MB
  workflow_config: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
