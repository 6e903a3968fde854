"""BoxPush (medium): push a box along a table to a goal point. Skills: walking + reaching.

Table 0.9 × 1.5 × 0.05 m, top at 1.0 m (G1 0.725 m), its near edge 0.55 m ahead; a 0.1 m cube of
about 1 kg near that edge, random yaw. Goal = spawn + (U(0, 0.1), U(−0.5, 0.5), 0), kept on the
table. Every reset restores the box's position, orientation and velocity (the reference restored
the position only, so a box knocked over stayed tilted and moving into the next episode).
Goal (9, heading frame): box − goal (3); wrists − box (6).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.tasks.box_push_config import BoxPushCfg, BoxPushCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import BoxTaskEnv, uniform


class BoxPushEnv(BoxTaskEnv):
    cfg: BoxPushCfg

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        g, n, dev = self.cfg.goal, self.num_envs, self.device
        goal = spawn + torch.stack((uniform(g.dx, n, dev), uniform(g.dy, n, dev), torch.zeros(n, device=dev)), 1)
        goal[:, 1] = goal[:, 1].clamp(-g.max_abs_y, g.max_abs_y)
        return goal
