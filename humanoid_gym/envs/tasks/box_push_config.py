"""Config classes of BoxPush (the env is in box_push.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

import math

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env_config import BoxTaskCfg, TaskCfgPPO


class BoxPushCfg(BoxTaskCfg):
    class asset(BoxTaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder"]

    class tables(BoxTaskCfg.tables):
        centres = [[1.0, 0.0, 0.975]]

    class box(BoxTaskCfg.box):
        spawn_z = 1.05  # table top + half the cube
        spawn_yaw = [-math.pi, math.pi]

    class goal:
        dx = [0.0, 0.1]
        dy = [-0.5, 0.5]
        max_abs_y = 0.7  # stay on the table (half width 0.75 − half the box)


class BoxPushCfgPPO(TaskCfgPPO):
    class runner(TaskCfgPPO.runner):
        max_iterations = 30001

    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching")
