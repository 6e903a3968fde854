"""Frozen low-level skills: observation normaliser + deterministic actor mean, loaded with checks.

A skill comes from one of two places:
- a training run, `logs/<experiment>/<run>/model_<it>.pt` next to its `config.yaml` (rsl_rl 5 checkpoint:
  `actor_state_dict` holds `obs_normalizer.*`, `mlp.*` and `distribution.*`);
- a shipped skill file, `resources/checkpoints/<robot>/<skill>.pt` (the default; `HUMANOID_GYM_SKILLS`
  moves the folder), written from a run by `write_skill_file` (or `scripts/export_skill.py`): a dict
  that describes itself, see SKILL_FORMAT.

A skill spec (one entry of a task's `policy.skills`) is a dict:
    clamp: (lo, hi) or per-dimension lists, the hard range of the subgoal the blender feeds it
    file:  path of a skill file                      } at most one of the two;
    run:   run folder (absolute or <exp>/<run>),     } neither = the shipped file
    variant: with neither, the shipped file of that variant (<skill>_<variant>.pt)
    checkpoint: iteration of the run (-1 = latest)
    arch:  written at resolution time (robot, sizes, hidden dims...), so a saved task run can rebuild
           its skills without these files: their weights are inside the task checkpoint.
"""

from __future__ import annotations

import copy
import os

import torch
from rsl_rl.modules import MLP, EmpiricalNormalization
from torch import nn

from humanoid_gym import ROOT_DIR
from humanoid_gym.envs.skills.contract import SKILL_GOALS, goal_obs_dims, proprio_dim
from humanoid_gym.rl.skill_files import default_skill_file, skill_source  # noqa: F401 (their old address too)
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError

SKILL_FORMAT = "humanoid_gym.skill/1"

SKILL_GOAL_DIMS = {name: goal.dim for name, goal in SKILL_GOALS.items()}
# tasks whose policy observation is a skill's ([the same goal | proprio]), so a run of one can stand
# in for the skill: the paper's HB baseline puts the PPO FarReach policy where reaching would be
SAME_CONTRACT_TASKS = {"reaching": ("reaching_wide", "farreach")}  # and reaching's variant
SOURCE_KEYS = ("file", "run", "variant", "checkpoint")  # a skill spec's keys that name its file
ARCH_KEYS = ("skill", "robot", "num_actions", "goal_dim", "obs_dim", "hidden_dims", "activation", "obs_normalization")


class FrozenSkill(nn.Module):
    """obs -> deterministic action of a trained skill actor. Never trains, never leaves eval mode."""

    def __init__(self, arch: dict) -> None:
        super().__init__()
        self.arch = {k: copy.deepcopy(arch[k]) for k in ARCH_KEYS}
        obs_dim, num_actions = int(arch["obs_dim"]), int(arch["num_actions"])
        self.normalizer = EmpiricalNormalization(obs_dim) if arch["obs_normalization"] else nn.Identity()
        self.mlp = MLP(obs_dim, num_actions, list(arch["hidden_dims"]), arch["activation"])
        for p in self.parameters():
            p.requires_grad_(False)
        super().train(False)

    def train(self, mode: bool = True) -> "FrozenSkill":
        # PPO switches the whole actor to train mode every iteration; a frozen skill stays in eval
        return super().train(False)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.mlp(self.normalizer(obs))


def read_skill(path: str, skill: str) -> tuple[dict, dict]:
    """(arch, state_dict of a FrozenSkill) from a skill file or from a run's model_<it>.pt."""
    return _skill_from(path, runs.load_checkpoint(path, map_location="cpu"), skill)


def _skill_from(path: str, loaded: dict, skill: str) -> tuple[dict, dict]:
    if loaded.get("format") == SKILL_FORMAT:
        return {k: loaded[k] for k in ARCH_KEYS}, loaded["state_dict"]
    if "actor_state_dict" in loaded:
        return _read_run_checkpoint(path, loaded, skill)
    raise UserError(f"skill '{skill}': {path} is neither a skill file ({SKILL_FORMAT}) nor an rsl_rl checkpoint")


