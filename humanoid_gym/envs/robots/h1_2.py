"""Unitree H1-2 (21 DoF: elbow roll, wrists and hands locked): the robot's numbers and its config
subclasses of every skill."""

import os

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
from humanoid_gym.envs.skills.reaching import ReachingCfg, ReachingCfgPPO
from humanoid_gym.envs.skills.squatting import SquattingCfg, SquattingCfgPPO
from humanoid_gym.envs.skills.stepping import SteppingCfg, SteppingCfgPPO
from humanoid_gym.envs.skills.walking import WalkingCfg, WalkingCfgPPO
from humanoid_gym.envs.tasks import (
    box_push, box_transfer, button_press, cabinet_close, far_reach, football_shoot, package_carry, package_lift,
)


class H1_2:
    """What every H1-2 env shares."""

    class asset(LeggedRobotCfg.asset):
        file = os.path.join(RESOURCES_DIR, "robots", "h1_2", "h1_2.xml")
        name = "h1_2"
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow"]
        penalize_contacts_on = ["hip", "knee", "pelvis", "torso", "shoulder", "elbow"]

    class init_state(LeggedRobotCfg.init_state):
        pos = [0.0, 0.0, 0.975]  # standing pelvis height at the default pose is 0.965 m
        default_joint_angles = {"hip_pitch": -0.4, "knee": 0.8, "ankle_pitch": -0.4}


class H1_2WalkingCfg(WalkingCfg):
    asset = H1_2.asset
    init_state = H1_2.init_state

    class rewards(WalkingCfg.rewards):
        base_height_target = 1.0
        min_feet_dist = 0.2
        max_feet_dist = 0.5
        max_knee_dist = 0.5


class H1_2WalkingCfgPPO(WalkingCfgPPO):
    class runner(WalkingCfgPPO.runner):
        experiment_name = "h1_2_walking"


class H1_2ReachingCfg(ReachingCfg):
    asset = H1_2.asset
    init_state = H1_2.init_state


class H1_2ReachingCfgPPO(ReachingCfgPPO):
    class runner(ReachingCfgPPO.runner):
        experiment_name = "h1_2_reaching"


class H1_2SquattingCfg(SquattingCfg):
    asset = H1_2.asset  # terminations as reaching (reference)
    init_state = H1_2.init_state

    class goals(SquattingCfg.goals):
        height_mean = 1.0
        height_range = [0.2, 0.955]  # standing pelvis height 0.965 m - 1 cm (the reference clipped at 1.1)


class H1_2SquattingCfgPPO(SquattingCfgPPO):
    class runner(SquattingCfgPPO.runner):
        experiment_name = "h1_2_squatting"


class H1_2SteppingCfg(SteppingCfg):
    asset = H1_2.asset
    init_state = H1_2.init_state


class H1_2SteppingCfgPPO(SteppingCfgPPO):
    class runner(SteppingCfgPPO.runner):
        experiment_name = "h1_2_stepping"


# ========================================================================================= tasks
# SkillBench at H1's scale (H1-2 is H1's size); terminations as the reference (§7.4).
class H1_2FarReachCfg(far_reach.FarReachCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow"]


class H1_2FarReachCfgPPO(far_reach.FarReachCfgPPO):
    class runner(far_reach.FarReachCfgPPO.runner):
        experiment_name = "h1_2_farreach"


class H1_2ButtonPressCfg(button_press.ButtonPressCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "hip", "knee"]


class H1_2ButtonPressCfgPPO(button_press.ButtonPressCfgPPO):
    class runner(button_press.ButtonPressCfgPPO.runner):
        experiment_name = "h1_2_buttonpress"


class H1_2CabinetCloseCfg(cabinet_close.CabinetCloseCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "hip", "knee"]


class H1_2CabinetCloseCfgPPO(cabinet_close.CabinetCloseCfgPPO):
    class runner(cabinet_close.CabinetCloseCfgPPO.runner):
        experiment_name = "h1_2_cabinetclose"


class H1_2FootballShootCfg(football_shoot.FootballShootCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow", "hip"]


class H1_2FootballShootCfgPPO(football_shoot.FootballShootCfgPPO):
    class runner(football_shoot.FootballShootCfgPPO.runner):
        experiment_name = "h1_2_footballshoot"


class H1_2BoxPushCfg(box_push.BoxPushCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder"]


class H1_2BoxPushCfgPPO(box_push.BoxPushCfgPPO):
    class runner(box_push.BoxPushCfgPPO.runner):
        experiment_name = "h1_2_boxpush"


class H1_2PackageLiftCfg(package_lift.PackageLiftCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "hip", "knee"]

    class rewards(package_lift.PackageLiftCfg.rewards):
        class scales(package_lift.PackageLiftCfg.rewards.scales):
            wrist_box_distance = 10.0


class H1_2PackageLiftCfgPPO(package_lift.PackageLiftCfgPPO):
    class runner(package_lift.PackageLiftCfgPPO.runner):
        experiment_name = "h1_2_packagelift"


class H1_2BoxTransferCfg(box_transfer.BoxTransferCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder"]


class H1_2BoxTransferCfgPPO(box_transfer.BoxTransferCfgPPO):
    class runner(box_transfer.BoxTransferCfgPPO.runner):
        experiment_name = "h1_2_boxtransfer"
        max_iterations = 70001


class H1_2PackageCarryCfg(package_carry.PackageCarryCfg):
    init_state = H1_2.init_state

    class asset(H1_2.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "hip", "knee"]


class H1_2PackageCarryCfgPPO(package_carry.PackageCarryCfgPPO):
    class runner(package_carry.PackageCarryCfgPPO.runner):
        experiment_name = "h1_2_packagecarry"
