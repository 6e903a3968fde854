"""Unitree G1 (21 DoF: waist roll/pitch and wrists locked): the robot's numbers and its config
subclasses of every skill. Goals and objects are scaled down as in the reference."""

import os

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
from humanoid_gym.envs.skills.reaching import ReachingCfg, ReachingCfgPPO
from humanoid_gym.envs.skills.squatting import SquattingCfg, SquattingCfgPPO
from humanoid_gym.envs.skills.stepping import SteppingCfg, SteppingCfgPPO
from humanoid_gym.envs.skills.walking import WalkingCfg, WalkingCfgPPO


class G1:
    """What every G1 env shares."""

    class asset(LeggedRobotCfg.asset):
        file = os.path.join(RESOURCES_DIR, "robots", "g1", "g1.xml")
        name = "g1"
        # the merged torso body is waist_yaw_link, hence "waist"
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "elbow", "wrist"]
        penalize_contacts_on = ["hip", "knee"]

    class init_state(LeggedRobotCfg.init_state):
        pos = [0.0, 0.0, 0.75]  # standing pelvis height at the default pose is 0.742 m
        default_joint_angles = {"hip_pitch": -0.4, "knee": 0.8, "ankle_pitch": -0.4}


class G1WalkingCfg(WalkingCfg):
    asset = G1.asset
    init_state = G1.init_state

    class commands(WalkingCfg.commands):
        class ranges(WalkingCfg.commands.ranges):
            lin_vel_x = [-0.5, 1.0]
            lin_vel_y = [-0.5, 0.5]
            ang_vel_yaw = [-0.5, 0.5]

    class rewards(WalkingCfg.rewards):
        base_height_target = 0.728
        min_feet_dist = 0.05
        max_feet_dist = 0.25
        max_knee_dist = 0.25

        class scales(WalkingCfg.rewards.scales):
            upper_body_pos = 2.0


class G1WalkingCfgPPO(WalkingCfgPPO):
    class runner(WalkingCfgPPO.runner):
        experiment_name = "g1_walking"


class G1ReachingCfg(ReachingCfg):
    asset = G1.asset
    init_state = G1.init_state

    class goals(ReachingCfg.goals):
        wrist_max_radius = 0.15
        left_wrist_box = [[-0.05, 0.15], [-0.05, 0.15], [-0.15, 0.15]]
        right_wrist_box = [[-0.05, 0.15], [-0.15, 0.05], [-0.15, 0.15]]

    class rewards(ReachingCfg.rewards):
        min_feet_dist = 0.05
        max_feet_dist = 0.25

        class scales(ReachingCfg.rewards.scales):
            wrist_pos = 10.0
            default_joint_pos = 2.0


class G1ReachingCfgPPO(ReachingCfgPPO):
    class runner(ReachingCfgPPO.runner):
        experiment_name = "g1_reaching"


class G1SquattingCfg(SquattingCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "elbow", "hip", "knee"]

    class goals(SquattingCfg.goals):
        height_mean = 0.728
        height_range = [0.2, 0.732]  # standing pelvis height 0.742 m - 1 cm (the reference clipped at 0.8)

    class rewards(SquattingCfg.rewards):
        min_feet_dist = 0.05
        max_feet_dist = 0.25


class G1SquattingCfgPPO(SquattingCfgPPO):
    class runner(SquattingCfgPPO.runner):
        experiment_name = "g1_squatting"


class G1SteppingCfg(SteppingCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "elbow", "hip", "knee"]

    class goals(SteppingCfg.goals):
        feet_max_radius = 0.15

    class rewards(SteppingCfg.rewards):
        class scales(SteppingCfg.rewards.scales):
            upper_body_pos = 1.0
            dof_vel = -5e-5


class G1SteppingCfgPPO(SteppingCfgPPO):
    class runner(SteppingCfgPPO.runner):
        experiment_name = "g1_stepping"
