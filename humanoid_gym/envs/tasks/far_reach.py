"""FarReach (easy): reach two distant 3-D points with both wrists. Skills: walking + reaching.

Targets are drawn around the robot where it stands when they are drawn (`goals.anchor = "current"`),
or, as the reference drew them (`"reset"`, the paper protocol), around where it stood after its last
reset, never re-anchored (the reference added every goal to the wrists' initial world position): a
centre offset shared by both hands (xy up to `max_center_distance` in any direction, z up to `center_height`) plus, per
hand, reaching's offset on a sphere inside the hand's box; they stay fixed in the world for
`goals.resampling_time` (10 s in training, 5 s in evaluation, as the reference's human.freq 1 / 2).
Goal (6, heading frame): [left wrist − left target, right wrist − right target], as reaching's.
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.skills.goal_skill import TimedGoals, place_in_heading_frame
from humanoid_gym.envs.skills.reaching import WristGoals
from humanoid_gym.envs.tasks.far_reach_config import FarReachCfg, FarReachCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import TaskEnv, uniform
from humanoid_gym.utils.errors import UserError


class FarReachEnv(WristGoals, TimedGoals, TaskEnv):
    """Reaching's wrist goals and goal clock; the targets are drawn around where the robot stands
    when they are drawn, or where it was reset (goals.anchor)."""

    cfg: FarReachCfg

    def _init_buffers(self) -> None:
        g = self.cfg.goals
        if g.centre_sampler not in ("all_around", "reference"):
            raise UserError(f"goals.centre_sampler is 'all_around' or 'reference', not {g.centre_sampler!r}")
        if g.anchor not in ("current", "reset"):
            raise UserError(f"goals.anchor is 'current' or 'reset', not {g.anchor!r}")
        super()._init_buffers()
        self.reset_pos = torch.zeros(self.num_envs, 3, device=self.device)  # root after the last reset
        self.reset_yaw = torch.zeros(self.num_envs, device=self.device)

    def _reset_goals(self, mask: torch.Tensor) -> None:
        self.reset_pos[:] = torch.where(mask[:, None], self.root_pos, self.reset_pos)
        self.reset_yaw[:] = torch.where(mask, self.heading, self.reset_yaw)
        super()._reset_goals(mask)

    def _resample_goals(self, mask: torch.Tensor) -> None:
        """World targets around each robot's xy and heading now, or after its last reset, at
        standing height."""
        n = self.num_envs
        centre = self.sample_centres(n)
        at_reset = self.cfg.goals.anchor == "reset"
        base = (self.reset_pos if at_reset else self.root_pos).clone()
        base[:, 2] = self.cfg.init_state.pos[2]
        yaw = self.reset_yaw if at_reset else self.heading
        targets = place_in_heading_frame(base, yaw, self.wrist_home + centre[:, None] + self.sample_offsets(n))
        self.wrist_targets[:] = torch.where(mask[:, None, None], targets, self.wrist_targets)

    def sample_centres(self, n: int) -> torch.Tensor:
        """(n, 3) centre offsets shared by both hands, heading frame (see goals.centre_sampler)."""
        g, dev = self.cfg.goals, self.device
        d = g.max_center_distance
        if g.centre_sampler == "reference":
            centre = d * torch.rand(n, 3, device=dev)
            centre[:, 2] = centre[:, 2].clamp(*g.center_height)
            return centre
        return torch.stack((uniform((-d, d), n, dev), uniform((-d, d), n, dev), uniform(g.center_height, n, dev)), 1)

    def _critic_extras(self) -> torch.Tensor:
        targets = self.to_heading(self.wrist_targets - self.root_pos[:, None]).reshape(self.num_envs, 6)
        return torch.cat((targets, self._goal_phase()), dim=1)
