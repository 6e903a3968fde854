"""Run folders: logs/<experiment>/<date>_<run>/ with config.yaml and model_<it>.pt."""

from __future__ import annotations

import os
import re
import shutil
from datetime import datetime

import yaml

from humanoid_gym import logs_dir
from humanoid_gym.utils.errors import UserError

CONFIG_FILE = "config.yaml"
_MODEL = re.compile(r"^model_(\d+)\.pt$")


def experiment_dir(experiment_name: str) -> str:
    return os.path.join(logs_dir(), experiment_name)


def new_run_dir(experiment_name: str, run_name: str = "") -> str:
    stamp = datetime.now().strftime("%Y-%m-%d_%H-%M-%S")
    name = f"{stamp}_{run_name}" if run_name else stamp
    return os.path.join(experiment_dir(experiment_name), name)


def checkpoints(run_dir: str) -> list[tuple[int, str]]:
    found = []
    for f in os.listdir(run_dir) if os.path.isdir(run_dir) else []:
        m = _MODEL.match(f)
        if m:
            found.append((int(m.group(1)), os.path.join(run_dir, f)))
    return sorted(found)


def find_run(experiment_name: str, load_run: str | int = -1) -> str:
    """A run folder by name, or the latest (-1) run of the experiment that holds a checkpoint."""
    root = experiment_dir(experiment_name)
    if str(load_run) not in ("-1", ""):
        path = load_run if os.path.isabs(str(load_run)) else os.path.join(root, str(load_run))
        if not os.path.isdir(path):
            raise UserError(f"run '{load_run}' not found: looked for {path}")
        return path
    runs = sorted(d for d in os.listdir(root) if os.path.isdir(os.path.join(root, d))) if os.path.isdir(root) else []
    runs = [r for r in runs if checkpoints(os.path.join(root, r))]
    if not runs:
        raise UserError(f"no run with a checkpoint found: looked in {root}")
    return os.path.join(root, runs[-1])


def find_checkpoint(run_dir: str, checkpoint: int = -1) -> str:
    found = checkpoints(run_dir)
    if not found:
        raise UserError(f"no checkpoint (model_<it>.pt) in {run_dir}")
    if int(checkpoint) == -1:
        return found[-1][1]
    for it, path in found:
        if it == int(checkpoint):
            return path
    raise UserError(f"checkpoint {checkpoint} not in {run_dir}; it has {[it for it, _ in found]}")


def save_config(run_dir: str, task: str, env_cfg: dict, train_cfg: dict) -> None:
    os.makedirs(run_dir, exist_ok=True)
    with open(os.path.join(run_dir, CONFIG_FILE), "w") as f:
        yaml.safe_dump({"task": task, "env": env_cfg, "train": train_cfg}, f, sort_keys=False)


def load_config(run_dir: str) -> dict:
    path = os.path.join(run_dir, CONFIG_FILE)
    if not os.path.isfile(path):
        raise UserError(f"run {run_dir} has no {CONFIG_FILE}")
    with open(path) as f:
        return yaml.safe_load(f)


def remove_if_unfinished(run_dir: str) -> None:
    """A run that never wrote a checkpoint is not a run: leave nothing half-written behind."""
    if os.path.isdir(run_dir) and not checkpoints(run_dir):
        shutil.rmtree(run_dir, ignore_errors=True)
        parent = os.path.dirname(run_dir)
        if os.path.isdir(parent) and not os.listdir(parent):
            os.rmdir(parent)
