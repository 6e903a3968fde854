"""A committed chunk's checkpoint without what a resume can read again elsewhere.

Two parts of a PPO checkpoint go: the optimiser state (two thirds of a skill's file; a resume starts
Adam afresh, at the learning rate the run had adapted to, which is kept) and, in a blended task, the
frozen skills' weights (`mlp.skills.<i>.*`, 40–50 % of what
is left), but only where they equal the skill files the run's config names: a load then reads them
again from those files. A digest of the dropped tensors stays in the checkpoint, so a resume, play or
evaluation that would read other files (a skill shipped again since) stops with one clear line
instead of blending networks the high-level policy never trained with.
"""

from __future__ import annotations

import hashlib
import os
from typing import Callable

import torch

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.rl.skills import load_skill, skill_source
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError

FROZEN_PREFIX = "mlp.skills."  # rl/blend.py: every frozen skill of a SkillBlend
DROPPED = "frozen_skills_dropped"  # the checkpoint key of the digest
LEARNING_RATE = "learning_rate"  # the optimiser's learning rate when its state was dropped


def frozen_digest(actor_state: dict) -> str:
    """sha256 over the frozen skills' tensors (names, dtypes, shapes and bytes), in name order."""
    digest = hashlib.sha256()
    for key in sorted(k for k in actor_state if k.startswith(FROZEN_PREFIX)):
        value = actor_state[key].detach().cpu().contiguous().reshape(-1)
        digest.update(f"{key}|{value.dtype}|{tuple(value.shape)}|".encode())
        digest.update(value.view(torch.uint8).numpy().tobytes())
    return digest.hexdigest()


def frozen_state_from_files(specs: dict, robot: str) -> dict:
    """`mlp.skills.<i>.*` of a blend whose skills are `specs` (name -> spec, in the actor's order), read
    from the files the specs name (rl/skill_files.skill_source: the shipped file by default)."""
    state = {}
    for i, (name, spec) in enumerate(specs.items()):
        if not spec.get("arch"):
            raise UserError(f"skill '{name}' has no resolved architecture: not a saved run's skill spec")
        entry = {"arch": spec["arch"], "weights": skill_source(spec, robot, name)}
        for key, value in load_skill(name, entry, robot, int(spec["arch"]["num_actions"])).state_dict().items():
            state[f"{FROZEN_PREFIX}{i}.{key}"] = value
    return state


def run_skill_files(checkpoint: str) -> Callable[[], dict] | None:
    """What the skill files of the run beside `checkpoint` hold, as `frozen_state_from_files` gives it;
    None for a run that blends no skills, or one whose files are not all the project's shipped ones
    (resources/checkpoints/: a provisional skill under HUMANOID_GYM_SKILLS is not committed, so the
    chunk must keep its copy)."""
    saved = runs.load_config(os.path.dirname(os.path.abspath(checkpoint)))
    specs = ((saved.get("train") or {}).get("policy") or {}).get("skills")
    robot = ((saved.get("env") or {}).get("asset") or {}).get("name")
    if not specs or not robot:
        return None
    shipped = os.path.join(os.path.abspath(RESOURCES_DIR), "checkpoints") + os.sep
    try:
        paths = [os.path.abspath(skill_source(spec, robot, name)) for name, spec in specs.items()]
    except UserError:
        return None
    if not all(path.startswith(shipped) for path in paths):
        return None
    return lambda: frozen_state_from_files(specs, robot)


def slim_checkpoint(saved: dict, skill_files: Callable[[], dict] | None = None) -> dict:
    """`saved` without its optimiser state, and without its frozen skills where `skill_files()` gives
    the same tensors (a new dict; a checkpoint without `actor_state_dict`, DreamerV3's, comes back as it was)."""
    if "actor_state_dict" not in saved:
        return saved
    out = {k: v for k, v in saved.items() if k != "optimizer_state_dict"}
    groups = (saved.get("optimizer_state_dict") or {}).get("param_groups") or []
    if groups and "lr" in groups[0]:  # the adaptive schedule's value: a resume starts Adam there
        out[LEARNING_RATE] = float(groups[0]["lr"])
    actor = saved["actor_state_dict"]
    if skill_files is None or not any(k.startswith(FROZEN_PREFIX) for k in actor):
        return out
    digest = frozen_digest(actor)
    try:
        same = frozen_digest(skill_files()) == digest
    except UserError:  # a skill file that is not there: the chunk keeps its own copy
        same = False
    if same:
        out[DROPPED] = digest
        out["actor_state_dict"] = type(actor)((k, v) for k, v in actor.items() if not k.startswith(FROZEN_PREFIX))
    return out


def restore_frozen_skills(loaded: dict, actor, path: str) -> dict:
    """`loaded` with the frozen skills put back, read from the files `actor` (a BlendActorCritic)
    names, after checking that they are the ones it was saved with; a full checkpoint comes back
    untouched."""
    if DROPPED not in loaded:
        return loaded
    if not hasattr(actor, "frozen_skills_from_files"):
        raise UserError(f"checkpoint {path} is a blended task's (its frozen skills left out): this run's actor "
                        f"({type(actor).__name__}) blends no skills")
    frozen = actor.frozen_skills_from_files()
    if frozen_digest(frozen) != loaded[DROPPED]:
        raise UserError(f"checkpoint {path} was committed without its frozen skills, and the skill files this run "
                        "reads are not the ones it trained with (a skill was shipped again since): put those "
                        "files back (git log resources/checkpoints) or start a new run")
    return {**loaded, "actor_state_dict": {**loaded["actor_state_dict"], **frozen}}
