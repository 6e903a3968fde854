"""Videos: the framing camera keeps the whole robot in frame, with a sky and a checker floor; and the
scene's visual dressing leaves the physics alone."""

import os

import mujoco  # conftest.py has chosen MUJOCO_GL (egl unless set)
import numpy as np
import pytest

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.sim import build_scene
from humanoid_gym.sim.render import WorldVideo, object_geoms, robot_geoms

H1 = f"{RESOURCES_DIR}/robots/h1/h1.xml"
BORDER = 2  # pixels the robot must keep from every edge


@pytest.fixture(scope="module")
def gl():
    """Skip, saying what is missing, where this machine has no offscreen OpenGL."""
    model = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='0.1'/></worldbody></mujoco>")
    try:
        mujoco.Renderer(model, 8, 8).close()
    except Exception as e:
        pytest.skip(
            f"no offscreen OpenGL with MUJOCO_GL={os.environ.get('MUJOCO_GL')} ({e}); "
            "EGL needs the Debian packages libegl1 libgl1-mesa-dri, OSMesa (MUJOCO_GL=osmesa) libosmesa6"
        )


def frames(env):
    """RGB and segmentation frames of world 0 from the default (framing) camera."""
    data = env.sim.host_state(0)
    mujoco.mj_forward(env.sim.mj_model, data)
    video = WorldVideo(env.sim)
    rgb = video.render(data)
    video.renderer.enable_segmentation_rendering()
    seg = video.render(data)
    video.renderer.close()
    is_geom = seg[..., 1] == mujoco.mjtObj.mjOBJ_GEOM
    geom = np.where(is_geom, seg[..., 0], -1)
    return rgb, geom, video


def assert_robot_framed(model, geom):
    robot = np.isin(geom, robot_geoms(model))
    assert robot.any(), "the robot is not in the frame"
    h, w = robot.shape
    rows, cols = np.flatnonzero(robot.any(1)), np.flatnonzero(robot.any(0))
    assert rows[0] >= BORDER and rows[-1] < h - BORDER, f"robot rows {rows[0]}..{rows[-1]} touch the frame's top/bottom"
    assert cols[0] >= BORDER and cols[-1] < w - BORDER, f"robot columns {cols[0]}..{cols[-1]} touch the frame's sides"
    # big enough to watch: at least 40% of the frame's height, and a few percent of its pixels
    assert rows[-1] - rows[0] > 0.4 * h, f"robot only {rows[-1] - rows[0]} of {h} rows high"
    assert 0.02 < robot.mean() < 0.5, f"robot covers {robot.mean():.1%} of the frame"


def test_walking_frame_shows_the_whole_robot_sky_and_checker_floor(gl, h1_walking_env):
    model = h1_walking_env.sim.mj_model
    rgb, geom, _ = frames(h1_walking_env)
    assert_robot_framed(model, geom)

    # sky: the top rows are skybox (no geom), and lit, not the old black
    top = slice(0, rgb.shape[0] // 10)
    sky = geom[top] == -1
    assert sky.mean() > 0.5, "the top rows are not sky"
    sky_rgb = rgb[top][sky].astype(float)
    assert sky_rgb.mean() > 120 and sky_rgb[:, 2].mean() > sky_rgb[:, 0].mean(), "the sky is dark or not blue"

    # floor: a checker of two shades, not a flat grey (near rows, where squares are big and sharp)
    ground = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "ground")
    near = slice(rgb.shape[0] // 2, None)
    floor = rgb[near][geom[near] == ground].astype(float).mean(1)
    assert floor.size > 0.1 * rgb[near].shape[0] * rgb.shape[1], "too little floor in the lower half"
    assert floor.std() > 15, f"the floor is flat (luminance std {floor.std():.1f})"


def test_task_frame_shows_the_robot_and_its_objects(gl, skill_env):
    env = skill_env("h1_boxpush")
    model = env.sim.mj_model
    rgb, geom, video = frames(env)
    assert_robot_framed(model, geom)
    box = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "box_geom")
    table = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "table_0")
    assert {box, table} <= set(object_geoms(model))
    assert (geom == box).any(), "the box is not in the frame"
    assert (geom == table).sum() > 0.01 * geom.size, "the table is not in the frame"
    # the camera looks across the robot -> box line (the box is ahead, +x): nearly side-on
    assert 45 < video.framing.cam.azimuth < 135


def test_visuals_leave_physics_unchanged():
    """Sky, floor texture, lamps and colours: the same trajectory to the bit with and without them."""
    plain, dressed = (build_scene(H1, timestep=0.005, root_height=1.0, visuals=v) for v in (False, True))
    assert dressed.ntex > plain.ntex and dressed.nlight > plain.nlight
    for name in ("nbody", "ngeom", "njnt", "nq", "nv", "nu"):
        assert getattr(plain, name) == getattr(dressed, name), name
    assert np.array_equal(plain.body_mass, dressed.body_mass)
    assert np.array_equal(plain.geom_friction, dressed.geom_friction)
    runs = []
    for model in (plain, dressed):
        data = mujoco.MjData(model)
        data.ctrl[:] = 0.1
        for _ in range(200):
            mujoco.mj_step(model, data)
        runs.append((data.qpos.copy(), data.qvel.copy(), data.ncon))
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2]


def test_mujoco_warp_takes_the_dressed_model():
    import mujoco_warp as mjw

    model = build_scene(H1, timestep=0.005, root_height=1.0)
    with __import__("warp").ScopedDevice("cpu"):
        mjw.put_model(model)
