"""Config classes of the goal skills' shared base (the env is in goal_skill.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg


class GoalSkillCfg(LeggedRobotCfg):
    class env(LeggedRobotCfg.env):
        episode_length_s = 24.0

    class goals:
        resampling_time = 1.0  # [s] between goal changes, counted per env
        home_joint_noise = 0.1  # [rad] joint noise of the pose the homes are taken in (the reset's)

    class rewards(LeggedRobotCfg.rewards):
        class scales:  # the regularisers every goal skill shares; each adds its own terms
            orientation = 1.0
            torques = -1e-5
            dof_vel = -5e-4
            dof_acc = -1e-7

    class evaluation(LeggedRobotCfg.evaluation):
        success_threshold = 0.05  # [m]: this project's skill threshold (the paper sets none for skills; FarReach's is 0.05 m)

        class paper(LeggedRobotCfg.evaluation.paper):
            overrides = {"env": {"episode_length_s": 8.0}}  # the reference's evaluation episode of a skill
