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
  chart_chunk: {runtime: 5, mem_mb: 500}  # measured: 12 jobs, longest 4.2 s, max_rss 195 MB
  chart_error: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 3.3 s, max_rss 218 MB
  chart_figure: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 6.8 s, max_rss 203 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.6 s, max_rss 134 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 2.1 s, max_rss 131 MB
  figures_2_1: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 5.6 s, max_rss 160 MB
  figures_2_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 9.5 s, max_rss 167 MB
  figures_2_3_variants: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 10.8 s, max_rss 172 MB
  figures_3_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 11.7 s, max_rss 185 MB
  figures_forensics: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 6.0 s, max_rss 188 MB
  figures_work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 5, mem_mb: 1800}  # measured: 2 jobs, longest 95.6 s, max_rss 683 MB
  foundation_data: {runtime: 5, mem_mb: 900}  # measured: 1 jobs, longest 20.2 s, max_rss 359 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1000}  # measured: 1 jobs, longest 42.6 s, max_rss 385 MB
  foundation_grid_study: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 1.4 s, max_rss 130 MB
  foundation_grid_study_part: {runtime: 7, mem_mb: 2700}  # measured: 2 jobs, longest 130.6 s, max_rss 1066 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 32 jobs, longest 0.3 s, max_rss 8 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 11.1 s, max_rss 189 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 10.7 s, max_rss 155 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 11.7 s, max_rss 207 MB
  membrane_data: {runtime: 5, mem_mb: 900}  # measured: 10 jobs, longest 8.3 s, max_rss 352 MB
  notebook: {runtime: 5, mem_mb: 1300}  # measured: 5 jobs, longest 16.7 s, max_rss 497 MB
  notebook_reader_copy: {runtime: 5, mem_mb: 500}  # measured: 5 jobs, longest 1.6 s, max_rss 103 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 1700}  # measured: 2 jobs, longest 62.1 s, max_rss 657 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 1.2 s, max_rss 84 MB
  work_precision_data: {runtime: 52, mem_mb: 3000}  # not measured: the profile's value kept
  workflow_config: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.2 s, max_rss 3 MB
