"""Scene composition with MjSpec: the robot MJCF, the ground, lights, a tracking camera and task objects.

Everything that only serves videos (sky, floor texture, lights, robot colours) is in `_dress`, and
touches no field that the physics reads: textures, materials, lights and rgba live in MjModel's
visual fields, which mj_step and MuJoCo Warp never read.
"""

from __future__ import annotations

import math
from typing import Callable

import mujoco
import numpy as np

from humanoid_gym.sim.terrain import GROUND, add_terrain

INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
}
CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}


def build_scene(
    robot_file: str,
    timestep: float,
    integrator: str = "implicitfast",
    cone: str = "pyramidal",
    impratio: float = 1.0,
    iterations: int = 10,
    ls_iterations: int = 20,
    ground_friction: float = 1.0,
    root_height: float | None = None,
    add_objects: Callable[[mujoco.MjSpec], None] | None = None,
    visuals: bool = True,
    variant: str = "project",
    reference_foot_box: list[float] | None = None,
    head_camera: dict | None = None,
    terrain: tuple | None = None,
    contact_force_sensor: bool = False,
) -> mujoco.MjModel:
    """Compile robot + flat ground (+ objects added by a task) into one MjModel.

    `root_height` moves the robot's root so that qpos0 is a standing pose: MuJoCo Warp's masked
    reset returns worlds to qpos0, which the env then perturbs. `visuals=False` leaves out what
    only the renderer uses (tests compare the two to show the physics is the same).
    `variant="reference"` gives the robot the reference implementation's dynamics (see
    `reference_dynamics`). `head_camera` ({body, pos, quat, fovy}) mounts the ego camera "head".
    `terrain` = (sim.terrain.TerrainGrid, mesh_type, boxes_cell) replaces the flat ground.
    `contact_force_sensor` adds an acceleration sensor on the root: MuJoCo's C engine computes the
    per-body contact forces (cfrc_ext) in every step only when a sensor needs them (Warp has its
    own switch, `opt.run_rne_postconstraint`).
    """
    spec = mujoco.MjSpec.from_file(robot_file)
    if variant == "reference":
        reference_dynamics(spec, reference_foot_box)
    elif variant != "project":
        raise ValueError(f"robot variant is 'project' or 'reference', not {variant!r}")
    spec.option.timestep = timestep
    spec.option.integrator = INTEGRATORS[integrator]
    spec.option.cone = CONES[cone]
    spec.option.impratio = impratio
    spec.option.iterations = iterations
    spec.option.ls_iterations = ls_iterations

    world = spec.worldbody
    if terrain is not None and terrain[1] != "plane":
        grid, mesh_type, boxes_cell = terrain
        add_terrain(spec, grid, mesh_type, [ground_friction, 0.005, 0.0001], boxes_cell)
    else:
        world.add_geom(
            name=GROUND,
            type=mujoco.mjtGeom.mjGEOM_PLANE,
            size=[0, 0, 0.05],
            friction=[ground_friction, 0.005, 0.0001],
            rgba=[0.35, 0.4, 0.45, 1],
            condim=3,
        )
    root = world.first_body()
    if root_height is not None:
        root.pos = [root.pos[0], root.pos[1], root_height]
    # a fixed-offset camera that follows the robot's COM (videos use render.FramingCamera, which
    # adapts to the robot's size and the task's objects; this one is for viewers and fallbacks).
    # TRACKCOM keeps the offset it has at qpos0, so it is placed relative to the root: 3/4 front
    # view from 3.6 m, looking 12 degrees down at the pelvis
    azimuth, elevation, distance = math.radians(135), math.radians(-12), 3.6
    forward = [math.cos(elevation) * math.cos(azimuth), math.cos(elevation) * math.sin(azimuth), math.sin(elevation)]
    root.add_camera(
        name="track",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[-distance * f for f in forward],
        xyaxes=[forward[1], -forward[0], 0, *_up(forward)],
    )
    if head_camera:
        add_head_camera(spec, **head_camera)
    if visuals:
        _dress(spec, root)  # before the task's objects: it recolours every geom there is, the robot's
    if add_objects is not None:
        add_objects(spec)
    if contact_force_sensor:
        spec.add_sensor(type=mujoco.mjtSensor.mjSENS_FRAMELINACC, objtype=mujoco.mjtObj.mjOBJ_XBODY,
                        objname=root.name)
    return spec.compile()


HEAD_CAMERA = "head"


def actuator_count(robot_file: str) -> int:
    """How many joint targets a robot takes (its MJCF's actuators; a task's objects add none), read
    without compiling: a blended run's skills are checked against it before any env is built."""
    return len(mujoco.MjSpec.from_file(robot_file).actuators)


def add_head_camera(spec: mujoco.MjSpec, body: str, pos, quat, fovy: float) -> None:
    """The camera "head" at a URDF-style frame (x forward, z up) of `body`.

    A MuJoCo camera looks along its -z with y up, so its axes in the frame are x = -y_frame,
    y = z_frame; robot files can then copy the published camera link as it is.
    """
    mount = spec.body(body)
    if mount is None:
        raise ValueError(f"head camera: the robot has no body '{body}'")
    right, up = np.zeros(3), np.zeros(3)
    q = np.asarray(quat, dtype=float)
    mujoco.mju_rotVecQuat(right, np.array([0.0, -1.0, 0.0]), q / np.linalg.norm(q))
    mujoco.mju_rotVecQuat(up, np.array([0.0, 0.0, 1.0]), q / np.linalg.norm(q))
    mount.add_camera(name=HEAD_CAMERA, pos=list(pos), xyaxes=[*right, *up], fovy=float(fovy))


