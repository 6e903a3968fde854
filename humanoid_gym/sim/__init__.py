"""The only package that imports mujoco, mujoco_warp and warp."""

import os

# offscreen rendering without a display; must be chosen before mujoco is imported
os.environ.setdefault("MUJOCO_GL", "egl")


from humanoid_gym.sim.scene import build_scene  # noqa: E402
from humanoid_gym.sim.simulator import CapturedStep, Simulator  # noqa: E402

__all__ = ["build_scene", "CapturedStep", "Simulator"]
