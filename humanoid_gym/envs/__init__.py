"""Skills, tasks and robots. The registered names are in envs/catalog.py; the registry
(`from humanoid_gym.utils import task_registry`) registers them on first use.

`from humanoid_gym.envs import *` gives what legged_gym's gives: the base classes and every env and
config class the catalog defines or uses (H1WalkingCfg, WalkingEnv, LeggedRobot, ...). They load on
that import (PEP 562), so importing a light module of this package loads no torch, warp or mujoco.
"""

from __future__ import annotations

import importlib

_BASE = {"LeggedRobot": "humanoid_gym.envs.base.legged_robot:LeggedRobot",
         "LeggedRobotCfg": "humanoid_gym.envs.base.legged_robot_config:LeggedRobotCfg",
         "LeggedRobotCfgPPO": "humanoid_gym.envs.base.legged_robot_config:LeggedRobotCfgPPO"}


def _catalog_addresses() -> dict[str, str]:
    """Public name -> "module:Class" of every config class the catalog holds and env class it names."""
    catalog = importlib.import_module("humanoid_gym.envs.catalog")  # config modules only: no torch
    names = dict(_BASE)
    for e in catalog.CATALOG:
        names.setdefault(e.env_class.rsplit(":", 1)[1], e.env_class)
    for name, value in vars(catalog).items():
        if isinstance(value, type) and name[0].isupper() and not name.startswith("_") and name != "Entry":
            names.setdefault(name, f"humanoid_gym.envs.catalog:{name}")
    return names


def __getattr__(name: str):
    if name == "__all__":
        return list(_catalog_addresses())
    if name[:1].isupper():  # a submodule (`observations`) is found by the import system, not here
        address = _catalog_addresses().get(name)
        if address is not None:
            module, attr = address.split(":")
            return getattr(importlib.import_module(module), attr)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
