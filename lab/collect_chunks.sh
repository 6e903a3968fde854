#!/usr/bin/env bash
# Makes a run the committed chunk that the next GPU machine (or the CPU) continues; then commit runs/.
#   bash lab/collect_chunks.sh FILES_AT            the <task>.tgz that a call of lab/gpu_runs.sh returned
#   bash lab/collect_chunks.sh logs/<task>/<run>   a run trained here (e.g. on the CPU)
# PYTHON names the interpreter (default python3): one with torch and this package
# runs/<task>/<run>/ keeps one run per task and method (the run folder's name after its date stamp:
# '' for a skill, _skillblender, _ppo, _skillblender_wo_walking, ...): the newest checkpoint
# (networks, iteration, env-steps; its optimiser state dropped), its config.yaml, and the TensorBoard
# events of this run and of every chunk before it, so the curves stay whole across machines.
set -euo pipefail
from=$(realpath "$1")
cd "$(dirname "$0")/.."
if [ -f "$from/config.yaml" ]; then  # a run folder: pack it as gpu_runs.sh packs a returned run
  task=$(basename "$(dirname "$from")"); last=$(ls "$from" | grep -E '^model_[0-9]+\.pt$' | sort -t_ -k2 -n | tail -1)
  packed=$(mktemp -d); name=$(basename "$from"); mkdir "$packed/$name"
  cp "$from/config.yaml" ${last:+"$from/$last"} "$packed/$name/"
  # its events, and those of the runs it resumed from here (train.runner.load_run, one after the
  # other: a CPU run resumed after each plateau stop), so the chunk's curve has every stretch
  for run in "$from" $("${PYTHON:-python3}" - "$from" <<'PY'
import os, sys, yaml
run, seen = sys.argv[1], set()
while run not in seen:
    seen.add(run)
    with open(os.path.join(run, "config.yaml")) as f:
        runner = (yaml.safe_load(f) or {}).get("train", {}).get("runner", {})
    if not runner.get("resume"):
        break
    before = str(runner.get("load_run", ""))
    before = before if os.sep in before else os.path.join(os.path.dirname(run), before)
    if not os.path.isfile(os.path.join(before, "config.yaml")):
        break
    run = before
    print(run)
PY
  ); do cp -n "$run"/events.out.tfevents.* "$packed/$name/" 2>/dev/null || true; done
  (cd "$packed" && tar czf "$task.tgz" "$name" && rm -rf "$name")
  from=$packed
fi
# a run folder's name without its date stamp (YYYY-MM-DD_HH-MM-SS, perhaps -2, ...): the method and run name
method_tag() { sed -E 's/^[0-9]{4}-[0-9]{2}-[0-9]{2}_[0-9]{2}-[0-9]{2}-[0-9]{2}(-[0-9]+)?//' <<< "$1"; }
# a call of gpu_runs.sh brings its runs' archives back in bundle_<k>.tar files
if ls "$from"/bundle_*.tar > /dev/null 2>&1; then
  unpacked=$(mktemp -d); for b in "$from"/bundle_*.tar; do tar xf "$b" -C "$unpacked"; done; from=$unpacked
fi
for tgz in "$from"/*.tgz; do
  [ -e "$tgz" ] || continue
  task=$(basename "$tgz" .tgz); task=${task%%_[0-9][0-9][0-9][0-9]-*}; task=${task%%__*}  # <task>.tgz, <task>_<run>.tgz or <task>__<method>.tgz
  listing=$(tar tzf "$tgz"); name=${listing%%/*}
  tmp=$(mktemp -d)
  tar xzf "$tgz" -C "$tmp"
  grep -q '/model_[0-9]*\.pt$' <<< "$listing" || { echo "$task: no checkpoint in $tgz, kept the old chunk"; rm -rf "$tmp"; continue; }
  tag=$(method_tag "$name")
  for old in runs/"$task"/*/; do
    [ -d "$old" ] || continue
    [ "$(method_tag "$(basename "$old")")" = "$tag" ] || continue  # another method's chunk stays
    # a resumed run (or the same run collected again) carries the earlier chunks' events too; a run
    # started from scratch replaces the old chunk without them (its curve is its own)
    if [ "$(basename "$old")" = "$name" ] || grep -qE '^ +resume: true' "$tmp/$name/config.yaml"; then
      cp -n "$old"/events.out.tfevents.* "$tmp/$name/" 2>/dev/null || true
      # where the chunks before checkpoints recorded their hardware trained (evaluation/skillbench.py)
      cp -n "$old"/hardware.yaml "$tmp/$name/" 2>/dev/null || true
    fi
    [ "$(basename "$old")" != "$name" ] || continue
    git rm -rq --cached "$old" 2>/dev/null || true
    rm -rf "$old"
  done
  rm -rf "runs/$task/$name" && mkdir -p "runs/$task" && mv "$tmp/$name" "runs/$task/" && rm -rf "$tmp"
  # the networks only (lab/slim_chunk.py): a resume starts the optimiser afresh, and runs/ fits a GPU call
  PYTHONPATH=$PWD${PYTHONPATH:+:$PYTHONPATH} "${PYTHON:-python3}" lab/slim_chunk.py runs/"$task"/"$name"/model_*.pt > /dev/null \
    || echo "$task: could not drop the optimiser state (no torch here?): run lab/slim_chunk.py before committing"
  echo "$task: runs/$task/$name/$(ls "runs/$task/$name" | grep -E '^model_' | sort -t_ -k2 -n | tail -1)"
done
