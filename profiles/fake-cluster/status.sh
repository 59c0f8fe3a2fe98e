#!/usr/bin/env bash
# The fake queue's answer for job <id>: running, success or failed (exit status 0 or not);
# each call recorded in $QUEUE/status_calls.
set -euo pipefail
queue="${FAKE_CLUSTER_QUEUE:-.fake-cluster}"
echo "$1" >> "$queue/status_calls"
if [ ! -f "$queue/$1.exit" ]; then
    echo running
elif [ "$(cat "$queue/$1.exit")" = 0 ]; then
    echo success
else
    echo failed
fi
