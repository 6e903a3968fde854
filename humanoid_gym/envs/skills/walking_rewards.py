"""Walking's reward terms as functions of (state, cfg), WalkingEnv's `reward_terms`
(envs/base/rewards.py says how a scale finds its term): velocity tracking and foot slip, and the gait
terms that follow the gait clock (`_stance_mask`, `_reference_dof_pos`) and keep state of their own
across steps (the swing height and air time of each foot, the last step's contacts: they update it).
tests/test_reward_terms.py checks each on a state built by hand.
"""

from __future__ import annotations

from typing import Any, Protocol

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
    root_pos: torch.Tensor  # (n, 3)
    dof_pos: torch.Tensor  # (n, d)
    feet_height: torch.Tensor  # (n, 2) each foot's lift since its last contact (updated here)
    feet_air_time: torch.Tensor  # (n, 2) [s] each foot's time off the ground (updated here)
    last_contacts: torch.Tensor  # (n, 2) bool, the last step's contacts (replaced here)
    knee_bodies: torch.Tensor  # body indices of the left and right knee, into sim.xpos
    sim: Any  # sim.xpos (n, bodies, 3): body positions

    def _stance_mask(self) -> torch.Tensor: ...  # (n, 2) bool: which feet the gait clock has down

    def _reference_dof_pos(self) -> torch.Tensor: ...  # (n, d) the sinusoidal gait's joint reference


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


def joint_pos(s: WalkingState, cfg) -> torch.Tensor:
    """exp(-2 * e) - 0.2 * clamp(e, 0, 0.5), e = |q - q_ref| (sinusoidal gait reference): joint tracking."""
    e = torch.norm(s.dof_pos - s._reference_dof_pos(), dim=1)
    return torch.exp(-2 * e) - 0.2 * torch.clamp(e, 0, 0.5)


def feet_clearance(s: WalkingState, cfg) -> torch.Tensor:
    """number of swing feet whose lift since last contact is within 0.01 of rewards.target_feet_height."""
    feet_z = s.foot_pos[:, :, 2]
    s.feet_height += feet_z - s.last_foot_pos[:, :, 2]
    swing = ~s._stance_mask()
    hit = torch.abs(s.feet_height - cfg.rewards.target_feet_height) < 0.01
    reward = (hit & swing).float().sum(dim=1)
    s.feet_height *= ~s.foot_contact
    return reward


def feet_contact_number(s: WalkingState, cfg) -> torch.Tensor:
    """mean over feet of (1 if contact == gait stance mask else -0.3)."""
    match = s.foot_contact == s._stance_mask()
    return torch.where(match, 1.0, -0.3).mean(dim=1)


def feet_air_time(s: WalkingState, cfg) -> torch.Tensor:
    """sum over feet of clamp(air_time, 0, 0.5) at first contact (contact, stance or last contact)."""
    contact_filt = s.foot_contact | s._stance_mask() | s.last_contacts
    s.last_contacts = s.foot_contact.clone()
    first_contact = (s.feet_air_time > 0) & contact_filt
    s.feet_air_time += s.dt
    air_time = s.feet_air_time.clamp(0, 0.5) * first_contact
    s.feet_air_time *= ~contact_filt
    return air_time.sum(dim=1)


def knee_distance(s: WalkingState, cfg) -> torch.Tensor:
    """0.5*(exp(-100|clamp(d-min_feet_dist,-0.5,0)|) + exp(-100|clamp(d-max_knee_dist,0,0.5)|)), d: knees xy."""
    knees = s.sim.xpos[:, s.knee_bodies, :2]
    d = torch.norm(knees[:, 0] - knees[:, 1], dim=1)
    r = cfg.rewards
    low = torch.exp(-100 * torch.abs(torch.clamp(d - r.min_feet_dist, -0.5, 0.0)))
    high = torch.exp(-100 * torch.abs(torch.clamp(d - r.max_knee_dist, 0.0, 0.5)))
    return 0.5 * (low + high)


def base_height(s: WalkingState, cfg) -> torch.Tensor:
    """exp(-100 * |z_root - (mean stance foot z - 0.05) - rewards.base_height_target|): base height."""
    stance = s._stance_mask().float()
    feet_z = (s.foot_pos[:, :, 2] * stance).sum(dim=1) / stance.sum(dim=1).clamp(min=1)
    height = s.root_pos[:, 2] - (feet_z - 0.05)
    return torch.exp(-100 * torch.abs(height - cfg.rewards.base_height_target))


WALKING_TERMS: dict[str, RewardTerm] = {fn.__name__: fn for fn in (
    foot_slip, tracking_lin_vel, tracking_ang_vel, vel_mismatch_exp, low_speed, track_vel_hard,
    joint_pos, feet_clearance, feet_contact_number, feet_air_time, knee_distance, base_height)}
