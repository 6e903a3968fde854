"""Every registered name: a robot (envs/robots/) doing a skill (envs/skills/) or a SkillBench task
(envs/tasks/). One entry a name, so searching for a name or a config class finds where it is made.

`entry` builds the pair's config classes from the robot's data (robots/robot.py) and records the
entry; the registry (humanoid_gym/registry.py) registers them all. A config class made here is a
plain subclass: `class MyH1WalkingCfg(H1WalkingCfg)` changes one number, as in legged_gym.
"""

from __future__ import annotations

from typing import NamedTuple

from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfgPPO
from humanoid_gym.envs.robots.g1 import G1
from humanoid_gym.envs.robots.h1 import H1
from humanoid_gym.envs.robots.h1_2 import H1_2
from humanoid_gym.envs.robots.robot import Robot, check_override_keys, robot_configs
from humanoid_gym.envs.skills.reaching_config import ReachingCfg, ReachingCfgPPO, ReachingWideCfg, ReachingWideCfgPPO
from humanoid_gym.envs.skills.squatting_config import SquattingCfg, SquattingCfgPPO
from humanoid_gym.envs.skills.stepping_config import SteppingCfg, SteppingCfgPPO
from humanoid_gym.envs.skills.walking_config import WalkingCfg, WalkingCfgPPO
from humanoid_gym.envs.tasks.box_push_config import BoxPushCfg, BoxPushCfgPPO
from humanoid_gym.envs.tasks.box_transfer_config import BoxTransferCfg, BoxTransferCfgPPO
from humanoid_gym.envs.tasks.button_press_config import ButtonPressCfg, ButtonPressCfgPPO
from humanoid_gym.envs.tasks.cabinet_close_config import CabinetCloseCfg, CabinetCloseCfgPPO
from humanoid_gym.envs.tasks.far_reach_config import FarReachCfg, FarReachCfgPPO
from humanoid_gym.envs.tasks.football_shoot_config import FootballShootCfg, FootballShootCfgPPO
from humanoid_gym.envs.tasks.package_carry_config import PackageCarryCfg, PackageCarryCfgPPO
from humanoid_gym.envs.tasks.package_lift_config import PackageLiftCfg, PackageLiftCfgPPO

# the env classes by name ("module:Class"): they import torch, warp and mujoco, so they load when
# an env is built (registry.make_env), not when the catalog is read (--help, the task list, flags)
REACHING_ENV = "humanoid_gym.envs.skills.reaching:ReachingEnv"
SQUATTING_ENV = "humanoid_gym.envs.skills.squatting:SquattingEnv"
STEPPING_ENV = "humanoid_gym.envs.skills.stepping:SteppingEnv"
WALKING_ENV = "humanoid_gym.envs.skills.walking:WalkingEnv"
BOX_PUSH_ENV = "humanoid_gym.envs.tasks.box_push:BoxPushEnv"
BOX_TRANSFER_ENV = "humanoid_gym.envs.tasks.box_transfer:BoxTransferEnv"
BUTTON_PRESS_ENV = "humanoid_gym.envs.tasks.button_press:ButtonPressEnv"
CABINET_CLOSE_ENV = "humanoid_gym.envs.tasks.cabinet_close:CabinetCloseEnv"
FAR_REACH_ENV = "humanoid_gym.envs.tasks.far_reach:FarReachEnv"
FOOTBALL_SHOOT_ENV = "humanoid_gym.envs.tasks.football_shoot:FootballShootEnv"
PACKAGE_CARRY_ENV = "humanoid_gym.envs.tasks.package_carry:PackageCarryEnv"
PACKAGE_LIFT_ENV = "humanoid_gym.envs.tasks.package_lift:PackageLiftEnv"


class Entry(NamedTuple):
    name: str
    env_class: str  # "module:Class"
    env_cfg: type
    train_cfg: type
    robot: Robot | None = None


CATALOG: list[Entry] = []


