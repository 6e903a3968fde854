"""Which layer of a config's resolution set each value (`--print_config`).

A run's config is the base class (LeggedRobotCfg / LeggedRobotCfgPPO) changed by layers, in order:
the task's config classes, the robot's overrides, the registered instance, the method, a saved
run's config.yaml, a script's protocol and the command line. `ConfigLayers` keeps a snapshot after
each layer; a value that differs from the base class is marked with the last layer that changed it.
"""

from __future__ import annotations

import inspect
import os

import yaml

from humanoid_gym import ROOT_DIR
from humanoid_gym.envs.base.base_config import to_dict

_MISSING = object()  # a key that a snapshot does not have yet


def class_layer(cls: type) -> str:
    """'robot: g1' for the class a robot's overrides made (`derive(..., layer=...)`), else
    'task: <class name>': a config class written in a task, skill or user file."""
    return cls.__dict__.get("_layer") or f"task: {cls.__name__}"


def source_of(cls: type) -> str:
    """The file a config class is written in, relative to the project where it is inside."""
    try:
        path = inspect.getsourcefile(cls)
    except (TypeError, OSError):
        return ""
    return os.path.relpath(path, ROOT_DIR) if path and path.startswith(ROOT_DIR + os.sep) else (path or "")


class ConfigLayers:
    """Snapshots of an env config and a PPO config, layer by layer, and the result as marked YAML."""

    def __init__(self, env_base: type, train_base: type) -> None:
        self.bases = {"env": env_base, "train": train_base}
        self.steps: dict[str, list[tuple[str, dict]]] = {"env": [], "train": []}
        self.sources: dict[str, str] = {}  # layer -> where it is written, in the order applied

    def record(self, label: str, env_cfg=None, train_cfg=None, source: str = "") -> None:
        """Snapshot the configs given (None: unchanged by this layer) after layer `label`."""
        for part, cfg in (("env", env_cfg), ("train", train_cfg)):
            if cfg is not None:
                self.steps[part].append((label, to_dict(cfg)))
        if label not in self.sources or source:
            self.sources[label] = source

    def record_classes(self, env_cfg, train_cfg) -> None:
        """The registered instances' config classes from their base class down, then the instances
        themselves (task_registry.register writes the experiment name into them)."""
        for part, cfg in (("env", env_cfg), ("train", train_cfg)):
            base = self.bases[part]
            for cls in reversed(type(cfg).__mro__):
                if isinstance(cls, type) and issubclass(cls, base) and cls is not base:
                    label = class_layer(cls)
                    self.record(label, **{f"{part}_cfg": cls()},
                                source="" if label.startswith("robot") else source_of(cls))
        self.record("registry", env_cfg, train_cfg, source="task_registry.register")

    def marks(self, part: str) -> dict[tuple, str]:
        """path (tuple of keys) -> the layer that set it, for every leaf of the last snapshot of
        `part` that differs from the base class."""
        base = to_dict(self.bases[part]())
        steps = self.steps[part]
        if not steps:
            return {}
        out = {}
        for path, value in _leaves(steps[-1][1]):
            if _get(base, path) == value:
                continue
            label, previous = "", _get(base, path)
            for step_label, snapshot in steps:
                current = _get(snapshot, path)
                if current != previous:
                    label = step_label
                previous = current
            out[path] = label
        return out

    def yaml(self, header: str = "") -> str:
        """The last snapshots as {"env": ..., "train": ...} YAML, each value that differs from the
        base class followed by `# <layer>`; yaml.safe_load reads back exactly the values."""
        lines = [f"# {line}" if line else "#" for line in header.splitlines()]
        marked = {label for part in ("env", "train") for label in self.marks(part).values()}
        used = [label for label in self.sources if label in marked]
        if used:
            lines.append(f"# a value that differs from {self.bases['env'].__name__} / "
                         f"{self.bases['train'].__name__} says which layer set it:")
            for label in used:
                source = self.sources.get(label, "")
                lines.append(f"#   {label}" + (f"  ({source})" if source else ""))
        for part in ("env", "train"):
            if not self.steps[part]:
                continue
            lines.append(f"{part}:")
            _emit(self.steps[part][-1][1], self.marks(part), (), 1, lines)
        return "\n".join(lines) + "\n"


def _leaves(tree: dict, prefix: tuple = ()):
    for key, value in tree.items():
        if isinstance(value, dict) and value:
            yield from _leaves(value, prefix + (key,))
        else:
            yield prefix + (key,), value


def _get(tree, path: tuple):
    for key in path:
        if not isinstance(tree, dict) or key not in tree:
            return _MISSING
        tree = tree[key]
    return tree


def _flow(value) -> str:
    """One value as YAML on one line (flow style), quoted where YAML needs it."""
    return yaml.safe_dump([value], default_flow_style=True, width=1 << 30, sort_keys=False).strip()[1:-1]


def _emit(tree: dict, marks: dict, prefix: tuple, depth: int, lines: list) -> None:
    indent = "  " * depth
    for key, value in tree.items():
        path = prefix + (key,)
        if isinstance(value, dict) and value:
            lines.append(f"{indent}{_flow(key)}:")
            _emit(value, marks, path, depth + 1, lines)
        else:
            mark = f"  # {marks[path]}" if path in marks else ""
            lines.append(f"{indent}{_flow(key)}: {_flow(value)}{mark}")
