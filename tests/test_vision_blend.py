"""Vision with blended skills: the blending actor's image encoder (formula, gradients, export), the
camera view beside the scene in play's video, and a 2-iteration h1_farreach run with RGB on stand-in
skills that plays and exports."""

import os
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest
import torch
from helpers import assert_gradients_skip_the_frozen_skills
from tensordict import TensorDict
from test_blend import DIST, GOAL, D, random_skill
from test_task_train_play import stand_in_skill

from humanoid_gym.rl.blend import BlendActorCritic
from humanoid_gym.rl.skills import proprio_dim, save_skill
from humanoid_gym.utils import task_registry
from humanoid_gym.utils.cli import get_args
from humanoid_gym.utils.errors import UserError

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default

CNN = {"output_channels": [8, 8], "kernel_size": [3, 3], "stride": [2, 2], "padding": "zeros",
       "activation": "elu", "flatten": True}
POINTS = 12  # a small flat vision group (as `points`): it joins the high level's input, not the skills'


@pytest.fixture()
def vision_actor(tmp_path):
    nets = {"walking": random_skill("walking", 3, seed=1), "reaching": random_skill("reaching", 6, seed=2)}
    clamps = {"walking": [-2.0, 2.0], "reaching": [-0.5, 0.5]}
    skills = {name: {"file": save_skill(net, str(tmp_path / f"{name}.pt")), "clamp": clamps[name]}
              for name, net in nets.items()}
    n = 6
    torch.manual_seed(3)
    obs = TensorDict({"policy": torch.randn(n, GOAL + proprio_dim(D)), "rgb": torch.rand(n, 3, 12, 16),
                      "depth": torch.rand(n, 1, 12, 16), "points": torch.randn(n, POINTS)}, batch_size=[n])
    actor = BlendActorCritic(obs, {"actor": ["policy", "rgb", "points", "depth"]}, "actor", D, skills=skills,
                             robot="h1", hidden_dims=[64, 32], obs_normalization=True, distribution_cfg=DIST,
                             cnn_cfg=CNN)
    actor.mlp.normalizer._mean.normal_(0, 1.0)
    actor.mlp.normalizer._std.uniform_(0.5, 2.0)
    return actor, obs, nets


