"""Rebuild a trained run: its saved config, its env (with play/eval overrides) and its policy."""

from __future__ import annotations

import os

from humanoid_gym.registry import config_dicts, task_registry
from humanoid_gym.utils import runs
from humanoid_gym.utils.config_check import check_saved_types, check_values
from humanoid_gym.utils.errors import UserError


def disable_training_randomisation(env_cfg) -> None:
    """The paper's evaluation protocol: observation noise, pushes and friction randomisation off."""
    env_cfg.noise.add_noise = False
    env_cfg.domain_rand.push_robots = False
    env_cfg.domain_rand.randomize_friction = False


def saved_configs(task: str, saved: dict, run_dir: str):
    """The task's configs with a run's saved values written in, each value type-checked first and
    every number checked after (a `.nan` is the right type)."""
    from humanoid_gym.rl.methods import saved_method

    method, _ = saved_method(saved)
    env_cfg, train_cfg = task_registry.get_cfgs(task, method=method)
    where = os.path.join(run_dir, runs.CONFIG_FILE)
    check_saved_types(env_cfg, saved["env"], where, "env.")
    check_saved_types(train_cfg, saved["train"], where, "train.")
    env_cfg, train_cfg = task_registry.get_cfgs(task, saved=saved)
    check_values(*config_dicts(env_cfg, train_cfg), where)
    return env_cfg, train_cfg


def resolve_run(args, default_num_envs: int = 1, edit_env_cfg=None):
    """(env_cfg, train_cfg, run_dir, checkpoint_path) of --task/--load_run/--checkpoint, the env
    config as play/evaluate use it, without building anything (sim2sim needs only the config).

    `edit_env_cfg(env_cfg)`, if given, changes the rebuilt config."""
    _, train_cfg = task_registry.get_cfgs(args.task)
    experiment = args.experiment_name or train_cfg.runner.experiment_name
    run_dir = runs.find_run(experiment, args.load_run if args.load_run is not None else -1)
    checkpoint = runs.find_checkpoint(run_dir, args.checkpoint if args.checkpoint is not None else -1)
    saved = runs.load_config(run_dir)
    if saved.get("task") != args.task:
        raise UserError(f"run {run_dir} was trained on task '{saved.get('task')}', not '{args.task}'")
    env_cfg, train_cfg = saved_configs(args.task, saved, run_dir)
    env_cfg.env.num_envs = args.num_envs or default_num_envs
    disable_training_randomisation(env_cfg)
    if edit_env_cfg is not None:
        edit_env_cfg(env_cfg)
    return env_cfg, train_cfg, run_dir, checkpoint


def load_run(args, default_num_envs: int = 1, edit_env_cfg=None):
    """(env, env_cfg, runner, train_cfg, run_dir, checkpoint_path) for --task/--load_run/--checkpoint.

    `edit_env_cfg(env_cfg)`, if given, changes the rebuilt config before the env is made."""
    env_cfg, train_cfg, run_dir, checkpoint = resolve_run(args, default_num_envs, edit_env_cfg)
    args.num_envs = env_cfg.env.num_envs
    env, env_cfg = task_registry.make_env(args.task, args, env_cfg)
    runner, train_cfg = task_registry.make_alg_runner(env, train_cfg=train_cfg, log_dir=None)
    runner.load(checkpoint)
    return env, env_cfg, runner, train_cfg, run_dir, checkpoint
