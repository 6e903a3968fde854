"""Train a skill or a task with PPO:  python humanoid_gym/scripts/train.py --task=h1_walking"""

from __future__ import annotations

import os
import sys

from humanoid_gym.rl.train_flags import EXAMPLE, EXTRA, check_command_line, check_flags
from humanoid_gym.utils.cli import TRAIN_FLAGS, get_args, run_main


def train(args) -> str | None:
    """Returns the run folder (None for --print_config, which builds nothing)."""
    method, skills, vision = check_flags(args)  # again: train() is also called with flags of its callers
    print_config = getattr(args, "print_config", False)
    # the seconds of the imports below are said (not where they are loaded already, or for YAML output)
    if not print_config and "humanoid_gym.run" not in sys.modules:
        print("loading torch, warp and mujoco", flush=True)
    from humanoid_gym.registry import config_layers
    from humanoid_gym.run import config_dicts, resolve

    run = resolve(args, method=method, skills=skills, vision=vision, layers=config_layers() if print_config else None)
    if run.layers is not None:
        what = f"resuming {run.where}" if run.checkpoint else "a new run"
        print(run.layers.yaml(f"train.py --task={args.task}: {what}"), end="")
        return None
    with run.folder() as folder:
        folder.save_config(run.task, *config_dicts(run.env_cfg, run.train_cfg))
        env = run.make_env()
        runner = run.make_runner(env, folder.path)
        if folder.path is not None:
            print(run.folder_line(folder), flush=True)
        learn(runner, folder, run.train_cfg.runner.max_iterations)
    if folder.path is not None:
        print(f"done: {folder.path}")
    return folder.path


def learn(runner, folder, iterations: int) -> None:
    """`runner.learn(iterations)` with how it ended recorded in the folder: completed, stopped by the
    stop rule, or interrupted (Ctrl-C, `timeout --signal=INT`), which first saves the iteration
    reached if this process learned anything. The interrupt goes on up: run_main exits 130, so a
    shell or a job queue sees that the run was stopped."""
    from humanoid_gym.utils.errors import UserError

    try:
        runner.learn(iterations, init_at_random_ep_len=True)
    except KeyboardInterrupt:
        if folder.path is not None and runner.env_steps > runner.env_steps_before:
            path = os.path.join(folder.path, f"model_{runner.current_learning_iteration}.pt")
            runner.save(path)
            folder.end("interrupted", env_steps=runner.env_steps)
            line = f"interrupted: saved {path}"
            print(line, flush=True)
            if not sys.stdout.isatty():  # under `| tee` a Ctrl-C kills the reader first: stderr too
                print(line, file=sys.stderr, flush=True)
        raise
    except UserError as e:  # a checkpoint that could not be written (a full disk): how it ended
        if folder.path is not None and folder.has_checkpoints():
            try:
                folder.end(f"failed: {e}", env_steps=runner.env_steps)
            except OSError:  # the disk that refused the checkpoint may refuse this too: the error stands
                pass
        raise
    if folder.path is not None:
        folder.end(f"stopped: {runner.stop_reason}" if runner.stopped_at is not None else "completed",
                   env_steps=runner.env_steps)


def main() -> None:
    train(get_args("Train a humanoid_gym skill or task with PPO.", EXTRA, flags=TRAIN_FLAGS, example=EXAMPLE,
                   check=check_command_line))


if __name__ == "__main__":
    run_main(main)
