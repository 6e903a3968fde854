"""What Reaching, Squatting, Stepping (and FarReach) share: a target that changes every
`goals.resampling_time`, per env.

Each env draws a new target whenever its own episode clock reaches a multiple of
`goals.resampling_time` (the reference advanced one global counter, so all envs switched at the same
step; with rsl_rl's random initial episode lengths the switches here are spread over the second).
Targets are anchored on the robot as it stands after each reset (root position and heading):

    target = root_reset + R(heading_reset) · (home + offset)

`home` is the wrist or foot position relative to the root, in the heading frame, at the default
pose with the reset's joint noise (drawn once per env, as the reference's), `offset` the sampled
displacement; a target stays fixed in the world
until the next goal change. (The reference captured the world positions once, at construction,
which only fits robots that always reset at the same spot facing +x.) The goal in the observation
is (current − target) rotated into the current heading frame, so no skill depends on absolute yaw.
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.skills.goal_skill_config import GoalSkillCfg  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.skills.skill_env import SkillEnv
from humanoid_gym.utils.math import world_to_heading


def place_in_heading_frame(anchor_pos: torch.Tensor, anchor_yaw: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """World positions (n, k, 3) of `points` (n, k, 3) given in the heading frame of a robot whose
    root was at `anchor_pos` (n, 3) with heading `anchor_yaw` (n,)."""
    return anchor_pos[:, None] + world_to_heading(-anchor_yaw[:, None], points)


class TimedGoals:
    """The goal clock, mixed into a LeggedRobot env (a skill or a task) whose `cfg.goals` has a
    `resampling_time`: new goals on each env's own clock, a rollout per goal, the wrists' and feet's
    home positions that goals are placed around."""

    def _init_buffers(self) -> None:
        super()._init_buffers()
        self.goal_interval = max(round(self.cfg.goals.resampling_time / self.dt), 1)
        # wrists and feet at the default pose, relative to the root (upright, yaw 0): (2, 3) each
        # (n, 2, 3) wrists and feet relative to the root (upright, yaw 0) at the default pose with
        # each joint off by U(±home_joint_noise), once per env: the reference recorded its homes
        # after a reset with joint noise, so even a foot that stays has a target a little away
        noise = getattr(self.cfg.goals, "home_joint_noise", 0.0)
        self.wrist_home = self._sites_at_default_pose(self.wrist_sites, noise)
        self.foot_home = self._sites_at_default_pose(self.foot_sites, noise)
        # (2, 3) the same at the exact default pose: the robot's stance, without the noise
        self.wrist_stance = self._sites_at_default_pose(self.wrist_sites)[0]
        self.foot_stance = self._sites_at_default_pose(self.foot_sites)[0]

    def _resample_goals(self, mask: torch.Tensor) -> None:
        """Draw new targets for the masked envs (vectorised: all are drawn, the masked are kept)."""
        raise NotImplementedError

    def _post_physics_step_callback(self) -> None:
        self._resample_goals((self.episode_length_buf % self.goal_interval) == 0)
        super()._post_physics_step_callback()

    def _reset_goals(self, mask: torch.Tensor) -> None:
        self._resample_goals(mask)

    def _goal_phase(self) -> torch.Tensor:
        """(n, 1) fraction of the current goal's interval that has passed (critic only)."""
        return ((self.episode_length_buf % self.goal_interval).float() / self.goal_interval)[:, None]

    def rollout_boundary(self) -> torch.Tensor:
        """A rollout is one goal: it ends on the step before the goal changes (or the episode ends)."""
        return ((self.episode_length_buf + 1) % self.goal_interval == 0) | super().rollout_boundary()


class GoalSkillEnv(TimedGoals, SkillEnv):
    cfg: GoalSkillCfg

    def _init_buffers(self) -> None:
        super()._init_buffers()
        self.anchor_pos = torch.zeros(self.num_envs, 3, device=self.device)  # root after the last reset
        self.anchor_yaw = torch.zeros(self.num_envs, device=self.device)  # heading after the last reset

    def _reset_goals(self, mask: torch.Tensor) -> None:
        self.anchor_pos[:] = torch.where(mask[:, None], self.root_pos, self.anchor_pos)
        self.anchor_yaw[:] = torch.where(mask, self.heading, self.anchor_yaw)
        super()._reset_goals(mask)

    def _place(self, home: torch.Tensor, offset: torch.Tensor) -> torch.Tensor:
        """World positions (n, k, 3) of points given in the heading frame of the reset robot."""
        return place_in_heading_frame(self.anchor_pos, self.anchor_yaw, home + offset)
