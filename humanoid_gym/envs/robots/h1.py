"""Unitree H1 (19 DoF): the robot's numbers and its config subclasses of every skill."""

import os

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
from humanoid_gym.envs.skills.reaching import ReachingCfg, ReachingCfgPPO
from humanoid_gym.envs.skills.squatting import SquattingCfg, SquattingCfgPPO
from humanoid_gym.envs.skills.stepping import SteppingCfg, SteppingCfgPPO
from humanoid_gym.envs.skills.walking import WalkingCfg, WalkingCfgPPO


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
