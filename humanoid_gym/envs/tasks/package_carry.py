"""PackageCarry (hard): lift a package and carry it to a point ahead. Skills: walking + reaching +
squatting.

The package of PackageLift (0.5 × 0.1 × 1.0 m, G1 0.7 m tall, U(0.1, 2.0) kg, friction 5); the goal
is the spawn moved by (U(0.3, 1.0), U(−0.3, 0.3), U(0.3, 0.6)) m (G1 z U(0.2, 0.4)), all three axes
rewarded and measured.
Goal (9, heading frame): package − goal (3); wrists − package (6).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.tasks.package_carry_config import PackageCarryCfg, PackageCarryCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import BoxTaskEnv, uniform


class PackageCarryEnv(BoxTaskEnv):
    cfg: PackageCarryCfg

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        g, n, dev = self.cfg.goal, self.num_envs, self.device
        return spawn + torch.stack((uniform(g.dx, n, dev), uniform(g.dy, n, dev), uniform(g.dz, n, dev)), 1)