def entry(name: str, env_class: str, robot: Robot, env_cfg: type, train_cfg: type = LeggedRobotCfgPPO):
    """Make `name` = <robot>_<key>: the robot's overrides for `key` applied to the skill/task configs."""
    if not name.startswith(robot.name + "_"):
        raise ValueError(f"catalog name '{name}' does not start with its robot's name '{robot.name}_'")
    env, ppo = robot_configs(robot, name[len(robot.name) + 1 :], env_cfg, train_cfg)
    CATALOG.append(Entry(name, env_class, env, ppo, robot))
    return env, ppo


def check_robots(entries: list[Entry]) -> None:
    """Every key of a robot's overrides names one of its entries (robots/robot.py, check_override_keys)."""
    keys: dict[str, list[str]] = {}
    for e in entries:
        if e.robot is not None:
            keys.setdefault(e.robot.name, []).append(e.name[len(e.robot.name) + 1 :])
    for robot in {e.robot.name: e.robot for e in entries if e.robot is not None}.values():
        check_override_keys(robot, keys[robot.name])


# ==================================================================================== skills
H1WalkingCfg, H1WalkingCfgPPO = entry("h1_walking", WALKING_ENV, H1, WalkingCfg, WalkingCfgPPO)
G1WalkingCfg, G1WalkingCfgPPO = entry("g1_walking", WALKING_ENV, G1, WalkingCfg, WalkingCfgPPO)
H1_2WalkingCfg, H1_2WalkingCfgPPO = entry("h1_2_walking", WALKING_ENV, H1_2, WalkingCfg, WalkingCfgPPO)
H1ReachingCfg, H1ReachingCfgPPO = entry("h1_reaching", REACHING_ENV, H1, ReachingCfg, ReachingCfgPPO)
G1ReachingCfg, G1ReachingCfgPPO = entry("g1_reaching", REACHING_ENV, G1, ReachingCfg, ReachingCfgPPO)
H1_2ReachingCfg, H1_2ReachingCfgPPO = entry("h1_2_reaching", REACHING_ENV, H1_2, ReachingCfg, ReachingCfgPPO)
H1ReachingWideCfg, H1ReachingWideCfgPPO = entry("h1_reaching_wide", REACHING_ENV, H1, ReachingWideCfg, ReachingWideCfgPPO)
H1SquattingCfg, H1SquattingCfgPPO = entry("h1_squatting", SQUATTING_ENV, H1, SquattingCfg, SquattingCfgPPO)
G1SquattingCfg, G1SquattingCfgPPO = entry("g1_squatting", SQUATTING_ENV, G1, SquattingCfg, SquattingCfgPPO)
H1_2SquattingCfg, H1_2SquattingCfgPPO = entry("h1_2_squatting", SQUATTING_ENV, H1_2, SquattingCfg, SquattingCfgPPO)
H1SteppingCfg, H1SteppingCfgPPO = entry("h1_stepping", STEPPING_ENV, H1, SteppingCfg, SteppingCfgPPO)
G1SteppingCfg, G1SteppingCfgPPO = entry("g1_stepping", STEPPING_ENV, G1, SteppingCfg, SteppingCfgPPO)
H1_2SteppingCfg, H1_2SteppingCfgPPO = entry("h1_2_stepping", STEPPING_ENV, H1_2, SteppingCfg, SteppingCfgPPO)

