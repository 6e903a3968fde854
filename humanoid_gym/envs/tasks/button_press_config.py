"""Config classes of ButtonPress (the env is in button_press.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env_config import TaskCfg, TaskCfgPPO


class ButtonPressCfg(TaskCfg):
    class asset(TaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "hip", "knee"]

    class wall:
        size = [0.05, 2.0, 3.0]  # full lengths x, y, z [m]
        centre = [1.5, 0.0, 1.5]

    class goal:
        y = [-0.5, 0.5]
        z = [0.5, 1.5]  # button_ori_z 1.0 + U(−0.5, 0.5)

    class rewards(TaskCfg.rewards):
        class scales:
            wrist_button_distance = 5.0
            right_arm_default = 0.5


class ButtonPressCfgPPO(TaskCfgPPO):
    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching")
