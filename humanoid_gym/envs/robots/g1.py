"""Unitree G1 (21 DoF: waist roll/pitch and wrists locked): the robot's numbers and its config
subclasses of every skill. Goals and objects are scaled down as in the reference."""

import os

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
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
