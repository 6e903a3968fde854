"""Unitree G1 (21 DoF: waist roll/pitch and wrists locked): the robot's numbers and its config
subclasses of every skill. Goals and objects are scaled down as in the reference."""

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
from humanoid_gym.envs.tasks.task_env import skill_set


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


# ========================================================================================= tasks
# SkillBench scaled to G1 as the reference: lower tables, button, cabinet and package, shorter
# reaches; walking's subgoal clamp ±1 (±0.5 m/s), reaching's ±0.3 m (twice its 0.15 m sphere).
G1_TASK_CLAMPS = dict(walking=[-1.0, 1.0], reaching=[-0.3, 0.3])


class G1FarReachCfg(far_reach.FarReachCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "elbow", "hip", "knee"]

    class goals(far_reach.FarReachCfg.goals):
        max_center_distance = 1.25
        center_height = [0.0, 0.25]
        wrist_max_radius = 0.15
        left_wrist_box = [[-0.05, 0.15], [-0.05, 0.15], [-0.15, 0.15]]
        right_wrist_box = [[-0.05, 0.15], [-0.15, 0.05], [-0.15, 0.15]]


class G1FarReachCfgPPO(far_reach.FarReachCfgPPO):
    class runner(far_reach.FarReachCfgPPO.runner):
        experiment_name = "g1_farreach"

    class policy(far_reach.FarReachCfgPPO.policy):
        skills = skill_set("walking", "reaching", **G1_TASK_CLAMPS)


class G1ButtonPressCfg(button_press.ButtonPressCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "hip", "knee"]

    class goal(button_press.ButtonPressCfg.goal):
        z = [0.4, 1.0]  # 0.7 + U(−0.3, 0.3)


class G1ButtonPressCfgPPO(button_press.ButtonPressCfgPPO):
    class runner(button_press.ButtonPressCfgPPO.runner):
        experiment_name = "g1_buttonpress"

    class policy(button_press.ButtonPressCfgPPO.policy):
        skills = skill_set("walking", "reaching", **G1_TASK_CLAMPS)


class G1CabinetCloseCfg(cabinet_close.CabinetCloseCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "hip", "knee"]

    class cabinet(cabinet_close.CabinetCloseCfg.cabinet):
        centre = [1.5, 0.0, 0.7]


class G1CabinetCloseCfgPPO(cabinet_close.CabinetCloseCfgPPO):
    class runner(cabinet_close.CabinetCloseCfgPPO.runner):
        experiment_name = "g1_cabinetclose"
        max_iterations = 60001

    class policy(cabinet_close.CabinetCloseCfgPPO.policy):
        skills = skill_set("walking", "reaching", **G1_TASK_CLAMPS)


class G1FootballShootCfg(football_shoot.FootballShootCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "elbow", "hip"]


class G1FootballShootCfgPPO(football_shoot.FootballShootCfgPPO):
    class runner(football_shoot.FootballShootCfgPPO.runner):
        experiment_name = "g1_footballshoot"

    class policy(football_shoot.FootballShootCfgPPO.policy):
        skills = skill_set("walking", "stepping", **G1_TASK_CLAMPS)


class G1BoxPushCfg(box_push.BoxPushCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder", "hip", "knee"]

    class tables(box_push.BoxPushCfg.tables):
        centres = [[1.0, 0.0, 0.7]]

    class box(box_push.BoxPushCfg.box):
        spawn_z = 0.775


class G1BoxPushCfgPPO(box_push.BoxPushCfgPPO):
    class runner(box_push.BoxPushCfgPPO.runner):
        experiment_name = "g1_boxpush"
        max_iterations = 90001

    class policy(box_push.BoxPushCfgPPO.policy):
        skills = skill_set("walking", "reaching", **G1_TASK_CLAMPS)


class G1PackageLiftCfg(package_lift.PackageLiftCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "hip", "knee"]

    class box(package_lift.PackageLiftCfg.box):
        size = [0.5, 0.1, 0.7]
        spawn_z = 0.35

    class goal(package_lift.PackageLiftCfg.goal):
        dz = [0.2, 0.4]

    class rewards(package_lift.PackageLiftCfg.rewards):
        class scales(package_lift.PackageLiftCfg.rewards.scales):
            wrist_box_distance = 10.0


class G1PackageLiftCfgPPO(package_lift.PackageLiftCfgPPO):
    class runner(package_lift.PackageLiftCfgPPO.runner):
        experiment_name = "g1_packagelift"

    class policy(package_lift.PackageLiftCfgPPO.policy):
        skills = skill_set("reaching", "squatting", **G1_TASK_CLAMPS)


class G1BoxTransferCfg(box_transfer.BoxTransferCfg):
    init_state = G1.init_state

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "shoulder"]

    class tables(box_transfer.BoxTransferCfg.tables):
        centres = [[1.0, 0.0, 0.7], [-1.0, 0.0, 0.7]]

    class box(box_transfer.BoxTransferCfg.box):
        spawn_z = 0.775

    class goal(box_transfer.BoxTransferCfg.goal):
        z = 0.775

    class rewards(box_transfer.BoxTransferCfg.rewards):
        class scales(box_transfer.BoxTransferCfg.rewards.scales):
            wrist_box_distance = 5.0


class G1BoxTransferCfgPPO(box_transfer.BoxTransferCfgPPO):
    class runner(box_transfer.BoxTransferCfgPPO.runner):
        experiment_name = "g1_boxtransfer"

    class policy(box_transfer.BoxTransferCfgPPO.policy):
        skills = skill_set("walking", "reaching", **G1_TASK_CLAMPS)


class G1PackageCarryCfg(package_carry.PackageCarryCfg):
    init_state = G1.init_state
    box = G1PackageLiftCfg.box

    class asset(G1.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "waist", "hip", "knee"]

    class goal(package_carry.PackageCarryCfg.goal):
        dz = [0.2, 0.4]

    class rewards(package_carry.PackageCarryCfg.rewards):
        class scales(package_carry.PackageCarryCfg.rewards.scales):
            wrist_box_distance = 10.0


class G1PackageCarryCfgPPO(package_carry.PackageCarryCfgPPO):
    class runner(package_carry.PackageCarryCfgPPO.runner):
        experiment_name = "g1_packagecarry"
        max_iterations = 60001

    class policy(package_carry.PackageCarryCfgPPO.policy):
        skills = skill_set("walking", "reaching", "squatting", **G1_TASK_CLAMPS)
