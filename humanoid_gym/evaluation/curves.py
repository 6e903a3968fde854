"""A run folder's curves from its TensorBoard events: each events file is one chunk of training (a
resumed run carries its earlier chunks' files, lab/collect_chunks.sh), read once into `Chunk`s.

`eval_curve`: the in-training evaluations (Eval/error) against env-steps and wall-clock; `idle_level`:
the logged idle Error; `training_curve`: reward and Error against rsl_rl's per-iteration clock;
`events_seconds`: the chunks' spans added up. scripts/plot.py draws them; skillbench.py reads the spans.
"""

from __future__ import annotations

import dataclasses
import glob
import os

import yaml

from humanoid_gym.utils.errors import UserError


@dataclasses.dataclass
class Chunk:
    start: float  # wall time of its first and last scalar [s]
    end: float
    scalars: dict[str, list[tuple[int, float, float]]]  # tag -> (step, wall time, value), in step order

    def values(self, tag: str) -> dict[int, float]:
        return {step: value for step, _, value in self.scalars.get(tag, [])}


def chunks(run_dir: str) -> list[Chunk]:
    """The run folder's events files with scalars, oldest first."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    out = []
    for path in glob.glob(os.path.join(run_dir, "events.out.tfevents.*")):
        acc = EventAccumulator(path, size_guidance={"scalars": 0})
        acc.Reload()
        scalars = {tag: sorted((e.step, e.wall_time, e.value) for e in acc.Scalars(tag))
                   for tag in acc.Tags().get("scalars", [])}
        times = [wall for series in scalars.values() for _, wall, _ in series]
        if times:
            out.append(Chunk(min(times), max(times), scalars))
    return sorted(out, key=lambda c: c.start)


def events_seconds(run_dir: str) -> float | None:
    """Each chunk's span of events added up (the gaps between chunks, other sessions, not counted);
    None without events."""
    found = chunks(run_dir)
    return sum(c.end - c.start for c in found) if found else None


def idle_level(run_dir: str, found: list[Chunk] | None = None) -> float | None:
    """The run's newest logged idle level (Eval/idle_error: an untouched object, a held pose);
    `found`: its chunks where they are read already."""
    newest = None
    for chunk in chunks(run_dir) if found is None else found:
        for _, wall, value in chunk.scalars.get("Eval/idle_error", []):
            if newest is None or wall > newest[0]:
                newest = (wall, value)
    return None if newest is None else newest[1]


def eval_curve(run_dir: str, chunk_envs: list[int] | None = None,
               found: list[Chunk] | None = None) -> tuple[list[float], list[float], list[float]]:
    """(env-steps, minutes, Eval/error) at each evaluation of the run and of the chunks in its events.
    Env-steps are Eval/env_steps where the events have them, else counted from the iterations with
    `chunk_envs` (worlds of each chunk, oldest first; default: the run's own config's for all);
    minutes are each evaluation's time since its chunk's first event, plus the chunks before.
    `found`: its chunks where they are read already."""
    config = os.path.join(run_dir, "config.yaml")
    if not os.path.isfile(config):
        raise UserError(f"{run_dir} is not a run folder (no config.yaml)")
    with open(config) as f:
        saved = yaml.safe_load(f)
    steps_per_env = int(saved["train"]["runner"]["num_steps_per_env"])
    found = chunks(run_dir) if found is None else found
    envs = chunk_envs or [int(saved["env"]["env"]["num_envs"])] * len(found)
    if len(envs) != len(found):
        raise UserError(f"{run_dir}: {len(found)} chunks of events, {len(envs)} world counts given")
    steps, minutes, errors, before, done_steps, done_it = [], [], [], 0.0, 0.0, -1
    for chunk, worlds in zip(found, envs):
        logged = chunk.values("Eval/env_steps")
        its = sorted(chunk.values("Train/mean_reward"))
        first = its[0] if its else done_it + 1  # the chunk's own iterations, at its own worlds
        for step, wall, value in chunk.scalars.get("Eval/error", []):
            steps.append(logged.get(step, done_steps + (step - first + 1) * steps_per_env * worlds))
            minutes.append((before + wall - chunk.start) / 60.0)
            errors.append(value)
        if its:
            done_steps += (its[-1] - first + 1) * steps_per_env * worlds
            done_it = its[-1]
        before += chunk.end - chunk.start
    return steps, minutes, errors


def training_curve(run_dirs: list[str]) -> tuple[list[float], list[float], list[float]]:
    """(seconds, mean reward, Task/error) at each iteration over the folders in training order, the
    clock summed from rsl_rl's per-iteration collection and learning times."""
    t, reward, error, clock = [], [], [], 0.0
    for run in run_dirs:
        if not os.path.isdir(run):
            raise UserError(f"no run folder {run}")
        merged: dict[str, dict[int, float]] = {}
        for chunk in chunks(run):
            for tag in ("Perf/collection_time", "Perf/learning_time", "Train/mean_reward", "Task/error"):
                merged.setdefault(tag, {}).update(chunk.values(tag))
        learn, rew, err = (merged.get(tag, {}) for tag in ("Perf/learning_time", "Train/mean_reward", "Task/error"))
        for step, collect in sorted(merged.get("Perf/collection_time", {}).items()):
            clock += collect + learn.get(step, 0.0)
            t.append(clock)
            reward.append(rew.get(step, float("nan")))
            error.append(err.get(step, float("nan")))
    return t, reward, error
