"""Config classes of CabinetClose (the env is in cabinet_close.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

import math

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env_config import TaskCfg, TaskCfgPPO


class CabinetCloseCfg(TaskCfg):
    class asset(TaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "hip", "knee"]

    class cabinet:
        centre = [1.5, 0.0, 1.0]  # carcass centre (the reference's root at scale 0.5)
        size = [0.4, 0.7, 0.6]  # carcass outer full lengths x (depth), y (width), z [m]
        wall = 0.02  # panel thickness [m]
        door_mass = 1.0  # [kg] each
        door_damping = 5.0  # [N m s / rad]
        door_range = [0.0, 0.5 * math.pi]
        door_open_angle = 1.0  # [rad] at reset
        hand_clearance = 0.05  # wrist target in front of the closed door [m]

    class rewards(TaskCfg.rewards):
        class scales:
            wrist_arti_obj_distance = 5.0
            arti_obj_dof = 5.0

    class evaluation(TaskCfg.evaluation):
        success_threshold = 0.01  # [rad], mean |door angle|


class CabinetCloseCfgPPO(TaskCfgPPO):
    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching")
