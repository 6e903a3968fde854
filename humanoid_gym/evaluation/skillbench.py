"""The SkillBench table of one robot from what the tree holds: every run folder under runs/<robot>_<task>/
is a row. A finished run keeps its saved evaluation (evaluation/model_<it>_paper.csv, written by
evaluate.py when it finished) and is read; a run still training keeps its newest checkpoint and is
evaluated now, by the paper protocol on 4 CPU worlds of its own simulator. Each row also says how much of the
reference's budget the run used, how long it trained and on which cards.

Where a run trained comes from its checkpoint's `hardware` entries (one per training process, see
utils/hardware.py) and, for chunks trained before checkpoints recorded it, from hardware.yaml beside
them (the same entries, written from the run's notes); env-steps that neither records are "unrecorded".
"""

from __future__ import annotations

import csv
import glob
import math
import os
import re
from dataclasses import dataclass, field
from functools import cached_property

import yaml

from humanoid_gym.envs.catalog import CATALOG
from humanoid_gym.evaluation.curves import events_seconds
from humanoid_gym.evaluation.tables import env_steps_text, error_cell, falls_cell, markdown_grid
from humanoid_gym.utils import hardware, runs

# the reference trains every task at 4,096 worlds x 60 steps an iteration; the task configs keep its
# iteration counts (at 24 steps: README, Training budget)
REFERENCE_WORLDS, REFERENCE_STEPS_PER_ENV = 4096, 60
SAVED_EVALUATION = re.compile(r"^model_(\d+)_paper\.csv$")
HARDWARE_FILE = "hardware.yaml"
HEADER = ["task", "method", "iteration", "Error", "success", "falls", "Tilt [rad]", "h [m]", "τ [N·m]", "P paper / true [W]",
          "env-steps", "of the reference's", "wall-clock", "trained on", "ended", "row from"]


def skillbench_tasks(robot: str) -> list[str]:
    """The robot's SkillBench task names, in the catalog's (the paper's) order."""
    return [e.name for e in CATALOG if e.env_class.startswith("humanoid_gym.envs.tasks.")
            and e.robot is not None and e.robot.name == robot]


def reference_env_steps(task: str) -> int:
    """The reference's budget of `task` in env-steps: its iterations (the catalog config's cap) x 60
    steps x 4,096 worlds."""
    train_cfg = next(e.train_cfg for e in CATALOG if e.name == task)
    return int(train_cfg.runner.max_iterations) * REFERENCE_STEPS_PER_ENV * REFERENCE_WORLDS


@dataclass
class RunRecord:
    """A run folder of runs/: its method, its newest checkpoint and its saved evaluations."""
    task: str
    folder: str
    config: dict
    checkpoint: str | None = None  # newest model_<it>.pt
    saved: dict[int, str] = field(default_factory=dict)  # iteration -> evaluation/model_<it>_paper.csv

    @property
    def method(self) -> str:
        cfg = (self.config.get("train") or {}).get("method") or {}
        without = cfg.get("without") or []
        return str(cfg.get("name", "?")) + (" w/o " + ", ".join(without) if without else "")

    @property
    def ended(self) -> str:
        """How its newest chunk ended, in a word: threshold, plateau, interrupted, completed, failed,
        or "training" where it has not (config.yaml's `ended`)."""
        how = str(((self.config.get("ended") or {}).get("how")) or "training")
        for word in ("threshold", "plateau"):
            if how.startswith("stopped") and word in how:
                return word
        return how.split(":")[0]

    @property
    def skills(self) -> list[str]:
        return list(((self.config.get("train") or {}).get("policy") or {}).get("skills") or {})

    @cached_property
    def earlier_chunks(self) -> dict:
        """hardware.yaml: `trained_on` (card, env-steps) and `seconds` of the chunks trained before
        checkpoints recorded their hardware, written from the run's notes; {} where there is none."""
        path = os.path.join(self.folder, HARDWARE_FILE)
        if not os.path.isfile(path):
            return {}
        with open(path) as f:
            return yaml.safe_load(f) or {}

    @cached_property
    def recorded_hardware(self) -> list[dict]:
        """The `hardware` entries of its newest checkpoint (read once); [] without one."""
        if self.checkpoint is None:
            return []
        infos = runs.load_checkpoint(self.checkpoint, map_location="cpu").get("infos") or {}
        return list(infos.get("hardware") or [])

    def needs_evaluation(self) -> bool:
        """Its newest checkpoint has no saved evaluation."""
        return self.checkpoint is not None and checkpoint_iteration(self.checkpoint) not in self.saved


