"""The project's MJCFs against the published numbers (robots.md): mass, joint order, standing
height, and PD tracking with the base fixed."""

import os

import mujoco
import numpy as np
import pytest

from humanoid_gym import RESOURCES_DIR

H1_JOINTS = [
    "left_hip_yaw_joint", "left_hip_roll_joint", "left_hip_pitch_joint", "left_knee_joint", "left_ankle_joint",
    "right_hip_yaw_joint", "right_hip_roll_joint", "right_hip_pitch_joint", "right_knee_joint", "right_ankle_joint",
    "torso_joint",
    "left_shoulder_pitch_joint", "left_shoulder_roll_joint", "left_shoulder_yaw_joint", "left_elbow_joint",
    "right_shoulder_pitch_joint", "right_shoulder_roll_joint", "right_shoulder_yaw_joint", "right_elbow_joint",
]  # fmt: skip

# robot: (published total mass [kg], joint order, published pelvis height at the SkillBlender default pose [m])
G1_JOINTS = [
    "left_hip_pitch_joint", "left_hip_roll_joint", "left_hip_yaw_joint", "left_knee_joint",
    "left_ankle_pitch_joint", "left_ankle_roll_joint",
    "right_hip_pitch_joint", "right_hip_roll_joint", "right_hip_yaw_joint", "right_knee_joint",
    "right_ankle_pitch_joint", "right_ankle_roll_joint",
    "waist_yaw_joint",
    "left_shoulder_pitch_joint", "left_shoulder_roll_joint", "left_shoulder_yaw_joint", "left_elbow_joint",
    "right_shoulder_pitch_joint", "right_shoulder_roll_joint", "right_shoulder_yaw_joint", "right_elbow_joint",
]  # fmt: skip
H1_2_JOINTS = [
    "left_hip_yaw_joint", "left_hip_pitch_joint", "left_hip_roll_joint", "left_knee_joint",
    "left_ankle_pitch_joint", "left_ankle_roll_joint",
    "right_hip_yaw_joint", "right_hip_pitch_joint", "right_hip_roll_joint", "right_knee_joint",
    "right_ankle_pitch_joint", "right_ankle_roll_joint",
    "torso_joint",
    "left_shoulder_pitch_joint", "left_shoulder_roll_joint", "left_shoulder_yaw_joint", "left_elbow_pitch_joint",
    "right_shoulder_pitch_joint", "right_shoulder_roll_joint", "right_shoulder_yaw_joint", "right_elbow_pitch_joint",
]  # fmt: skip

# robot: (published total mass [kg], joint order, published pelvis height at the SkillBlender default pose [m])
ROBOTS = {
    "h1": (51.6499, H1_JOINTS, 0.9810),
    "g1": (33.3411, G1_JOINTS, 0.7416),
    "h1_2": (67.3676, H1_2_JOINTS, 0.9650),
}
SETTLE_TIME_S = {"h1_2": 3.0}
DEFAULT_POSE = {"hip_pitch": -0.4, "knee": 0.8, "ankle": -0.4}


def robot_file(robot):
    return os.path.join(RESOURCES_DIR, "robots", robot, f"{robot}.xml")


def default_angles(names):
    out = np.zeros(len(names))
    for i, name in enumerate(names):
        for key, value in DEFAULT_POSE.items():
            if key in name and "roll" not in name:
                out[i] = value
    return out


def actuated(m):
    joint_ids = m.actuator_trnid[:, 0]
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, int(j)) for j in joint_ids]
    return names, m.jnt_qposadr[joint_ids], m.jnt_range[joint_ids]