def _read_run_checkpoint(path: str, loaded: dict, skill: str) -> tuple[dict, dict]:
    run_dir = os.path.dirname(path)
    saved = runs.load_config(run_dir)
    policy = saved["train"]["policy"]
    if policy.get("actor_class_name", "MLPModel") != "MLPModel":
        raise UserError(f"skill '{skill}': {path} has actor {policy.get('actor_class_name')}, not a plain MLPModel")
    robot = saved["env"]["asset"]["name"]
    task = saved.get("task", "")
    allowed = [f"{robot}_{t}" for t in (skill, *SAME_CONTRACT_TASKS.get(skill, ()))]
    if task not in allowed:
        also = f" (or '{', '.join(allowed[1:])}')" if allowed[1:] else ""
        raise UserError(f"skill '{skill}': run {run_dir} trained task '{task}', not '{allowed[0]}'{also}")
    actor = loaded["actor_state_dict"]
    state = {}
    for key, value in actor.items():
        if key.startswith("obs_normalizer."):
            state["normalizer." + key[len("obs_normalizer.") :]] = value
        elif key.startswith("mlp."):
            state[key] = value
    linear = sorted({int(k.split(".")[1]) for k in state if k.startswith("mlp.") and k.endswith(".weight")})
    obs_dim = int(state[f"mlp.{linear[0]}.weight"].shape[1])
    num_actions = int(state[f"mlp.{linear[-1]}.weight"].shape[0])
    arch = {
        "skill": skill,
        "robot": robot,
        "num_actions": num_actions,
        "goal_dim": obs_dim - proprio_dim(num_actions),
        "obs_dim": obs_dim,
        "hidden_dims": [int(state[f"mlp.{i}.weight"].shape[0]) for i in linear[:-1]],
        "activation": policy["activation"],
        "obs_normalization": bool(policy.get("actor_obs_normalization", False)),
    }
    return arch, state


def read_action_std(path: str) -> torch.Tensor | None:
    """The learned action std (d,) a skill file or run checkpoint stores, else None (MCP's Gaussians)."""
    return _action_std_from(runs.load_checkpoint(path, map_location="cpu"))


def _action_std_from(loaded: dict) -> torch.Tensor | None:
    if loaded.get("format") == SKILL_FORMAT:
        std = loaded.get("action_std")
        return None if std is None else torch.as_tensor(std, dtype=torch.float32)
    actor = loaded.get("actor_state_dict", {})
    if "distribution.std_param" in actor:
        return actor["distribution.std_param"].detach().float().abs()
    if "distribution.log_std_param" in actor:
        return actor["distribution.log_std_param"].detach().float().exp()
    return None


def check_arch(arch: dict, skill: str, robot: str, num_actions: int, where: str) -> None:
    """UserError naming every number of the skill that does not fit this env."""
    # a skill whose goal may end with the gait clock fits with either size (contract.goal_obs_dims)
    allowed = goal_obs_dims(skill) if skill in SKILL_GOALS else (int(arch.get("goal_dim") or 0),)
    goal_dim = int(arch["goal_dim"]) if arch.get("goal_dim") in allowed else allowed[0]
    expected = {
        "skill": skill,
        "robot": robot,
        "num_actions": num_actions,
        "goal_dim": goal_dim,
        "obs_dim": goal_dim + proprio_dim(num_actions),
    }
    diffs = [f"{k} {arch.get(k)!r} (expected {' or '.join(map(repr, allowed)) if k == 'goal_dim' else repr(v)})"
             for k, v in expected.items() if arch.get(k) != v]
    if diffs:
        raise UserError(f"skill '{skill}' from {where} does not fit this env: " + ", ".join(diffs))


# ==================================================================================== resolution
def resolve_skills(skills: dict, robot: str, num_actions: int) -> dict:
    """Task skill specs -> the BlendActorCritic's `skills` argument, checking every source.

    A spec without `arch` is resolved from its file (which must exist and fit); its `arch` is written
    back into the spec so that the run's saved config can rebuild the skill without the file. A spec
    with `arch` comes from a saved run: its weights are in the task checkpoint, no file is read.
    """
    if not skills:
        raise UserError("a blended task needs policy.skills")
    out = {}
    for name, spec in skills.items():
        if name not in SKILL_GOAL_DIMS:
            raise UserError(f"unknown skill '{name}'; known skills: {', '.join(SKILL_GOAL_DIMS)}")
        if "clamp" not in spec:
            raise UserError(f"skill '{name}' has no subgoal clamp")
        if spec.get("arch"):
            arch, weights = dict(spec["arch"]), None
            check_arch(arch, name, robot, num_actions, "the run's config")
        else:
            weights = skill_source(spec, robot, name)
            arch, _ = read_skill(weights, name)
            check_arch(arch, name, robot, num_actions, weights)
            spec["arch"] = dict(arch)
        # where the file is stays beside them: a chunk committed without its frozen weights (rl/slim.py) reads them again
        source = {k: copy.deepcopy(spec[k]) for k in SOURCE_KEYS if spec.get(k) is not None}
        out[name] = {"clamp": copy.deepcopy(spec["clamp"]), "arch": arch, "weights": weights, **source}
    return out


