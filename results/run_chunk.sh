#!/bin/bash
# One chunk of a reproduction campaign: run for at most SECONDS of wall time (then stop, as a job
# time limit would), and write the compact dump that is committed.
#   results/run_chunk.sh results/repro-2d SECONDS [JOBS]
# (YS: the yieldscale that runs, default build/yieldscale; YS_DUMP: the one that dumps. Run a copy
# of this script if you may edit it meanwhile: bash reads a running script as it goes.)
# The dump is one file per size (trials-L<L>.jsonl.gz, `campaign dump --size`) when the folder
# already holds such files, else one trials.jsonl.gz: a finished size's file then stays the same
# bytes from chunk to chunk, and each file stays small.
set -uo pipefail
dir=$1; secs=$2; jobs=${3:-2}
ys=${YS:-build/yieldscale}
ysd=${YS_DUMP:-$ys}  # the build that dumps (--size needs one from 2026-12-17 on)
name=$(basename "$dir")
db=$dir/$name.db
shopt -s nullglob
per_size=("$dir"/trials-L*.jsonl.gz)
dumps=("$dir"/trials.jsonl.gz "${per_size[@]}")
dumps=($(ls "${dumps[@]}" 2>/dev/null))
if [ ! -f "$db" ] && [ ${#dumps[@]} -gt 0 ]; then
  $ys campaign import "$db" "${dumps[@]}" || exit 2
fi
timeout --signal=INT "$secs" $ys campaign run "$dir/campaign.toml" --jobs "$jobs"
rc=$?
[ $rc -eq 124 ] && echo "run_chunk: stopped after $secs s (resume with the same command)" >&2
if [ ${#per_size[@]} -gt 0 ]; then
  # the sizes of the campaign file's `L = [...]` line
  # A size whose trial lines did not change keeps its file: the header names the build that
  # dumps (code_version), so a new build would otherwise rewrite every finished size's bytes.
  for L in $(sed -n 's/^L *= *\[\(.*\)\].*/\1/p' "$dir/campaign.toml" | tr ',' ' '); do
    out=$dir/trials-L$L.jsonl.gz
    tmp=$(mktemp "$dir/.trials-L$L.XXXXXX.jsonl.gz")
    if $ysd campaign dump "$db" -o "$tmp" --size "$L"; then
      if [ -f "$out" ] && cmp -s <(zcat "$out" | tail -n +2) <(zcat "$tmp" | tail -n +2); then
        rm -f "$tmp"
      else
        chmod a+r "$tmp" && mv -f "$tmp" "$out"  # mktemp makes it 0600
      fi
    else
      rm -f "$tmp"
    fi
  done
else
  $ysd campaign dump "$db" -o "$dir/trials.jsonl.gz"
fi
$ys campaign status "$db"
