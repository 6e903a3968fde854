"""legged_gym-style configuration: nested classes, instantiated recursively, varied by subclassing."""

from __future__ import annotations

import copy
import difflib
import inspect

from humanoid_gym.utils.errors import UserError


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


def _is_group(value) -> bool:
    return inspect.isclass(value) or (hasattr(value, "__dict__") and not callable(value))


def config_keys(obj) -> list[str]:
    """The public settings and groups of a config class or instance."""
    return [k for k in dir(obj) if not k.startswith("_") and (_is_group(getattr(obj, k)) or not callable(getattr(obj, k)))]


def to_dict(obj) -> dict:
    """A config instance as plain nested dicts (for yaml and for rsl_rl)."""
    if not _is_group(obj):
        return obj
    result: dict = {}
    for key in config_keys(obj):
        value = getattr(obj, key)
        if _is_group(value):
            result[key] = to_dict(value)
        elif isinstance(value, tuple):
            result[key] = list(value)
        else:
            result[key] = copy.deepcopy(value)
    return result


def _known(obj, key: str, path: str) -> object:
    """obj.key, or a UserError naming the full path and the nearest existing names: a typo in an
    override must not create a setting nothing reads."""
    if key in config_keys(obj):
        return getattr(obj, key)
    raise UserError(f"unknown config key '{path}{key}'{did_you_mean(key, config_keys(obj))}")


def did_you_mean(name: str, known) -> str:
    """'; did you mean a, b?' with the names of `known` nearest to `name`, else '; known: ...'."""
    known = list(known)
    near = difflib.get_close_matches(name, known, n=3)
    if near:
        return f"; did you mean {', '.join(near)}?"
    return f"; known: {', '.join(known)}" if known else "; there are none"


def update_from_dict(obj, values: dict, path: str = "") -> None:
    """Write nested dict values into a config instance (a run's saved config, an evaluation
    override); every key must already exist."""
    for key, value in values.items():
        current = _known(obj, key, path)
        if isinstance(value, dict) and _is_group(current):
            update_from_dict(current, value, f"{path}{key}.")
        else:
            setattr(obj, key, value)


def derive(base: type, name: str, values: dict, path: str = "", layer: str = "") -> type:
    """A subclass of config class `base` named `name` with nested `values` overriding its settings,
    as a hand-written `class name(base)` with nested group subclasses would. `layer` names where the
    values come from, for --print_config (envs/base/config_layers.py)."""
    attrs: dict[str, object] = {"_layer": layer} if layer else {}
    for key, value in values.items():
        current = _known(base, key, path)
        if isinstance(value, dict) and inspect.isclass(current):
            attrs[key] = derive(current, key, value, f"{path}{key}.")
        else:
            attrs[key] = value
    return type(name, (base,), attrs)
