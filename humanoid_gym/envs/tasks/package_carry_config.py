"""Config classes of PackageCarry (the env is in package_carry.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.package_lift_config import PackageLiftCfg
from humanoid_gym.envs.tasks.task_env_config import BoxTaskCfg, TaskCfgPPO


class PackageCarryCfg(BoxTaskCfg):
    class asset(BoxTaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "hip", "knee"]

    box = PackageLiftCfg.box

    class goal:
        dx = [0.3, 1.0]
        dy = [-0.3, 0.3]
        dz = [0.3, 0.6]

    class evaluation(BoxTaskCfg.evaluation):
        success_threshold = 0.1  # [m], mean |package − goal| over xyz

        class paper(BoxTaskCfg.evaluation.paper):
            skip_first_rollouts = 1  # the reference skipped its first rollout ("reset errors")


class PackageCarryCfgPPO(TaskCfgPPO):
    class runner(TaskCfgPPO.runner):
        max_iterations = 30001

    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching", "squatting")
