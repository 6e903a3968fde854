"""Squatting: stand and move the pelvis to a target height that changes every second.

Goal in the policy observation (1 number, metres): root z − target z (height above the ground plane,
which no rotation changes).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.base.reward_terms import kernel
from humanoid_gym.envs.skills.goal_skill import GoalSkillEnv
from humanoid_gym.envs.skills.squatting_config import SquattingCfg, SquattingCfgPPO  # noqa: F401 (also their address before the split)


def sample_heights(goals, count: int, device="cpu") -> torch.Tensor:
    """(count,) pelvis targets ~ N(goals.height_mean, goals.height_std), clipped to goals.height_range."""
    z = goals.height_mean + goals.height_std * torch.randn(count, device=device)
    return torch.clamp(z, goals.height_range[0], goals.height_range[1])


def squatting(s, cfg) -> torch.Tensor:
    """exp(-4 * |z_root - height_target|) (kernel): pelvis to the target height."""
    return kernel(s.height_error()[:, None])


class SquattingEnv(GoalSkillEnv):
    cfg: SquattingCfg
    skill = "squatting"
    # its reward terms (envs/base/rewards.py: a scale finds its term here or in a base class's table)
    reward_terms = {"squatting": squatting}

    def _init_buffers(self) -> None:
        super()._init_buffers()
        self.height_target = torch.zeros(self.num_envs, device=self.device)

    def sample_heights(self, count: int) -> torch.Tensor:
        return sample_heights(self.cfg.goals, count, self.device)

    def _resample_goals(self, mask: torch.Tensor) -> None:
        self.height_target[:] = torch.where(mask, self.sample_heights(self.num_envs), self.height_target)

    def height_error(self) -> torch.Tensor:
        return self.root_pos[:, 2] - self.height_target

    def _goal_obs(self) -> torch.Tensor:
        return obs_fn.height_goal(self.root_pos[:, 2], self.height_target)

    def goal_markers(self) -> torch.Tensor:
        """The target height as two points 0.3 m either side of the pelvis: one in it would be hidden."""
        left = self.heading_to_world(torch.tensor([0.0, 0.3, 0.0], device=self.device).expand(self.num_envs, 3))
        points = self.root_pos[:, None] + torch.stack((left, -left), dim=1)
        points[..., 2] = self.height_target[:, None]
        return points

    def _critic_extras(self) -> torch.Tensor:
        return torch.cat((self.root_pos[:, 2:3], self.height_target[:, None], self._goal_phase()), dim=1)

    def evaluation_error(self) -> torch.Tensor:
        """|root z − target z| [m]."""
        return self.height_error().abs()
