"""BlendActorCritic and frozen skills: the blend formula, clamps, gradients, loading checks, export."""

import os

import numpy as np
import pytest
import torch
import yaml
from helpers import assert_gradients_skip_the_frozen_skills
from tensordict import TensorDict

from humanoid_gym.rl.blend import BlendActorCritic
from humanoid_gym.rl.skills import FrozenSkill, load_skill, proprio_dim, read_skill, resolve_skills, save_skill, write_skill_file
from humanoid_gym.utils.errors import UserError

D = 19  # H1
GOAL = 6  # a FarReach-like task goal
DIST = {"class_name": "GaussianDistribution", "init_std": 1.0, "std_type": "scalar"}


def random_skill(skill, goal_dim, robot="h1", num_actions=D, seed=0, normalise=True):
    torch.manual_seed(seed)
    arch = {"skill": skill, "robot": robot, "num_actions": num_actions, "goal_dim": goal_dim,
            "obs_dim": goal_dim + proprio_dim(num_actions), "hidden_dims": [32, 16], "activation": "elu",
            "obs_normalization": normalise}
    net = FrozenSkill(arch)
    for p in net.parameters():
        p.data.normal_(0, 0.3)
    if normalise:  # non-trivial statistics: a skill must be fed raw observations through its own normaliser
        net.normalizer._mean.normal_(0, 0.5)
        net.normalizer._std.uniform_(0.5, 2.0)
    return net


@pytest.fixture()
def skill_files(tmp_path):
    walking, reaching = random_skill("walking", 3, seed=1), random_skill("reaching", 6, seed=2)
    files = {"walking": save_skill(walking, str(tmp_path / "walking.pt")),
             "reaching": save_skill(reaching, str(tmp_path / "reaching.pt"))}
    return files, {"walking": walking, "reaching": reaching}


def make_actor(files, clamps=None, obs_normalization=True, n=8):
    clamps = clamps or {"walking": [-2.0, 2.0], "reaching": [-0.5, 0.5]}
    obs = TensorDict({"policy": torch.randn(n, GOAL + proprio_dim(D))}, batch_size=[n])
    skills = {name: {"file": path, "clamp": clamps[name]} for name, path in files.items()}
    actor = BlendActorCritic(obs, {"actor": ["policy"]}, "actor", D, skills=skills, robot="h1",
                             hidden_dims=[64, 32], obs_normalization=obs_normalization, distribution_cfg=DIST)
    return actor, obs


