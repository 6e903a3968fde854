"""Head-camera vision on the CPU: MuJoCo Warp's batch renderer against mujoco.mj_ray, segmentation
at a projected pixel, the point cloud of the floor, group shapes, and training / export with RGB."""

import math
import os
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest
import torch

from humanoid_gym.utils import task_registry
from humanoid_gym.utils.errors import UserError

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default

RENDERED = np.array([1, 1, 1, 1, 0, 0], dtype=np.uint8)  # geom groups 0-3, as sim/cameras.py renders


def make_env(task, groups, width=32, height=24, num_points=64, num_envs=2):
    env_cfg, _ = task_registry.get_cfgs(task)
    env_cfg.env.num_envs = num_envs
    env_cfg.terrain.mesh_type = "plane"  # the floor checks expect a flat floor
    env_cfg.vision.groups = list(groups)
    env_cfg.vision.width, env_cfg.vision.height, env_cfg.vision.num_points = width, height, num_points
    env, _ = task_registry.make_env(task, SimpleNamespace(device="cpu", seed=0, num_envs=num_envs), env_cfg)
    return env


@pytest.fixture(scope="module")
def boxpush():
    return make_env("h1_boxpush", ["depth", "segmentation", "points", "rgb"])


def host_world(env, world=0):
    data = env.sim.host_state(world)
    mujoco.mj_forward(env.sim.mj_model, data)
    return data


def test_depth_matches_a_ray_cast_from_the_camera(boxpush):
    env, cams = boxpush, boxpush.vision.cameras
    model, data = env.sim.mj_model, host_world(env)
    cam = cams.camera_id
    rot = data.cam_xmat[cam].reshape(3, 3)
    checked = 0
    for row in range(0, cams.height, 5):
        for col in range(0, cams.width, 7):
            local = cams.rays[row, col].double().numpy()
            geom = np.zeros(1, dtype=np.int32)
            dist = mujoco.mj_ray(model, data, data.cam_xpos[cam], rot @ local, RENDERED, 1, -1, geom)
            rendered = float(cams.depth[0, row, col])
            if dist < 0:
                assert rendered == 0.0, f"pixel {row},{col}: the ray hits nothing, the renderer saw {rendered}"
                continue
            planar = dist * -local[2]  # the renderer's depth is along the optical axis
            assert rendered == pytest.approx(planar, rel=0.01), f"pixel {row},{col} (geom {geom[0]})"
            checked += 1
    assert checked > 20


def test_segmentation_labels_the_box_at_its_projected_pixel(boxpush):
    env, cams = boxpush, boxpush.vision.cameras
    model, data = env.sim.mj_model, host_world(env)
    cam = cams.camera_id
    box = model.body("box").id
    in_cam = data.cam_xmat[cam].reshape(3, 3).T @ (data.xpos[box] - data.cam_xpos[cam])
    assert in_cam[2] < 0, "the box is behind the head camera"
    f = 0.5 * cams.height / math.tan(math.radians(model.cam_fovy[cam]) / 2)
    col = int(cams.width / 2 + f * in_cam[0] / -in_cam[2])
    row = int(cams.height / 2 - f * in_cam[1] / -in_cam[2])
    assert 0 <= row < cams.height and 0 <= col < cams.width, "the box is outside the head camera's view"
    seg = env.get_observations()["segmentation"]
    names = env.vision.class_names
    assert names[int(seg[0, 0, row, col])] == "box"
    assert {"ground", "robot", "table_0"} <= {names[int(c)] for c in seg[0].unique()}


def test_point_cloud_of_the_floor_is_flat():
    env = make_env("h1_walking", ["points", "segmentation"], num_points=128)
    obs = env.get_observations()
    points = obs["points"].view(env.num_envs, -1, 3)
    pixels = env.vision.point_pixels
    for world in range(env.num_envs):
        ground = obs["segmentation"][world, 0].flatten()[pixels] == 1
        assert ground.sum() > 50
        z = points[world, ground, 2]
        # root-relative: the floor lies at minus the root's height, wherever the robot looks
        assert torch.allclose(z, -env.root_pos[world, 2].expand_as(z), atol=2e-3)
        assert points[world, ground, 0].min() > 0  # ahead of the robot: the camera looks forward


def test_group_shapes_follow_the_config(boxpush):
    obs = boxpush.get_observations()
    assert obs["rgb"].shape == (2, 3, 24, 32) and obs["depth"].shape == (2, 1, 24, 32)
    assert obs["segmentation"].shape == (2, 1, 24, 32) and obs["points"].shape == (2, 3 * 64)
    assert 0 <= obs["rgb"].min() and obs["rgb"].max() <= 1 and 0 < obs["depth"].min() and obs["depth"].max() <= 1
    stepped, *_ = boxpush.step(torch.zeros(2, boxpush.num_actions))
    assert set(stepped.keys()) == {"policy", "critic", "gait_clock", "rgb", "depth", "segmentation", "points"}


def test_no_vision_renders_nothing(h1_walking_env):
    assert h1_walking_env.vision is None
    assert set(h1_walking_env.get_observations().keys()) == {"policy", "critic", "gait_clock"}


@pytest.mark.parametrize("change, message", [
    ({"groups": ["rgbd"]}, "unknown 'rgbd'"),
    ({"groups": ["points"], "num_points": 0}, "num_points"),
    ({"groups": ["rgb"], "width": 0}, "width"),
])
def test_bad_vision_config_is_one_clear_error(change, message):
    env_cfg, _ = task_registry.get_cfgs("h1_walking")
    env_cfg.env.num_envs = 1
    for key, value in change.items():
        setattr(env_cfg.vision, key, value)
    with pytest.raises(UserError, match=message):
        task_registry.make_env("h1_walking", SimpleNamespace(device="cpu", seed=0, num_envs=1), env_cfg)


def test_two_iterations_with_rgb_train_play_and_export(logs_root, monkeypatch):
    import onnxruntime

    from humanoid_gym.scripts.play import play
    from humanoid_gym.scripts.train import EXTRA, train
    from humanoid_gym.utils import runs
    from humanoid_gym.utils.cli import get_args

    cfg = task_registry.env_cfgs["h1_walking"]
    monkeypatch.setattr(cfg.vision, "width", 16)
    monkeypatch.setattr(cfg.vision, "height", 12)
    fast = ["--task=h1_walking", "--num_envs=2", "--device=cpu"]
    run = train(get_args(argv=fast + ["--max_iterations=2", "--vision=rgb"], extra=EXTRA))
    assert {"model_0.pt", "model_1.pt"} <= set(os.listdir(run))
    saved = runs.load_config(run)
    assert saved["env"]["vision"]["groups"] == ["rgb"]  # the run records what it saw
    state = torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["actor_state_dict"]
    assert any(k.startswith("cnns.rgb.") for k in state)

    written = play(get_args(argv=fast + ["--load_run=-1", "--steps=2", "--no_video"], extra=[
        {"name": "--steps", "type": int}, {"name": "--no_video", "action": "store_true"},
        {"name": "--no_export", "action": "store_true"}]))
    session = onnxruntime.InferenceSession(written["onnx"])
    inputs = {i.name: i.shape for i in session.get_inputs()}
    assert set(inputs) == {"obs", "rgb"} and list(inputs["rgb"][1:]) == [3, 12, 16]
