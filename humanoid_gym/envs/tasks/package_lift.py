"""PackageLift (medium): lift a package standing on the ground to a target height.
Skills: reaching + squatting.

Package: a box 0.5 (x) × 0.1 (y) × 1.0 (z) m (G1 0.7 m tall) standing on the ground 0.5-0.7 m ahead,
mass U(0.1, 2.0) kg per world, friction 5 (it is squeezed between the wrists). Goal: the same xy,
the centre raised by U(0.3, 0.6) m (G1 U(0.2, 0.4)). Only the height is rewarded and measured.
Goal (9, heading frame): package − goal (3); wrists − package (6).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env import BoxTaskCfg, BoxTaskEnv, TaskCfgPPO, uniform


class PackageLiftCfg(BoxTaskCfg):
    class asset(BoxTaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "hip", "knee"]

    class box(BoxTaskCfg.box):
        size = [0.5, 0.1, 1.0]
        mass_range = [0.1, 2.0]
        friction = 5.0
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


class PackageLiftEnv(BoxTaskEnv):
    cfg: PackageLiftCfg

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        lift = uniform(self.cfg.goal.dz, self.num_envs, self.device)
        return spawn + torch.nn.functional.pad(lift[:, None], (2, 0))
