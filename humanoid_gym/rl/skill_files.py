"""Where a task's frozen skills come from, found without torch: the shipped skill files
(resources/checkpoints/<robot>/<skill>.pt, or HUMANOID_GYM_SKILLS) or training runs, and the
check that they are all there, which train.py runs before torch, warp and mujoco load.
"""

from __future__ import annotations

import copy
import os

from humanoid_gym import RESOURCES_DIR, logs_dir
from humanoid_gym.envs import catalog
from humanoid_gym.rl.methods import apply_method
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError


def skills_dir() -> str:
    """Where shipped skill files live; HUMANOID_GYM_SKILLS moves it (read at call time)."""
    return os.environ.get("HUMANOID_GYM_SKILLS", os.path.join(RESOURCES_DIR, "checkpoints"))


def skill_key(skill: str, variant: str | None = None) -> str:
    """A skill's name in its training task and shipped file: reaching, or reaching_wide for the
    variant "wide" (a config subclass of the skill, e.g. the task h1_reaching_wide)."""
    return f"{skill}_{variant}" if variant else skill


def default_skill_file(robot: str, skill: str, variant: str | None = None) -> str:
    return os.path.join(skills_dir(), robot, f"{skill_key(skill, variant)}.pt")


def how_to_make(robot: str, skill: str, variant: str | None = None) -> str:
    task = f"{robot}_{skill_key(skill, variant)}"
    return (
        f"train it (python humanoid_gym/scripts/train.py --task={task}), then write the file "
        f"(python humanoid_gym/scripts/export_skill.py --task={task} --load_run=-1), "
        f"or point policy.skills['{skill}'] at a run"
    )


def skill_source(spec: dict, robot: str, skill: str) -> str:
    """The file a spec points at (a skill file or a run's model_<it>.pt); UserError if it is missing."""
    if spec.get("file") and spec.get("run"):
        raise UserError(f"skill '{skill}': give either 'file' or 'run', not both")
    if spec.get("run"):
        run = str(spec["run"])
        run_dir = run if os.path.isabs(run) else os.path.join(logs_dir(), run)
        if not os.path.isdir(run_dir):
            raise UserError(f"skill '{skill}': run not found: {run_dir}")
        return runs.find_checkpoint(run_dir, spec.get("checkpoint", -1) if spec.get("checkpoint") is not None else -1)
    path = spec.get("file") or default_skill_file(robot, skill, spec.get("variant"))
    if not os.path.isfile(path):
        raise UserError(f"skill file missing: {path}; {how_to_make(robot, skill, spec.get('variant'))}")
    return path


def check_skill_sources(skills: dict, robot: str) -> None:
    """Fail fast (before an env is built) when skills a task names cannot be found: all of them in
    one error, each with the commands that make it."""
    problems = []
    for name, spec in (skills or {}).items():
        if not spec.get("arch"):
            try:
                skill_source(spec, robot, name)
            except UserError as e:
                problems.append(str(e))
    if len(problems) == 1:
        raise UserError(problems[0])
    if problems:
        raise UserError(f"{len(problems)} skills are missing:\n  - " + "\n  - ".join(problems))


def check_catalog_task_skills(task: str, method: str | None = None, skills: list[str] | None = None) -> None:
    """check_skill_sources for a catalog task trained with `method` on `skills`, from its config
    classes alone (no env, no torch); a task the catalog does not hold is checked when it is built."""
    entry = next((e for e in catalog.CATALOG if e.name == task), None)
    if entry is None or entry.robot is None:
        return
    train_cfg = copy.deepcopy(entry.train_cfg())
    apply_method(train_cfg, task, method, skills)
    check_skill_sources(getattr(train_cfg.policy, "skills", None) or {}, entry.robot.name)
