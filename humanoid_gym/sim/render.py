"""Frames of one world for videos (MuJoCo's offscreen renderer on EGL; no display needed)."""

from __future__ import annotations

import mujoco
import numpy as np

from humanoid_gym.utils.errors import UserError


class WorldVideo:
    """Renders world `world` of a Simulator from the scene's tracking camera."""

    def __init__(self, sim, world: int = 0, width: int = 640, height: int = 480, camera: str = "track") -> None:
        self.sim, self.world, self.camera = sim, world, camera
        try:
            self.renderer = mujoco.Renderer(sim.mj_model, height=height, width=width)
        except Exception as e:  # no GL platform on this machine
            raise UserError(f"cannot render offscreen ({e}); set MUJOCO_GL=egl or osmesa, or pass --no_video") from e
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 1  # colliders (group 3) are the robot's only shapes
        self.frames: list[np.ndarray] = []

    def capture(self) -> None:
        mjd = self.sim.host_state(self.world)
        self.renderer.update_scene(mjd, camera=self.camera, scene_option=self.option)
        self.frames.append(self.renderer.render().copy())

    def save(self, path: str, fps: float) -> None:
        import imageio

        imageio.mimsave(path, self.frames, fps=fps, macro_block_size=1)
