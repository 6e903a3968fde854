"""Scene composition with MjSpec: the robot MJCF, the ground, a light, a tracking camera and task objects."""

from __future__ import annotations

from typing import Callable

import mujoco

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
    iterations: int = 10,
    ls_iterations: int = 20,
    ground_friction: float = 1.0,
    root_height: float | None = None,
    add_objects: Callable[[mujoco.MjSpec], None] | None = None,
) -> mujoco.MjModel:
    """Compile robot + flat ground (+ objects added by a task) into one MjModel.

    `root_height` moves the robot's root so that qpos0 is a standing pose: MuJoCo Warp's masked
    reset returns worlds to qpos0, which the env then perturbs.
    """
    spec = mujoco.MjSpec.from_file(robot_file)
    spec.option.timestep = timestep
    spec.option.integrator = INTEGRATORS[integrator]
    spec.option.cone = CONES[cone]
    spec.option.iterations = iterations
    spec.option.ls_iterations = ls_iterations

    world = spec.worldbody
    world.add_geom(
        name="ground",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[0, 0, 0.05],
        friction=[ground_friction, 0.005, 0.0001],
        rgba=[0.35, 0.4, 0.45, 1],
        condim=3,
    )
    world.add_light(name="sun", pos=[0, 0, 6], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, diffuse=[0.8, 0.8, 0.8])
    root = world.first_body()
    if root_height is not None:
        root.pos = [root.pos[0], root.pos[1], root_height]
    # a camera that follows the robot, for videos
    world.add_camera(
        name="track",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0.0, -3.0, 0.2],
        xyaxes=[1, 0, 0, 0, 0.1, 1],
        targetbody=root.name,
    )
    if add_objects is not None:
        add_objects(spec)
    return spec.compile()