def test_blended_action_with_images_is_the_formula_on_the_encoders_features(vision_actor):
    actor, obs, nets = vision_actor
    assert actor.image_groups == ["rgb", "depth"] and actor.obs_groups == ["policy", "points"]
    x = torch.cat((obs["policy"], obs["points"]), dim=1)
    with torch.no_grad():
        action = actor(obs)
        weights = actor.blend_weights
        norm = actor.mlp.normalizer
        features = [actor.mlp.encoders[0](obs["rgb"]), actor.mlp.encoders[1](obs["depth"])]
        out = actor.mlp.high_level(torch.cat([(x - norm._mean) / (norm._std + 1e-2), *features], dim=1))
        sub_w, sub_r = out[:, :3].clamp(-2, 2), out[:, 3:9].clamp(-0.5, 0.5)
        logits = out[:, 9:].reshape(-1, 2, D)
        w = torch.exp(logits) / torch.exp(logits).sum(dim=1, keepdim=True)
        proprio = obs["policy"][:, GOAL:]  # the task observation's tail: not the points after it
        expected = w[:, 0] * nets["walking"](torch.cat((sub_w, proprio), 1)) \
            + w[:, 1] * nets["reaching"](torch.cat((sub_r, proprio), 1))
        # the images do change the action: the encoder is in the loop
        other = obs.clone()
        other["rgb"] = torch.rand_like(obs["rgb"])
        moved = actor(other)
    torch.testing.assert_close(action, expected, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(weights, w)
    assert not torch.allclose(moved, action)


def test_gradients_reach_the_encoders_and_high_level_net_only(vision_actor):
    actor, obs, _ = vision_actor
    assert {"encoders", "high_level"} <= assert_gradients_skip_the_frozen_skills(actor, obs, obs.batch_size[0], D)
    # the normaliser sees the flat groups only
    actor.update_normalization(TensorDict({"policy": 3 + torch.randn(64, obs["policy"].shape[1]),
                                           "points": 3 + torch.randn(64, POINTS)}, batch_size=[64]))
    assert actor.mlp.normalizer._mean.mean() > 1.0


@pytest.mark.parametrize("method", ["NoSoftmaxActorCritic", "SequentialActorCritic", "MCPActorCritic"])
def test_baselines_on_the_pipeline_take_images_too(vision_actor, tmp_path, method):
    import humanoid_gym.rl.baselines as baselines

    _, obs, nets = vision_actor
    skills = {name: {"file": save_skill(net, str(tmp_path / f"{name}.pt")), "clamp": [-1.0, 1.0]}
              for name, net in nets.items()}
    actor = getattr(baselines, method)(obs, {"actor": ["policy", "rgb"]}, "actor", D, skills=skills, robot="h1",
                                       hidden_dims=[32], distribution_cfg=DIST, cnn_cfg=CNN)
    assert len(actor.mlp.encoders) == 1
    assert actor(obs).shape == (obs.batch_size[0], D)


def test_export_takes_the_images_and_equals_the_actor(vision_actor, tmp_path):
    import onnxruntime

    from humanoid_gym.rl.export import export_onnx

    actor, obs, _ = vision_actor
    actor.eval()
    with torch.no_grad():
        expected = actor(obs)
    x, images = torch.cat((obs["policy"], obs["points"]), dim=1), [obs["rgb"], obs["depth"]]
    torch.jit.script(actor.as_jit()).save(str(tmp_path / "p.pt"))
    jit = torch.jit.load(str(tmp_path / "p.pt"))
    torch.testing.assert_close(jit(x, images), expected, rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(jit.blend_weights(x, images), actor.blend_weights, rtol=1e-5, atol=1e-5)
    session = onnxruntime.InferenceSession(export_onnx(actor.as_onnx(), str(tmp_path / "p.onnx")))
    assert [i.name for i in session.get_inputs()] == ["obs", "rgb", "depth"]  # as the ppo path names them
    for row in range(2):
        out = session.run(None, {"obs": x[row:row + 1].numpy(), "rgb": obs["rgb"][row:row + 1].numpy(),
                                 "depth": obs["depth"][row:row + 1].numpy()})[0]
        np.testing.assert_allclose(out[0], expected[row].numpy(), rtol=1e-4, atol=1e-4)


def test_an_encoder_that_shrinks_the_image_to_nothing_is_one_clear_error(vision_actor, tmp_path):
    _, obs, nets = vision_actor
    skills = {"walking": {"file": save_skill(nets["walking"], str(tmp_path / "w.pt")), "clamp": [-2.0, 2.0]}}
    deep = dict(CNN, output_channels=[8] * 6, kernel_size=3, stride=2, padding="none")
    with pytest.raises(UserError, match="shrinks the 16 x 12 'rgb' image to nothing"):
        BlendActorCritic(obs, {"actor": ["policy", "rgb"]}, "actor", D, skills=skills, robot="h1",
                         hidden_dims=[32], distribution_cfg=DIST, cnn_cfg=deep)


def test_the_runner_config_gives_a_blended_actor_the_cnn_and_refuses_others_clearly():
    from humanoid_gym.rl.runner import rsl_rl_config

    env_cfg, train_cfg = task_registry.get_cfgs("h1_farreach")
    env_cfg.vision.groups = ["rgb", "points"]
    fake_env = SimpleNamespace(cfg=env_cfg, num_actions=19)
    train_cfg.policy.skills = {}
    config = rsl_rl_config(train_cfg, fake_env)
    assert config["actor"]["class_name"].endswith(":BlendActorCritic")
    assert config["actor"]["cnn_cfg"] == train_cfg.policy.cnn
    assert config["critic"]["class_name"] == "CNNModel"
    train_cfg.policy.actor_class_name = "RNNModel"  # a model that encodes no images
    with pytest.raises(UserError, match="takes no images"):
        rsl_rl_config(train_cfg, fake_env)


def offscreen_gl() -> bool:
    model = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='0.1'/></worldbody></mujoco>")
    try:
        mujoco.Renderer(model, 8, 8).close()
        return True
    except Exception:
        return False


@pytest.mark.parametrize("groups", [["rgb"], ["depth"]])
def test_the_video_shows_the_camera_view_beside_the_scene(groups):
    if not offscreen_gl():
        pytest.skip(f"no offscreen OpenGL with MUJOCO_GL={os.environ.get('MUJOCO_GL')}")
    from humanoid_gym.sim.render import WorldVideo

    env_cfg, _ = task_registry.get_cfgs("h1_walking")
    env_cfg.env.num_envs = 1
    env_cfg.vision.groups, env_cfg.vision.width, env_cfg.vision.height = groups, 16, 12
    env, _ = task_registry.make_env("h1_walking", SimpleNamespace(device="cpu", seed=0, num_envs=1), env_cfg)
    view = env.vision.view(0)
    assert view.shape == (12, 16, 3) and view.dtype == np.uint8
    if groups == ["depth"]:  # grey: the three channels are the depth image
        assert (view == view[..., :1]).all()
        grey = (env.get_observations()["depth"][0, 0] * 255).round().to(torch.uint8).numpy()
        np.testing.assert_array_equal(view[..., 0], grey)
    video = WorldVideo(env.sim, width=64, height=48)
    video.capture(view)
    frame = video.frames[0]
    assert frame.shape == (48, 64 + 64, 3)  # the camera, upscaled 4x to the scene's height
    np.testing.assert_array_equal(frame[:, 64:], view.repeat(4, axis=0).repeat(4, axis=1))
    video.renderer.close()


def test_two_iterations_of_a_blended_task_with_rgb_train_play_and_export(tmp_path, logs_root, monkeypatch):
    import onnxruntime

    from humanoid_gym.run import load_run
    from humanoid_gym.scripts.play import EXTRA as PLAY_EXTRA
    from humanoid_gym.scripts.play import play
    from humanoid_gym.scripts.train import EXTRA, train
    from humanoid_gym.utils import runs

    walking_file, walking = stand_in_skill("walking", 3, tmp_path / "walking.pt")
    reaching_file, _ = stand_in_skill("reaching", 6, tmp_path / "reaching.pt")
    monkeypatch.setattr(task_registry.train_cfgs["h1_farreach"].policy, "skills",
                        {"walking": {"file": walking_file, "clamp": [-2.0, 2.0]},
                         "reaching": {"file": reaching_file, "clamp": [-0.5, 0.5]}})
    cfg = task_registry.env_cfgs["h1_farreach"]
    monkeypatch.setattr(cfg.vision, "width", 16)
    monkeypatch.setattr(cfg.vision, "height", 12)
    fast = ["--task=h1_farreach", "--num_envs=2", "--device=cpu"]
    run = train(get_args(argv=fast + ["--max_iterations=2", "--vision=rgb"], extra=EXTRA))
    assert os.path.basename(run).endswith("_skillblender_rgb")
    assert runs.load_config(run)["env"]["vision"]["groups"] == ["rgb"]
    first = torch.load(os.path.join(run, "model_0.pt"), weights_only=False)["actor_state_dict"]
    last = torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["actor_state_dict"]
    assert not torch.equal(first["mlp.encoders.0.0.weight"], last["mlp.encoders.0.0.weight"])
    for key, value in walking.state_dict().items():  # frozen: the file's weights, unchanged
        torch.testing.assert_close(last[f"mlp.skills.0.{key}"], value)

    video = [] if offscreen_gl() else ["--no_video"]
    written = play(get_args(argv=fast + ["--load_run=-1", "--steps=2", *video], extra=PLAY_EXTRA))
    if not video:
        assert os.path.getsize(written["video"]) > 0
    session = onnxruntime.InferenceSession(written["onnx"])
    inputs = {i.name: i.shape for i in session.get_inputs()}
    assert set(inputs) == {"obs", "rgb"} and list(inputs["rgb"][1:]) == [3, 12, 16]
    _, env, runner = load_run(get_args(argv=fast + ["--load_run=-1"]), default_num_envs=2)
    obs = env.get_observations()
    with torch.no_grad():
        expected = runner.alg.get_policy()(obs)
    out = session.run(None, {"obs": obs["policy"][:1].numpy(), "rgb": obs["rgb"][:1].numpy()})[0]
    np.testing.assert_allclose(out[0], expected[0].numpy(), rtol=1e-4, atol=1e-4)
    jit = torch.jit.load(written["jit"])
    torch.testing.assert_close(jit(obs["policy"], [obs["rgb"]]), expected, rtol=1e-5, atol=1e-5)
