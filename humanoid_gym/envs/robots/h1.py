"""Unitree H1 (19 DoF): the robot's numbers and its config subclasses of every skill."""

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


class H1:
    """What every H1 env shares."""

    class asset(LeggedRobotCfg.asset):
        file = os.path.join(RESOURCES_DIR, "robots", "h1", "h1.xml")
        name = "h1"
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow"]
        penalize_contacts_on = ["hip", "knee"]

    class init_state(LeggedRobotCfg.init_state):
        # standing pelvis height at the default pose is 0.981 m; spawn 1 cm above it, not the
        # reference's 1.0 m drop
        pos = [0.0, 0.0, 0.99]
        default_joint_angles = {"hip_pitch": -0.4, "knee": 0.8, "ankle": -0.4}


class H1WalkingCfg(WalkingCfg):
    asset = H1.asset
    init_state = H1.init_state

    class rewards(WalkingCfg.rewards):
        base_height_target = 0.89
        min_feet_dist = 0.2
        max_feet_dist = 0.5
        max_knee_dist = 0.5


class H1WalkingCfgPPO(WalkingCfgPPO):
    class runner(WalkingCfgPPO.runner):
        experiment_name = "h1_walking"


class H1ReachingCfg(ReachingCfg):
    asset = H1.asset
    init_state = H1.init_state


class H1ReachingCfgPPO(ReachingCfgPPO):
    class runner(ReachingCfgPPO.runner):
        experiment_name = "h1_reaching"


class H1SquattingCfg(SquattingCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = H1.asset.terminate_after_contacts_on + ["hip", "knee"]

    class goals(SquattingCfg.goals):
        height_mean = 0.89
        height_range = [0.2, 0.971]  # standing pelvis height 0.981 m - 1 cm


class H1SquattingCfgPPO(SquattingCfgPPO):
    class runner(SquattingCfgPPO.runner):
        experiment_name = "h1_squatting"


class H1SteppingCfg(SteppingCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = H1.asset.terminate_after_contacts_on + ["hip", "knee"]


class H1SteppingCfgPPO(SteppingCfgPPO):
    class runner(SteppingCfgPPO.runner):
        experiment_name = "h1_stepping"


# ========================================================================================= tasks
# SkillBench at H1's scale (the task files hold H1's numbers); terminations as the reference (§7.4).
class H1FarReachCfg(far_reach.FarReachCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow"]


class H1FarReachCfgPPO(far_reach.FarReachCfgPPO):
    class runner(far_reach.FarReachCfgPPO.runner):
        experiment_name = "h1_farreach"


class H1ButtonPressCfg(button_press.ButtonPressCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "hip", "knee"]


class H1ButtonPressCfgPPO(button_press.ButtonPressCfgPPO):
    class runner(button_press.ButtonPressCfgPPO.runner):
        experiment_name = "h1_buttonpress"


class H1CabinetCloseCfg(cabinet_close.CabinetCloseCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "hip", "knee"]


class H1CabinetCloseCfgPPO(cabinet_close.CabinetCloseCfgPPO):
    class runner(cabinet_close.CabinetCloseCfgPPO.runner):
        experiment_name = "h1_cabinetclose"


class H1FootballShootCfg(football_shoot.FootballShootCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow", "hip"]


class H1FootballShootCfgPPO(football_shoot.FootballShootCfgPPO):
    class runner(football_shoot.FootballShootCfgPPO.runner):
        experiment_name = "h1_footballshoot"


class H1BoxPushCfg(box_push.BoxPushCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder"]


class H1BoxPushCfgPPO(box_push.BoxPushCfgPPO):
    class runner(box_push.BoxPushCfgPPO.runner):
        experiment_name = "h1_boxpush"


class H1PackageLiftCfg(package_lift.PackageLiftCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "hip", "knee"]


class H1PackageLiftCfgPPO(package_lift.PackageLiftCfgPPO):
    class runner(package_lift.PackageLiftCfgPPO.runner):
        experiment_name = "h1_packagelift"


class H1BoxTransferCfg(box_transfer.BoxTransferCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder"]


class H1BoxTransferCfgPPO(box_transfer.BoxTransferCfgPPO):
    class runner(box_transfer.BoxTransferCfgPPO.runner):
        experiment_name = "h1_boxtransfer"


class H1PackageCarryCfg(package_carry.PackageCarryCfg):
    init_state = H1.init_state

    class asset(H1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "hip", "knee"]


class H1PackageCarryCfgPPO(package_carry.PackageCarryCfgPPO):
    class runner(package_carry.PackageCarryCfgPPO.runner):
        experiment_name = "h1_packagecarry"