def reference_dynamics(spec: mujoco.MjSpec, foot_box: list[float] | None = None) -> None:
    """The robot as the reference trained it: zero armature on every joint (its URDFs have no
    <dynamics> and Isaac Gym's asset armature was 0), no collider on the pelvis (the URDFs' pelvis
    collision elements are empty), and, where given, its foot collider as one box per foot
    `foot_box` = [half x, half y, half z, centre x, y, z] in the foot body (H1's 3 cm keel)."""
    for joint in spec.joints:
        if joint.type != mujoco.mjtJoint.mjJNT_FREE:
            joint.armature = 0.0
    for geom in spec.body("pelvis").geoms:
        if geom.contype or geom.conaffinity:
            geom.contype, geom.conaffinity = 0, 0
            geom.group = 2  # shown as a visual only
    if foot_box is not None:
        for geom in spec.geoms:
            if geom.classname.name == "foot":
                geom.type = mujoco.mjtGeom.mjGEOM_BOX
                geom.size, geom.pos = list(foot_box[:3]), list(foot_box[3:])


def _up(forward: list[float]) -> list[float]:
    """The camera's y axis: world-up made perpendicular to `forward` (right = forward x up)."""
    right = [forward[1], -forward[0], 0.0]  # forward x z
    up = [right[1] * forward[2] - right[2] * forward[1], right[2] * forward[0] - right[0] * forward[2],
          right[0] * forward[1] - right[1] * forward[0]]
    n = math.sqrt(sum(u * u for u in up))
    return [u / n for u in up]


# the robots' MJCF default classes -> colour: light shells over dark joints, so that the limbs read
# apart against each other and against the floor
ROBOT_COLOURS = {
    "collision": [0.80, 0.82, 0.86, 1.0],
    "visual": [0.22, 0.24, 0.28, 1.0],
    "foot": [0.15, 0.15, 0.17, 1.0],
}


def _dress(spec: mujoco.MjSpec, root: mujoco.MjsBody) -> None:
    """Sky, checker floor, lights and robot colours for videos."""
    # a light-blue sky fading to a pale horizon; the camera looks slightly down, so the top rows show it
    spec.add_texture(
        name="sky",
        type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
        rgb1=[0.35, 0.55, 0.85],
        rgb2=[0.85, 0.9, 0.95],
        width=512,
        height=3072,
    )
    # 0.5 m squares (one texture of 2 x 2 squares per metre) make walking speed readable
    spec.add_texture(
        name="checker",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.55, 0.58, 0.62],
        rgb2=[0.72, 0.75, 0.78],
        mark=mujoco.mjtMark.mjMARK_EDGE,
        markrgb=[0.85, 0.87, 0.9],
        width=512,
        height=512,
    )
    floor = spec.add_material(name="floor", texrepeat=[1, 1], texuniform=True)
    floor.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "checker"
    for geom in spec.geoms:
        if geom.name == GROUND or geom.name.startswith(f"{GROUND}_"):  # a plane, or heightfield pieces
            geom.material, geom.rgba = "floor", [1, 1, 1, 1]  # rgba tints the texture; white shows it as is

    robot_skin = spec.add_material(name="robot", specular=0.4, shininess=0.4)
    for geom in spec.geoms:
        colour = ROBOT_COLOURS.get(geom.classname.name)
        if geom.classname.name == "visual" and geom.type != mujoco.mjtGeom.mjGEOM_CYLINDER:
            colour = ROBOT_COLOURS["collision"]  # only the motor cylinders are joints; the rest is shell (head)
        if colour is not None:
            geom.rgba = colour
            geom.material = robot_skin.name

    v = spec.visual
    # the headlight fills what the lamps leave in shadow; kept weak so that shading shows the shapes
    v.headlight.ambient = [0.2, 0.2, 0.2]
    v.headlight.diffuse = [0.35, 0.35, 0.35]
    v.headlight.specular = [0.1, 0.1, 0.1]
    v.quality.shadowsize = 4096
    v.quality.offsamples = 4
    v.map.haze = 0.3
    v.rgba.haze = [0.85, 0.9, 0.95, 1.0]  # the horizon colour of the sky, so the floor fades into it

    # Shadows come from a spot light, not the sun: a directional light's shadow map covers a box
    # around the light, and past its edge the shadow lookup clamps to the edge texels, which draws
    # the floor in speckled acne (the old "streaks"). A spot lights nothing outside its cone, so with
    # the shadow frustum as wide as the cone (shadowscale 1) no lit pixel lies outside the map; a
    # high exponent fades the cone out well before its cutoff, so it has no visible rim. It tracks
    # the robot's COM so its shadow follows it anywhere; the shadowless sun lights the far floor.
    sun_dir = [-0.45, -0.35, -1.0]
    spec.worldbody.add_light(
        name="sun",
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
        pos=[0, 0, 10],
        dir=sun_dir,
        castshadow=False,
        diffuse=[0.45, 0.45, 0.45],
        specular=[0.1, 0.1, 0.1],
    )
    v.map.shadowscale = 1.0
    root.add_light(
        name="key",
        type=mujoco.mjtLightType.mjLIGHT_SPOT,
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[-8 * c for c in sun_dir],  # 9.4 m away
        dir=sun_dir,
        cutoff=50,
        exponent=8,
        castshadow=True,
        diffuse=[0.55, 0.55, 0.52],
        specular=[0.2, 0.2, 0.2],
    )
