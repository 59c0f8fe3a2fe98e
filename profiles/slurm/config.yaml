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
  chart_chunk: {runtime: 5, mem_mb: 500}  # measured: 12 jobs, longest 3.4 s, max_rss 194 MB
  chart_error: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 2.7 s, max_rss 219 MB
  chart_figure: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 5.2 s, max_rss 203 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.4 s, max_rss 131 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.4 s, max_rss 120 MB
  figures_2_1: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 3.2 s, max_rss 153 MB
  figures_2_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 5.1 s, max_rss 166 MB
  figures_2_3_variants: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 10.3 s, max_rss 172 MB
  figures_3_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 10.4 s, max_rss 185 MB
  figures_forensics: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 5.7 s, max_rss 188 MB
  figures_work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 5, mem_mb: 1400}  # measured: 2 jobs, longest 78.5 s, max_rss 549 MB
  foundation_data: {runtime: 5, mem_mb: 900}  # measured: 1 jobs, longest 15.7 s, max_rss 357 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1100}  # measured: 1 jobs, longest 31.8 s, max_rss 410 MB
  foundation_grid_study: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 1.2 s, max_rss 131 MB
  foundation_grid_study_figure: {runtime: 5, mem_mb: 2600}  # measured: 3 jobs, longest 69.6 s, max_rss 1016 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 33 jobs, longest 0.7 s, max_rss 78 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 7.2 s, max_rss 188 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 9.6 s, max_rss 154 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 8.8 s, max_rss 188 MB
  membrane_data: {runtime: 5, mem_mb: 800}  # measured: 10 jobs, longest 6.1 s, max_rss 317 MB
  notebook: {runtime: 5, mem_mb: 1500}  # measured: 5 jobs, longest 19.8 s, max_rss 585 MB
  notebook_reader_copy: {runtime: 5, mem_mb: 500}  # measured: 5 jobs, longest 1.6 s, max_rss 103 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 1900}  # measured: 2 jobs, longest 48.9 s, max_rss 730 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.6 s, max_rss 86 MB
  work_precision_data: {runtime: 52, mem_mb: 3000}  # not measured: the profile's value kept
  workflow_config: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.5 s, max_rss 6 MB