# ======================================================================= SkillBench tasks
H1FarReachCfg, H1FarReachCfgPPO = entry("h1_farreach", FAR_REACH_ENV, H1, FarReachCfg, FarReachCfgPPO)
G1FarReachCfg, G1FarReachCfgPPO = entry("g1_farreach", FAR_REACH_ENV, G1, FarReachCfg, FarReachCfgPPO)
H1_2FarReachCfg, H1_2FarReachCfgPPO = entry("h1_2_farreach", FAR_REACH_ENV, H1_2, FarReachCfg, FarReachCfgPPO)
H1ButtonPressCfg, H1ButtonPressCfgPPO = entry("h1_buttonpress", BUTTON_PRESS_ENV, H1, ButtonPressCfg, ButtonPressCfgPPO)
G1ButtonPressCfg, G1ButtonPressCfgPPO = entry("g1_buttonpress", BUTTON_PRESS_ENV, G1, ButtonPressCfg, ButtonPressCfgPPO)
H1_2ButtonPressCfg, H1_2ButtonPressCfgPPO = entry("h1_2_buttonpress", BUTTON_PRESS_ENV, H1_2, ButtonPressCfg, ButtonPressCfgPPO)
H1CabinetCloseCfg, H1CabinetCloseCfgPPO = entry("h1_cabinetclose", CABINET_CLOSE_ENV, H1, CabinetCloseCfg, CabinetCloseCfgPPO)
G1CabinetCloseCfg, G1CabinetCloseCfgPPO = entry("g1_cabinetclose", CABINET_CLOSE_ENV, G1, CabinetCloseCfg, CabinetCloseCfgPPO)
H1_2CabinetCloseCfg, H1_2CabinetCloseCfgPPO = entry("h1_2_cabinetclose", CABINET_CLOSE_ENV, H1_2, CabinetCloseCfg, CabinetCloseCfgPPO)
H1FootballShootCfg, H1FootballShootCfgPPO = entry("h1_footballshoot", FOOTBALL_SHOOT_ENV, H1, FootballShootCfg, FootballShootCfgPPO)
G1FootballShootCfg, G1FootballShootCfgPPO = entry("g1_footballshoot", FOOTBALL_SHOOT_ENV, G1, FootballShootCfg, FootballShootCfgPPO)
H1_2FootballShootCfg, H1_2FootballShootCfgPPO = entry("h1_2_footballshoot", FOOTBALL_SHOOT_ENV, H1_2, FootballShootCfg, FootballShootCfgPPO)
H1BoxPushCfg, H1BoxPushCfgPPO = entry("h1_boxpush", BOX_PUSH_ENV, H1, BoxPushCfg, BoxPushCfgPPO)
G1BoxPushCfg, G1BoxPushCfgPPO = entry("g1_boxpush", BOX_PUSH_ENV, G1, BoxPushCfg, BoxPushCfgPPO)
H1_2BoxPushCfg, H1_2BoxPushCfgPPO = entry("h1_2_boxpush", BOX_PUSH_ENV, H1_2, BoxPushCfg, BoxPushCfgPPO)
H1PackageLiftCfg, H1PackageLiftCfgPPO = entry("h1_packagelift", PACKAGE_LIFT_ENV, H1, PackageLiftCfg, PackageLiftCfgPPO)
G1PackageLiftCfg, G1PackageLiftCfgPPO = entry("g1_packagelift", PACKAGE_LIFT_ENV, G1, PackageLiftCfg, PackageLiftCfgPPO)
H1_2PackageLiftCfg, H1_2PackageLiftCfgPPO = entry("h1_2_packagelift", PACKAGE_LIFT_ENV, H1_2, PackageLiftCfg, PackageLiftCfgPPO)
H1BoxTransferCfg, H1BoxTransferCfgPPO = entry("h1_boxtransfer", BOX_TRANSFER_ENV, H1, BoxTransferCfg, BoxTransferCfgPPO)
G1BoxTransferCfg, G1BoxTransferCfgPPO = entry("g1_boxtransfer", BOX_TRANSFER_ENV, G1, BoxTransferCfg, BoxTransferCfgPPO)
H1_2BoxTransferCfg, H1_2BoxTransferCfgPPO = entry("h1_2_boxtransfer", BOX_TRANSFER_ENV, H1_2, BoxTransferCfg, BoxTransferCfgPPO)
H1PackageCarryCfg, H1PackageCarryCfgPPO = entry("h1_packagecarry", PACKAGE_CARRY_ENV, H1, PackageCarryCfg, PackageCarryCfgPPO)
G1PackageCarryCfg, G1PackageCarryCfgPPO = entry("g1_packagecarry", PACKAGE_CARRY_ENV, G1, PackageCarryCfg, PackageCarryCfgPPO)
H1_2PackageCarryCfg, H1_2PackageCarryCfgPPO = entry("h1_2_packagecarry", PACKAGE_CARRY_ENV, H1_2, PackageCarryCfg, PackageCarryCfgPPO)

# after the last entry: only now are all of a robot's keys known
check_robots(CATALOG)
