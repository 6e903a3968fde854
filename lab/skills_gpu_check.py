"""Sanity check of a skill on the GPU: PPO for a time budget, then the evaluation protocol on the
first and the last checkpoint.

    python lab/skills_gpu_check.py h1_reaching 150 [out_dir] [device]
"""

import contextlib
import os
import sys
import time

from humanoid_gym.utils.cli import get_args


def main(task: str, seconds: float, out: str, device: str) -> None:
    from humanoid_gym.registry import task_registry
    from humanoid_gym.run import config_dicts
    from humanoid_gym.scripts.evaluate import EXTRA, evaluate
    from humanoid_gym.utils import runs

    args = get_args(argv=[f"--task={task}", f"--device={device}"])
    env_cfg, train_cfg = task_registry.get_cfgs(task)
    t0 = time.time()
    env, env_cfg = task_registry.make_env(task, args, env_cfg)
    run_dir = runs.new_run_dir(train_cfg.runner.experiment_name, "gpucheck")
    runner, train_cfg = task_registry.make_alg_runner(env, task, args, train_cfg, log_dir=run_dir)
    runs.save_config(run_dir, task, *config_dicts(env_cfg, train_cfg))
    built = time.time() - t0
    with open(os.path.join(out, f"{task}_train.log"), "w") as log, contextlib.redirect_stdout(log):
        t1 = time.time()
        runner.learn(10, init_at_random_ep_len=True)
        per_it = (time.time() - t1) / 10
        n = max(int((seconds - (time.time() - t1)) / per_it), 1)
        runner.learn(n)
    total = time.time() - t1
    print(f"{task}: {env.num_envs} envs, built in {built:.0f} s, {10 + n} iterations in {total:.0f} s "
          f"({total / (10 + n):.2f} s/it), step graph captured: {env.step_graph.captured}")
    del runner, env
    envs, rollouts = (64, 128) if device.startswith("cuda") else (4, 8)
    for checkpoint in ("0", "-1"):
        evaluate(get_args(argv=[f"--task={task}", f"--load_run={os.path.basename(run_dir)}", f"--checkpoint={checkpoint}",
                                f"--rollouts={rollouts}", f"--num_envs={envs}", f"--device={device}"], extra=EXTRA))


if __name__ == "__main__":
    argv = sys.argv[1:] + [".", "cuda:0"][len(sys.argv) - 3:]
    main(argv[0], float(argv[1]), argv[2], argv[3])
