"""PackageLift (medium): lift a package standing on the ground to a target height.
Skills: reaching + squatting.

Package: a box 0.5 (x) × 0.1 (y) × 1.0 (z) m (G1 0.7 m tall) standing on the ground 0.5-0.7 m ahead,
mass U(0.1, 2.0) kg per world, friction 5 (it is squeezed between the wrists). Goal: the same xy,
the centre raised by U(0.3, 0.6) m (G1 U(0.2, 0.4)). Only the height is rewarded and measured.
Goal (9, heading frame): package − goal (3); wrists − package (6).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.tasks.package_lift_config import PackageLiftCfg, PackageLiftCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import BoxTaskEnv, uniform


class PackageLiftEnv(BoxTaskEnv):
    cfg: PackageLiftCfg

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        lift = uniform(self.cfg.goal.dz, self.num_envs, self.device)
        return spawn + torch.nn.functional.pad(lift[:, None], (2, 0))
