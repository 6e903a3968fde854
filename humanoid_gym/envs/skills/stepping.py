"""Stepping: place the feet on ground targets that change every second.

Goal in the policy observation (4 numbers, metres, heading frame):
[left foot xy − left target xy (2), right foot xy − right target xy (2)], feet = sites
left_foot/right_foot. Each goal keeps one foot at its home (offset 0) and moves the other to a point
on a circle of radius feet_max_radius around its home; either foot with probability 1/2.
"""

from __future__ import annotations

import math

import torch

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.base.mirror import VECTOR
from humanoid_gym.envs.base.reward_terms import kernel
from humanoid_gym.envs.skills.goal_skill import GoalSkillEnv
from humanoid_gym.envs.skills.stepping_config import SteppingCfg, SteppingCfgPPO  # noqa: F401 (also their address before the split)


def sample_step_offsets(radius: float, count: int, device="cpu") -> torch.Tensor:
    """(count, 2 feet, 2): one foot 0, the other on the circle; which one is a fair coin."""
    angle = 2 * math.pi * torch.rand(count, device=device)
    moving = radius * torch.stack((torch.cos(angle), torch.sin(angle)), dim=1)
    left_moves = (torch.rand(count, device=device) < 0.5)[:, None]
    zero = torch.zeros_like(moving)
    return torch.stack((torch.where(left_moves, moving, zero), torch.where(left_moves, zero, moving)), dim=1)


def mirror_foot_pairs(x: torch.Tensor) -> torch.Tensor:
    """(..., 4) = (left xy, right xy) in a heading frame -> its mirror image: (right xy, left xy), y negated."""
    pairs = x.reshape(*x.shape[:-1], 2, 2).flip(-2) * VECTOR[:2].to(x.device)
    return pairs.reshape(x.shape)


def feet_pos(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|foot_xy - target_xy|) (kernel), heading frame: both feet to their targets."""
    return kernel(s.foot_error())


class SteppingEnv(GoalSkillEnv):
    cfg: SteppingCfg
    skill = "stepping"
    # its reward terms (envs/base/rewards.py: a scale finds its term here or in a base class's table)
    reward_terms = {"feet_pos": feet_pos}

    def _init_buffers(self) -> None:
        super()._init_buffers()
        self.foot_targets = torch.zeros(self.num_envs, 2, 3, device=self.device)  # world frame; z is not used

    def sample_offsets(self, count: int) -> torch.Tensor:
        return sample_step_offsets(self.cfg.goals.feet_max_radius, count, self.device)

    def _resample_goals(self, mask: torch.Tensor) -> None:
        offsets = self.sample_offsets(self.num_envs)
        offsets_3d = torch.cat((offsets, torch.zeros_like(offsets[..., :1])), dim=-1)
        m = mask[:, None, None]
        self.foot_targets[:] = torch.where(m, self._place(self.foot_home, offsets_3d), self.foot_targets)

    def foot_error(self) -> torch.Tensor:
        """(n, 2, 2) foot xy − target xy in the heading frame."""
        return obs_fn.relative_goal(self.foot_pos, self.foot_targets, self.heading)[..., :2]

    def _goal_obs(self) -> torch.Tensor:
        return obs_fn.foot_goal(self.foot_pos, self.foot_targets, self.heading)

    def goal_markers(self) -> torch.Tensor:
        return self.foot_targets

    def _critic_extras(self) -> torch.Tensor:
        root = self.root_pos[:, None]
        feet = self.to_heading(self.foot_pos - root)[..., :2].reshape(self.num_envs, 4)
        targets = self.to_heading(self.foot_targets - root)[..., :2].reshape(self.num_envs, 4)
        return torch.cat((feet, targets, self._goal_phase()), dim=1)

    def _mirror_goal(self, goal: torch.Tensor) -> torch.Tensor:
        """[left foot xy error, right foot xy error] -> the feet swapped, y negated."""
        return mirror_foot_pairs(goal)

    def _mirror_critic_extras(self, extras: torch.Tensor) -> torch.Tensor:
        """[feet xy (4) | targets xy (4) | goal phase (1)] (heading frame, relative to the root)."""
        return torch.cat((mirror_foot_pairs(extras[..., :4]), mirror_foot_pairs(extras[..., 4:8]), extras[..., 8:]), dim=-1)

    def idle_error(self) -> float:
        """Feet kept at the default stance: with exact homes one of the four components is off by
        r·|cos θ| or r·|sin θ| for a uniform θ, the others by 0, so the mean is r/π (H1: 0.080 m);
        each env's homes are also off the stance by its joint noise, so the level is estimated over
        these envs' homes and 64 draws of the offsets. A policy that has learned to stand but not
        yet to step sits here, and must not be stopped as plateaued."""
        stance = self.foot_stance[:, :2]
        draws = torch.stack([self.sample_offsets(self.num_envs) for _ in range(64)])
        return float((self.foot_home[None, ..., :2] + draws - stance).abs().mean())

    def evaluation_error(self) -> torch.Tensor:
        """Mean |foot xy − target xy| over both feet [m]."""
        return self.foot_error().abs().mean(dim=(1, 2))
