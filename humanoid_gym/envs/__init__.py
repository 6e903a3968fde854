"""Skills, tasks and robots. The registered names are in envs/catalog.py; the registry
(`from humanoid_gym.utils import task_registry`) registers them on first use.

`from humanoid_gym.envs import *` gives what legged_gym's gives: the base classes and every env and
config class the catalog defines or uses (H1WalkingCfg, WalkingEnv, LeggedRobot, ...). They load on
that import (PEP 562), so importing a light module of this package loads no torch, warp or mujoco.
"""

from __future__ import annotations

import ast
import os


def _catalog_names() -> list[str]:
    """The public names catalog.py imports from envs/ or assigns, read from its source."""
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "catalog.py")) as f:
        tree = ast.parse(f.read())
    names = []
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("humanoid_gym.envs"):
            names += [alias.asname or alias.name for alias in node.names]
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                names += [n.id for n in (target.elts if isinstance(target, ast.Tuple) else [target])
                          if isinstance(n, ast.Name)]
    return [n for n in dict.fromkeys(names) if not n.startswith("_") and n[0].isupper() and n != "CATALOG"]


_BASE = {"LeggedRobot": "humanoid_gym.envs.base.legged_robot",
         "LeggedRobotCfg": "humanoid_gym.envs.base.legged_robot_config",
         "LeggedRobotCfgPPO": "humanoid_gym.envs.base.legged_robot_config"}


def __getattr__(name: str):
    if name == "__all__":
        return [*_BASE, *(n for n in _catalog_names() if n not in _BASE)]
    import importlib

    if name in _BASE:
        return getattr(importlib.import_module(_BASE[name]), name)
    if name in _catalog_names():  # only these: `from humanoid_gym.envs import observations` is a submodule
        return getattr(importlib.import_module("humanoid_gym.envs.catalog"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
