"""Batch cameras: one camera of the model seen from every world in one launch of MuJoCo Warp's ray
tracer (RGB, depth, segmentation), exposed as torch views.

The render is a stage of the Simulator (`add_stage`), so it is a captured graph like the physics and
sits inside a recorded env step. Videos for people are render.py's business (MuJoCo's GL renderer,
one world); this is the renderer policies see, and the only one that scales with the worlds.
"""

from __future__ import annotations

import mujoco
import mujoco_warp as mjw
import numpy as np
import torch
import warp as wp

# segmentation classes before the task objects (3, 4, ... in geom order of their first geom)
BACKGROUND, GROUND, ROBOT = 0, 1, 2
# the robot's shapes are its colliders (group 3) and the motor cylinders (group 2): render both
RENDERED_GEOM_GROUPS = [0, 1, 2, 3]


def segment_classes(model: mujoco.MjModel, root_body: int = 1) -> tuple[np.ndarray, list[str]]:
    """(class of each geom (ngeom,), name of each class): background, ground, robot, then one class
    per task object. An object is a body under the world with all its children (a cabinet and its
    doors), or one geom fixed to the world (a table, a wall); planes and heightfields (the rough
    ground's pieces) fixed to the world are ground."""
    names = ["background", "ground", "robot"]
    classes = np.full(model.ngeom, BACKGROUND, dtype=np.int64)
    objects: dict[tuple[str, int], int] = {}
    for g in range(model.ngeom):
        body = int(model.geom_bodyid[g])
        root = int(model.body_rootid[body])
        if root == root_body:
            classes[g] = ROBOT
        elif body == 0 and int(model.geom_type[g]) in (mujoco.mjtGeom.mjGEOM_PLANE, mujoco.mjtGeom.mjGEOM_HFIELD):
            classes[g] = GROUND
        else:
            key = ("geom", g) if body == 0 else ("body", root)
            if key not in objects:
                objects[key] = len(names)
                kind = mujoco.mjtObj.mjOBJ_GEOM if body == 0 else mujoco.mjtObj.mjOBJ_BODY
                names.append(mujoco.mj_id2name(model, kind, key[1]) or f"{key[0]}{key[1]}")
            classes[g] = objects[key]
    return classes, names


class BatchCameras:
    """Camera `camera` of `sim`'s model in all its worlds, `width` x `height`.

    After `render()`: `rgb` (n, h, w, 3) in [0, 1], `depth` (n, h, w) planar depth (along the optical
    axis) in metres, 0 where a ray hit nothing, `geom` (n, h, w) the geom id seen, -1 for none; only
    the outputs asked for exist. `pose()` gives the camera's world pose, `rays` its unit pixel
    directions in the camera frame (x right, y up, looking along -z), the ones the tracer casts.
    """

    def __init__(
        self,
        sim,
        camera: str,
        width: int,
        height: int,
        rgb: bool = True,
        depth: bool = False,
        segmentation: bool = False,
        use_textures: bool = False,
        use_shadows: bool = False,
    ) -> None:
        m = sim.mj_model
        self.sim, self.width, self.height = sim, int(width), int(height)
        self.camera_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if self.camera_id < 0:
            raise KeyError(f"no camera named '{camera}' in the model")
        n, h, w = sim.num_worlds, self.height, self.width
        with wp.ScopedDevice(sim.wp_device):
            self.context = mjw.create_render_context(
                m,
                nworld=n,
                cam_res=(w, h),
                render_rgb=bool(rgb),
                render_depth=bool(depth),
                render_seg=bool(segmentation),
                cam_active=[self.camera_id],
                enabled_geom_groups=RENDERED_GEOM_GROUPS,
                # the checker floor's texture would teach a policy the floor's pattern, not the scene
                use_textures=use_textures,
                use_shadows=use_shadows,
            )
            self._rgb = wp.zeros((n, h, w), dtype=wp.vec3) if rgb else None
        rc = self.context
        self.rgb = wp.to_torch(self._rgb) if rgb else None
        # depth and segmentation are read where the tracer writes them (one camera: address 0):
        # get_depth would clamp to [0, 1] of a scale, and both would cost a copy
        self.depth = wp.to_torch(rc.depth_data)[:, : h * w].view(n, h, w) if depth else None
        self.geom = wp.to_torch(rc.seg_data)[:, : h * w, 0].view(n, h, w) if segmentation else None
        # one active camera, one sample a pixel: the context's precomputed rays are this camera's, row-major
        self.rays = wp.to_torch(self.context.ray)[: h * w].reshape(h, w, 3).clone()
        self._cam_xpos = wp.to_torch(sim.data.cam_xpos)
        self._cam_xmat = wp.to_torch(sim.data.cam_xmat)
        sim.add_stage("render", self._render)

    def _render(self) -> None:
        m, d, rc = self.sim.model, self.sim.data, self.context
        # worlds reset in this step had only their kinematics refreshed; cameras follow the bodies
        mjw.camlight(m, d)
        mjw.refit_bvh(m, d, rc)
        mjw.render(m, d, rc)
        if self._rgb is not None:
            mjw.get_rgb(rc, 0, self._rgb)  # unpacks the tracer's uint32 pixels

    def render(self) -> None:
        """Draw every world now (a captured graph where the simulator captures)."""
        self.sim.run_stage("render")

    def pose(self) -> tuple[torch.Tensor, torch.Tensor]:
        """(position (n, 3), rotation (n, 3, 3), columns = camera axes in the world), views."""
        return self._cam_xpos[:, self.camera_id], self._cam_xmat[:, self.camera_id]
