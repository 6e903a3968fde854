"""Helpers every layer may use: flags and one-line errors, run folders, checks, math, tables.

`from humanoid_gym.utils import get_args, task_registry` is legged_gym's address of the flags and of
the registry, so a legged_gym user's scripts run with only the package name changed.
"""

from humanoid_gym.utils.cli import get_args  # noqa: F401
from humanoid_gym.utils.state_logger import Logger  # noqa: F401

# The registry lives above envs/ and rl/ (humanoid_gym/registry.py), which import utils: it is
# loaded on first use of these names (PEP 562). This is the one import that goes up the layers, for
# users' scripts; .importlinter names it, and forbids the package below the scripts to use this address.
_REGISTRY_NAMES = ("task_registry", "set_seed")
_EXPORT_NAMES = ("export_policy_as_jit",)  # rl/export.py, legged_gym's address for it


def __getattr__(name: str):
    if name in _REGISTRY_NAMES:
        from humanoid_gym import registry

        return getattr(registry, name)
    if name in _EXPORT_NAMES:
        from humanoid_gym.rl import export

        return getattr(export, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_REGISTRY_NAMES, *_EXPORT_NAMES])
