"""Config classes of PackageCarry (the env is in package_carry.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load.

PackageCarry is PackageLift's package, terminations, threshold and budget with a goal ahead as well as
up, rewarded over all three axes, and walking among the skills."""

from __future__ import annotations

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.package_lift_config import PackageLiftCfg, PackageLiftCfgPPO
from humanoid_gym.envs.tasks.task_env_config import BoxTaskCfg


class PackageCarryCfg(PackageLiftCfg):
    class goal:
        dx = [0.3, 1.0]
        dy = [-0.3, 0.3]
        dz = [0.3, 0.6]

    class rewards(PackageLiftCfg.rewards):
        box_axes = BoxTaskCfg.rewards.box_axes  # x, y and z: the package is carried, not only lifted

    class evaluation(PackageLiftCfg.evaluation):
        pass  # PackageLift's 0.1 m, here of the mean |package − goal| over xyz


class PackageCarryCfgPPO(PackageLiftCfgPPO):
    class policy(PackageLiftCfgPPO.policy):
        skills = skill_set("walking", "reaching", "squatting")
