"""Walking's velocity-tracking and foot-slip terms as functions of (state, cfg), in WalkingEnv's
table `reward_terms` (envs/base/reward_terms.py says how a scale finds its term). Walking's gait terms,
which keep state of their own (air time, swing height) or follow the gait clock, are still its
`_reward_<name>` methods. tests/test_reward_terms.py checks each on a state built by hand.
"""

from __future__ import annotations

from typing import Protocol

import torch

from humanoid_gym.envs.base.reward_terms import RewardTerm


class WalkingState(Protocol):
    """What these terms read (n worlds)."""

    dt: float  # policy step [s]
    commands: torch.Tensor  # (n, 4) v_x, v_y, yaw rate, heading
    base_lin_vel: torch.Tensor  # (n, 3) base frame
    base_ang_vel: torch.Tensor  # (n, 3) base frame
    foot_pos: torch.Tensor  # (n, 2, 3) left, right foot sites, and one policy step before:
    last_foot_pos: torch.Tensor
    foot_contact: torch.Tensor  # (n, 2) bool


def foot_slip(s: WalkingState, cfg) -> torch.Tensor:
    """sum over feet in contact of sqrt(|v_foot_xy|), v = d(foot_pos)/dt: slip penalty (negative scale)."""
    foot_vel = (s.foot_pos - s.last_foot_pos)[:, :, :2] / s.dt
    return (torch.sqrt(torch.norm(foot_vel, dim=2)) * s.foot_contact).sum(dim=1)


def tracking_lin_vel(s: WalkingState, cfg) -> torch.Tensor:
    """exp(-sigma * |v_cmd_xy - v_xy|^2), sigma = rewards.tracking_sigma: linear velocity tracking."""
    err = torch.sum((s.commands[:, :2] - s.base_lin_vel[:, :2]) ** 2, dim=1)
    return torch.exp(-err * cfg.rewards.tracking_sigma)


def tracking_ang_vel(s: WalkingState, cfg) -> torch.Tensor:
    """exp(-sigma * (w_cmd_z - w_z)^2), sigma = rewards.tracking_sigma: yaw rate tracking."""
    err = (s.commands[:, 2] - s.base_ang_vel[:, 2]) ** 2
    return torch.exp(-err * cfg.rewards.tracking_sigma)


def vel_mismatch_exp(s: WalkingState, cfg) -> torch.Tensor:
    """0.5 * (exp(-10 * v_z^2) + exp(-5 * |w_xy|)): little vertical and roll/pitch base velocity."""
    lin = torch.exp(-10 * s.base_lin_vel[:, 2] ** 2)
    ang = torch.exp(-5 * torch.norm(s.base_ang_vel[:, :2], dim=1))
    return 0.5 * (lin + ang)


def low_speed(s: WalkingState, cfg) -> torch.Tensor:
    """-1 if |v_x| < 0.5|c_x|, 1.2 if within [0.5, 1.2]|c_x|, else 0; -2 if signs differ; 0 if |c_x| <= 0.1."""
    vx, cx = torch.abs(s.base_lin_vel[:, 0]), torch.abs(s.commands[:, 0])
    reward = torch.zeros_like(vx)
    reward = torch.where(vx < 0.5 * cx, -1.0, reward)
    reward = torch.where((vx >= 0.5 * cx) & (vx <= 1.2 * cx), 1.2, reward)
    reward = torch.where(torch.sign(s.base_lin_vel[:, 0]) != torch.sign(s.commands[:, 0]), -2.0, reward)
    return reward * (cx > 0.1)


def track_vel_hard(s: WalkingState, cfg) -> torch.Tensor:
    """0.5 * (exp(-10 * e_xy) + exp(-10 * e_yaw)) - 0.2 * (e_xy + e_yaw), e = |command - base velocity|."""
    e_xy = torch.norm(s.commands[:, :2] - s.base_lin_vel[:, :2], dim=1)
    e_yaw = torch.abs(s.commands[:, 2] - s.base_ang_vel[:, 2])
    return 0.5 * (torch.exp(-10 * e_xy) + torch.exp(-10 * e_yaw)) - 0.2 * (e_xy + e_yaw)


WALKING_TERMS: dict[str, RewardTerm] = {fn.__name__: fn for fn in (
    foot_slip, tracking_lin_vel, tracking_ang_vel, vel_mismatch_exp, low_speed, track_vel_hard)}
