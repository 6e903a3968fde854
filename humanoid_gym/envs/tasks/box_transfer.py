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

from humanoid_gym.envs.tasks.box_transfer_config import BoxTransferCfg, BoxTransferCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import BoxTaskEnv, uniform


class BoxTransferEnv(BoxTaskEnv):
    cfg: BoxTransferCfg

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        g, n, dev = self.cfg.goal, self.num_envs, self.device
        return torch.stack((uniform(g.x, n, dev), uniform(g.y, n, dev), torch.full((n,), g.z, device=dev)), 1)
