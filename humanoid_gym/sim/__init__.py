"""The only package that imports mujoco, mujoco_warp and warp."""

import os

# offscreen rendering without a display; must be chosen before mujoco is imported
os.environ.setdefault("MUJOCO_GL", "egl")


import torch  # noqa: E402
import warp as wp  # noqa: E402

from humanoid_gym.sim.scene import build_scene  # noqa: E402
from humanoid_gym.sim.simulator import CapturedStep, Simulator  # noqa: E402

__all__ = ["build_scene", "CapturedStep", "Simulator", "synchronize"]


def synchronize(device: torch.device) -> None:
    """Wait until the device has done its queued warp and torch work (timers around GPU work); nothing
    on the CPU."""
    if device.type == "cuda":
        wp.synchronize()
        torch.cuda.synchronize(device)
