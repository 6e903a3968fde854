"""Train a skill or a task with PPO:  python humanoid_gym/scripts/train.py --task=h1_walking"""

from __future__ import annotations

import os
import sys

from humanoid_gym.envs.base.vision_groups import parse_groups
from humanoid_gym.rl.distributed import local_device_and_seed
from humanoid_gym.rl.methods import method_cfg, method_label, parse_skills, saved_method
from humanoid_gym.rl.skill_files import check_catalog_task_skills, check_skill_sources
from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import TRAIN_FLAGS, check_seed, get_args, run_main
from humanoid_gym.utils.config_check import check_values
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

    # the seconds of the imports below are said (not where they are loaded already, or for YAML output)
    if not getattr(args, "print_config", False) and "humanoid_gym.registry" not in sys.modules:
        print("loading torch, warp and mujoco", flush=True)
    from humanoid_gym.registry import (
        config_dicts,
        config_layers,
        cpu_default_num_envs,
        locate_run,
        run_folder_name,
        task_registry,
        update_cfg_from_args,
    )
    from humanoid_gym.rl.profiles import resolve_ppo_profile

    layers = config_layers() if getattr(args, "print_config", False) else None
    # fails fast on an unknown task, method or skill
    env_cfg, train_cfg = task_registry.get_cfgs(args.task, method=method, skills=skills, layers=layers)
    update_cfg_from_args(None, train_cfg, args)  # make_env applies the env's part
    where = f"the config of {args.task}"
    resume_path = None
    if train_cfg.runner.resume:
        r = train_cfg.runner
        run, resume_path = locate_run(r.experiment_name, r.load_run, r.checkpoint)
        runs.load_checkpoint(resume_path)  # a broken checkpoint fails before the env is built
        saved = runs.load_config(run)
        if saved.get("task") != args.task:
            raise UserError(f"run {run} was trained on task '{saved.get('task')}', not '{args.task}'")
        saved_name, saved_without = saved_method(saved)
        if (method is not None or skills is not None) and saved_name is not None and \
                (train_cfg.method.name, list(train_cfg.method.without)) != (saved_name, saved_without):
            trained = saved_name + (" w/o " + ", ".join(saved_without) if saved_without else "")
            raise UserError(f"run {run} trained {trained}, not {method_label(train_cfg)}: a resumed run continues "
                            "with its own method and skills (drop --method and --skills, or start a new run)")
        # the run's config.yaml wins over the task's config classes, hand edits included, as when
        # play.py and evaluate.py rebuild it; the flags given still override it
        where = os.path.join(run, runs.CONFIG_FILE)
        layers = config_layers() if layers is not None else None
        env_cfg, train_cfg = task_registry.get_cfgs(args.task, saved=saved, where=where, layers=layers)
        update_cfg_from_args(None, train_cfg, args)
        if args.num_envs is None:  # the CPU's small default is for new runs: a resumed run keeps its worlds
            args.num_envs = int(env_cfg.env.num_envs)
            print(f"resuming with the run's own {args.num_envs} envs (--num_envs changes it)", flush=True)
        # make_alg_runner loads the checkpoint checked here, not one that -1 finds later
        train_cfg.runner.load_run = os.path.basename(run)
        train_cfg.runner.checkpoint = next(it for it, path in runs.checkpoints(run) if path == resume_path)
    if vision is not None:
        env_cfg.vision.groups = list(vision)
    if layers is not None:
        if cpu_default_num_envs(env_cfg, args) is not None:  # its own layer: no flag set it
            update_cfg_from_args(env_cfg, None, args)
            layers.record("CPU default (no --num_envs)", env_cfg, None)
        update_cfg_from_args(env_cfg, None, args)
        layers.record("command line", env_cfg, train_cfg)
    profile = resolve_ppo_profile(train_cfg, args.device, getattr(args, "profile", None))
    if layers is not None:
        if profile is not None:
            layers.record(f"PPO profile: {profile}", None, train_cfg)
        print(layers.yaml(f"train.py --task={args.task}: " + (f"resuming {where}" if resume_path else "a new run")),
              end="")
        return None
    if train_cfg.runner.max_iterations < 1:
        raise UserError(f"max_iterations must be at least 1 ({where} says {train_cfg.runner.max_iterations})")
    check_values(*config_dicts(env_cfg, train_cfg), where)
    train_cfg.seed = check_seed(train_cfg.seed, "seed")  # a config's -1 draws one, as --seed=-1 does
    args.device, args.seed, is_main_rank = local_device_and_seed(args.device, train_cfg.seed)
    if getattr(train_cfg.policy, "skills", None):  # a blended task: its skills must exist first
        check_skill_sources(train_cfg.policy.skills, env_cfg.asset.name)

    run_dir = runs.new_run_dir(train_cfg.runner.experiment_name, run_folder_name(env_cfg, train_cfg)) \
        if is_main_rank else None
    try:
        env, env_cfg = task_registry.make_env(args.task, args, env_cfg)
        runner, train_cfg = task_registry.make_alg_runner(env, args.task, train_cfg=train_cfg, log_root=None,
                                                          log_dir=run_dir)
        if run_dir is not None:
            runs.save_config(run_dir, args.task, *config_dicts(env_cfg, train_cfg))
            profiled = f" (PPO profile: {profile})" if profile is not None and train_cfg.method.name != "dreamerv3" else ""
            print(f"run folder: {run_dir}{profiled}", flush=True)
        try:
            runner.learn(train_cfg.runner.max_iterations, init_at_random_ep_len=True)
        except KeyboardInterrupt:  # Ctrl-C (or timeout --signal=INT) keeps what was learned so far
            if run_dir is not None and runner.env_steps > runner.env_steps_before:  # something was learned here
                path = os.path.join(run_dir, f"model_{runner.current_learning_iteration}.pt")
                runner.save(path)
                runs.mark_ended(run_dir, "interrupted", env_steps=runner.env_steps)
                print(f"interrupted: saved {path}", flush=True)
            raise  # run_main exits with 130, so a shell or a job queue sees the run was stopped
        if run_dir is not None:
            how = f"stopped: {runner.stop_reason}" if runner.stopped_at is not None else "completed"
            runs.mark_ended(run_dir, how, env_steps=runner.env_steps)
    finally:
        if run_dir is not None:
            runs.remove_if_unfinished(run_dir)
    if run_dir is not None:
        print(f"done: {run_dir}")
    return run_dir


def main() -> None:
    train(get_args("Train a humanoid_gym skill or task with PPO.", EXTRA, flags=TRAIN_FLAGS, example=EXAMPLE,
                   check=check_command_line))


if __name__ == "__main__":
    run_main(main)
