"""When a world's state has left physics: non-finite, or faster or farther than anything in these
scenes can be. A world can blow up and stay finite (an evaluation once scored a package at 4.3e11 m),
so finiteness alone lets garbage into rewards and Errors; both simulators reset such worlds as bad.
"""

from __future__ import annotations

import torch

MAX_SPEED = 1e3  # [m/s, rad/s] no joint, body or object in these scenes moves at a kilometre a second
MAX_COORDINATE = 1e4  # [m] the largest terrain is a few hundred metres across


def unphysical(qpos: torch.Tensor, qvel: torch.Tensor) -> torch.Tensor:
    """(num_worlds,) True where qpos or qvel is non-finite or beyond MAX_COORDINATE / MAX_SPEED."""
    finite = torch.isfinite(qpos).all(dim=1) & torch.isfinite(qvel).all(dim=1)
    bounded = (qpos.abs() <= MAX_COORDINATE).all(dim=1) & (qvel.abs() <= MAX_SPEED).all(dim=1)
    return ~(finite & bounded)
