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
from humanoid_gym.envs.skills.reaching import ReachingCfg, ReachingCfgPPO, ReachingEnv
from humanoid_gym.envs.skills.squatting import SquattingCfg, SquattingCfgPPO, SquattingEnv
from humanoid_gym.envs.skills.stepping import SteppingCfg, SteppingCfgPPO, SteppingEnv
from humanoid_gym.envs.skills.walking import WalkingCfg, WalkingCfgPPO, WalkingEnv
from humanoid_gym.envs.tasks.box_push import BoxPushCfg, BoxPushCfgPPO, BoxPushEnv
from humanoid_gym.envs.tasks.box_transfer import BoxTransferCfg, BoxTransferCfgPPO, BoxTransferEnv
from humanoid_gym.envs.tasks.button_press import ButtonPressCfg, ButtonPressCfgPPO, ButtonPressEnv
from humanoid_gym.envs.tasks.cabinet_close import CabinetCloseCfg, CabinetCloseCfgPPO, CabinetCloseEnv
from humanoid_gym.envs.tasks.far_reach import FarReachCfg, FarReachCfgPPO, FarReachEnv
from humanoid_gym.envs.tasks.football_shoot import FootballShootCfg, FootballShootCfgPPO, FootballShootEnv
from humanoid_gym.envs.tasks.package_carry import PackageCarryCfg, PackageCarryCfgPPO, PackageCarryEnv
from humanoid_gym.envs.tasks.package_lift import PackageLiftCfg, PackageLiftCfgPPO, PackageLiftEnv


class Entry(NamedTuple):
    name: str
    env_class: type
    env_cfg: type
    train_cfg: type
    robot: Robot | None = None


CATALOG: list[Entry] = []


def entry(name: str, env_class: type, robot: Robot, env_cfg: type, train_cfg: type = LeggedRobotCfgPPO):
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
H1WalkingCfg, H1WalkingCfgPPO = entry("h1_walking", WalkingEnv, H1, WalkingCfg, WalkingCfgPPO)
G1WalkingCfg, G1WalkingCfgPPO = entry("g1_walking", WalkingEnv, G1, WalkingCfg, WalkingCfgPPO)
H1_2WalkingCfg, H1_2WalkingCfgPPO = entry("h1_2_walking", WalkingEnv, H1_2, WalkingCfg, WalkingCfgPPO)
H1ReachingCfg, H1ReachingCfgPPO = entry("h1_reaching", ReachingEnv, H1, ReachingCfg, ReachingCfgPPO)
G1ReachingCfg, G1ReachingCfgPPO = entry("g1_reaching", ReachingEnv, G1, ReachingCfg, ReachingCfgPPO)
H1_2ReachingCfg, H1_2ReachingCfgPPO = entry("h1_2_reaching", ReachingEnv, H1_2, ReachingCfg, ReachingCfgPPO)
H1SquattingCfg, H1SquattingCfgPPO = entry("h1_squatting", SquattingEnv, H1, SquattingCfg, SquattingCfgPPO)
G1SquattingCfg, G1SquattingCfgPPO = entry("g1_squatting", SquattingEnv, G1, SquattingCfg, SquattingCfgPPO)
H1_2SquattingCfg, H1_2SquattingCfgPPO = entry("h1_2_squatting", SquattingEnv, H1_2, SquattingCfg, SquattingCfgPPO)
H1SteppingCfg, H1SteppingCfgPPO = entry("h1_stepping", SteppingEnv, H1, SteppingCfg, SteppingCfgPPO)
G1SteppingCfg, G1SteppingCfgPPO = entry("g1_stepping", SteppingEnv, G1, SteppingCfg, SteppingCfgPPO)
H1_2SteppingCfg, H1_2SteppingCfgPPO = entry("h1_2_stepping", SteppingEnv, H1_2, SteppingCfg, SteppingCfgPPO)

