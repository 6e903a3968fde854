"""A robot is data: its model, its default pose, how its body names map onto the names skills and
tasks use, and its numbers for each skill and task as overrides of their configs.

`robot_configs` turns one robot and one skill/task config into that pair's config classes; the
catalog (envs/catalog.py) calls it once per registered name. PD gains, torque limits and armature
live in the robot's MJCF actuators and joints, so a robot file holds none.
"""

from __future__ import annotations

import copy
import os
from dataclasses import dataclass, field

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.envs.base.base_config import derive, did_you_mean
from humanoid_gym.utils.errors import UserError


@dataclass(frozen=True)
class Robot:
    name: str  # prefix of its registered names, `asset.name`, folder of its MJCF and skill files
    root_height: float  # root z at reset [m]: just above the standing height at the default pose
    default_joint_angles: dict  # joint-name substring -> angle [rad]; later keys win
    # a body-name substring used by skills and tasks -> the substrings of this robot's bodies
    body_aliases: dict = field(default_factory=dict)
    # skill/task key ("walking", "farreach"; "*" = every one) -> nested env config values
    overrides: dict = field(default_factory=dict)
    ppo_overrides: dict = field(default_factory=dict)  # the same for the PPO config
    # skill -> the subgoal clamp blended tasks give it on this robot (its scale, not the default's)
    subgoal_clamps: dict = field(default_factory=dict)
    # joint group ("waist", "arms", "hip_yaw_roll") -> this robot's joint-name substrings
    joint_groups: dict = field(default_factory=dict)
    model: str = ""  # its MJCF; "" = resources/robots/<name>/<name>.xml
    # the ego-centric camera (`asset.head_camera`): the body it is mounted on, its position and
    # orientation there as a URDF frame (x forward, z up; quat w, x, y, z) and its vertical field of view
    # [deg]; build_scene adds it as the camera "head"
    head_camera: dict = field(default_factory=dict)

    @property
    def model_file(self) -> str:
        return self.model or os.path.join(RESOURCES_DIR, "robots", self.name, f"{self.name}.xml")

    def bodies(self, names: list[str]) -> list[str]:
        """Skill/task body names as this robot's body-name substrings, in order."""
        return [b for n in names for b in self.body_aliases.get(n, [n])]


# The reference's dynamics (asset.variant "reference"): armature 0 makes the light distal joints
# stiff for a 5 ms step (random targets blow up H1 and H1-2 worlds there), so it runs at the
# largest step that stays stable under random actions at full gains for every robot,
# 2 ms x 5 = the same 100 Hz policy (tests/test_robot_variants.py)
REFERENCE_DYNAMICS = {"asset": {"variant": "reference"}, "sim": {"dt": 0.002}, "control": {"decimation": 5}}
DYNAMICS = {"project": {}, "reference": REFERENCE_DYNAMICS}  # variant -> nested env config values


def merge(into: dict, values: dict) -> dict:
    """Nested dict update (later values win, groups merge)."""
    for key, value in values.items():
        if isinstance(value, dict) and isinstance(into.get(key), dict):
            merge(into[key], value)
        else:
            into[key] = copy.deepcopy(value)
    return into


def robot_configs(robot: Robot, key: str, env_base: type, ppo_base: type) -> tuple[type, type]:
    """(env config class, PPO config class) of `robot` doing skill/task `key`."""
    values = {
        "asset": {"file": robot.model_file, "name": robot.name, "head_camera": copy.deepcopy(robot.head_camera),
                  "joint_groups": {**env_base.asset.joint_groups, **robot.joint_groups}},
        "init_state": {"pos": [0.0, 0.0, robot.root_height], "default_joint_angles": dict(robot.default_joint_angles)},
    }
    merge(values, robot.overrides.get("*", {}))
    merge(values, robot.overrides.get(key, {}))
    asset = values["asset"]
    for bodies in ("terminate_after_contacts_on", "penalize_contacts_on"):
        asset[bodies] = robot.bodies(asset.get(bodies, getattr(env_base.asset, bodies)))

    ppo = merge(merge({}, robot.ppo_overrides.get("*", {})), robot.ppo_overrides.get(key, {}))
    skills = getattr(ppo_base.policy, "skills", None)
    if skills and robot.subgoal_clamps:
        clamped = {n: {**s, "clamp": list(robot.subgoal_clamps.get(n, s["clamp"]))} for n, s in skills.items()}
        merge(ppo, {"policy": {"skills": clamped}})
    name = f"{robot.name.upper()}{env_base.__name__}"
    layer = f"robot: {robot.name}"
    return derive(env_base, name, values, layer=layer), derive(ppo_base, f"{name}PPO", ppo, layer=layer)


def check_override_keys(robot: Robot, keys) -> None:
    """UserError for a key of the robot's overrides, ppo_overrides or subgoal_clamps that is none of
    `keys` (the skills and tasks it is registered for) nor "*": `robot_configs` looks a key up and
    takes nothing when it is absent, so a misspelt one would change nothing, silently."""
    keys = sorted(keys)
    for table in ("overrides", "ppo_overrides", "subgoal_clamps"):
        for key in getattr(robot, table):
            if key != "*" and key not in keys:
                raise UserError(f"robot {robot.name}: {table} key '{key}' is none of its skills or tasks"
                                f"{did_you_mean(key, keys)}")
