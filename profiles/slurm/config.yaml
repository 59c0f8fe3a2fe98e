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
  chart_chunk: {runtime: 5, mem_mb: 600}  # measured: 12 jobs, longest 4.6 s, max_rss 217 MB
  chart_error: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 3.9 s, max_rss 239 MB
  chart_figure: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 6.0 s, max_rss 203 MB
  chart_merge: {runtime: 5, mem_mb: 500}  # measured: 2 jobs, longest 1.4 s, max_rss 131 MB
  codegen: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  docs: {runtime: 10, mem_mb: 2000}  # not measured: the profile's value kept
  experiment_data: {runtime: 5, mem_mb: 500}  # measured: 3 jobs, longest 1.3 s, max_rss 126 MB
  figures_2_1: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 3.8 s, max_rss 160 MB
  figures_2_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 6.7 s, max_rss 166 MB
  figures_2_3_variants: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 11.5 s, max_rss 172 MB
  figures_3_3: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 11.8 s, max_rss 185 MB
  figures_forensics: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 7.1 s, max_rss 188 MB
  figures_work_precision: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  forensics_data: {runtime: 5, mem_mb: 1600}  # measured: 2 jobs, longest 98.5 s, max_rss 602 MB
  foundation_data: {runtime: 5, mem_mb: 900}  # measured: 1 jobs, longest 18.0 s, max_rss 355 MB
  foundation_data_a0: {runtime: 5, mem_mb: 1000}  # measured: 1 jobs, longest 36.7 s, max_rss 394 MB
  foundation_grid_study: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 1.2 s, max_rss 130 MB
  foundation_grid_study_figure: {runtime: 5, mem_mb: 2600}  # measured: 3 jobs, longest 70.6 s, max_rss 1022 MB
  job_config: {runtime: 5, mem_mb: 500}  # measured: 33 jobs, longest 1.1 s, max_rss 78 MB
  membrane_curvature_data: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 7.6 s, max_rss 216 MB
  membrane_curvature_data_law8: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 12.3 s, max_rss 151 MB
  membrane_curvature_data_printed: {runtime: 5, mem_mb: 600}  # measured: 1 jobs, longest 9.4 s, max_rss 216 MB
  membrane_data: {runtime: 5, mem_mb: 900}  # measured: 10 jobs, longest 7.1 s, max_rss 332 MB
  notebook: {runtime: 5, mem_mb: 1400}  # measured: 5 jobs, longest 17.3 s, max_rss 544 MB
  notebook_reader_copy: {runtime: 5, mem_mb: 500}  # measured: 5 jobs, longest 1.4 s, max_rss 103 MB
  rulegraph: {runtime: 5, mem_mb: 1000}  # not measured: the profile's value kept
  stress: {runtime: 5, mem_mb: 500}  # not measured: the profile's value kept
  stress_data: {runtime: 5, mem_mb: 2500}  # measured: 2 jobs, longest 60.9 s, max_rss 975 MB
  values_json: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.6 s, max_rss 82 MB
  work_precision_data: {runtime: 52, mem_mb: 3000}  # not measured: the profile's value kept
  workflow_config: {runtime: 5, mem_mb: 500}  # measured: 1 jobs, longest 0.5 s, max_rss 6 MB
