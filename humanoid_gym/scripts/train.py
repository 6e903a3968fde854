"""Train a skill or a task with PPO:  python humanoid_gym/scripts/train.py --task=h1_walking"""

from __future__ import annotations

import contextlib
import os
import sys

from humanoid_gym.envs.base.vision_groups import parse_groups
from humanoid_gym.rl.distributed import local_device_and_seed
from humanoid_gym.rl.methods import method_cfg, parse_skills
from humanoid_gym.rl.skill_files import check_catalog_task_skills
from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import TRAIN_FLAGS, get_args, run_main
from humanoid_gym.utils.errors import UserError

EXAMPLE = ("python humanoid_gym/scripts/train.py --task=h1_walking --num_envs=4096\n"
           "  python humanoid_gym/scripts/train.py --task=h1_walking --resume --load_run=-1 --max_iterations=500\n"
           "  python humanoid_gym/scripts/train.py --task=h1_buttonpress --method=mcp\n"
           "  python humanoid_gym/scripts/train.py --task=h1_boxpush --method=dreamerv3 --vision=rgb   # 16 worlds\n"
           "  python humanoid_gym/scripts/train.py --task=h1_buttonpress --skills=reaching   # w/o Walking\n"
           "  python humanoid_gym/scripts/train.py --task=h1_walking --vision=rgb,depth   # head camera images\n"
           "  python humanoid_gym/scripts/train.py --task=g1_buttonpress --method=mcp --print_config   # by layer")
EXTRA = [
    {"name": "--method", "type": str, "default": None,
     "help": "skillblender (a task's default), ppo, hb, sequential, mcp, no_softmax, dreamerv3 (see rl/methods.py)"},
    {"name": "--skills", "type": str, "default": None,
     "help": "a subset of the task's skills, e.g. walking,reaching (default: all of them)"},
    {"name": "--profile", "type": str, "default": None,
     "help": "PPO settings: auto (cpu on a CPU device, else reference), cpu, reference (rl/profiles.py; "
             "default: the config's, auto; a resumed run keeps its own)"},
    {"name": "--vision", "type": str, "default": None,
     "help": "head camera groups to observe: rgb, depth, segmentation, points, comma-separated, or none "
             "(default: the task's config; a resumed run keeps its own)"},
]


def check_flags(args) -> tuple[str | None, list[str] | None, list[str] | None]:
    """What the flags alone can tell, before torch, warp and mujoco load (seconds): (method, skills,
    vision groups) as parsed."""
    if not args.resume and (args.load_run is not None or args.checkpoint is not None):
        raise UserError("--load_run and --checkpoint choose what to continue: add --resume "
                        "(a new run always starts from scratch)")
    method, skills = getattr(args, "method", None), parse_skills(getattr(args, "skills", None))
    if method is not None:
        method_cfg(method)
    return method, skills, parse_groups(getattr(args, "vision", None))


def check_command_line(args) -> None:
    """check_flags, and a new run's skill files as the catalog's config classes name them (a resumed
    run's skills are inside its checkpoint; train() checks the config it builds again)."""
    method, skills, _ = check_flags(args)
    if not args.resume and not getattr(args, "print_config", False) and args.task is not None:
        check_catalog_task_skills(args.task, method, skills)


def train(args) -> str | None:
    """Returns the run folder (None for --print_config, which builds nothing)."""
    method, skills, vision = check_flags(args)  # again: train() is also called with flags of its callers
    print_config = getattr(args, "print_config", False)
    # the seconds of the imports below are said (not where they are loaded already, or for YAML output)
    if not print_config and "humanoid_gym.registry" not in sys.modules:
        print("loading torch, warp and mujoco", flush=True)
    from humanoid_gym.registry import config_dicts, config_layers, resolve_training, run_folder_name, task_registry

    layers = config_layers() if print_config else None
    setup = resolve_training(args, method, skills, vision, layers)
    env_cfg, train_cfg = setup.env_cfg, setup.train_cfg
    if layers is not None:
        what = f"resuming {setup.where}" if setup.resume_path else "a new run"
        print(layers.yaml(f"train.py --task={args.task}: {what}"), end="")
        return None
    args.device, args.seed, is_main_rank = local_device_and_seed(args.device, train_cfg.seed)
    folder = runs.RunFolder(train_cfg.runner.experiment_name, run_folder_name(env_cfg, train_cfg)) if is_main_rank else None
    with folder or contextlib.nullcontext():
        env, env_cfg = task_registry.make_env(args.task, args, env_cfg)
        runner, train_cfg = task_registry.make_alg_runner(env, args.task, train_cfg=train_cfg, log_root=None,
                                                          log_dir=folder.path if folder else None)
        if folder is not None:
            folder.save_config(args.task, *config_dicts(env_cfg, train_cfg))
            ppo = setup.profile is not None and train_cfg.method.name != "dreamerv3"
            print(f"run folder: {folder.path}" + (f" (PPO profile: {setup.profile})" if ppo else ""), flush=True)
        try:
            runner.learn(train_cfg.runner.max_iterations, init_at_random_ep_len=True)
        except KeyboardInterrupt:  # Ctrl-C (or timeout --signal=INT) keeps what was learned so far
            if folder is not None and runner.env_steps > runner.env_steps_before:  # something was learned here
                path = os.path.join(folder.path, f"model_{runner.current_learning_iteration}.pt")
                runner.save(path)
                folder.end("interrupted", env_steps=runner.env_steps)
                print(f"interrupted: saved {path}", flush=True)
            raise  # run_main exits with 130, so a shell or a job queue sees the run was stopped
        if folder is not None:
            folder.end(f"stopped: {runner.stop_reason}" if runner.stopped_at is not None else "completed",
                       env_steps=runner.env_steps)
    if folder is not None:
        print(f"done: {folder.path}")
    return folder.path if folder is not None else None


def main() -> None:
    train(get_args("Train a humanoid_gym skill or task with PPO.", EXTRA, flags=TRAIN_FLAGS, example=EXAMPLE,
                   check=check_command_line))


if __name__ == "__main__":
    run_main(main)