def checkpoint_iteration(path: str) -> int:
    return int(os.path.basename(path)[len("model_"):-len(".pt")])


def find_records(robot: str, root: str | None = None) -> list[RunRecord]:
    """Every run folder under `root`/<robot>_<task>/ for the robot's SkillBench tasks (default root:
    the project's runs/), task by task in the paper's order."""
    root = root or os.path.join(runs.ROOT_DIR, "runs")
    records = []
    for task in skillbench_tasks(robot):
        for folder in sorted(glob.glob(os.path.join(root, task, "*", runs.CONFIG_FILE))):
            folder = os.path.dirname(folder)
            models = sorted(glob.glob(os.path.join(folder, "model_*.pt")), key=checkpoint_iteration)
            saved = saved_evaluations(folder)
            records.append(RunRecord(task, folder, runs.load_config(folder), models[-1] if models else None, saved))
    return records


def saved_evaluations(folder: str) -> dict[int, str]:
    """iteration -> the run's saved paper-protocol evaluation of that checkpoint."""
    where = os.path.join(folder, "evaluation")
    names = os.listdir(where) if os.path.isdir(where) else []
    return {int(m.group(1)): os.path.join(where, name) for name in names for m in [SAVED_EVALUATION.match(name)] if m}


def read_saved(path: str) -> dict:
    """The summary of a saved evaluation (its csv's first row), numbers as numbers."""
    with open(path, newline="") as f:
        row = next(csv.DictReader(f), None)
    if row is None:
        raise ValueError(f"{path}: no row")
    summary: dict = {}
    for key, text in row.items():
        if text in ("", None):
            summary[key] = None
        elif text in ("True", "False"):
            summary[key] = text == "True"
        else:
            try:
                summary[key] = int(text) if key in ("rollouts", "falls", "diverged", "steps", "env_steps") else float(text)
            except ValueError:
                summary[key] = text
    return summary


def ledger(record: RunRecord) -> list[dict]:
    """Where the run trained: hardware.yaml's chunks, then those its checkpoint records."""
    return list(record.earlier_chunks.get("trained_on") or []) + record.recorded_hardware


def training_seconds(record: RunRecord) -> float | None:
    """The run's wall-clock of training (collection, update and its evaluations): hardware.yaml's
    seconds plus those its checkpoint records; without hardware.yaml, its events' spans."""
    if "seconds" not in record.earlier_chunks:
        return events_seconds(record.folder)
    return float(record.earlier_chunks["seconds"]) + sum(float(e["seconds"]) for e in record.recorded_hardware)


def duration_text(seconds: float | None) -> str:
    if seconds is None:
        return "–"
    minutes = seconds / 60.0
    return f"{minutes:.0f} min" if minutes < 120 else f"{minutes / 60.0:.1f} h"


def trained_on(entries: list[dict], env_steps: int | None) -> str:
    """"NVIDIA H100 80GB HBM3 176.9M + CPU, 1 of 2 threads 8.0M", with what no entry accounts for."""
    per_card = hardware.env_steps_per_card(entries)
    unrecorded = (env_steps or 0) - sum(per_card.values())
    if env_steps and unrecorded > 0.01 * env_steps:
        per_card["unrecorded"] = unrecorded
    return " + ".join(f"{card} {env_steps_text(steps)}" for card, steps in per_card.items()) or "–"


def row(record: RunRecord, iteration: int, summary: dict, source: str) -> list[str]:
    """The table's cells of one run's summary of checkpoint `iteration` (evaluate.py's, or a saved one)."""
    env_steps = summary.get("env_steps") or None
    threshold = summary.get("success_threshold")
    error = error_cell(summary, "±")
    if threshold is not None and not math.isnan(float(threshold)) and summary.get("error_mean") is not None \
            and summary["error_mean"] < threshold:
        error = f"**{error}** ✓"
    success = summary.get("success_rate")
    success = "–" if success is None or math.isnan(float(success)) else f"{100 * float(success):.0f}%"
    share = f"{env_steps / reference_env_steps(record.task):.3f}" if env_steps else "–"
    skills = " + ".join(record.skills)
    power = f"{summary['power_ref']:.2f} / {summary['power']:.2f}"
    return [record.task, record.method + (f" ({skills})" if skills else ""), str(iteration), error, success,
            falls_cell(summary), f"{summary['tilt']:.3f}", f"{summary['height']:.3f}", f"{summary['torque']:.2f}",
            power, env_steps_text(env_steps), share, duration_text(training_seconds(record)),
            trained_on(ledger(record), env_steps), record.ended, source]


def markdown(rows: list[list[str]]) -> str:
    return markdown_grid(HEADER, rows)
