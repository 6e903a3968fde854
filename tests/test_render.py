"""Videos: the framing camera keeps the whole robot in frame, with a sky and a checker floor, on flat
and rough ground; goal markers are drawn where the goals are; and the scene's visual dressing
leaves the physics alone."""

import copy
import os
from types import SimpleNamespace

import mujoco  # conftest.py has chosen MUJOCO_GL (egl unless set)
import numpy as np
import pytest
import torch

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.sim import build_scene
from humanoid_gym.sim.render import HIDDEN_GROUP, MARKER_RGBA, WorldVideo, object_geoms, robot_geoms

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default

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


def frames(env, extent=None):
    """RGB and segmentation frames of world 0 from the default (framing) camera; `extent` sets the
    scene's size (model.stat.extent), as a bigger terrain grid would."""
    model = env.sim.mj_model
    if extent is not None:
        model = copy.copy(model)
        model.stat.extent = extent
    data = env.sim.host_state(0)
    mujoco.mj_forward(model, data)
    video = WorldVideo(SimpleNamespace(mj_model=model))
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


@pytest.mark.parametrize("extent", [None, 400.0])
def test_rough_ground_frame_shows_the_robot(gl, skill_env, extent):
    """A terrain grid makes the scene's extent hundreds of metres (h1_walking's: 200-300 m; 400 m
    with a 60 m border), and MuJoCo's near plane (vis.map.znear x extent) stood metres out, in
    front of the robot: the frame showed only ground."""
    env = skill_env("h1_walking")  # rough ground is walking's default
    model = env.sim.mj_model
    assert model.stat.extent > 100
    znear, groups = model.vis.map.znear, model.geom_group.copy()
    rgb, geom, video = frames(env, extent)
    assert_robot_framed(model, geom)
    ground = np.isin(geom, np.flatnonzero(model.geom_type == mujoco.mjtGeom.mjGEOM_HFIELD))
    assert ground[rgb.shape[0] // 2:].mean() > 0.3, "no ground under the robot"
    if video.software:  # a CPU draws a quarter of the pixels, and of the ground only what is near
        assert rgb.shape[:2] == (240, 320) and video.frame_stride(0.01) == 4
        pieces = np.flatnonzero(model.geom_type == mujoco.mjtGeom.mjGEOM_HFIELD)
        half = model.hfield_size[model.geom_dataid[pieces], :2]
        gap = np.maximum(np.abs(model.geom_pos[pieces, :2] - env.sim.host_state(0).xpos[1, :2]) - half, 0)
        far = pieces[np.linalg.norm(gap, axis=1) > 30.0]  # past the 16 m drawn around the camera
        assert (video.model.geom_group[far] == HIDDEN_GROUP).all()
    # the renderer changed its own copy of the model, not the simulation's
    assert model.vis.map.znear == znear and np.array_equal(model.geom_group, groups)


def project(scene, point, width, height):
    """(column, row) of world `point` in a frame of `scene`'s (mono) camera."""
    cam = scene.camera[0]
    forward, up = np.array(cam.forward), np.array(cam.up)
    right = np.cross(forward, up)
    rel = np.asarray(point) - np.array(cam.pos)
    depth = rel @ forward
    x, y = (rel @ right) * cam.frustum_near / depth, (rel @ up) * cam.frustum_near / depth
    half_w = 0.5 * width / height * (cam.frustum_top - cam.frustum_bottom)
    col = (x - cam.frustum_center + half_w) / (2 * half_w) * width
    row = (cam.frustum_top - y) / (cam.frustum_top - cam.frustum_bottom) * height
    return col, row


def test_goal_markers_are_drawn_where_the_goals_are(gl, skill_env):
    env = skill_env("h1_reaching")
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    targets = env.goal_markers()[0].numpy()
    assert targets.shape == (2, 3)  # both wrists' targets, world frame
    data = env.sim.host_state(0)
    mujoco.mj_forward(env.sim.mj_model, data)
    video = WorldVideo(env.sim)
    plain = video.render(data)
    geoms = video.renderer.scene.ngeom
    marked = video.render(data, targets)
    assert video.renderer.scene.ngeom == geoms + 2
    h, w = marked.shape[:2]
    red = (marked[..., 0] > 150) & (marked[..., 1] < 110) & (marked[..., 2] < 110)
    assert not ((plain[..., 0] > 150) & (plain[..., 1] < 110) & (plain[..., 2] < 110)).any()
    for point in targets:
        col, row = project(video.renderer.scene, point, w, h)
        assert 0 <= col < w and 0 <= row < h, "a target is outside the frame"
        r, c = int(row), int(col)
        near = red[max(r - 6, 0):r + 7, max(c - 6, 0):c + 7]
        assert near.sum() >= 4, f"no marker (colour {MARKER_RGBA[:3]}) drawn at its target's pixel ({c}, {r})"
    video.close()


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
