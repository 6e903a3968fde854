"""Frames of one world for videos (MuJoCo's offscreen renderer on EGL; no display needed).

The default camera is a free one aimed anew every frame (`FramingCamera`) rather than a camera of
the model: a fixed offset cannot know how tall the robot is or where a task put its objects.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from humanoid_gym.utils.errors import UserError


def robot_geoms(model: mujoco.MjModel, root_body: int = 1) -> np.ndarray:
    """Ids of the geoms of the robot: build_scene adds the robot first, so its root is body 1."""
    return np.flatnonzero(model.body_rootid[model.geom_bodyid] == root_body)


def object_geoms(model: mujoco.MjModel, root_body: int = 1) -> np.ndarray:
    """Ids of the task's geoms: everything but the robot and the (infinite) ground plane."""
    others = model.body_rootid[model.geom_bodyid] != root_body
    return np.flatnonzero(others & (model.geom_type != mujoco.mjtGeom.mjGEOM_PLANE))


class FramingCamera:
    """A free camera that keeps the robot, and the task objects near it, in frame.

    Each frame it bounds the robot's geoms (and nearby objects') by one sphere and backs off until
    that sphere fits the narrower of the two fields of view, so nothing of it can leave the frame
    from any viewing direction. The view direction is fixed for the whole video: a 3/4 front view of
    the robot, or, with objects, a view across the line from the robot to them (from slightly
    behind the robot), so that neither hides the other.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        aspect: float,
        azimuth: float | None = None,
        elevation: float = -15.0,
        margin: float = 1.08,
        object_reach: float = 3.0,
        object_radius: float = 0.35,
        smoothing: float = 0.15,
    ) -> None:
        self.model = model
        self.robot = robot_geoms(model)
        self.objects = object_geoms(model)
        if self.robot.size == 0:
            raise ValueError("the model has no robot geoms to frame (body 1 has no geoms in its subtree)")
        self.azimuth, self.elevation, self.margin = azimuth, elevation, margin
        # far objects (football's goal 5 m ahead) would shrink the robot to a few pixels; huge ones
        # (ButtonPress's 2 x 3 m wall) count only with the part of them around their centre
        self.object_reach, self.object_radius = object_reach, object_radius
        self.smoothing = smoothing
        half_v = math.radians(model.vis.global_.fovy) / 2
        half_h = math.atan(aspect * math.tan(half_v))
        self.half_fov = min(half_v, half_h)
        self.cam = mujoco.MjvCamera()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        self._offset = None  # smoothed (centre − robot root), so the camera has no lag in translation
        self._radius = None

    def _bounds(self, data: mujoco.MjData) -> tuple[np.ndarray, float, np.ndarray]:
        pos = data.geom_xpos[self.robot]
        rad = self.model.geom_rbound[self.robot]
        robot_centre = 0.5 * ((pos - rad[:, None]).min(0) + (pos + rad[:, None]).max(0))
        if self.objects.size:
            opos = data.geom_xpos[self.objects]
            near = np.linalg.norm((opos - robot_centre)[:, :2], axis=1) < self.object_reach
            orad = np.minimum(self.model.geom_rbound[self.objects], self.object_radius)
            pos, rad = np.concatenate([pos, opos[near]]), np.concatenate([rad, orad[near]])
        else:
            near = np.zeros(0, dtype=bool)
        centre = 0.5 * ((pos - rad[:, None]).min(0) + (pos + rad[:, None]).max(0))
        radius = float((np.linalg.norm(pos - centre, axis=1) + rad).max())
        towards_objects = centre - robot_centre if near.any() else None
        return centre, radius, towards_objects

    def update(self, data: mujoco.MjData) -> mujoco.MjvCamera:
        centre, radius, towards_objects = self._bounds(data)
        root = data.xpos[1]
        if self._offset is None:
            self._offset, self._radius = centre - root, radius
            if self.azimuth is None:
                self.azimuth = self._auto_azimuth(data, towards_objects)
        else:
            a = self.smoothing
            self._offset = self._offset + a * (centre - root - self._offset)
            # grow at once (a flung arm must not leave the frame), shrink slowly (no breathing zoom)
            self._radius = max(radius, self._radius + a * (radius - self._radius))
        self.cam.lookat[:] = root + self._offset
        self.cam.distance = self.margin * self._radius / math.sin(self.half_fov)
        self.cam.azimuth, self.cam.elevation = self.azimuth, self.elevation
        return self.cam

    @staticmethod
    def _auto_azimuth(data: mujoco.MjData, towards_objects: np.ndarray | None) -> float:
        if towards_objects is not None and np.linalg.norm(towards_objects[:2]) > 0.05:
            # across the robot-object line, a little from behind the robot: the sides of objects
            # that the robot works on face it, so from the robot's side they face the camera too
            return math.degrees(math.atan2(towards_objects[1], towards_objects[0])) + 80.0
        # robot's heading at the start (x axis of the root body), seen from its front-right
        x_axis = data.xmat[1].reshape(3, 3)[:, 0]
        return math.degrees(math.atan2(x_axis[1], x_axis[0])) + 135.0


class WorldVideo:
    """Renders world `world` of a Simulator, by default from a FramingCamera.

    `camera` names a camera of the model instead (e.g. the scene's "track").
    """

    def __init__(
        self,
        sim,
        world: int = 0,
        width: int = 640,
        height: int = 480,
        camera: str | None = None,
        azimuth: float | None = None,
        elevation: float = -15.0,
    ) -> None:
        self.sim, self.world, self.camera = sim, world, camera
        model = sim.mj_model
        # the offscreen buffer is sized from the model; a bigger video needs a bigger one (visual only)
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        try:
            self.renderer = mujoco.Renderer(model, height=height, width=width)
        except Exception as e:  # no GL platform on this machine
            raise UserError(f"cannot render offscreen ({e}); set MUJOCO_GL=egl or osmesa, or pass --no_video") from e
        self.framing = None if camera is not None else FramingCamera(model, width / height, azimuth, elevation)
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 1  # colliders (group 3) are the robot's only shapes
        self.frames: list[np.ndarray] = []

    def render(self, data: mujoco.MjData) -> np.ndarray:
        """One RGB frame of `data` (which must have been through mj_kinematics or a step)."""
        camera = self.camera if self.framing is None else self.framing.update(data)
        self.renderer.update_scene(data, camera=camera, scene_option=self.option)
        if self.framing is not None:
            self._aim_lights(data, self.framing.cam.azimuth)
        return self.renderer.render().copy()

    def _aim_lights(self, data: mujoco.MjData, azimuth: float, side: float = 45.0, elevation: float = 55.0) -> None:
        """Turn the scene's lamps to shine from above the camera's left shoulder.

        The model's lamps have one fixed direction, and the camera's azimuth depends on where a
        task puts its objects: lit from a fixed side, a task's objects can face the camera in their
        own shadow. This turns only the copies in the render scene; the model is untouched.
        """
        az, el = math.radians(azimuth - 180.0 - side), math.radians(elevation)
        towards_lamp = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
        com = data.subtree_com[1]
        scene = self.renderer.scene
        for i in range(scene.nlight):
            lamp = scene.lights[i]
            if lamp.headlight:
                continue
            if lamp.type == mujoco.mjtLightType.mjLIGHT_SPOT:
                # keep its distance from the robot: the spot's cone and shadow map were sized for it
                lamp.pos[:] = com + np.linalg.norm(lamp.pos - com) * towards_lamp
            lamp.dir[:] = -towards_lamp

    def capture(self, beside: np.ndarray | None = None) -> None:
        """One frame; `beside` (h, w, 3 uint8, e.g. the head camera's view) is drawn right of the scene."""
        frame = self.render(self.sim.host_state(self.world))
        if beside is not None:
            frame = np.concatenate([frame, upscale(beside, frame.shape[0])], axis=1)
        self.frames.append(frame)

    def save(self, path: str, fps: float) -> None:
        import imageio

        imageio.mimsave(path, self.frames, fps=fps, macro_block_size=1)


def upscale(image: np.ndarray, height: int) -> np.ndarray:
    """Nearest-neighbour resize to `height` rows (aspect kept): a 64 x 48 camera's pixels stay visible."""
    h, w = image.shape[:2]
    # an even width: H.264's 4:2:0 chroma needs it, and the scene's own width is even
    width = max(2, 2 * round(w * height / (2 * h)))
    rows = np.arange(height) * h // height
    cols = np.arange(width) * w // width
    return image[rows[:, None], cols[None, :]]
