"""Frames of one world for videos (MuJoCo's offscreen renderer on EGL; no display needed).

The default camera is a free one aimed anew every frame (`FramingCamera`) rather than a camera of
the model: a fixed offset cannot know how tall the robot is or where a task put its objects.

Where OpenGL is Mesa's CPU rasteriser (no GPU), videos are made cheaper: a smaller frame, fewer
frames a second, no multisampling, a smaller shadow map, and only the ground near the robot.
"""

from __future__ import annotations

import copy
import math

import mujoco
import numpy as np

from humanoid_gym.utils.errors import UserError

HARDWARE_SIZE, SOFTWARE_SIZE = (640, 480), (320, 240)
SOFTWARE_FPS = 25  # frames a second kept where each costs a CPU's time; a GPU keeps every step
# goal markers: small red spheres, as the web viewer draws them
MARKER_RGBA = np.array([0.9, 0.24, 0.24, 1.0], dtype=np.float32)
MARKER_RADIUS = 0.05
HIDDEN_GROUP = 5  # geom group the renderer leaves out: far ground pieces (no model geom uses it)


def software_gl() -> bool:
    """Whether offscreen OpenGL here is a CPU rasteriser (Mesa's llvmpipe, softpipe or swrast)."""
    try:
        from OpenGL import GL

        context = mujoco.GLContext(16, 16)
        try:
            context.make_current()
            name = (GL.glGetString(GL.GL_RENDERER) or b"").decode(errors="replace").lower()
        finally:
            context.free()
    except Exception:  # no GL at all: WorldVideo says so when it makes its renderer
        return False
    return any(s in name for s in ("llvmpipe", "softpipe", "swrast"))


def robot_geoms(model: mujoco.MjModel, root_body: int = 1) -> np.ndarray:
    """Ids of the geoms of the robot: build_scene adds the robot first, so its root is body 1."""
    return np.flatnonzero(model.body_rootid[model.geom_bodyid] == root_body)


def object_geoms(model: mujoco.MjModel, root_body: int = 1) -> np.ndarray:
    """Ids of the task's geoms: everything but the robot and the ground (a plane, or heightfields)."""
    others = model.body_rootid[model.geom_bodyid] != root_body
    ground = np.isin(model.geom_type, (mujoco.mjtGeom.mjGEOM_PLANE, mujoco.mjtGeom.mjGEOM_HFIELD))
    return np.flatnonzero(others & ~ground)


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


def fixed_camera(position, lookat) -> mujoco.MjvCamera:
    """A free camera at `position` looking at `lookat` (world coordinates, metres)."""
    pos, target = np.asarray(position, dtype=np.float64), np.asarray(lookat, dtype=np.float64)
    forward = target - pos
    distance = float(np.linalg.norm(forward))
    if not np.isfinite(distance) or distance < 1e-6:
        raise UserError(f"viewer.pos {list(pos)} and viewer.lookat {list(target)} must be two different points")
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = target
    cam.distance = distance
    cam.azimuth = math.degrees(math.atan2(forward[1], forward[0]))
    cam.elevation = math.degrees(math.asin(forward[2] / distance))
    return cam


