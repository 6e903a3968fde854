#!/usr/bin/env bash
# Here, before a GPU machine is asked for: is the bundle (../shared/device/prepare.sh) whole, and does
# every call that carries one part of it, plus the tracked tree, fit the 64 MiB a call may carry?
#   bash lab/gpu_bundle_check.sh        exit 0 and one line "bundle ok ..." or the first problem
set -euo pipefail
cd "$(dirname "$0")/.."
fail() { echo "bundle: $*"; exit 1; }
parts=(); for d in .gpuA .gpuB .gpuC .gpuD .gpuE .gpuF; do [ -d "$d" ] && parts+=("$d"); done
[ ${#parts[@]} -gt 0 ] || fail "no .gpuA/: run  bash ../shared/device/prepare.sh"
last=${parts[-1]}
[ -f "$last/parts" ] || fail "$last/parts missing: rebuild with prepare.sh"
pieces() { for d in "${parts[@]}"; do ls "$d"/warp.part* 2>/dev/null; done | sort -t. -k3; }
want=$(cat "$last/parts"); have=$(pieces | wc -l)
[ "$have" = "$want" ] || fail "$have of $want warp pieces present: rebuild with prepare.sh"
cat $(pieces) | xz -t 2>/dev/null || fail "the warp pieces do not join into a valid archive"
for d in "${parts[@]}"; do [ -f "$d/on_device.sh" ] || fail "$d/on_device.sh missing"; done
# what the project imports on the machine (the image has torch, numpy, tensorboard, pyyaml)
for w in mujoco mujoco_core mujoco_warp rsl_rl_lib tensordict pyvers gitpython gitdb smmap; do
  ls "$last"/${w}-*.whl > /dev/null 2>&1 || fail "no $w wheel in $last/"
done
warp=$(cat $(pieces) | xz -d | tar xO ./warp/config.py 2>/dev/null | grep -oP '^version\s*(:\s*str)?\s*=\s*"\K[^"]+' || true)
# what every call carries besides the bundle part: tracked and untracked (not ignored) files, and the
# source snapshot .gpuSrc/ when one is made (lab/gpu_runs.sh's header)
tree=$( (git ls-files -z -c -o --exclude-standard | xargs -0 du -cb 2>/dev/null || true) | awk '$2 == "total" {s += $1} END {print s + 0}')
[ -d .gpuSrc ] && tree=$(( tree + $(du -sb .gpuSrc | cut -f1) ))
biggest=0; for d in "${parts[@]}"; do s=$(du -sb "$d" | cut -f1); [ "$s" -gt "$biggest" ] && biggest=$s; done
total=$(( (tree + biggest) / 1048576 ))
[ "$total" -lt 62 ] || fail "a call would carry ${total} MiB (tree $((tree / 1048576)) MiB + part $((biggest / 1048576)) MiB): rebuild with more PARTS (up to 6) or commit less under runs/"
echo "bundle ok: ${#parts[@]} parts, warp ${warp:-?}, $(ls "$last"/*.whl | wc -l) wheels, largest call ${total} MiB of 64"
