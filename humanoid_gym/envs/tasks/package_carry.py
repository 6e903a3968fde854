"""PackageCarry (hard): lift a package and carry it to a point ahead. Skills: walking + reaching +
squatting.

The package of PackageLift (0.5 × 0.1 × 1.0 m, G1 0.7 m tall, U(0.1, 2.0) kg, friction 5); the goal
is the spawn moved by (U(0.3, 1.0), U(−0.3, 0.3), U(0.3, 0.6)) m (G1 z U(0.2, 0.4)), all three axes
rewarded and measured.
Goal (9, heading frame): package − goal (3); wrists − package (6).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.package_lift import PackageLiftCfg
from humanoid_gym.envs.tasks.task_env import BoxTaskCfg, BoxTaskEnv, TaskCfgPPO, uniform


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


class PackageCarryEnv(BoxTaskEnv):
    cfg: PackageCarryCfg

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        g, n, dev = self.cfg.goal, self.num_envs, self.device
        return spawn + torch.stack((uniform(g.dx, n, dev), uniform(g.dy, n, dev), uniform(g.dz, n, dev)), 1)
