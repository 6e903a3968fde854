"""Quaternion helpers in MuJoCo's (w, x, y, z) order, batched over the leading dimension."""

from __future__ import annotations

import math

import torch


def quat_rotate_inverse(q: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Rotate world vectors `v` into the frame whose orientation is `q` (R(q)^T v)."""
    w, xyz = q[..., :1], q[..., 1:]
    t = 2.0 * torch.cross(xyz, v, dim=-1)
    return v - w * t + torch.cross(xyz, t, dim=-1)


def quat_to_euler_xyz(q: torch.Tensor) -> torch.Tensor:
    """Roll, pitch, yaw (fixed-axis x-y-z), each wrapped to (-pi, pi]."""
    w, x, y, z = q.unbind(-1)
    roll = torch.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = torch.asin(torch.clamp(2 * (w * y - z * x), -1.0, 1.0))
    yaw = torch.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return torch.stack((roll, pitch, yaw), dim=-1)


def yaw_quat(yaw: torch.Tensor) -> torch.Tensor:
    half = 0.5 * yaw
    zeros = torch.zeros_like(yaw)
    return torch.stack((torch.cos(half), zeros, zeros, torch.sin(half)), dim=-1)


def heading_yaw(q: torch.Tensor) -> torch.Tensor:
    """Yaw of the body x axis projected on the ground plane."""
    w, x, y, z = q.unbind(-1)
    # first column of R(q): the body x axis in the world
    fx = 1 - 2 * (y * y + z * z)
    fy = 2 * (x * y + w * z)
    return torch.atan2(fy, fx)


def world_to_heading(yaw: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Rotate world vectors (..., 3) by -yaw about z: the robot's heading frame."""
    c, s = torch.cos(yaw), torch.sin(yaw)
    x, y = v[..., 0], v[..., 1]
    return torch.stack((c * x + s * y, -s * x + c * y, v[..., 2]), dim=-1)


def wrap_to_pi(angle: torch.Tensor) -> torch.Tensor:
    return torch.remainder(angle + math.pi, 2 * math.pi) - math.pi
