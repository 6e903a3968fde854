#!/usr/bin/env bash
# GPU machine, issue 11 (see ../shared/device/README.md for the bundles). The most valuable first,
# each step under its own timeout, results to $OUT as they come:
#   bash lab/gpu_bench.sh all   # everything in one call (~9 min)
#   bash lab/gpu_bench.sh a     # graph check + h1_walking at 1024..16384 envs (captured step)
#   bash lab/gpu_bench.sh b     # eager baseline, other robots, a blended task, contacts, per-part profile
set -u
part=${1:-all}
export HUMANOID_GYM_LOGS=/tmp/hg_logs
# the project from this folder (the lent machine has the bundle's packages, not the project installed)
export PYTHONPATH=$PWD${PYTHONPATH:+:$PYTHONPATH}
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee -a "$OUT/card.txt"
bench() {  # name, seconds, then benchmark.py flags
  local name=$1 seconds=$2; shift 2
  timeout "$seconds" python3 humanoid_gym/scripts/benchmark.py --steps=${STEPS:-100} --ppo_iterations=${PPO:-2} "$@" 2>&1 \
    | tail -9 | tee "$OUT/bench_$name.txt"
}
if [ "$part" = essential ]; then  # ~4 min: is the captured step right, and what does 4096 give
  timeout 100 python3 lab/check_step_graph.py 2>&1 | tail -5 | tee "$OUT/graph_check.txt"
  STEPS=40 PPO=1 bench h1_graph 90 --task=h1_walking --num_envs_list=4096 --graph
  STEPS=40 PPO=1 bench h1_eager 60 --task=h1_walking --num_envs_list=4096 --eager
fi
if [ "$part" = slim ]; then  # the essentials in ~6 min: graph check, the 4096 table, contacts, a blended task
  timeout 110 python3 lab/check_step_graph.py 2>&1 | tail -5 | tee "$OUT/graph_check.txt"
  STEPS=50 PPO=1 bench h1_graph 130 --task=h1_walking --num_envs_list=4096,16384 --graph
  timeout 45 python3 lab/contact_budget.py --task=h1_walking --num_envs=4096 --seconds=2 2>&1 | tail -4 | tee "$OUT/contacts_h1.txt"
  STEPS=50 PPO=1 bench h1_eager 45 --task=h1_walking --num_envs_list=4096 --eager
  python3 humanoid_gym/scripts/export_skill.py --stand_in=h1 --out=/tmp/stand_in --replace > /dev/null
  STEPS=50 PPO=1 HUMANOID_GYM_SKILLS=/tmp/stand_in bench farreach_graph 45 --task=h1_farreach --num_envs_list=4096 --graph
fi
if [ "$part" = a ] || [ "$part" = all ]; then
  timeout 120 python3 lab/check_step_graph.py 2>&1 | tail -5 | tee "$OUT/graph_check.txt"
  bench h1_graph 300 --task=h1_walking --num_envs_list=1024,4096,8192,16384 --graph
fi
if [ "$part" = b ] || [ "$part" = all ]; then
  python3 humanoid_gym/scripts/export_skill.py --stand_in=h1 --out=/tmp/stand_in --replace > /dev/null
  timeout 60 python3 lab/contact_budget.py --task=h1_walking --num_envs=4096 --seconds=3 2>&1 | tail -4 | tee "$OUT/contacts_h1.txt"
  bench h1_eager 50 --task=h1_walking --num_envs_list=4096 --eager
  HUMANOID_GYM_SKILLS=/tmp/stand_in bench farreach_graph 50 --task=h1_farreach --num_envs_list=4096 --graph
  bench g1_graph 45 --task=g1_walking --num_envs_list=4096 --graph
  bench h1_2_graph 45 --task=h1_2_walking --num_envs_list=4096 --graph
  timeout 60 python3 humanoid_gym/scripts/benchmark.py --parts --task=h1_walking --num_envs=4096 2>&1 | tail -14 | tee "$OUT/profile_h1.txt"
fi
