"""legged_gym's task registry: name -> (env class, env config, PPO config).

It sits above envs/ and rl/ (nothing there imports it) and registers every name of the catalog
when first imported; `humanoid_gym.utils.task_registry` is the legged_gym address of the same object.
"""

from __future__ import annotations

import copy
import random

import numpy as np
import torch

from humanoid_gym.envs import catalog
from humanoid_gym.envs.base.base_config import to_dict, update_from_dict
from humanoid_gym.utils.cli import check_task
from humanoid_gym.utils.errors import UserError


def set_seed(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    if torch.cuda.is_available():
        torch.cuda.manual_seed_all(seed)


# settings runs saved before they were removed (nothing read them): dropped when such a run is rebuilt.
# (terrain.mesh_type was retired once and is read again since rough terrain came: it is kept.)
RETIRED_ENV_KEYS = (("env", "send_timeouts"),)


def _without_retired(saved_env: dict) -> dict:
    saved_env = copy.deepcopy(saved_env)
    for group, key in RETIRED_ENV_KEYS:
        saved_env.get(group, {}).pop(key, None)
    return saved_env


class TaskRegistry:
    def __init__(self) -> None:
        self.task_classes: dict[str, type] = {}
        self.env_cfgs: dict[str, object] = {}
        self.train_cfgs: dict[str, object] = {}

    def register(self, name: str, task_class: type, env_cfg, train_cfg) -> None:
        """`env_cfg` and `train_cfg` are config instances; an empty experiment_name becomes `name`."""
        if not train_cfg.runner.experiment_name:
            train_cfg.runner.experiment_name = name
        self.task_classes[name] = task_class
        self.env_cfgs[name] = env_cfg
        self.train_cfgs[name] = train_cfg

    def task_names(self) -> list[str]:
        return sorted(self.task_classes)

    def _check(self, name: str) -> None:
        check_task(name, self.task_names())

    def get_task_class(self, name: str) -> type:
        self._check(name)
        return self.task_classes[name]

    def get_cfgs(self, name: str, saved: dict | None = None, method: str | None = None,
                 skills: list[str] | None = None):
        """Fresh copies of a task's configs, set up to train with `method` on `skills` (rl/methods.py;
        default: the task's own); `saved` (a run's config.yaml) overrides them, method included, so
        an old run is rebuilt as it was trained even if the repository's config changed since."""
        from humanoid_gym.rl.methods import apply_method, saved_method

        self._check(name)
        env_cfg = copy.deepcopy(self.env_cfgs[name])
        train_cfg = copy.deepcopy(self.train_cfgs[name])
        without = None
        if saved is not None and method is None:
            method, without = saved_method(saved)
        apply_method(train_cfg, name, method, skills, without)
        if saved is not None:
            update_from_dict(env_cfg, _without_retired(saved["env"]))
            update_from_dict(train_cfg, saved["train"])
        return env_cfg, train_cfg

    def make_env(self, name: str, args=None, env_cfg=None):
        task_class = self.get_task_class(name)
        if env_cfg is None:
            env_cfg, _ = self.get_cfgs(name)
        device = getattr(args, "device", None) or ("cuda:0" if torch.cuda.is_available() else "cpu")
        if args is not None and getattr(args, "num_envs", None) is not None:
            env_cfg.env.num_envs = args.num_envs
        elif torch.device(device).type == "cpu" and env_cfg.env.num_envs > 64:
            env_cfg.env.num_envs = 16  # a laptop-sized default; the GPU default stays the config's
        _, train_cfg = self.get_cfgs(name)
        seed = getattr(args, "seed", None)
        set_seed(seed if seed is not None else train_cfg.seed)
        env = task_class(cfg=env_cfg, device=device)
        return env, env_cfg

    def make_alg_runner(self, env, name: str | None = None, args=None, train_cfg=None, log_dir: str | None = None):
        from humanoid_gym.rl.runner import Runner, rsl_rl_config

        if train_cfg is None:
            if name is None:
                raise UserError("make_alg_runner needs a task name or a train_cfg")
            _, train_cfg = self.get_cfgs(name)
        apply_train_args(train_cfg, args)
        from humanoid_gym.utils.cli import is_verbose

        runner = Runner(env, rsl_rl_config(train_cfg, env), log_dir=log_dir, device=str(env.device),
                        full_log_interval=train_cfg.runner.full_log_interval, verbose=is_verbose(),
                        stop_at_error=stop_level(train_cfg, env.cfg), stop_patience=train_cfg.runner.stop_patience)
        return runner, train_cfg


def stop_level(train_cfg, env_cfg) -> float | None:
    """The logged Task/error below which training may stop early (None: never)."""
    r = train_cfg.runner
    if r.stop_at_error is not None:
        return float(r.stop_at_error)
    threshold = env_cfg.evaluation.success_threshold
    return float(threshold) if r.stop_at_threshold and threshold is not None else None


def apply_train_args(train_cfg, args) -> None:
    if args is None:
        return
    r = train_cfg.runner
    for flag in ("experiment_name", "run_name", "max_iterations", "load_run", "checkpoint"):
        value = getattr(args, flag, None)
        if value is not None:
            setattr(r, flag, value)
    if getattr(args, "resume", False):
        r.resume = True
    if getattr(args, "seed", None) is not None:
        train_cfg.seed = args.seed


def config_dicts(env_cfg, train_cfg) -> tuple[dict, dict]:
    return to_dict(env_cfg), to_dict(train_cfg)


task_registry = TaskRegistry()
for _entry in catalog.CATALOG:
    task_registry.register(_entry.name, _entry.env_class, _entry.env_cfg(), _entry.train_cfg())