# ======================================================================= SkillBench tasks
H1FarReachCfg, H1FarReachCfgPPO = entry("h1_farreach", FarReachEnv, H1, FarReachCfg, FarReachCfgPPO)
G1FarReachCfg, G1FarReachCfgPPO = entry("g1_farreach", FarReachEnv, G1, FarReachCfg, FarReachCfgPPO)
H1_2FarReachCfg, H1_2FarReachCfgPPO = entry("h1_2_farreach", FarReachEnv, H1_2, FarReachCfg, FarReachCfgPPO)
H1ButtonPressCfg, H1ButtonPressCfgPPO = entry("h1_buttonpress", ButtonPressEnv, H1, ButtonPressCfg, ButtonPressCfgPPO)
G1ButtonPressCfg, G1ButtonPressCfgPPO = entry("g1_buttonpress", ButtonPressEnv, G1, ButtonPressCfg, ButtonPressCfgPPO)
H1_2ButtonPressCfg, H1_2ButtonPressCfgPPO = entry("h1_2_buttonpress", ButtonPressEnv, H1_2, ButtonPressCfg, ButtonPressCfgPPO)
H1CabinetCloseCfg, H1CabinetCloseCfgPPO = entry("h1_cabinetclose", CabinetCloseEnv, H1, CabinetCloseCfg, CabinetCloseCfgPPO)
G1CabinetCloseCfg, G1CabinetCloseCfgPPO = entry("g1_cabinetclose", CabinetCloseEnv, G1, CabinetCloseCfg, CabinetCloseCfgPPO)
H1_2CabinetCloseCfg, H1_2CabinetCloseCfgPPO = entry("h1_2_cabinetclose", CabinetCloseEnv, H1_2, CabinetCloseCfg, CabinetCloseCfgPPO)
H1FootballShootCfg, H1FootballShootCfgPPO = entry("h1_footballshoot", FootballShootEnv, H1, FootballShootCfg, FootballShootCfgPPO)
G1FootballShootCfg, G1FootballShootCfgPPO = entry("g1_footballshoot", FootballShootEnv, G1, FootballShootCfg, FootballShootCfgPPO)
H1_2FootballShootCfg, H1_2FootballShootCfgPPO = entry("h1_2_footballshoot", FootballShootEnv, H1_2, FootballShootCfg, FootballShootCfgPPO)
H1BoxPushCfg, H1BoxPushCfgPPO = entry("h1_boxpush", BoxPushEnv, H1, BoxPushCfg, BoxPushCfgPPO)
G1BoxPushCfg, G1BoxPushCfgPPO = entry("g1_boxpush", BoxPushEnv, G1, BoxPushCfg, BoxPushCfgPPO)
H1_2BoxPushCfg, H1_2BoxPushCfgPPO = entry("h1_2_boxpush", BoxPushEnv, H1_2, BoxPushCfg, BoxPushCfgPPO)
H1PackageLiftCfg, H1PackageLiftCfgPPO = entry("h1_packagelift", PackageLiftEnv, H1, PackageLiftCfg, PackageLiftCfgPPO)
G1PackageLiftCfg, G1PackageLiftCfgPPO = entry("g1_packagelift", PackageLiftEnv, G1, PackageLiftCfg, PackageLiftCfgPPO)
H1_2PackageLiftCfg, H1_2PackageLiftCfgPPO = entry("h1_2_packagelift", PackageLiftEnv, H1_2, PackageLiftCfg, PackageLiftCfgPPO)
H1BoxTransferCfg, H1BoxTransferCfgPPO = entry("h1_boxtransfer", BoxTransferEnv, H1, BoxTransferCfg, BoxTransferCfgPPO)
G1BoxTransferCfg, G1BoxTransferCfgPPO = entry("g1_boxtransfer", BoxTransferEnv, G1, BoxTransferCfg, BoxTransferCfgPPO)
H1_2BoxTransferCfg, H1_2BoxTransferCfgPPO = entry("h1_2_boxtransfer", BoxTransferEnv, H1_2, BoxTransferCfg, BoxTransferCfgPPO)
H1PackageCarryCfg, H1PackageCarryCfgPPO = entry("h1_packagecarry", PackageCarryEnv, H1, PackageCarryCfg, PackageCarryCfgPPO)
G1PackageCarryCfg, G1PackageCarryCfgPPO = entry("g1_packagecarry", PackageCarryEnv, G1, PackageCarryCfg, PackageCarryCfgPPO)
H1_2PackageCarryCfg, H1_2PackageCarryCfgPPO = entry("h1_2_packagecarry", PackageCarryEnv, H1_2, PackageCarryCfg, PackageCarryCfgPPO)

# after the last entry: only now are all of a robot's keys known
check_robots(CATALOG)
