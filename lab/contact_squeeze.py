"""How hard the contacts of a held object are (MuJoCo's C engine, the scene's 5 ms step and solver):

    python lab/contact_squeeze.py      # prints a table, one row per contact model

Squeeze: a 2 kg package 0.1 m thick held in the air between two boxes pressed together at 30 N each
(slide joints, motors), 2 s: the boxes' deepest penetration into the package and the package's creep
(its mean downward speed over the last second). Stand: the package upright on the ground, untouched,
1 s: how far it sinks. tests/test_contact_model.py asserts the config classes' row.
"""

from __future__ import annotations

import mujoco

PACKAGE = (0.05, 0.25, 0.5)  # half-sizes: 0.1 m thick, 0.5 m wide, 1 m tall (PackageLift's)


def scene(friction: float, cone: str, impratio: float, priority: int, solimp, standing: bool) -> mujoco.MjModel:
    z = PACKAGE[2] if standing else 0.7
    contact = f'priority="{priority}"' + ("" if solimp is None else ' solimp="' + " ".join(map(str, solimp)) + '"')
    hands = "" if standing else "".join(f"""
    <body name="{side}" pos="{x} 0 {z}"><joint name="{side}" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.03 0.05 0.05" mass="1" friction="1 0.005 0.0001"/></body>""" for side, x in (("left", -0.08),
                                                                                                           ("right", 0.08)))
    actuators = "" if standing else '<actuator><motor joint="left"/><motor joint="right"/></actuator>'
    xml = f"""<mujoco><option timestep="0.005" integrator="implicitfast" cone="{cone}" impratio="{impratio}"
      iterations="10" ls_iterations="20"/>
      <worldbody><geom type="plane" size="3 3 0.05" friction="1 0.005 0.0001"/>
        <body name="package" pos="0 0 {z}"><freejoint/>
          <geom type="box" size="{PACKAGE[0]} {PACKAGE[1]} {PACKAGE[2]}" mass="2" friction="{friction} 0.005 0.0001"
            {contact}/></body>{hands}
      </worldbody>{actuators}</mujoco>"""
    return mujoco.MjModel.from_xml_string(xml)


def squeeze(model: tuple, force: float = 30.0, seconds: float = 2.0) -> tuple[float, float]:
    """(deepest penetration of a box into the package [m], creep over the last second [m/s])."""
    m = scene(*model, standing=False)
    d = mujoco.MjData(m)
    d.ctrl[:] = (force, -force)
    package = m.body("package").id
    deepest, heights, steps = 0.0, [], int(seconds / m.opt.timestep)
    for i in range(steps):
        mujoco.mj_step(m, d)
        if i > steps // 4:  # once the boxes have closed
            for c in d.contact[: d.ncon]:
                if package in (m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]):
                    deepest = max(deepest, -float(c.dist))
        if i >= steps // 2:
            heights.append(float(d.xpos[package, 2]))
    return deepest, (heights[0] - heights[-1]) / (len(heights) * m.opt.timestep)


def stand(model: tuple, seconds: float = 1.0) -> float:
    """How far [m] the untouched package standing on the ground has sunk after `seconds`."""
    m = scene(*model, standing=True)
    d = mujoco.MjData(m)
    for _ in range(int(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
    return PACKAGE[2] - float(d.xpos[m.body("package").id, 2])


def project_model(task_box=None) -> tuple:
    """(friction, cone, impratio, priority, solimp) of PackageLift's package as the config classes set them."""
    from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
    from humanoid_gym.envs.tasks.package_lift_config import PackageLiftCfg

    b = task_box or PackageLiftCfg.box
    return b.friction, LeggedRobotCfg.sim.cone, LeggedRobotCfg.sim.impratio, b.contact_priority, b.contact_solimp


HARD = (0.999, 0.9999, 0.001)
MODELS = {  # name -> (friction, cone, impratio, priority, solimp)
    "friction 5, MuJoCo's contact defaults (the reference's; before)": (5.0, "pyramidal", 1.0, 0, None),
    "friction 1, defaults": (1.0, "pyramidal", 1.0, 0, None),
    "friction 5, elliptic cone": (5.0, "elliptic", 1.0, 0, None),
    "friction 5, elliptic cone, impratio 10 (global)": (5.0, "elliptic", 10.0, 0, None),
    "friction 1, impratio 10 (global)": (1.0, "pyramidal", 10.0, 0, None),
    "friction 5, solimp 0.999 on the package, averaged with the wrists'": (5.0, "pyramidal", 1.0, 0, HARD),
    "friction 5, solimp 0.99, the package's own (priority 2)": (5.0, "pyramidal", 1.0, 2, (0.99, 0.999, 0.001)),
    "friction 5, solimp 0.999, the package's own (priority 2)": (5.0, "pyramidal", 1.0, 2, HARD),
    "friction 1, solimp 0.999, the package's own (priority 2)": (1.0, "pyramidal", 1.0, 2, HARD),
}


def main() -> None:
    print("| contact model | squeeze penetration [mm] | creep [mm/s] | standing sink [mm] |\n|---|---:|---:|---:|")
    for name, model in {"the config classes'": project_model(), **MODELS}.items():
        depth, creep = squeeze(model)
        print(f"| {name} | {1e3 * depth:.1f} | {1e3 * creep:.2f} | {1e3 * stand(model):.1f} |")


if __name__ == "__main__":
    main()
