#!/usr/bin/env bash
# GPU machine, issue 11 (see ../shared/device/README.md for the bundles). Two parts, one call each:
#   bash tools/gpu_bench.sh a   # graph check + h1_walking at 1024..16384 envs (captured step)
#   bash tools/gpu_bench.sh b   # eager baseline, other robots, a blended task, contacts, per-part profile
set -u
part=${1:-a}
export HUMANOID_GYM_LOGS=/tmp/hg_logs
quiet() { grep -v -E "^Module|^Warp .* initialized|^   |^$" ; }
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee -a "$OUT/card.txt"
bench() {  # name, seconds, then benchmark.py flags
  local name=$1 seconds=$2; shift 2
  timeout "$seconds" python3 humanoid_gym/scripts/benchmark.py --steps=100 --ppo_iterations=2 "$@" 2>&1 | quiet | tail -9 | tee "$OUT/bench_$name.txt"
}
if [ "$part" = a ]; then
  timeout 200 python3 tools/check_step_graph.py 2>&1 | quiet | tail -5 | tee "$OUT/graph_check.txt"
  bench h1_graph 360 --task=h1_walking --num_envs_list=1024,4096,8192,16384 --graph
else
  python3 tools/stand_in_skills.py h1 /tmp/stand_in > /dev/null
  bench h1_eager 60 --task=h1_walking --num_envs_list=4096 --eager
  bench g1_graph 90 --task=g1_walking --num_envs_list=4096 --graph
  bench h1_2_graph 90 --task=h1_2_walking --num_envs_list=4096 --graph
  HUMANOID_GYM_SKILLS=/tmp/stand_in bench farreach_graph 90 --task=h1_farreach --num_envs_list=4096 --graph
  timeout 90 python3 tools/contact_budget.py --task=h1_walking --num_envs=4096 --seconds=5 2>&1 | quiet | tail -4 | tee "$OUT/contacts_h1.txt"
  timeout 90 python3 tools/profile_step.py --task=h1_walking --num_envs=4096 2>&1 | quiet | tail -14 | tee "$OUT/profile_h1.txt"
fi
