"""A MuJoCo scene in the browser through viser: each geom a mesh under its body's frame, so one
update per body (its world pose from an MjData) moves the robot.

Static geoms (the ground plane) become a grid; the robots here are primitive colliders (boxes,
capsules, cylinders, spheres, ellipsoids), with mesh geoms taken from the model as they are.
"""

from __future__ import annotations

import mujoco
import numpy as np

G = mujoco.mjtGeom


def geom_mesh(model: mujoco.MjModel, g: int):
    """(vertices, faces) of geom `g` in its own frame, or None for a plane or a type not drawn."""
    import trimesh

    t, size = model.geom_type[g], model.geom_size[g]
    if t == G.mjGEOM_BOX:
        m = trimesh.creation.box(extents=2 * size)
    elif t == G.mjGEOM_SPHERE:
        m = trimesh.creation.icosphere(subdivisions=2, radius=size[0])
    elif t == G.mjGEOM_ELLIPSOID:
        m = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        m.apply_scale(size)
    elif t == G.mjGEOM_CAPSULE:
        m = trimesh.creation.capsule(height=2 * size[1], radius=size[0], count=[12, 12])
    elif t == G.mjGEOM_CYLINDER:
        m = trimesh.creation.cylinder(radius=size[0], height=2 * size[1], sections=16)
    elif t == G.mjGEOM_MESH:
        i = model.geom_dataid[g]
        v0, nv = model.mesh_vertadr[i], model.mesh_vertnum[i]
        f0, nf = model.mesh_faceadr[i], model.mesh_facenum[i]
        return model.mesh_vert[v0 : v0 + nv].copy(), model.mesh_face[f0 : f0 + nf].copy()
    else:
        return None
    return np.asarray(m.vertices, dtype=np.float32), np.asarray(m.faces, dtype=np.int32)


class WebScene:
    def __init__(self, server, model: mujoco.MjModel, root: str = "/scene") -> None:
        self.server, self.model = server, model
        scene = server.scene
        scene.set_up_direction("+z")  # MuJoCo's world is z-up; viser's default view is y-up
        # the default environment map washes the light-grey shells out to white; a dimmer one
        # leaves the default lights' shading to show the limbs
        scene.set_environment_map(hdri=None, environment_intensity=0.0)
        server.initial_camera.position = (2.4, -2.4, 1.5)
        server.initial_camera.look_at = (0.0, 0.0, 0.8)
        scene.add_grid(f"{root}/ground", width=20.0, height=20.0, cell_size=0.5, plane="xy",
                       plane_color=(118, 126, 136), plane_opacity=1.0)
        self.bodies = {}
        for g in range(model.ngeom):
            if model.geom_type[g] == G.mjGEOM_PLANE:
                continue
            mesh = geom_mesh(model, g)
            if mesh is None:
                continue
            b = int(model.geom_bodyid[g])
            if b not in self.bodies:
                self.bodies[b] = scene.add_frame(f"{root}/body{b}", show_axes=False)
            rgba = model.geom_rgba[g]
            scene.add_mesh_simple(f"{root}/body{b}/geom{g}", mesh[0], mesh[1],
                                  color=tuple(int(255 * c) for c in rgba[:3]), opacity=float(rgba[3]) if rgba[3] < 1 else None,
                                  position=model.geom_pos[g], wxyz=model.geom_quat[g])

    def update(self, data: mujoco.MjData) -> None:
        with self.server.atomic():
            for b, frame in self.bodies.items():
                frame.position, frame.wxyz = data.xpos[b].copy(), data.xquat[b].copy()
