"""The idle level of each task (the Error of doing nothing: the default pose held, every object
untouched; evaluation/evaluator.idle_error) under the paper protocol, as the stop rule and
evaluate.py's `idle` column measure it:

    python tools/idle_levels.py [--robot=h1] [--num_envs=4] [--rollouts=20] [--backend=mujoco]
"""

from __future__ import annotations

import argparse
from types import SimpleNamespace

TASKS = ("farreach", "buttonpress", "cabinetclose", "footballshoot", "boxpush", "packagelift", "boxtransfer", "packagecarry")


def main() -> None:
    from humanoid_gym.evaluation.evaluator import idle_error
    from humanoid_gym.evaluation.protocol import evaluation_config
    from humanoid_gym.utils import task_registry

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="h1")
    parser.add_argument("--num_envs", type=int, default=4)
    parser.add_argument("--rollouts", type=int, default=20)
    parser.add_argument("--backend", default="mujoco", choices=("warp", "mujoco"))
    args = parser.parse_args()
    print("| task | idle Error | success threshold |\n|---|---:|---:|")
    for name in TASKS:
        task = f"{args.robot}_{name}"
        cfg, _ = task_registry.get_cfgs(task)
        evaluation_config(cfg, "paper")
        cfg.sim.backend = args.backend
        env, _ = task_registry.make_env(task, SimpleNamespace(num_envs=args.num_envs, device="cpu", seed=1), cfg)
        print(f"| {task} | {idle_error(env, args.rollouts):.3f} | {cfg.evaluation.success_threshold:g} |", flush=True)


if __name__ == "__main__":
    main()
