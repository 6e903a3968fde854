"""A task's objects, written into the MjSpec: static boxes, free boxes and spheres, box panels and
hinges on a body. The tasks (envs/tasks/) describe their objects with these, so MuJoCo's enums stay
in sim/."""

from __future__ import annotations

import mujoco

GEOM_TYPES = {"box": mujoco.mjtGeom.mjGEOM_BOX, "sphere": mujoco.mjtGeom.mjGEOM_SPHERE}


def _contact(friction: float) -> dict:
    return dict(friction=[friction, 0.005, 0.0001], condim=3)


def add_fixed_box(spec, name: str, size, pos, rgba=(0.55, 0.45, 0.35, 1.0), friction=1.0) -> None:
    """A static box collider (size = full lengths x, y, z) welded to the world."""
    spec.worldbody.add_geom(name=name, type=GEOM_TYPES["box"], size=[0.5 * s for s in size], pos=list(pos),
                            rgba=list(rgba), **_contact(friction))


def add_free_body(spec, name: str, geom_type: str, size, pos, mass: float, rgba, friction=1.0,
                  priority: int = 0, solimp=None) -> None:
    """A free-floating box (size = full lengths) or sphere (size = radius); its free joint is named
    `<name>_free`, its geom `<name>_geom`. `priority` above the robot's (0) makes its contacts take
    this geom's friction and `solimp` alone (MuJoCo averages them otherwise)."""
    body = spec.worldbody.add_body(name=name, pos=list(pos))
    body.add_freejoint(name=f"{name}_free")
    if geom_type == "box":
        half = [0.5 * s for s in size]
    elif geom_type == "sphere":
        half = [float(size), 0.0, 0.0]
    else:
        raise ValueError(f"free bodies are boxes or spheres, not {geom_type}")
    extra = {} if solimp is None else {"solimp": [*solimp, 0.5, 2.0][:5]}
    body.add_geom(name=f"{name}_geom", type=GEOM_TYPES[geom_type], size=half, mass=mass, rgba=list(rgba),
                  priority=int(priority), **_contact(friction), **extra)


def add_box(body, name: str, half, pos, rgba, **geom) -> None:
    """A box geom of half sizes `half` on `body` (an MjSpec body); `geom`: further MjsGeom fields
    (mass, contype, conaffinity, ...)."""
    body.add_geom(name=name, type=GEOM_TYPES["box"], size=list(half), pos=list(pos), rgba=list(rgba), **geom)


def add_hinge(body, name: str, axis, limits, damping: float) -> None:
    """A passive hinge joint on `body`, limited to `limits` (lo, hi) [rad]."""
    body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_HINGE, axis=list(axis), range=list(limits),
                   limited=mujoco.mjtLimited.mjLIMITED_TRUE, damping=damping)
