"""The only package that imports mujoco, mujoco_warp and warp."""

import os

# offscreen rendering without a display; must be chosen before mujoco is imported
os.environ.setdefault("MUJOCO_GL", "egl")


import torch  # noqa: E402
import warp as wp  # noqa: E402

from humanoid_gym.sim.plain import PlainSimulator  # noqa: E402
from humanoid_gym.sim.scene import build_scene  # noqa: E402
from humanoid_gym.sim.simulator import CapturedStep, Simulator  # noqa: E402
from humanoid_gym.utils.errors import UserError  # noqa: E402

__all__ = ["build_scene", "CapturedStep", "make_simulator", "PlainSimulator", "Simulator", "SIMULATORS", "synchronize"]

# sim.backend of a config: MuJoCo Warp trains; plain MuJoCo is the second simulator a policy is checked in
SIMULATORS = {"warp": Simulator, "mujoco": PlainSimulator}


def make_simulator(backend: str, mj_model, num_worlds: int, device: str, **settings):
    """The `backend` simulator of `num_worlds` copies of `mj_model` (the settings of Simulator's)."""
    if backend not in SIMULATORS:
        raise UserError(f"sim.backend is one of {', '.join(SIMULATORS)}, not {backend!r}")
    return SIMULATORS[backend](mj_model, num_worlds, device, **settings)


def synchronize(device: torch.device) -> None:
    """Wait until the device has done its queued warp and torch work (timers around GPU work); nothing
    on the CPU."""
    if device.type == "cuda":
        wp.synchronize()
        torch.cuda.synchronize(device)
