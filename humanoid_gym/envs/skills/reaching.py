"""Reaching: stand still and bring both wrists to 3-D targets that change every second.

Goal in the policy observation (6 numbers, metres, heading frame):
[left wrist − left target (3), right wrist − right target (3)], wrists = sites left_wrist/right_wrist.
Positions only: the reference's 8 quaternion numbers (a random unit quaternion added component-wise
to the wrist's, never rewarded) are dropped.
"""

from __future__ import annotations

import torch

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.base.reward_terms import kernel
from humanoid_gym.envs.skills.goal_skill import GoalSkillEnv
from humanoid_gym.envs.skills.reaching_config import ReachingCfg, ReachingCfgPPO  # noqa: F401 (also their address before the split)


def sample_sphere_in_box(radius: float, box, count: int, device="cpu", min_radius: float | None = None) -> torch.Tensor:
    """`count` points uniform on the sphere of `radius` restricted to `box` [[x lo, hi], [y ..], [z ..]]
    (rejection sampling of uniform directions, as the reference's sampler). With `min_radius`, the
    points fill the shell between the two radii instead, their distance uniform in [min_radius, radius]."""
    box = torch.as_tensor(box, dtype=torch.float)
    found, total = [], 0
    while total < count:
        d = torch.randn(4 * count, 3)
        length = radius if min_radius is None else torch.empty(4 * count, 1).uniform_(min_radius, radius)
        p = length * d / d.norm(dim=1, keepdim=True).clamp(min=1e-9)
        inside = ((p >= box[:, 0]) & (p <= box[:, 1])).all(dim=1)
        found.append(p[inside])
        total += int(inside.sum())
        if total == 0 and len(found) > 8:
            raise ValueError(f"the sphere of radius {radius} does not meet the box {box.tolist()}")
    return torch.cat(found)[:count].to(device)


def wrist_pos(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|wrist - target|) (kernel), heading frame: both wrists to their targets."""
    return kernel(s.wrist_error())


class WristGoals:
    """Both wrists to world targets: mixed into a TimedGoals env whose `cfg.goals` gives the
    offsets' sphere and per-hand boxes (reaching, FarReach). Goal: wrists − targets, heading frame."""
    # its reward terms (envs/base/rewards.py: a scale finds its term here or in a base class's table)
    reward_terms = {"wrist_pos": wrist_pos}

    def _init_buffers(self) -> None:
        super()._init_buffers()
        g, n, dev = self.cfg.goals, self.num_envs, self.device
        self.offset_pool = torch.stack(
            [sample_sphere_in_box(g.wrist_max_radius, box, g.pool_size, dev, g.wrist_min_radius)
             for box in (g.left_wrist_box, g.right_wrist_box)]
        )  # (2 hands, pool, 3)
        self._hands = torch.arange(2, device=dev)
        self.wrist_targets = torch.zeros(n, 2, 3, device=dev)  # world frame

    def sample_offsets(self, count: int) -> torch.Tensor:
        """(count, 2, 3) wrist offsets from home, heading frame; the two hands are drawn independently."""
        idx = torch.randint(self.offset_pool.shape[1], (count, 2), device=self.device)
        return self.offset_pool[self._hands, idx]

    def wrist_error(self) -> torch.Tensor:
        """(n, 2, 3) wrist − target in the heading frame."""
        return obs_fn.relative_goal(self.wrist_pos, self.wrist_targets, self.heading)

    def _goal_obs(self) -> torch.Tensor:
        return obs_fn.wrist_goal(self.wrist_pos, self.wrist_targets, self.heading)

    def goal_markers(self) -> torch.Tensor:
        return self.wrist_targets

    def evaluation_error(self) -> torch.Tensor:
        """Mean |wrist − target| over both hands and xyz [m]."""
        return self.wrist_error().abs().mean(dim=(1, 2))


class ReachingEnv(WristGoals, GoalSkillEnv):
    cfg: ReachingCfg
    skill = "reaching"

    def _init_buffers(self) -> None:
        super()._init_buffers()
        self.wrist_offsets = torch.zeros(self.num_envs, 2, 3, device=self.device)

    def _resample_goals(self, mask: torch.Tensor) -> None:
        offsets = self.sample_offsets(self.num_envs)
        m = mask[:, None, None]
        self.wrist_offsets[:] = torch.where(m, offsets, self.wrist_offsets)
        self.wrist_targets[:] = torch.where(m, self._place(self.wrist_home, offsets), self.wrist_targets)

    def _critic_extras(self) -> torch.Tensor:
        root = self.root_pos[:, None]
        wrists = self.to_heading(self.wrist_pos - root).reshape(self.num_envs, 6)
        targets = self.to_heading(self.wrist_targets - root).reshape(self.num_envs, 6)
        return torch.cat((wrists, targets, self._goal_phase()), dim=1)
