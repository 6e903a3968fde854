"""The evaluation protocols as config edits: what evaluate.py, sim2sim.py and view.py measure with,
and what training's periodic evaluation (rl/evaluator.py) judges a run by."""

from __future__ import annotations

import copy

from humanoid_gym.envs.base.base_config import update_from_dict
from humanoid_gym.utils.errors import UserError

PROTOCOLS = ("paper", "strict")  # the config groups evaluation.paper / evaluation.strict
TERRAINS = ("rough", "flat")


def apply_evaluation_overrides(env_cfg, protocol: str = "paper", terrain: str | None = None,
                               command: list[float] | None = None) -> None:
    """The task's evaluation overrides, then the protocol's (`evaluation.paper` / `.strict`), then
    --terrain: `flat` a plane, `rough` the evaluation tiles (`evaluation.rough_terrain`), then
    --command: walking's fixed (v_x, v_y, yaw rate), the yaw rate given, not a heading held."""
    update_from_dict(env_cfg, copy.deepcopy(env_cfg.evaluation.overrides or {}))
    update_from_dict(env_cfg, copy.deepcopy(getattr(env_cfg.evaluation, protocol).overrides or {}))
    if terrain == "flat":
        env_cfg.terrain.mesh_type = "plane"
    elif terrain == "rough":
        update_from_dict(env_cfg, {"terrain": copy.deepcopy(env_cfg.evaluation.rough_terrain)})
    if command is not None:
        if not hasattr(getattr(env_cfg, "commands", None), "fixed"):
            raise UserError("--command is for the walking skill, whose goal is a velocity command")
        env_cfg.commands.fixed, env_cfg.commands.heading_command = list(command), False
