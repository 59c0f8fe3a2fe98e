# A cluster whose queue is faked and whose executor is real: Snakemake's cluster-generic
# executor (snakemake-executor-plugin-cluster-generic, in the dev extra) submits every job
# that is not a localrule through submit.sh, which runs it on this machine in the background
# and records the submission; status.sh answers the executor's polling, cancel.sh ends jobs.
# The queue's records go to $FAKE_CLUSTER_QUEUE (default .fake-cluster/). tests/test_cluster.py
# runs the chart with it:
#   snakemake --workflow-profile none --profile profiles/fake-cluster chart
executor: cluster-generic
cluster-generic-submit-cmd: "profiles/fake-cluster/submit.sh"
cluster-generic-status-cmd: "profiles/fake-cluster/status.sh"
cluster-generic-cancel-cmd: "profiles/fake-cluster/cancel.sh"
jobs: 2                   # this machine's 2 cores
local-cores: 1
seconds-between-status-checks: 1
latency-wait: 10
retries: 1                # a job the queue killed is submitted again, once
printshellcmds: true
rerun-incomplete: true
default-resources:
  mem_mb: 1000