def collider_bottom(m, d, g):
    """World z of the lowest point of collider `g` (box, sphere or capsule) at the pose in `d`."""
    R = d.geom_xmat[g].reshape(3, 3)
    size = m.geom_size[g]
    if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
        extent = np.abs(R[2]) @ size
    elif m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE:
        extent = size[0]
    elif m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE:
        extent = abs(R[2, 2]) * size[1] + size[0]
    else:
        pytest.fail(f"unexpected collider type {m.geom_type[g]}")
    return d.geom_xpos[g][2] - extent


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_mass_and_joint_order(robot):
    mass, joints, _ = ROBOTS[robot]
    m = mujoco.MjModel.from_xml_path(robot_file(robot))
    assert abs(m.body_mass.sum() - mass) / mass < 0.01
    names, _, _ = actuated(m)
    assert names == joints
    hinge_names = [m.joint(i).name for i in range(m.njnt) if m.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE]
    assert hinge_names == joints  # qpos order is the reference DoF order too
    for site in ("left_wrist", "right_wrist", "left_foot", "right_foot", "torso", "imu"):
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, site) >= 0, site


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_standing_height_at_default_pose(robot):
    """Pelvis height when the lowest collider touches the ground, as robots.md computes it."""
    _, _, height = ROBOTS[robot]
    m = mujoco.MjModel.from_xml_path(robot_file(robot))
    d = mujoco.MjData(m)
    names, qadr, _ = actuated(m)
    d.qpos[qadr] = default_angles(names)
    d.qpos[2] = 2.0
    mujoco.mj_forward(m, d)
    lowest = min(collider_bottom(m, d, g) for g in range(m.ngeom) if m.geom_contype[g] or m.geom_conaffinity[g])
    assert abs((2.0 - lowest) - height) < 0.02
    assert d.ncon == 0, "self-contacts at the default pose"


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_fixed_base_pd_tracks_random_targets(robot):
    """Position actuators (kp, kv, torque clip) reach random targets within 0.05 rad in 1 s.

    Gravity and contacts are off: with the reference gains a P controller sags by tau_g / kp
    (up to 0.15 rad on an outstretched arm), which is the controller's nature, not the model's.
    Targets are default +- 0.4 rad (a policy's action range x action scale).
    H1-2 is given 3 s: its published hip damping (kd 2.5 for kp 200, every public H1-2 config)
    leaves the legs ringing with a damping ratio near 0.07; 1 s is not enough for any armature."""
    settle_s = SETTLE_TIME_S.get(robot, 1.0)
    spec = mujoco.MjSpec.from_file(robot_file(robot))
    root = spec.worldbody.first_body()
    spec.delete(root.first_joint())
    spec.option.timestep = 0.005
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.gravity = [0, 0, 0]
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    m = spec.compile()
    names, qadr, ranges = actuated(m)
    default = default_angles(names)
    rng = np.random.default_rng(0)
    for _ in range(10):
        d = mujoco.MjData(m)
        d.qpos[qadr] = default
        target = np.clip(default + rng.uniform(-0.4, 0.4, len(names)), ranges[:, 0], ranges[:, 1])
        d.ctrl[:] = target
        for _ in range(int(settle_s / m.opt.timestep)):
            mujoco.mj_step(m, d)
        err = np.abs(d.qpos[qadr] - target)
        assert err.max() < 0.05, f"{names[int(err.argmax())]} off by {err.max():.3f} rad"


def lowest_squat(m, clearance=0.02, com_margin=0.02, steps=60):
    """Lowest pelvis height above the soles over symmetric squats with the soles flat, the pelvis
    level, the centre of mass over the feet (com_margin inside the sole box, fore-aft) and no other
    collider within `clearance` of the ground; a grid over the knee and ankle-pitch ranges, the hip
    pitch keeping the sole flat."""
    d = mujoco.MjData(m)

    def qpos_index(key):
        return [m.jnt_qposadr[i] for i in range(m.njnt) if key in m.joint(i).name]

    hip, knee, ankle = qpos_index("hip_pitch"), qpos_index("knee"), qpos_index("ankle_pitch") or qpos_index("ankle")
    joint_range = {adr: m.jnt_range[i] for i, adr in enumerate(m.jnt_qposadr)}
    feet = {m.site_bodyid[m.site(side + "_foot").id] for side in ("left", "right")}
    sole = next(g for g in range(m.ngeom) if m.geom_bodyid[g] in feet and m.geom_contype[g])
    others = [g for g in range(m.ngeom) if m.geom_contype[g] and m.geom_bodyid[g] not in feet]
    lowest = np.inf
    for k in np.linspace(*joint_range[knee[0]], steps):
        for a in np.linspace(*joint_range[ankle[0]], steps):
            h = -(k + a)  # all three pitch axes are parallel: the sole stays level
            if not joint_range[hip[0]][0] <= h <= joint_range[hip[0]][1]:
                continue
            d.qpos[:] = 0
            d.qpos[2], d.qpos[3] = 2.0, 1.0
            d.qpos[hip], d.qpos[knee], d.qpos[ankle] = h, k, a
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            ground = d.geom_xpos[sole][2] - m.geom_size[sole][2]
            if abs(d.subtree_com[1][0] - d.geom_xpos[sole][0]) > m.geom_size[sole][0] - com_margin:
                continue
            if min(collider_bottom(m, d, g) for g in others) - ground >= clearance:
                lowest = min(lowest, d.xpos[1][2] - ground)
    return lowest


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_squat_targets_are_reachable(robot):
    """Squatting's target clip lies within the pelvis heights the robot can hold: the lower clip at or
    above the lowest level-pelvis squat (H1's knee stops at 2.05 rad: about 0.70 m, not the
    reference's 0.2), the upper at or below the standing height at the default pose."""
    from humanoid_gym.registry import task_registry

    env_cfg, _ = task_registry.get_cfgs(f"{robot}_squatting")
    low, high = env_cfg.goals.height_range
    lowest = lowest_squat(mujoco.MjModel.from_xml_path(robot_file(robot)))
    assert lowest - 0.005 <= low, f"targets from {low} m, but the lowest squat found is {lowest:.3f} m"
    assert high <= ROBOTS[robot][2]


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_the_actuator_count_read_without_compiling_is_the_envs_joint_targets(robot, skill_env):
    """run.resolve checks a blend's skills against sim/scene.actuator_count before any env exists:
    it must be what the built env (robot, ground, a task's objects) actuates."""
    from humanoid_gym.sim.scene import actuator_count

    env = skill_env(f"{robot}_buttonpress")
    assert actuator_count(env.cfg.asset.file) == env.num_actions == env.sim.mj_model.nu
