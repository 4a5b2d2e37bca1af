#!/bin/bash
# One chunk of a reproduction campaign: run for at most SECONDS of wall time (then stop, as a job
# time limit would), and write the compact dump that is committed.
#   results/run_chunk.sh results/repro-2d SECONDS [JOBS]
set -uo pipefail
dir=$1; secs=$2; jobs=${3:-2}
ys=${YS:-build/yieldscale}
name=$(basename "$dir")
db=$dir/$name.db
if [ ! -f "$db" ] && [ -f "$dir/trials.jsonl.gz" ]; then
  $ys campaign import "$db" "$dir/trials.jsonl.gz" || exit 2
fi
timeout --signal=INT "$secs" $ys campaign run "$dir/campaign.toml" --jobs "$jobs"
rc=$?
[ $rc -eq 124 ] && echo "run_chunk: stopped after $secs s (resume with the same command)" >&2
$ys campaign dump "$db" -o "$dir/trials.jsonl.gz"
$ys campaign status "$db"
