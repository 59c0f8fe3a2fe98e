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
  benchmarks: {runtime: 60, mem_mb: 1000}  # not measured: the profile's value kept
  chart: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  chart_chunk: {runtime: 5, mem_mb: 600}  # not measured: the profile's value kept
  chart_error: {runtime: 5, mem_mb: 600}  # not measured: the profile's value kept
  chart_figure: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  chart_merge: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 22.9 s, max_rss 122 MB
  figures_2_1: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 63.6 s, max_rss 132 MB
  figures_2_3: {runtime: 6, mem_mb: 500}  # measured: 1 jobs, longest 100.3 s, max_rss 152 MB
  figures_2_3_variants: {runtime: 13, mem_mb: 500}  # measured: 1 jobs, longest 240.6 s, max_rss 154 MB
  figures_3_3: {runtime: 7, mem_mb: 500}  # measured: 1 jobs, longest 120.8 s, max_rss 153 MB
  figures_forensics: {runtime: 60, mem_mb: 1000}  # not measured: the profile's value kept
  figures_work_precision: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 18.7 s, max_rss 162 MB
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 5, mem_mb: 1800}  # not measured: the profile's value kept
  foundation_data: {runtime: 15, mem_mb: 900}  # measured: 1 jobs, longest 281.4 s, max_rss 342 MB
  foundation_data_a0: {runtime: 29, mem_mb: 1100}  # measured: 1 jobs, longest 570.9 s, max_rss 439 MB
  foundation_grid_study: {runtime: 10, mem_mb: 4100}  # not measured: the profile's value kept
  foundation_grid_study_figure: {runtime: 60, mem_mb: 1000}  # not measured: the profile's value kept
  job_config: {runtime: 5, mem_mb: 500}  # measured: 36 jobs, longest 1.9 s, max_rss 25 MB
  membrane_curvature_data: {runtime: 6, mem_mb: 600}  # measured: 1 jobs, longest 110.8 s, max_rss 207 MB
  membrane_curvature_data_law8: {runtime: 8, mem_mb: 500}  # measured: 1 jobs, longest 145.4 s, max_rss 136 MB
  membrane_curvature_data_printed: {runtime: 6, mem_mb: 600}  # measured: 1 jobs, longest 119.9 s, max_rss 206 MB
  membrane_data: {runtime: 5, mem_mb: 600}  # measured: 10 jobs, longest 86.4 s, max_rss 217 MB
  notebook: {runtime: 5, mem_mb: 700}  # measured: 3 jobs, longest 34.4 s, max_rss 252 MB
  notebook_reader_copy: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 1800}  # not measured: the profile's value kept
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 10.9 s, max_rss 78 MB
  work_precision_data: {runtime: 52, mem_mb: 3000}  # measured: 2 jobs, longest 1026.2 s, max_rss 1160 MB
  workflow_config: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
