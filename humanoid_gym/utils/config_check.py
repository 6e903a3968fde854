"""Values read back from a run's config.yaml, checked against the types of the config classes, and
every config's numbers checked before a run is built, so a hand-edited `decimation: two` or a `.nan`
reward scale is one error that names the key, not a traceback deep in the env or a run that trains
to `mean return nan`."""

from __future__ import annotations

import math
import numbers

from humanoid_gym.utils.cli import SEED_LIMIT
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
        if expected == "dict" and found == "dict" and _numbers_only(current):
            # a free-form mapping of numbers (joint angles, reward scales): its entries stay numbers
            for entry, item in value.items():
                if isinstance(item, bool) or not isinstance(item, (int, float)):
                    raise UserError(f"{where}: '{name}.{entry}' is {item!r}, but the config expects a number "
                                    f"there (as in {dict(list(current.items())[:2])!r}); fix the value in the file")
            continue
        if expected in ("none", "dict") or found == "none" and expected != "group":
            continue  # optional values, and free-form dicts (skills), take any content
        if expected in _FITS.get(found, ()):
            continue
        if key in _NAME_OR_INDEX and found in ("int", "str"):
            continue
        raise UserError(f"{where}: '{name}' is {value!r} ({found}), but the config expects a {expected} "
                        f"like {current!r}; fix the value in the file")


def _numbers_only(mapping: dict) -> bool:
    values = list(mapping.values())
    return bool(values) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


# keys whose value divides time or counts worlds: zero or less has no meaning
_POSITIVE = ("env.sim.dt", "env.control.decimation", "env.env.num_envs")


def _first_non_finite(value, name: str):
    if isinstance(value, dict):
        for key, item in value.items():
            found = _first_non_finite(item, f"{name}.{key}" if name else str(key))
            if found:
                return found
    elif isinstance(value, (list, tuple)):
        for i, item in enumerate(value):
            found = _first_non_finite(item, f"{name}[{i}]")
            if found:
                return found
    elif isinstance(value, numbers.Real) and not isinstance(value, bool) and not math.isfinite(value):
        return name, value
    return None


def check_values(env: dict, train: dict, where: str) -> None:
    """UserError at the first number of a run's two configs (as dicts, after every override) that is
    not finite, a time step or world count that is not positive, or a seed numpy cannot take; `where`
    says where the values came from (a config.yaml, or the task's config classes)."""
    values = {"env": env, "train": train}
    found = _first_non_finite(values, "")
    if found:
        name, value = found
        raise UserError(f"{where}: '{name}' is {value!r}; config numbers must be finite")
    for name in _POSITIVE:
        value = values
        for key in name.split("."):
            value = value.get(key) if isinstance(value, dict) else None
        if isinstance(value, numbers.Real) and not value > 0:
            raise UserError(f"{where}: '{name}' must be positive, not {value!r}")
    seed = train.get("seed")
    if isinstance(seed, numbers.Integral) and not -1 <= seed < SEED_LIMIT:
        raise UserError(f"{where}: 'train.seed' must be -1 (draw one) or between 0 and 2**32 - 1 (got {seed!r})")
