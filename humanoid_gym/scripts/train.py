"""Train a skill or a task with PPO:  python humanoid_gym/scripts/train.py --task=h1_walking"""

from __future__ import annotations

import sys

from humanoid_gym.rl.train_flags import EXAMPLE, EXTRA, check_command_line, check_flags
from humanoid_gym.utils.cli import TRAIN_FLAGS, get_args, run_main


def train(args) -> str | None:
    """Returns the run folder (None for --print_config, which builds nothing)."""
    method, skills, vision = check_flags(args)  # again: train() is also called with flags of its callers
    print_config = getattr(args, "print_config", False)
    # the seconds of the imports below are said (not where they are loaded already, or for YAML output)
    if not print_config and "humanoid_gym.registry" not in sys.modules:
        print("loading torch, warp and mujoco", flush=True)
    from humanoid_gym.registry import config_dicts, config_layers, resolve, task_registry

    layers = config_layers() if print_config else None
    setup = resolve(args, method=method, skills=skills, vision=vision, layers=layers)
    if layers is not None:
        what = f"resuming {setup.where}" if setup.checkpoint else "a new run"
        print(layers.yaml(f"train.py --task={args.task}: {what}"), end="")
        return None
    with setup.run_folder() as folder:
        env, env_cfg = task_registry.make_env(args.task, args, setup.env_cfg)
        runner, train_cfg = task_registry.make_alg_runner(env, args.task, train_cfg=setup.train_cfg,
                                                          log_root=None, log_dir=folder.path)
        folder.save_config(args.task, *config_dicts(env_cfg, train_cfg))
        if folder.path is not None:
            print(setup.folder_line(folder), flush=True)
        folder.learn(runner, train_cfg.runner.max_iterations)
    if folder.path is not None:
        print(f"done: {folder.path}")
    return folder.path


def main() -> None:
    train(get_args("Train a humanoid_gym skill or task with PPO.", EXTRA, flags=TRAIN_FLAGS, example=EXAMPLE,
                   check=check_command_line))


if __name__ == "__main__":
    run_main(main)
