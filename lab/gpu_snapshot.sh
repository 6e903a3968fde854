#!/usr/bin/env bash
# Here: a snapshot of one commit (default HEAD) in .gpuSrc/ (git-ignored), for GPU calls made while the
# working tree is mid-change: the carried tree is the working tree, so a half-edited file would
# otherwise reach the machine. runs/ stays out (the carried tree has it already: link it on the machine).
#   bash lab/gpu_snapshot.sh [COMMIT]        then on the machine: cd .gpuSrc && ln -sfn ../runs runs && ...
set -euo pipefail
cd "$(dirname "$0")/.."
commit=${1:-HEAD}
grep -qx "/.gpuSrc/" .git/info/exclude 2>/dev/null || echo "/.gpuSrc/" >> .git/info/exclude
rm -rf .gpuSrc && mkdir .gpuSrc
git archive "$commit" | tar x -C .gpuSrc --exclude=runs
echo "snapshot of $(git rev-parse --short "$commit") in .gpuSrc/ ($(du -sh .gpuSrc | cut -f1))"
