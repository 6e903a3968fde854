#!/usr/bin/env bash
# Here, after a call of tools/gpu_runs.sh returned: makes each returned run the committed chunk that the
# next GPU machine (or the CPU) continues.   bash tools/gpu_collect.sh FILES_AT   then commit runs/.
# runs/<task>/<run>/ keeps one run per task: the newest checkpoint (optimiser state included), its
# config.yaml, and the TensorBoard events of this run and of every chunk before it, so the curves
# stay whole across machines.
set -euo pipefail
from=$1
cd "$(dirname "$0")/.."
for tgz in "$from"/*.tgz; do
  [ -e "$tgz" ] || continue
  task=$(basename "$tgz" .tgz)
  listing=$(tar tzf "$tgz"); name=${listing%%/*}
  tmp=$(mktemp -d)
  tar xzf "$tgz" -C "$tmp"
  grep -q '/model_[0-9]*\.pt$' <<< "$listing" || { echo "$task: no checkpoint in $tgz, kept the old chunk"; rm -rf "$tmp"; continue; }
  for old in runs/"$task"/*/; do
    [ -d "$old" ] && [ "$(basename "$old")" != "$name" ] || continue
    cp -n "$old"/events.out.tfevents.* "$tmp/$name/" 2>/dev/null || true
    git rm -rq --cached "$old" 2>/dev/null || true
    rm -rf "$old"
  done
  rm -rf "runs/$task/$name" && mkdir -p "runs/$task" && mv "$tmp/$name" "runs/$task/" && rm -rf "$tmp"
  echo "$task: runs/$task/$name/$(ls "runs/$task/$name" | grep -E '^model_' | sort -t_ -k2 -n | tail -1)"
done
