#!/usr/bin/env bash
# One training chunk on the GPU machine (see ../shared/device/README.md), checkpoint and logs to $OUT.
#   bash tools/gpu_train.sh TASK SECONDS [extra train.py flags]
# To continue a chunk, carry the returned run folder as logs/<task>/<run> and pass --resume.
set -u
task=$1; seconds=$2; shift 2
export HUMANOID_GYM_LOGS=${HUMANOID_GYM_LOGS:-$PWD/logs}
timeout --signal=INT "$seconds" python3 humanoid_gym/scripts/train.py --task="$task" --headless "$@" \
  > "$OUT/train_$task.log" 2>&1
echo "train exit $?"
run=$(ls -td "$HUMANOID_GYM_LOGS/$task"/*/ | head -1)
last=$(ls "$run" | grep -E '^model_[0-9]+\.pt$' | sort -t_ -k2 -n | tail -1)
mkdir -p "$OUT/run"
cp "$run/config.yaml" "$run/$last" "$OUT/run/" && cp "$run"/events.out.tfevents.* "$OUT/run/" 2>/dev/null
echo "run $(basename "$run") last checkpoint $last"
grep -E "^it |run folder|resuming|interrupted" "$OUT/train_$task.log" | tail -12
