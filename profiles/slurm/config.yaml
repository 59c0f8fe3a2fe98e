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
  chart_chunk: {runtime: 5, mem_mb: 500}  # measured: 12 jobs, longest 3.1 s, max_rss 195 MB
  chart_error: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 3.0 s, max_rss 218 MB
  chart_figure: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 4.7 s, max_rss 203 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.4 s, max_rss 135 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.3 s, max_rss 131 MB
  figures_2_1: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 3.7 s, max_rss 160 MB
  figures_2_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 3.8 s, max_rss 167 MB
  figures_2_3_variants: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 8.0 s, max_rss 173 MB
  figures_3_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 8.7 s, max_rss 186 MB
  figures_forensics: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 6.1 s, max_rss 189 MB
  figures_work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 5, mem_mb: 1600}  # measured: 2 jobs, longest 74.4 s, max_rss 614 MB
  foundation_data: {runtime: 5, mem_mb: 1000}  # measured: 1 jobs, longest 14.7 s, max_rss 381 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1200}  # measured: 1 jobs, longest 29.8 s, max_rss 452 MB
  foundation_grid_study: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 1.0 s, max_rss 97 MB
  foundation_grid_study_part: {runtime: 5, mem_mb: 2700}  # measured: 3 jobs, longest 69.4 s, max_rss 1076 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 33 jobs, longest 0.6 s, max_rss 77 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 8.4 s, max_rss 190 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 8.4 s, max_rss 150 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 7.4 s, max_rss 213 MB
  membrane_data: {runtime: 5, mem_mb: 900}  # measured: 10 jobs, longest 6.4 s, max_rss 322 MB
  notebook: {runtime: 5, mem_mb: 1500}  # measured: 5 jobs, longest 14.0 s, max_rss 573 MB
  notebook_reader_copy: {runtime: 5, mem_mb: 500}  # measured: 5 jobs, longest 1.4 s, max_rss 104 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 2100}  # measured: 2 jobs, longest 43.7 s, max_rss 837 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.5 s, max_rss 3 MB
  work_precision_data: {runtime: 52, mem_mb: 3000}  # not measured: the profile's value kept
  workflow_config: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.4 s, max_rss 3 MB
