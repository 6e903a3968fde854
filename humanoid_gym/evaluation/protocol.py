"""The evaluation protocols as config edits: what evaluate.py, sim2sim.py and view.py measure with,
and what training's periodic evaluation (evaluation/evaluator.py) judges a run by; the walking
command and terrain flags. No torch: scripts import this before their flags are parsed."""

from __future__ import annotations

import copy
import math

from humanoid_gym.envs.base.base_config import update_from_dict
from humanoid_gym.utils.errors import UserError

PROTOCOLS = ("paper", "strict")  # the config groups evaluation.paper / evaluation.strict
TERRAINS = ("rough", "flat")


def training_randomisation_off(env_cfg) -> None:
    """What no evaluation or replay of a trained policy keeps of training: observation noise, pushes
    and friction randomisation."""
    env_cfg.noise.add_noise = False
    env_cfg.domain_rand.push_robots = False
    env_cfg.domain_rand.randomize_friction = False


def evaluation_config(env_cfg, protocol: str = "paper", terrain: str | None = None,
                      command: list[float] | None = None) -> None:
    """`env_cfg` as `protocol` evaluates it: training's randomisation off, then the task's and the
    protocol's overrides, --terrain and --command (apply_evaluation_overrides). The one edit every
    evaluation makes: evaluate.py's, training's periodic one, a shipped skill's, the idle levels."""
    training_randomisation_off(env_cfg)
    apply_evaluation_overrides(env_cfg, protocol, terrain, command)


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


def parse_command(flag: str | None) -> list[float] | None:
    """--command=v_x,v_y,yaw_rate -> three finite floats."""
    if flag is None:
        return None
    try:
        values = [float(v) for v in flag.split(",")]
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise UserError(f"--command={flag}: give three numbers v_x,v_y,yaw_rate, e.g. --command=0,0.5,0")
    return values


def terrain_label(env_cfg) -> str:
    t = env_cfg.terrain
    return "flat" if t.mesh_type == "plane" else f"rough {t.num_rows}x{t.num_cols}"
