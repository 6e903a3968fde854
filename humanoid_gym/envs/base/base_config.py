"""legged_gym-style configuration: nested classes, instantiated recursively, varied by subclassing."""

from __future__ import annotations

import copy
import inspect


class BaseConfig:
    """A config is a class whose nested classes are config groups.

    Instantiating it turns every nested class into an instance (recursively), so that a run can
    edit its own copy without touching the class a user subclassed.
    """

    def __init__(self) -> None:
        self._init_member_classes(self)

    @staticmethod
    def _init_member_classes(obj) -> None:
        for key in dir(obj):
            if key.startswith("__"):
                continue
            var = getattr(obj, key)
            if inspect.isclass(var):
                instance = var()
                setattr(obj, key, instance)
                BaseConfig._init_member_classes(instance)
            elif isinstance(var, (list, dict)):
                # class-level mutables would otherwise be shared between instances
                setattr(obj, key, copy.deepcopy(var))


def to_dict(obj) -> dict:
    """A config instance as plain nested dicts (for yaml and for rsl_rl)."""
    if not hasattr(obj, "__dict__") and not inspect.isclass(obj):
        return obj
    result = {}
    for key in dir(obj):
        if key.startswith("_"):
            continue
        value = getattr(obj, key)
        if callable(value) and not inspect.isclass(value):
            continue
        if hasattr(value, "__dict__") or inspect.isclass(value):
            result[key] = to_dict(value)
        elif isinstance(value, tuple):
            result[key] = list(value)
        else:
            result[key] = copy.deepcopy(value)
    return result


def update_from_dict(obj, values: dict) -> None:
    """Write nested dict values into a config instance (loading a run's saved config)."""
    for key, value in values.items():
        current = getattr(obj, key, None)
        if isinstance(value, dict) and current is not None and hasattr(current, "__dict__"):
            update_from_dict(current, value)
        else:
            setattr(obj, key, value)
