#!/usr/bin/env bash
# Submit a job script to the fake queue: run it in the background in its own process group,
# record "<id> <attempt> <rule> <outputs>" in $QUEUE/submissions and print the id.
# $FAKE_CLUSTER_KILL (an output path): the first job with that output is killed by the queue
# after a second (SIGKILL to its process group), as a scheduler ends a job that overran; a
# marker in $QUEUE remembers it, so its resubmission runs.
set -euo pipefail
jobscript="${*: -1}"
queue="${FAKE_CLUSTER_QUEUE:-.fake-cluster}"
mkdir -p "$queue"
id="$(date +%s%N)-$$"
properties="$(grep -m1 '^# properties = ' "$jobscript" | cut -d= -f2-)"
rule="$(python3 -c 'import json, sys; print(json.loads(sys.argv[1])["rule"])' "$properties")"
outputs="$(python3 -c 'import json, sys; print(",".join(json.loads(sys.argv[1])["output"]))' \
    "$properties")"
attempt=1
[ -f "$queue/submissions" ] && attempt=$(( $(grep -cF " $rule $outputs" "$queue/submissions" \
    || true) + 1 ))
echo "$id $attempt $rule $outputs" >> "$queue/submissions"
kill_it=0
if [ -n "${FAKE_CLUSTER_KILL:-}" ] && [[ ",$outputs," == *",$FAKE_CLUSTER_KILL,"* ]] \
        && [ ! -f "$queue/killed" ]; then
    echo "$id" > "$queue/killed"
    kill_it=1
fi
(
    setsid bash "$jobscript" > "$queue/$id.log" 2>&1 &
    pid=$!
    echo "$pid" > "$queue/$id.pid"
    if [ "$kill_it" = 1 ]; then
        sleep 1
        kill -KILL -- "-$pid" 2> /dev/null || true
    fi
    status=0
    wait "$pid" || status=$?
    echo "$status" > "$queue/$id.exit.tmp"
    mv "$queue/$id.exit.tmp" "$queue/$id.exit"  # whole, for status.sh to read
) > /dev/null 2>&1 &
echo "$id"
