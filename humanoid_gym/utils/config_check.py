"""Values read back from a run's config.yaml, checked against the types of the config classes, so a
hand-edited `decimation: two` is one error that names the key, not a traceback deep in the env."""

from __future__ import annotations

import numbers

from humanoid_gym.utils.errors import UserError


def _kind(value) -> str:
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, numbers.Integral):
        return "int"
    if isinstance(value, numbers.Real):
        return "float"
    if isinstance(value, str):
        return "str"
    if isinstance(value, (list, tuple)):
        return "list"
    if isinstance(value, dict):
        return "dict"
    if value is None:
        return "none"
    return "group" if hasattr(value, "__dict__") else type(value).__name__


# saved kind -> the config kinds it may stand for (yaml writes 1.0 as 1.0 but a user may write 1)
_FITS = {"int": {"int", "float"}, "float": {"float"}, "bool": {"bool"}, "str": {"str"}, "list": {"list"},
         "dict": {"dict", "group"}}
# keys that hold a run's name or its index (legged_gym's load_run: -1 or '<date>_<run>')
_NAME_OR_INDEX = {"load_run"}


def check_saved_types(cfg, saved: dict, where: str, path: str = "") -> None:
    """UserError at the first key of `saved` whose value cannot be what `cfg` holds there."""
    for key, value in saved.items():
        name = f"{path}{key}"
        if not hasattr(cfg, key):
            continue  # unknown keys are the config loader's to refuse
        current = getattr(cfg, key)
        expected, found = _kind(current), _kind(value)
        if expected == "group" and found == "dict":
            check_saved_types(current, value, where, name + ".")
            continue
        if expected in ("none", "dict") or found == "none" and expected != "group":
            continue  # optional values, and free-form dicts (reward scales, skills), take any content
        if expected == "float" and found == "int" or expected in _FITS.get(found, ()):
            continue
        if key in _NAME_OR_INDEX and found in ("int", "str"):
            continue
        raise UserError(f"{where}: '{name}' is {value!r} ({found}), but the config expects a {expected} "
                        f"like {current!r}; fix the value in the file")
