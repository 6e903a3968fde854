"""Config classes of BoxTransfer (the env is in box_transfer.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env_config import BoxTaskCfg, TaskCfgPPO


class BoxTransferCfg(BoxTaskCfg):
    class asset(BoxTaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder"]

    class tables(BoxTaskCfg.tables):
        centres = [[1.0, 0.0, 0.975], [-1.0, 0.0, 0.975]]

    class box(BoxTaskCfg.box):
        mass = 0.01
        spawn_z = 1.05

    class goal:
        x = [-0.65, -0.55]
        y = [-0.3, 0.3]
        z = 1.05

    class rewards(BoxTaskCfg.rewards):
        class scales:
            box_pos = 5.0
            wrist_box_distance = 1.0


class BoxTransferCfgPPO(TaskCfgPPO):
    class runner(TaskCfgPPO.runner):
        max_iterations = 100001

    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching")
