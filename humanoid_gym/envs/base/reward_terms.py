"""The regularisers every env shares (legged_gym / SkillBlender definitions), as functions of
(state, cfg): `state` is what `LeggedRobot.read_state` reads each step plus the history buffers and
the joint indices built once (`RewardState` names each), `cfg` the env's config. These are
`LeggedRobot.reward_terms`; an env's table (`reward_table()`, envs/base/rewards.py) adds its own
classes' terms. Each term's docstring states its formula; tests/test_reward_terms.py checks each on
a state built by hand.
"""

from __future__ import annotations

from typing import Callable, Protocol

import torch


class RewardState(Protocol):
    """What the shared terms read (shapes for n worlds, d joints, b bodies)."""

    num_envs: int
    device: torch.device
    dt: float  # policy step [s]
    torques: torch.Tensor  # (n, d) actuator forces
    dof_pos: torch.Tensor  # (n, d)
    dof_vel: torch.Tensor  # (n, d)
    last_dof_vel: torch.Tensor  # (n, d) one policy step before
    default_dof_pos: torch.Tensor  # (d,)
    actions: torch.Tensor  # (n, d), and the two before
    last_actions: torch.Tensor
    last_last_actions: torch.Tensor
    root_vel: torch.Tensor  # (n, 6) free-joint velocity: world linear, body angular
    last_root_vel: torch.Tensor
    base_euler: torch.Tensor  # (n, 3) roll, pitch, yaw
    projected_gravity: torch.Tensor  # (n, 3) gravity's direction in the base frame
    foot_pos: torch.Tensor  # (n, 2, 3) left, right foot sites
    contact_forces: torch.Tensor  # (n, b, 3) world-frame contact force on each body
    foot_bodies: torch.Tensor  # indices into b
    penalized_bodies: list | torch.Tensor  # indices into b
    hip_yaw_roll_idx: torch.Tensor  # joint indices (built when default_joint_pos is on)
    hip_yaw_roll_left: torch.Tensor  # bool, per hip_yaw_roll_idx entry
    upper_body_idx: torch.Tensor  # joint indices (built when upper_body_pos is on)


def kernel(delta: torch.Tensor, k: float = 4.0) -> torch.Tensor:
    """exp(−k · mean |Δ|) over every dimension but the first: the reference's goal kernel."""
    return torch.exp(-k * delta.abs().flatten(1).mean(dim=1))


def torques(s: RewardState, cfg) -> torch.Tensor:
    """sum(tau^2) over actuators: torque penalty (negative scale)."""
    return torch.sum(s.torques**2, dim=1)


def dof_vel(s: RewardState, cfg) -> torch.Tensor:
    """sum(dq^2) over joints: joint velocity penalty (negative scale)."""
    return torch.sum(s.dof_vel**2, dim=1)


def dof_acc(s: RewardState, cfg) -> torch.Tensor:
    """sum(((dq_last - dq) / dt)^2) over joints: joint acceleration penalty (negative scale)."""
    return torch.sum(((s.last_dof_vel - s.dof_vel) / s.dt) ** 2, dim=1)


def orientation(s: RewardState, cfg) -> torch.Tensor:
    """0.5 * (exp(-10 * (|roll| + |pitch|)) + exp(-20 * |projected_gravity_xy|)): base kept upright."""
    roll_pitch = torch.abs(s.base_euler[:, :2]).sum(dim=1)
    return 0.5 * (torch.exp(-10.0 * roll_pitch) + torch.exp(-20.0 * torch.norm(s.projected_gravity[:, :2], dim=1)))


def collision(s: RewardState, cfg) -> torch.Tensor:
    """count of penalized_bodies with contact force |F| > 0.1 (0 if none): penalty (negative scale)."""
    if len(s.penalized_bodies) == 0:
        return torch.zeros(s.num_envs, device=s.device)
    forces = torch.norm(s.contact_forces[:, s.penalized_bodies], dim=-1)
    return (forces > 0.1).float().sum(dim=1)


def action_smoothness(s: RewardState, cfg) -> torch.Tensor:
    """sum((a - a_1)^2) + sum((a - 2*a_1 + a_2)^2) + 0.05 * sum(|a|): penalty (negative scale)."""
    a, a1, a2 = s.actions, s.last_actions, s.last_last_actions
    return torch.sum((a - a1) ** 2, dim=1) + torch.sum((a - 2 * a1 + a2) ** 2, dim=1) + 0.05 * torch.sum(torch.abs(a), dim=1)


def base_acc(s: RewardState, cfg) -> torch.Tensor:
    """exp(-3 * |root_vel_last - root_vel|), the 6-D free-joint velocity: small base acceleration."""
    return torch.exp(-3.0 * torch.norm(s.last_root_vel - s.root_vel, dim=1))


def feet_distance(s: RewardState, cfg) -> torch.Tensor:
    """0.5*(exp(-100|clamp(d-min_feet_dist,-0.5,0)|) + exp(-100|clamp(d-max_feet_dist,0,0.5)|)), d: feet xy."""
    d = torch.norm(s.foot_pos[:, 0, :2] - s.foot_pos[:, 1, :2], dim=1)
    r = cfg.rewards
    low = torch.exp(-100 * torch.abs(torch.clamp(d - r.min_feet_dist, -0.5, 0.0)))
    high = torch.exp(-100 * torch.abs(torch.clamp(d - r.max_feet_dist, 0.0, 0.5)))
    return 0.5 * (low + high)


def feet_contact_forces(s: RewardState, cfg) -> torch.Tensor:
    """sum over feet of clamp(|F| - max_contact_force, 0, 400): excess force penalty (negative scale)."""
    forces = torch.norm(s.contact_forces[:, s.foot_bodies], dim=-1)
    return torch.clamp(forces - cfg.rewards.max_contact_force, 0.0, 400.0).sum(dim=1)


def default_joint_pos(s: RewardState, cfg) -> torch.Tensor:
    """exp(-100 * clamp(|dq_hip_L| + |dq_hip_R| - 0.1, 0, 50)) - 0.01 * |dq|; dq_hip: hip yaw/roll q - q0."""
    dq = s.dof_pos - s.default_dof_pos
    hips = dq[:, s.hip_yaw_roll_idx]
    left = s.hip_yaw_roll_left
    y = torch.norm(hips * left, dim=1) + torch.norm(hips * ~left, dim=1)
    return torch.exp(-100 * torch.clamp(y - 0.1, 0, 50)) - 0.01 * torch.norm(dq, dim=1)


def upper_body_pos(s: RewardState, cfg) -> torch.Tensor:
    """exp(-4 * mean|q - q_default|) over rewards.upper_body_joint_groups (kernel): upper body at default."""
    idx = s.upper_body_idx
    return kernel(s.dof_pos[:, idx] - s.default_dof_pos[idx])


RewardTerm = Callable[[RewardState, object], torch.Tensor]

SHARED_TERMS: dict[str, RewardTerm] = {fn.__name__: fn for fn in (
    torques, dof_vel, dof_acc, orientation, collision, action_smoothness, base_acc, feet_distance,
    feet_contact_forces, default_joint_pos, upper_body_pos)}
