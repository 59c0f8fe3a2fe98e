#!/usr/bin/env bash
# Cancel jobs of the fake queue: SIGTERM to each job's process group, its id recorded in
# $QUEUE/cancelled.
set -euo pipefail
queue="${FAKE_CLUSTER_QUEUE:-.fake-cluster}"
for id in "$@"; do
    echo "$id" >> "$queue/cancelled"
    [ -f "$queue/$id.pid" ] && kill -TERM -- "-$(cat "$queue/$id.pid")" 2> /dev/null || true
done
