"""legged_gym's API over the project's own, in one place: what a legged_gym user's scripts call.

- `task_registry.make_env(name=, args=)` and `task_registry.make_alg_runner(env=, name=, args=)`
  (registry.py's methods call these), and `update_cfg_from_args`, legged_gym's one place where the
  command line enters a config: each builds or edits through run.py's `Run`;
- `from humanoid_gym.utils import get_args, task_registry, export_policy_as_jit` (utils/__init__.py:
  the addresses, loaded on first use), `--headless` accepted and ignored (utils/cli.py);
- the env's legged_gym names (`feet_indices`, `extras["episode"]`, `dof_pos`, ...: envs/base/legged_robot.py)
  and `ppo_runner.log_dir` (rl/runner.py), which are the env's and runner's own attributes.

The project's scripts resolve a run once (`run.resolve`) and never come here.
"""

from __future__ import annotations

import weakref

from humanoid_gym.registry import task_registry
from humanoid_gym.run import (
    Run,
    apply_env_flags,
    apply_run_flags,
    config_dicts,
    locate_run,
    resolved_skills,
    run_folder_name,
    run_for_config,
)
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError


def update_cfg_from_args(env_cfg, train_cfg, args):
    """legged_gym's one place where command-line values enter a config: --num_envs into `env_cfg`
    (without it, on the CPU, a config's thousands of worlds become CPU_NUM_ENVS), the run flags and
    --seed into `train_cfg`. Either config may be None, and so may `args` (no flags)."""
    if env_cfg is not None:
        apply_env_flags(env_cfg, args, getattr(args, "num_envs", None), getattr(args, "device", None))
    if train_cfg is not None and args is not None:
        apply_run_flags(train_cfg, args)
    return env_cfg, train_cfg


def make_env(name: str, args=None, env_cfg=None):
    """legged_gym's `task_registry.make_env`: the env of task `name` built from `env_cfg` (default:
    the task's config) with the command line's --num_envs; seeded with --seed, else the task's PPO
    seed."""
    task_registry.get_task_class(name)
    if env_cfg is None:
        env_cfg, _ = task_registry.get_cfgs(name)
    return run_for_config(name, env_cfg, args).make_env(), env_cfg


def make_alg_runner(env, name: str | None = None, args=None, train_cfg=None, log_root="default",
                    log_dir: str | None = None):
    """legged_gym's `task_registry.make_alg_runner`: a PPO runner for `env` from `train_cfg` (default:
    the task's config) with the command line's run flags. Its logs and checkpoints go to `log_dir`,
    else as legged_gym's `log_root` says: "default" a new run folder under logs/<experiment_name>/
    holding the config.yaml that play.py and evaluate.py rebuild the run from (removed again if it
    never gets a checkpoint), None none. With `runner.resume` the checkpoint `runner.load_run` /
    `runner.checkpoint` name (-1: the newest) is loaded."""
    if train_cfg is None:
        if name is None:
            raise UserError("make_alg_runner needs a task name or a train_cfg")
        _, train_cfg = task_registry.get_cfgs(name)
    update_cfg_from_args(None, train_cfg, args)
    r = train_cfg.runner
    resume_path = locate_run(r.experiment_name, r.load_run, r.checkpoint)[1] if r.resume else None
    skills = resolved_skills(env.cfg, train_cfg)  # before the config is saved: it records their architecture
    made_here = log_dir is None and log_root is not None
    if made_here:
        if name is None:
            raise UserError("make_alg_runner needs the task name to record its run (or log_root=None)")
        experiment = r.experiment_name if log_root == "default" else log_root
        folder = runs.RunFolder(experiment, run_folder_name(env.cfg, train_cfg))
        folder.save_config(name, *config_dicts(env.cfg, train_cfg))
        log_dir = folder.path
    run = Run(name or "", env.cfg, train_cfg, str(env.device), train_cfg.seed, "make_alg_runner", None, resume_path,
              skills=skills)
    runner = run.make_runner(env, log_dir)
    if made_here:  # train.py ends its runs itself; a script of legged_gym's kind cannot
        weakref.finalize(runner, folder.close, "process exited")
    return runner, train_cfg
