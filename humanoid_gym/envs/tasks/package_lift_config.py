"""Config classes of PackageLift (the env is in package_lift.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env_config import BoxTaskCfg, TaskCfgPPO


class PackageLiftCfg(BoxTaskCfg):
    class asset(BoxTaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "hip", "knee"]

    class box(BoxTaskCfg.box):
        size = [0.5, 0.1, 1.0]
        mass_range = [0.1, 2.0]
        friction = 5.0  # the reference's; held by the hard contacts of BoxTaskCfg.box.contact_*
        spawn_x = [0.5, 0.7]  # 1.0 + U(−0.5, −0.3)
        spawn_y = [-0.05, 0.05]
        spawn_z = 0.5  # standing on the ground: half its height
        rgba = [0.6, 0.45, 0.3, 1.0]

    class goal:
        dz = [0.3, 0.6]

    class rewards(BoxTaskCfg.rewards):
        box_axes = [2]

    class evaluation(BoxTaskCfg.evaluation):
        success_threshold = 0.1  # [m], |package z − goal z|

        class paper(BoxTaskCfg.evaluation.paper):
            skip_first_rollouts = 1  # the reference skipped its first rollout ("reset errors")


class PackageLiftCfgPPO(TaskCfgPPO):
    class runner(TaskCfgPPO.runner):
        max_iterations = 30001

    class policy(TaskCfgPPO.policy):
        skills = skill_set("reaching", "squatting")
