#!/usr/bin/env bash
# GPU machine: check the captured env step against the eager one, then the benchmark table.
set -u
export HUMANOID_GYM_LOGS=/tmp/hg_logs
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
timeout 170 python3 tools/check_step_graph.py 2>&1 | grep -v "^Module" | tail -6
timeout 330 python3 humanoid_gym/scripts/benchmark.py --task=h1_walking --num_envs_list=1024,4096,8192 \
  --steps=100 --ppo_iterations=2 --graph 2>&1 | grep -v "^Module" | tail -8 | tee "$OUT/bench_graph.txt"
timeout 90 python3 humanoid_gym/scripts/benchmark.py --task=h1_walking --num_envs_list=4096 \
  --steps=100 --ppo_iterations=1 --eager 2>&1 | grep -v "^Module" | tail -4 | tee "$OUT/bench_eager.txt"
