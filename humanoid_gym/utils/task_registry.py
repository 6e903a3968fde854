"""legged_gym's address of the registry: `from humanoid_gym.utils.task_registry import task_registry`
works first in a script, as there. The registry itself lives above envs/ and rl/
(humanoid_gym/registry.py); it is loaded on first use, so importing utils never loads them."""

_NAMES = ("task_registry", "TaskRegistry", "apply_train_args", "config_dicts", "set_seed")


def __getattr__(name: str):
    if name in _NAMES:
        from humanoid_gym import registry

        return getattr(registry, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(_NAMES)