def test_blended_action_is_the_softmax_weighted_sum_of_skill_actions(skill_files):
    files, nets = skill_files
    actor, obs = make_actor(files)
    # give the high-level normaliser statistics too: it must not leak into the skills' input
    actor.mlp.normalizer._mean.normal_(0, 1.0)
    actor.mlp.normalizer._std.uniform_(0.5, 2.0)
    x = obs["policy"]
    with torch.no_grad():
        action = actor(obs)
        out = actor.mlp.high_level((x - actor.mlp.normalizer._mean) / (actor.mlp.normalizer._std + 1e-2))
        sub_w = out[:, :3].clamp(-2, 2)
        sub_r = out[:, 3:9].clamp(-0.5, 0.5)
        logits = out[:, 9:].reshape(-1, 2, D)
        w = torch.exp(logits) / torch.exp(logits).sum(dim=1, keepdim=True)
        proprio = x[:, GOAL:]
        a_w = nets["walking"](torch.cat((sub_w, proprio), 1))
        a_r = nets["reaching"](torch.cat((sub_r, proprio), 1))
        expected = w[:, 0] * a_w + w[:, 1] * a_r
    assert actor.skill_names == ["walking", "reaching"]
    torch.testing.assert_close(action, expected, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(actor.blend_weights, w)
    torch.testing.assert_close(actor.blend_weights.sum(dim=1), torch.ones(8, D))
    # a sample is drawn around the blended mean with the learned std
    torch.manual_seed(0)
    sample = actor(obs, stochastic_output=True)
    torch.testing.assert_close(actor.output_mean, expected, rtol=1e-5, atol=1e-6)
    assert not torch.allclose(sample, expected)


def test_subgoals_are_clamped_to_each_skill_range(skill_files):
    files, _ = skill_files
    actor, obs = make_actor(files, clamps={"walking": [-2.0, 2.0], "reaching": [[-0.1] * 6, [0.3] * 6]})
    last = actor.mlp.high_level[-1]
    with torch.no_grad():
        last.weight.zero_()
        last.bias[:9] = torch.tensor([5.0, -5.0, 1.0, 9.0, -9.0, 0.2, 9.0, -9.0, 0.0])
    seen = []
    handle = actor.mlp.skills[1].register_forward_pre_hook(lambda m, inp: seen.append(inp[0][:, :6].clone()))
    with torch.no_grad():
        actor(obs)
    handle.remove()
    torch.testing.assert_close(actor.subgoals[0], torch.tensor([2.0, -2.0, 1.0, 0.3, -0.1, 0.2, 0.3, -0.1, 0.0]))
    torch.testing.assert_close(seen[0][0], torch.tensor([0.3, -0.1, 0.2, 0.3, -0.1, 0.0]))


def test_gradients_reach_only_the_high_level_net(skill_files):
    files, _ = skill_files
    actor, obs = make_actor(files)
    assert "high_level" in assert_gradients_skip_the_frozen_skills(actor, obs, 8, D)
    # normaliser statistics: the high-level branch learns them, the skills' stay frozen
    before = [s.normalizer._mean.clone() for s in actor.mlp.skills]
    actor.update_normalization(TensorDict({"policy": 3 + torch.randn(64, obs["policy"].shape[1])}, batch_size=[64]))
    assert actor.mlp.normalizer._mean.mean() > 1.0
    for s, m in zip(actor.mlp.skills, before):
        assert torch.equal(s.normalizer._mean, m)


def test_skills_are_saved_inside_the_actor_state(skill_files):
    files, nets = skill_files
    actor, obs = make_actor(files)
    state = actor.state_dict()
    assert any(k.startswith("mlp.skills.0.mlp.") for k in state)
    # a second actor built from the architectures alone (no files) acts identically after loading
    for path in files.values():
        os.remove(path)
    entries = {name: {"clamp": [-1, 1], "arch": dict(net.arch), "weights": None} for name, net in nets.items()}
    entries["walking"]["clamp"], entries["reaching"]["clamp"] = [-2.0, 2.0], [-0.5, 0.5]
    rebuilt = BlendActorCritic(obs, {"actor": ["policy"]}, "actor", D, skills=entries, robot="h1",
                               hidden_dims=[64, 32], obs_normalization=True, distribution_cfg=DIST)
    assert not torch.allclose(rebuilt(obs), actor(obs))
    rebuilt.load_state_dict(state)
    torch.testing.assert_close(rebuilt(obs), actor(obs))


def test_export_contains_the_whole_blended_pipeline(skill_files, tmp_path):
    import onnxruntime

    from humanoid_gym.rl.export import export_onnx

    files, _ = skill_files
    actor, obs = make_actor(files)
    actor.mlp.normalizer._mean.normal_(0, 1.0)
    actor.eval()
    with torch.no_grad():
        expected = actor(obs)
    torch.jit.script(actor.as_jit()).save(str(tmp_path / "p.pt"))  # what rsl_rl's export_policy_to_jit does
    jit = torch.jit.load(str(tmp_path / "p.pt"))
    torch.testing.assert_close(jit(obs["policy"]), expected, rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(jit.blend_weights(obs["policy"]), actor.blend_weights, rtol=1e-5, atol=1e-5)
    session = onnxruntime.InferenceSession(export_onnx(actor.as_onnx(), str(tmp_path / "p.onnx")))
    out = session.run(None, {"obs": obs["policy"][:1].numpy()})[0]
    np.testing.assert_allclose(out[0], expected[0].numpy(), rtol=1e-4, atol=1e-4)


def test_a_walking_skill_with_the_gait_clock_is_fed_the_task_clock(tmp_path):
    """A walking skill whose goal is [command | sin, cos] gets the high level's 3-D subgoal and the
    observation's gait_clock group, whichever place that group has among the actor's groups; its
    export takes the groups concatenated in the same order."""
    import onnxruntime

    from humanoid_gym.rl.export import export_onnx

    walking, reaching = random_skill("walking", 5, seed=3), random_skill("reaching", 6, seed=4)
    files = {"walking": save_skill(walking, str(tmp_path / "w.pt")), "reaching": save_skill(reaching, str(tmp_path / "r.pt"))}
    skills = {name: {"file": path, "clamp": [-0.5, 0.5]} for name, path in files.items()}
    n = 6
    angle = torch.rand(n) * 6.28
    obs = TensorDict({"policy": torch.randn(n, GOAL + proprio_dim(D)), "points": torch.randn(n, 4),
                      "gait_clock": torch.stack((torch.sin(angle), torch.cos(angle)), 1)}, batch_size=[n])
    actor = BlendActorCritic(obs, {"actor": ["policy", "points", "gait_clock"]}, "actor", D, skills=skills, robot="h1",
                             hidden_dims=[32], obs_normalization=False, distribution_cfg=DIST)
    actor.eval()
    x = torch.cat((obs["policy"], obs["points"], obs["gait_clock"]), 1)
    with torch.no_grad():
        action = actor(obs)
        out = actor.mlp.high_level(x)
        assert out.shape[1] == 3 + 6 + 2 * D  # the clock is not a subgoal
        proprio = obs["policy"][:, GOAL:]
        a_w = walking(torch.cat((out[:, :3].clamp(-0.5, 0.5), obs["gait_clock"], proprio), 1))
        a_r = reaching(torch.cat((out[:, 3:9].clamp(-0.5, 0.5), proprio), 1))
        w = torch.softmax(out[:, 9:].reshape(-1, 2, D), dim=1)
    torch.testing.assert_close(action, w[:, 0] * a_w + w[:, 1] * a_r, rtol=1e-5, atol=1e-6)
    session = onnxruntime.InferenceSession(export_onnx(actor.as_onnx(), str(tmp_path / "p.onnx")))
    np.testing.assert_allclose(session.run(None, {"obs": x[:1].numpy()})[0][0], action[0].numpy(), rtol=1e-4, atol=1e-4)
    # without the group the actor cannot feed the clock, and says so
    with pytest.raises(UserError, match="take the gait clock: the actor's observation groups need 'gait_clock'"):
        BlendActorCritic(obs, {"actor": ["policy"]}, "actor", D, skills=skills, robot="h1", hidden_dims=[32],
                         distribution_cfg=DIST)


def test_loading_checks_name_the_numbers_that_differ(tmp_path):
    g1_walking = save_skill(random_skill("walking", 3, robot="g1", num_actions=21), str(tmp_path / "g1.pt"))
    with pytest.raises(UserError, match=r"robot 'g1' \(expected 'h1'\), num_actions 21 \(expected 19\)"):
        resolve_skills({"walking": {"file": g1_walking, "clamp": [-2, 2]}}, "h1", D)
    old_reaching = save_skill(random_skill("reaching", 14), str(tmp_path / "r14.pt"))
    with pytest.raises(UserError, match=r"goal_dim 14 \(expected 6\)"):
        resolve_skills({"reaching": {"file": old_reaching, "clamp": [-1, 1]}}, "h1", D)
    odd_walking = save_skill(random_skill("walking", 4), str(tmp_path / "w4.pt"))  # neither with nor without the clock
    with pytest.raises(UserError, match=r"goal_dim 4 \(expected 3 or 5\)"):
        resolve_skills({"walking": {"file": odd_walking, "clamp": [-2, 2]}}, "h1", D)
    with pytest.raises(UserError, match=r"skill file missing: .*nowhere\.pt; train it .*--task=h1_walking"):
        resolve_skills({"walking": {"file": str(tmp_path / "nowhere.pt"), "clamp": [-2, 2]}}, "h1", D)
    with pytest.raises(UserError, match="unknown skill 'flying'"):
        resolve_skills({"flying": {"clamp": [-1, 1]}}, "h1", D)


def test_a_skill_loads_from_a_training_run_and_converts_to_a_skill_file(tmp_path, logs_root):
    """An rsl_rl 5 run (model_<it>.pt + config.yaml) -> FrozenSkill -> shipped-format file, same actions."""
    from rsl_rl.models import MLPModel

    obs_dim = 3 + proprio_dim(D)
    obs = TensorDict({"policy": torch.randn(16, obs_dim)}, batch_size=[16])
    model = MLPModel(obs, {"actor": ["policy"]}, "actor", D, hidden_dims=[32, 16], activation="elu",
                     obs_normalization=True, distribution_cfg=DIST)
    model.train()
    model.update_normalization(TensorDict({"policy": 2 + 3 * torch.randn(256, obs_dim)}, batch_size=[256]))
    run = logs_root / "h1_walking" / "2026-01-01_00-00-00"
    run.mkdir(parents=True)
    torch.save({"actor_state_dict": model.state_dict(), "iter": 7}, run / "model_7.pt")
    config = {"task": "h1_walking", "env": {"asset": {"name": "h1"}},
              "train": {"policy": {"actor_class_name": "MLPModel", "activation": "elu", "actor_obs_normalization": True}}}
    (run / "config.yaml").write_text(yaml.safe_dump(config))

    entries = resolve_skills({"walking": {"run": "h1_walking/2026-01-01_00-00-00", "clamp": [-2, 2]}}, "h1", D)
    skill = load_skill("walking", entries["walking"], "h1", D)
    assert entries["walking"]["arch"]["hidden_dims"] == [32, 16]
    with torch.no_grad():
        expected = model(obs)
    torch.testing.assert_close(skill(obs["policy"]), expected)

    out = write_skill_file(str(run), out=str(tmp_path / "walking.pt"))
    before = (tmp_path / "walking.pt").read_bytes()
    with pytest.raises(UserError, match=r"walking.pt exists \(trained from .*model_7.pt\): add --replace"):
        write_skill_file(str(run), out=out)  # a skill file is never overwritten silently
    assert (tmp_path / "walking.pt").read_bytes() == before
    assert write_skill_file(str(run), out=out, replace=True) == out
    # the record names the run, not this machine's disk (the logs here lie outside the project)
    assert torch.load(out, weights_only=False)["source"] == os.path.join("h1_walking", "2026-01-01_00-00-00", "model_7.pt")
    arch, state = read_skill(out, "walking")
    assert arch["robot"] == "h1" and arch["goal_dim"] == 3 and arch["obs_normalization"]
    shipped = load_skill("walking", {"arch": arch, "weights": out}, "h1", D)
    torch.testing.assert_close(shipped(obs["policy"]), expected)
    with pytest.raises(UserError, match="trained task 'h1_walking', not 'h1_reaching'"):
        resolve_skills({"reaching": {"run": str(run), "clamp": [-1, 1]}}, "h1", D)
