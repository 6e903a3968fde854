"""Config classes of FarReach (the env is in far_reach.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env_config import TaskCfg, TaskCfgPPO


class FarReachCfg(TaskCfg):
    class env(TaskCfg.env):
        episode_length_s = 24.0

    class goals:
        resampling_time = 10.0  # [s] per env
        # "all_around": centre x, y ~ U(−d, d), z ~ U(center_height): goals are heading-relative,
        # so they may lie anywhere around the robot. "reference": as the reference drew them,
        # rand(0, 1) · d per axis, z clamped to center_height: only ahead and to the left, and the
        # centre at the top of its height range 3/4 of the time (H1; G1 4/5).
        centre_sampler = "all_around"
        # "current": around the robot's xy and heading when a goal is drawn; "reset": around its
        # pose after the last reset, for every goal of the episode (the reference's ori_wrist_pos)
        anchor = "current"
        max_center_distance = 2.0  # d [m]
        center_height = [0.0, 0.5]  # [m]
        wrist_max_radius = 0.25
        wrist_min_radius = None  # every offset on the sphere
        left_wrist_box = [[-0.10, 0.25], [-0.10, 0.25], [-0.25, 0.25]]
        right_wrist_box = [[-0.10, 0.25], [-0.25, 0.10], [-0.25, 0.25]]
        pool_size = 16384

    class rewards(TaskCfg.rewards):
        class scales:
            wrist_pos = 5.0

    class evaluation(TaskCfg.evaluation):
        overrides = {"goals": {"resampling_time": 5.0}}

        class paper(TaskCfg.evaluation.paper):
            # the reference: one 2000 s episode with a goal every 5 s, its targets drawn as in training
            # there; a goal cut short by a reset is skipped, not counted
            overrides = {"env": {"episode_length_s": 2000.0}, "goals": {"centre_sampler": "reference", "anchor": "reset"}}
            falls_in_error = False


class FarReachCfgPPO(TaskCfgPPO):
    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching")