def load_skill(name: str, entry: dict, robot: str, num_actions: int) -> FrozenSkill:
    """A FrozenSkill from a resolved entry; its weights are read when the entry names a file."""
    skill = FrozenSkill(entry["arch"])
    if entry.get("weights"):
        arch, state = read_skill(entry["weights"], name)
        check_arch(arch, name, robot, num_actions, entry["weights"])
        missing, unexpected = skill.load_state_dict(state, strict=False)
        if missing or unexpected:
            raise UserError(f"skill '{name}' from {entry['weights']}: missing {missing[:4]}, unexpected {unexpected[:4]}")
    return skill


def skill_file_target(run_dir: str, out: str | None = None, skill: str | None = None) -> tuple[str, str, str]:
    """(the file a skill run is written to: `out` or resources/checkpoints/<robot>/<skill>.pt, the skill,
    the robot)."""
    saved = runs.load_config(run_dir)
    robot = saved["env"]["asset"]["name"]
    task = saved.get("task", "")
    key = task[len(robot) + 1 :] if task.startswith(robot + "_") else task  # reaching or reaching_wide
    skill = skill or next((s for s in SKILL_GOAL_DIMS if key == s or key.startswith(s + "_")), key)
    variant = key[len(skill) + 1 :] if key.startswith(skill + "_") else None  # a variant's own file
    if skill not in SKILL_GOAL_DIMS:
        raise UserError(f"run {run_dir} trained '{task}', which is not a skill ({', '.join(SKILL_GOAL_DIMS)})")
    return out or default_skill_file(robot, skill, variant), skill, robot


def write_skill_file(run_dir: str, checkpoint: int = -1, out: str | None = None, skill: str | None = None,
                     replace: bool = False) -> str:
    """Write a run's actor as a self-contained skill file (default resources/checkpoints/<robot>/<skill>.pt).
    An existing file is replaced only with `replace` (the shipped skills are tracked results)."""
    target, skill, robot = skill_file_target(run_dir, out, skill)
    if os.path.exists(target) and not replace:
        raise UserError(f"{target} exists (trained from {skill_file_source(target)}): add --replace to overwrite it, "
                        "or --out=PATH to write elsewhere")
    path = runs.find_checkpoint(run_dir, checkpoint)
    loaded = runs.load_checkpoint(path, map_location="cpu")  # read once: the actor and its std
    arch, state = _skill_from(path, loaded, skill)
    check_arch(arch, skill, robot, arch["num_actions"], path)
    # the training task names the env the file is evaluated in: a variant's (h1_reaching_wide) differs from its skill's
    task = runs.load_config(run_dir).get("task")
    return _write_skill_record(target, arch, state, _portable_source(path), _action_std_from(loaded), task)


def _portable_source(checkpoint: str) -> str:
    """A checkpoint's name as a shipped file records it: relative to the project where it lies inside,
    else `<task folder>/<run>/model_<it>.pt` (an absolute path names one machine's disk)."""
    path = os.path.abspath(checkpoint)
    if os.path.commonpath([path, ROOT_DIR]) == ROOT_DIR:
        return os.path.relpath(path, ROOT_DIR)
    return os.path.join(*path.split(os.sep)[-3:])


def skill_file_source(skill_file: str) -> str:
    """The checkpoint a skill file was written from, as its record says."""
    try:
        return str(torch.load(skill_file, map_location="cpu", weights_only=False).get("source") or "an unknown run")
    except Exception:  # an unreadable file is still a file the user may want to keep
        return "an unreadable record"


def save_skill(skill: FrozenSkill, out: str, source: str = "", action_std=None) -> str:
    """Write an in-memory FrozenSkill in the skill-file format (tests, conversions)."""
    return _write_skill_record(out, skill.arch, skill.state_dict(), source, action_std)


def _write_skill_record(out: str, arch: dict, state: dict, source: str, action_std, task: str | None = None) -> str:
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    record = {"format": SKILL_FORMAT, **arch, "state_dict": state, "source": source}
    if task:
        record["task"] = task
    if action_std is not None:
        record["action_std"] = torch.as_tensor(action_std, dtype=torch.float32)
    torch.save(record, out)
    return out
