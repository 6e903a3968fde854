"""How hard the contacts of a held object are, under the scene's contact settings (MuJoCo's C engine):

    python tools/contact_squeeze.py      # prints a table, one row per contact model

Squeeze: a 2 kg package 0.1 m thick held in the air between two boxes pressed together at 30 N each
(slide joints, motors), 2 s at the scene's 5 ms step: the boxes' penetration into the package and the
package's creep (its mean downward speed over the last second). Stand: the package upright on the
ground, untouched, 1 s: how far it sinks. The same scene is what tests/test_contact_model.py asserts.
"""

from __future__ import annotations

import mujoco
import numpy as np

PACKAGE = (0.05, 0.25, 0.5)  # half-sizes: 0.1 m thick, 0.5 m wide, 1 m tall (PackageLift's)


def scene(package_friction: float, cone: str, impratio: float, standing: bool, solref=None, solimp=None) -> mujoco.MjModel:
    z = PACKAGE[2] if standing else 0.7
    contact = "" if solref is None else f' solref="{solref[0]} {solref[1]}"'
    contact += "" if solimp is None else ' solimp="' + " ".join(str(v) for v in solimp) + '"'
    hands = "" if standing else f"""
    <body name="left" pos="-0.08 0 {z}"><joint name="lx" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.03 0.05 0.05" mass="1" friction="1 0.005 0.0001"/></body>
    <body name="right" pos="0.08 0 {z}"><joint name="rx" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.03 0.05 0.05" mass="1" friction="1 0.005 0.0001"/></body>"""
    actuators = "" if standing else '<actuator><motor joint="lx"/><motor joint="rx"/></actuator>'
    xml = f"""<mujoco><option timestep="0.005" integrator="implicitfast" cone="{cone}" impratio="{impratio}"
      iterations="10" ls_iterations="20"/>
      <worldbody><geom type="plane" size="3 3 0.05" friction="1 0.005 0.0001"/>
        <body name="package" pos="0 0 {z}"><freejoint/>
          <geom name="package" type="box" size="{PACKAGE[0]} {PACKAGE[1]} {PACKAGE[2]}" mass="2"
            friction="{package_friction} 0.005 0.0001"{contact}/></body>{hands}
      </worldbody>{actuators}</mujoco>"""
    return mujoco.MjModel.from_xml_string(xml)


def squeeze(package_friction=5.0, cone="pyramidal", impratio=1.0, force=30.0, seconds=2.0, **solver) -> tuple[float, float]:
    """(deepest penetration of a box into the package [m], creep over the last second [m/s])."""
    m = scene(package_friction, cone, impratio, standing=False, **solver)
    d = mujoco.MjData(m)
    d.ctrl[:] = (force, -force)
    pkg = m.body("package").id
    deepest, heights, steps = 0.0, [], int(seconds / m.opt.timestep)
    for i in range(steps):
        mujoco.mj_step(m, d)
        for c in d.contact[: d.ncon]:
            if pkg in (m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]) and i > steps // 4:
                deepest = max(deepest, -float(c.dist))
        if i >= steps // 2:
            heights.append(float(d.xpos[pkg, 2]))
    creep = (heights[0] - heights[-1]) / (len(heights) * m.opt.timestep)
    return deepest, creep


def stand(package_friction=5.0, cone="pyramidal", impratio=1.0, seconds=1.0, **solver) -> float:
    """How far [m] the untouched package standing on the ground has sunk after `seconds`."""
    m = scene(package_friction, cone, impratio, standing=True, **solver)
    d = mujoco.MjData(m)
    for _ in range(int(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
    return PACKAGE[2] - float(d.xpos[m.body("package").id, 2])


def project_model() -> tuple[float, str, float]:
    """(package friction, cone, impratio) as the config classes set them now."""
    from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
    from humanoid_gym.envs.tasks.package_lift_config import PackageLiftCfg

    return PackageLiftCfg.box.friction, LeggedRobotCfg.sim.cone, LeggedRobotCfg.sim.impratio


MODELS = {  # name -> (package friction, cone, impratio)
    "friction 5, pyramidal, impratio 1 (the reference's, this project's before)": (5.0, "pyramidal", 1.0),
    "friction 1, pyramidal, impratio 1": (1.0, "pyramidal", 1.0),
    "friction 2, pyramidal, impratio 1": (2.0, "pyramidal", 1.0),
    "friction 5, elliptic, impratio 1": (5.0, "elliptic", 1.0),
    "friction 5, elliptic, impratio 10": (5.0, "elliptic", 10.0),
    "friction 1, elliptic, impratio 10": (1.0, "elliptic", 10.0),
    "friction 5, pyramidal, impratio 10": (5.0, "pyramidal", 10.0),
    "friction 2, pyramidal, impratio 10": (2.0, "pyramidal", 10.0),
    "friction 1, pyramidal, impratio 10 (chosen)": (1.0, "pyramidal", 10.0),
}


def main() -> None:
    print("| contact model | squeeze penetration [mm] | creep [mm/s] | standing sink [mm] |\n|---|---:|---:|---:|")
    mu, cone, impratio = project_model()
    for name, (mu, cone, impratio) in {f"the config classes' (friction {mu:g}, {cone}, impratio {impratio:g})":
                                       (mu, cone, impratio), **MODELS}.items():
        depth, creep = squeeze(mu, cone, impratio)
        print(f"| {name} | {1e3 * depth:.1f} | {1e3 * creep:.2f} | {1e3 * stand(mu, cone, impratio):.1f} |")


if __name__ == "__main__":
    np.set_printoptions(precision=4)
    main()