class WorldVideo:
    """Renders world `world` of a Simulator, by default from a FramingCamera.

    `camera` names a camera of the model instead (e.g. the scene's "track"), and `view` = (position,
    look-at point), world coordinates in metres, fixes a free camera there (legged_gym's
    `viewer.pos` / `viewer.lookat`). The frame is
    `width` x `height`, by default 640 x 480 (320 x 240 in software OpenGL). After `record(path,
    fps)` frames go to that mp4 as they come (`close()` finishes it); before, they collect in `frames`.
    """

    def __init__(
        self,
        sim,
        world: int = 0,
        width: int | None = None,
        height: int | None = None,
        camera: str | None = None,
        azimuth: float | None = None,
        elevation: float = -15.0,
        ground_radius: float = 16.0,
        view=None,
    ) -> None:
        self.sim, self.world, self.camera = sim, world, camera
        self.software = software_gl()
        default = SOFTWARE_SIZE if self.software else HARDWARE_SIZE
        width, height = width or default[0], height or default[1]
        # the renderer's own copy of the model: its visual fields change per frame (clip planes,
        # ground pieces shown), and the simulation's model must not see that
        self.model = model = copy.copy(sim.mj_model)
        # the offscreen buffer is sized from the model; a bigger video needs a bigger one
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        self._zfar = model.vis.map.zfar * model.stat.extent
        self._pieces = np.zeros(0, dtype=int)
        if self.software:
            # llvmpipe pays for every sample and every triangle: no multisampling, a 1k shadow map
            model.vis.quality.offsamples = 0
            model.vis.quality.shadowsize = min(model.vis.quality.shadowsize, 1024)
            self._ground_near(ground_radius)
        try:
            self.renderer = mujoco.Renderer(model, height=height, width=width)
        except Exception as e:  # no GL platform on this machine
            raise UserError(f"cannot render offscreen ({e}); set MUJOCO_GL=egl or osmesa, or pass --no_video") from e
        self.fixed = None if view is None else fixed_camera(*view)
        self.framing = None if camera is not None or view is not None else \
            FramingCamera(model, width / height, azimuth, elevation)
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 1  # colliders (group 3) are the robot's only shapes
        self.option.geomgroup[HIDDEN_GROUP] = 0
        self.frames: list[np.ndarray] = []
        self._writer = None

    def _ground_near(self, radius: float) -> None:
        """Draw only the heightfield pieces within `radius` of the camera (software OpenGL).

        MuJoCo draws every cell of a heightfield each pass: the training grid is millions of
        triangles, seconds a frame on a CPU. The far plane moves in so that the sky (drawn at 0.7 of
        it) covers the ground where pieces were left out.
        """
        m = self.model
        pieces = np.flatnonzero((m.geom_type == mujoco.mjtGeom.mjGEOM_HFIELD) & (m.geom_bodyid == 0))
        if pieces.size == 0:
            return
        self._pieces, self._piece_group = pieces, m.geom_group[pieces].copy()
        self._piece_centre = m.geom_pos[pieces, :2].copy()
        self._piece_half = m.hfield_size[m.geom_dataid[pieces], :2]
        self._radius = radius
        self._zfar = radius / 0.7

    def _show_ground_near(self, head: np.ndarray) -> None:
        gap = np.maximum(np.abs(head[:2] - self._piece_centre) - self._piece_half, 0.0)
        far = np.linalg.norm(gap, axis=1) > self._radius
        self.model.geom_group[self._pieces] = np.where(far, HIDDEN_GROUP, self._piece_group)

    def _free_camera(self, data: mujoco.MjData):
        return self.fixed if self.fixed is not None else self.framing.update(data) if self.framing is not None else None

    def _camera_position(self, data: mujoco.MjData) -> np.ndarray:
        cam = self.fixed if self.fixed is not None else self.framing.cam if self.framing is not None else None
        if cam is None:
            return data.cam_xpos[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, self.camera)]
        az, el = math.radians(cam.azimuth), math.radians(cam.elevation)
        forward = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
        return cam.lookat - cam.distance * forward

    def render(self, data: mujoco.MjData, markers: np.ndarray | None = None) -> np.ndarray:
        """One RGB frame of `data` (which must have been through mj_kinematics or a step), with a
        red sphere at each world point of `markers` (k, 3), the env's goals."""
        free = self._free_camera(data)
        camera = self.camera if free is None else free
        head = self._camera_position(data)
        # MuJoCo's clip planes are multiples of the scene's extent, which a terrain grid makes a few
        # hundred metres: the near plane stood metres out, in front of the robot. The robot's
        # bounding sphere, fitted into the view, begins past 0.6 of the camera's distance from it,
        # so a near plane at a twentieth of that distance cuts nothing of it
        extent = self.model.stat.extent
        self.model.vis.map.znear = 0.05 * np.linalg.norm(head - data.xpos[1]) / extent
        self.model.vis.map.zfar = self._zfar / extent
        if self._pieces.size:
            self._show_ground_near(head)
        self.renderer.update_scene(data, camera=camera, scene_option=self.option)
        if free is not None:
            self._aim_lights(data, free.azimuth)
        if markers is not None:
            self._add_markers(markers)
        return self.renderer.render().copy()

    def _add_markers(self, points: np.ndarray) -> None:
        scene = self.renderer.scene
        for p in np.asarray(points, dtype=np.float64).reshape(-1, 3)[: scene.maxgeom - scene.ngeom]:
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_SPHERE, np.full(3, MARKER_RADIUS), p,
                                np.eye(3).ravel(), MARKER_RGBA)
            geom.category = mujoco.mjtCatBit.mjCAT_DECOR  # casts no shadow: it is not in the world
            geom.segid = -1  # and not in a segmentation frame
            scene.ngeom += 1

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

    def frame_stride(self, dt: float) -> int:
        """Steps of `dt` seconds per kept frame: every step on a GPU, about SOFTWARE_FPS on a CPU."""
        return max(1, round(1.0 / (dt * SOFTWARE_FPS))) if self.software else 1

    def capture(self, beside: np.ndarray | None = None, markers: np.ndarray | None = None) -> None:
        """One frame; `beside` (h, w, 3 uint8, e.g. the head camera's view) is drawn right of the
        scene, `markers` (k, 3) as in render()."""
        frame = self.render(self.sim.host_state(self.world), markers)
        if beside is not None:
            frame = np.concatenate([frame, upscale(beside, frame.shape[0])], axis=1)
        if self._writer is not None:
            self._writer.append_data(frame)
        else:
            self.frames.append(frame)

    def record(self, path: str, fps: float) -> None:
        """Write the frames captured from now on to the mp4 `path`, as they come."""
        import imageio

        # imageio starts ffmpeg in a process group of its own: Ctrl-C reaches only this process,
        # which can then close the file properly
        self._writer = imageio.get_writer(path, fps=fps, macro_block_size=1)

    def close(self) -> None:
        """Finish the mp4 being recorded (a valid file of the frames so far) and free the renderer."""
        if self._writer is not None:
            self._writer.close()
            self._writer = None
        self.renderer.close()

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
