"""BoxTransfer (hard): carry a box from a table in front to a goal on a table behind.
Skills: walking + reaching.

Two tables 0.9 × 1.5 × 0.05 m at x = ±1.0 m, tops at 1.0 m (G1 0.725 m); a 0.1 m cube of 0.01 kg
(the reference's mass) upright on the front table; the goal is on the back table, mirrored:
x ∈ [−0.65, −0.55], y ∈ [−0.3, 0.3], at the box's resting height. The robot has to turn round; its
goal vectors are heading-relative, so it sees the goal move as it turns.
Goal (9, heading frame): box − goal (3); wrists − box (6).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env import BoxTaskCfg, BoxTaskEnv, TaskCfgPPO, uniform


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

    class evaluation(BoxTaskCfg.evaluation):
        success_threshold = 0.05


class BoxTransferCfgPPO(TaskCfgPPO):
    class runner(TaskCfgPPO.runner):
        max_iterations = 100001

    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching")


class BoxTransferEnv(BoxTaskEnv):
    cfg: BoxTransferCfg

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        g, n, dev = self.cfg.goal, self.num_envs, self.device
        return torch.stack((uniform(g.x, n, dev), uniform(g.y, n, dev), torch.full((n,), g.z, device=dev)), 1)
