"""Config classes of Squatting (the env is in squatting.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfgPPO
from humanoid_gym.envs.skills.goal_skill_config import GoalSkillCfg


class SquattingCfg(GoalSkillCfg):
    class asset(GoalSkillCfg.asset):
        # the legs fold (squatting) or lift (stepping) near the ground: a knee or hip that
        # touches it is a fall
        terminate_after_contacts_on = GoalSkillCfg.asset.terminate_after_contacts_on + ["hip", "knee"]

    class goals(GoalSkillCfg.goals):
        # target ~ N(height_mean, height_std) clipped to height_range. The reference's clips (0.2 and
        # 1.1 m) lie outside the pelvis heights H1 can hold, so 17 % of its targets could not be
        # met by any policy; the clips here are the lowest squat with the soles flat, the pelvis
        # level and the centre of mass over the feet (H1 0.697 m: the knee stops at 2.05 rad) and
        # the standing pelvis height at the default pose minus 1 cm (H1 0.981 m); a robot's own
        # are checked against its model by tests/test_robot_models.py
        height_mean = 0.89
        height_std = 0.2
        height_range = [0.70, 0.971]

    class rewards(GoalSkillCfg.rewards):
        class scales(GoalSkillCfg.rewards.scales):
            squatting = 5.0
            feet_distance = 0.5
            default_joint_pos = 0.5
            upper_body_pos = 1.0  # torso and arms


class SquattingCfgPPO(LeggedRobotCfgPPO):
    class runner(LeggedRobotCfgPPO.runner):
        # the shipped run passed 0.05 m after ~12M
        min_env_steps = 5_000_000
