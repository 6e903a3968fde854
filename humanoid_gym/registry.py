"""The task registry (legged_gym's API): name -> (env class, env config, PPO config), and each
task's configs resolved from its classes, its method and a saved run's config.yaml (`get_cfgs`).

It sits above envs/ and rl/ (nothing there imports it) and registers every name of the catalog when
first imported. Its address is legged_gym's: `from humanoid_gym.utils import get_args, task_registry`
(utils/__init__.py loads this module on first use). A run from the command line is resolved and
built by run.py; `make_env` and `make_alg_runner` here are legged_gym's names for it (legged_gym_api.py).
"""

from __future__ import annotations

import copy
import os
from typing import Any

from rsl_rl.utils.utils import resolve_callable

from humanoid_gym.envs import catalog
from humanoid_gym.envs.base.base_config import to_dict, update_from_dict
from humanoid_gym.envs.base.config_layers import ConfigLayers, source_of
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg, LeggedRobotCfgPPO
from humanoid_gym.rl.methods import apply_method, method_label, saved_method
from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import check_task
from humanoid_gym.utils.config_check import check_saved_types, check_values
from humanoid_gym.utils.errors import UserError

# settings of a saved run that its rebuild does not take: those removed since (nothing read them), and
# those of how a run is stepped rather than what it trained.
# (terrain.mesh_type was retired once and is read again since rough terrain came: it is kept.)
RETIRED_ENV_KEYS = (("env", "send_timeouts"),
                    # how a run is stepped, not what it trained (the captured step is the same physics):
                    # the config classes' value, so runs saved when it was off step captured too
                    ("sim", "capture_env_step"))
# the stop on the training log's Task/error, replaced by runner.stop_rule (evaluation/evaluator.py)
RETIRED_TRAIN_KEYS = (("runner", "stop_at_threshold"), ("runner", "stop_at_error"), ("runner", "stop_patience"),
                      # counted in evaluations and a relative margin until the stop rule counted env-steps
                      # and standard errors: a resumed run takes the new rule's values
                      ("runner", "plateau_patience"), ("runner", "plateau_min_improvement"))



def _without_retired(saved: dict, retired=RETIRED_ENV_KEYS) -> dict:
    saved = copy.deepcopy(saved)
    for group, key in retired:
        saved.get(group, {}).pop(key, None)
    return saved


def config_layers() -> ConfigLayers:
    """An empty record of a resolution's layers, for get_cfgs(layers=...) and --print_config."""
    return ConfigLayers(LeggedRobotCfg, LeggedRobotCfgPPO)


class TaskRegistry:
    def __init__(self) -> None:
        self.task_classes: dict[str, type | str] = {}
        self.env_cfgs: dict[str, Any] = {}  # config instances (BaseConfig trees)
        self.train_cfgs: dict[str, Any] = {}

    def register(self, name: str, task_class: type | str, env_cfg, train_cfg) -> None:
        """`task_class`: the env class or its "module:Class" name (imported when an env is built);
        `env_cfg` and `train_cfg` are config instances; an empty experiment_name becomes `name`."""
        if not train_cfg.runner.experiment_name:
            train_cfg.runner.experiment_name = name
        self.task_classes[name] = task_class
        self.env_cfgs[name] = env_cfg
        self.train_cfgs[name] = train_cfg

    def task_names(self) -> list[str]:
        return sorted(self.task_classes)

    def get_task_class(self, name: str) -> type:
        check_task(name, self.task_names())
        task_class = self.task_classes[name]
        if isinstance(task_class, str):  # a catalog entry: its module loads now
            task_class = self.task_classes[name] = resolve_callable(task_class)
        return task_class

    def get_cfgs(self, name: str, saved: dict | None = None, method: str | None = None,
                 skills: list[str] | None = None, where: str = "the saved config",
                 layers: ConfigLayers | None = None):
        """Fresh copies of a task's configs, set up to train with `method` on `skills` (rl/methods.py;
        default: the task's own). `saved` (a run's config.yaml, read from `where`) overrides them,
        method included, so an old run is rebuilt as it was trained even if the repository's config
        changed since: each saved value is type-checked before it is written in, every number after.
        `layers`, if given, records each step for --print_config."""
        check_task(name, self.task_names())
        env_cfg = copy.deepcopy(self.env_cfgs[name])
        train_cfg = copy.deepcopy(self.train_cfgs[name])
        if layers is not None:
            layers.record_classes(self.env_cfgs[name], self.train_cfgs[name])
        without, chosen = None, method is not None or skills is not None
        saved_name, saved_without = saved_method(saved) if saved is not None else (None, [])
        if saved is not None and not chosen:
            method, without = saved_name, saved_without
        apply_method(train_cfg, name, method, skills, without)
        if chosen and saved_name is not None and \
                (train_cfg.method.name, list(train_cfg.method.without)) != (saved_name, list(saved_without)):
            trained = saved_name + (" w/o " + ", ".join(saved_without) if saved_without else "")
            run = os.path.dirname(where) if where.endswith(runs.CONFIG_FILE) else where
            raise UserError(f"run {run} trained {trained}, not {method_label(train_cfg)}: a resumed run continues "
                            "with its own method and skills (drop --method and --skills, or start a new run)")
        method_env = getattr(train_cfg.method, "env", None)
        if method_env is not None:  # a method's own env settings (DreamerV3: 16 worlds, final observations)
            update_from_dict(env_cfg, {"env": to_dict(method_env)}, "env.")
        if layers is not None:
            layers.record(f"method: {train_cfg.method.name}", env_cfg, train_cfg,
                          source=source_of(type(train_cfg.method)))
        if saved is not None:
            check_saved_types(env_cfg, saved["env"], where, "env.")
            check_saved_types(train_cfg, saved["train"], where, "train.")
            try:
                update_from_dict(env_cfg, _without_retired(saved["env"]), "env.")
                update_from_dict(train_cfg, _without_retired(saved["train"], RETIRED_TRAIN_KEYS), "train.")
            except UserError as e:
                raise UserError(f"{where}: {e}") from None
            check_values(to_dict(env_cfg), to_dict(train_cfg), where)
            if layers is not None:
                layers.record("saved run", env_cfg, train_cfg, source=where)
        return env_cfg, train_cfg

    def make_env(self, name: str, args=None, env_cfg=None):
        """legged_gym's: the env of task `name` from `env_cfg` (default: the task's config) with the
        command line's --num_envs and --seed (legged_gym_api.py, over run.py's `Run`)."""
        from humanoid_gym import legged_gym_api  # the layer above (.importlinter)

        if self is not task_registry:
            raise UserError("make_env builds from the package's task_registry")
        return legged_gym_api.make_env(name, args, env_cfg)

    def make_alg_runner(self, env, name: str | None = None, args=None, train_cfg=None, log_root="default",
                        log_dir: str | None = None):
        """legged_gym's: a PPO runner for `env` (legged_gym_api.py, over run.py's `Run`)."""
        from humanoid_gym import legged_gym_api  # the layer above (.importlinter)

        if self is not task_registry:
            raise UserError("make_alg_runner builds from the package's task_registry")
        return legged_gym_api.make_alg_runner(env, name, args, train_cfg, log_root, log_dir)


task_registry = TaskRegistry()
for _entry in catalog.CATALOG:
    task_registry.register(_entry.name, _entry.env_class, _entry.env_cfg(), _entry.train_cfg())
