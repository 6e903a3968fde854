"""The baselines' actors (rl/baselines.py) on stand-in skills: each action is its hand-computed
formula, gradients reach only the trainable parts, and every one exports."""

import numpy as np
import pytest
import torch
from helpers import assert_gradients_skip_the_frozen_skills
from tensordict import TensorDict
from test_blend import DIST, GOAL, D, random_skill
from torch.distributions import Normal

from humanoid_gym.rl import baselines
from humanoid_gym.rl.skills import proprio_dim, save_skill
from humanoid_gym.utils.errors import UserError

N = 8
CLAMPS = {"walking": [-2.0, 2.0], "reaching": [-0.5, 0.5]}


@pytest.fixture()
def stand_ins(tmp_path):
    """Walking without a stored std, reaching with one (as a skill file from a run has)."""
    nets = {"walking": random_skill("walking", 3, seed=1), "reaching": random_skill("reaching", 6, seed=2)}
    reaching_std = torch.linspace(0.1, 0.4, D)
    files = {"walking": save_skill(nets["walking"], str(tmp_path / "walking.pt")),
             "reaching": save_skill(nets["reaching"], str(tmp_path / "reaching.pt"), action_std=reaching_std)}
    return files, nets, reaching_std


def make(cls, files, names=("walking", "reaching"), **options):
    torch.manual_seed(3)
    obs = TensorDict({"policy": torch.randn(N, GOAL + proprio_dim(D))}, batch_size=[N])
    skills = {n: {"file": files[n], "clamp": CLAMPS[n]} for n in names}
    actor = cls(obs, {"actor": ["policy"]}, "actor", D, skills=skills, robot="h1", hidden_dims=[64, 32],
                obs_normalization=True, distribution_cfg=DIST, pipeline_options=options)
    actor.mlp.normalizer._mean.normal_(0, 1.0)
    actor.mlp.normalizer._std.uniform_(0.5, 2.0)
    return actor, obs


def high_level_out(actor, obs):
    n = actor.mlp.normalizer
    return actor.mlp.high_level((obs["policy"] - n._mean) / (n._std + 1e-2))


def skill_actions(out, obs, nets, names=("walking", "reaching")):
    """Each skill on its clamped subgoal and the raw proprioception: (n, K, d)."""
    proprio, start, actions = obs["policy"][:, GOAL:], 0, []
    for name in names:
        dim = 3 if name == "walking" else 6
        lo, hi = CLAMPS[name]
        actions.append(nets[name](torch.cat((out[:, start : start + dim].clamp(lo, hi), proprio), 1)))
        start += dim
    return torch.stack(actions, 1), start


def test_no_softmax_uses_the_raw_weights(stand_ins):
    files, nets, _ = stand_ins
    actor, obs = make(baselines.NoSoftmaxActorCritic, files)
    with torch.no_grad():
        action = actor(obs)
        out = high_level_out(actor, obs)
        a, start = skill_actions(out, obs, nets)
        raw = out[:, start:].reshape(N, 2, D)
        expected = raw[:, 0] * a[:, 0] + raw[:, 1] * a[:, 1]
    torch.testing.assert_close(action, expected, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(actor.blend_weights, raw)
    assert not torch.allclose(actor.blend_weights.sum(dim=1), torch.ones(N, D), atol=1e-2)  # not normalised
    assert (actor.blend_weights < 0).any()


@pytest.mark.parametrize("training", [False, True])
def test_sequential_uses_exactly_one_skill_per_env_and_step(stand_ins, training):
    files, nets, _ = stand_ins
    actor, obs = make(baselines.SequentialActorCritic, files, temperature=1.0, gumbel_noise=True)
    actor.train(training)
    with torch.no_grad():
        out = high_level_out(actor, obs)
        a, start = skill_actions(out, obs, nets)
    picks = []
    for _ in range(20 if training else 1):
        with torch.no_grad():  # each step's observations come fresh from the env, without a stored pick
            action = actor(obs.exclude(baselines.PICK_GROUP))
        w = actor.blend_weights
        assert torch.equal(w.sum(dim=1), torch.ones(N, D))  # one-hot per env, the same for every joint
        assert torch.equal((w[:, :, 0] == 1).sum(dim=1), torch.ones(N, dtype=torch.long))
        pick = w[:, :, 0].argmax(dim=1)
        torch.testing.assert_close(action, a[torch.arange(N), pick], rtol=1e-5, atol=1e-6)  # only it acts
        picks.append(pick)
    if training:  # Gumbel noise explores the pick
        assert len({tuple(p.tolist()) for p in picks}) > 1
    else:  # eval: the argmax of the selection logits
        assert torch.equal(picks[0], out[:, start:].argmax(dim=1))


def test_sequential_ppo_scores_the_pick_the_rollout_made(stand_ins):
    files, _, _ = stand_ins
    actor, obs = make(baselines.SequentialActorCritic, files)
    actor.train()
    assert actor.transition_groups == {baselines.PICK_GROUP: 2}
    rollout_obs = obs.exclude(baselines.PICK_GROUP)
    with torch.no_grad():  # PPO.act: the rollout's forward stores its pick in the observations
        actions = actor(rollout_obs, stochastic_output=True)
        log_p = actor.get_output_log_prob(actions)
    pick = rollout_obs[baselines.PICK_GROUP]
    assert torch.equal(pick, actor.blend_weights[:, :, 0]) and torch.equal(pick.sum(dim=1), torch.ones(N))
    repicked = 0
    for seed in range(10):  # PPO.update's forwards on the stored batch: new noise, the same pick and log-prob
        torch.manual_seed(100 + seed)
        with torch.no_grad():
            actor(rollout_obs.clone(), stochastic_output=True)
            torch.testing.assert_close(actor.blend_weights[:, :, 0], pick)
            torch.testing.assert_close(actor.get_output_log_prob(actions), log_p)
            torch.manual_seed(100 + seed)
            actor(rollout_obs.exclude(baselines.PICK_GROUP), stochastic_output=True)  # as before the fix
            repicked += int(not torch.equal(actor.blend_weights[:, :, 0], pick))
    assert repicked > 0  # fresh noise would have scored another skill's Gaussian for some env


def test_the_rollout_storage_keeps_sequential_picks(stand_ins, tmp_path, monkeypatch):
    """Through rsl_rl's own PPO.act / storage / mini-batches: the stored pick is the rollout's."""
    from types import SimpleNamespace

    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.rl.methods import apply_method
    from humanoid_gym.utils import task_registry

    files, _, _ = stand_ins
    env_cfg, train_cfg = task_registry.get_cfgs("h1_buttonpress")
    apply_method(train_cfg, "h1_buttonpress", "sequential", None)
    train_cfg.policy.skills = {n: {"file": files[n], "clamp": CLAMPS[n]} for n in ("walking", "reaching")}
    env, _ = task_registry.make_env("h1_buttonpress", SimpleNamespace(num_envs=2, device="cpu", seed=0), env_cfg)
    runner, _ = task_registry.make_alg_runner(env, "h1_buttonpress", train_cfg=train_cfg, log_root=None)
    alg, obs = runner.alg, env.get_observations()
    alg.train_mode()
    with torch.inference_mode():
        alg.act(obs)
    picked = alg.actor.blend_weights[:, :, 0].clone()
    obs, rewards, dones, extras = env.step(alg.transition.actions)
    with torch.inference_mode():
        alg.process_env_step(obs, rewards, dones, extras)
    torch.testing.assert_close(alg.storage.observations[baselines.PICK_GROUP][0], picked)
    batch = next(alg.storage.mini_batch_generator(1, 1))
    assert baselines.PICK_GROUP in batch.observations.keys()


def test_sequential_pick_is_trained_through_the_straight_through_gradient(stand_ins):
    files, _, _ = stand_ins
    actor, obs = make(baselines.SequentialActorCritic, files)
    actor.train()
    actor(obs, stochastic_output=True).sum()
    (-actor.get_output_log_prob(torch.zeros(N, D)).mean()).backward()
    last = actor.mlp.high_level[-1]
    assert last.weight.grad[-2:].abs().sum() > 0  # the two selection logits get gradient


def test_mcp_is_the_closed_form_weighted_product_of_the_skill_gaussians(stand_ins):
    files, nets, reaching_std = stand_ins
    actor, obs = make(baselines.MCPActorCritic, files, skill_std=0.3, max_std=1.0)
    # walking has no stored std: the configured one; reaching: the learned one its file stores
    torch.testing.assert_close(actor.mlp.skill_std, torch.stack((torch.full((D,), 0.3), reaching_std)))
    with torch.no_grad():
        out = high_level_out(actor, obs)
        a, start = skill_actions(out, obs, nets)
        w = torch.sigmoid(out[:, start:])
        s = actor.mlp.skill_std
        precision = w[:, 0, None] / s[0] ** 2 + w[:, 1, None] / s[1] ** 2
        mean = (w[:, 0, None] * a[:, 0] / s[0] ** 2 + w[:, 1, None] * a[:, 1] / s[1] ** 2) / precision
        std = precision.rsqrt()
        torch.manual_seed(0)
        sample = actor(obs, stochastic_output=True)
    assert actor.mlp.high_level[-1].out_features == 9 + 2  # subgoals + one scalar weight per skill
    torch.testing.assert_close(actor.output_mean, mean, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(actor.output_std, std, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(actor(obs), mean, rtol=1e-5, atol=1e-6)
    # PPO's log-prob is the product's: log N(x; mean, std), which differs from
    # sum_i w_i log N(x; a_i, s_i) by a constant (the product's normaliser), whatever x is
    with torch.no_grad():
        actor(obs, stochastic_output=True)
        for x in (sample, torch.zeros(N, D), sample + 0.3):
            log_p = actor.get_output_log_prob(x)
            torch.testing.assert_close(log_p, Normal(mean, std).log_prob(x).sum(-1), rtol=1e-5, atol=1e-4)
        offsets = [actor.get_output_log_prob(x) - sum(w[:, i, None] * Normal(a[:, i], s[i]).log_prob(x)
                                                      for i in range(2)).sum(-1)
                   for x in (sample, torch.zeros(N, D), sample + 0.3)]
    torch.testing.assert_close(offsets[0], offsets[1], rtol=1e-4, atol=1e-3)
    torch.testing.assert_close(offsets[0], offsets[2], rtol=1e-4, atol=1e-3)
    assert not any(k.startswith("distribution.") for k in actor.state_dict())  # no separate learned std


def test_hb_acts_with_the_reaching_policy_on_the_high_levels_goal(stand_ins):
    files, nets, _ = stand_ins
    actor, obs = make(baselines.HBActorCritic, files, names=("reaching",))
    assert actor.mlp.high_level[-1].out_features == 6  # only the reaching goal
    with torch.no_grad():
        out = high_level_out(actor, obs)
        expected = nets["reaching"](torch.cat((out.clamp(-0.5, 0.5), obs["policy"][:, GOAL:]), 1))
        torch.testing.assert_close(actor(obs), expected, rtol=1e-5, atol=1e-6)
    with pytest.raises(UserError, match="hb: the low level is one two-hand reaching policy"):
        make(baselines.HBActorCritic, files, names=("walking",))


CASES = [(baselines.NoSoftmaxActorCritic, ("walking", "reaching"), {}),
         (baselines.SequentialActorCritic, ("walking", "reaching"), {"temperature": 0.5}),
         (baselines.MCPActorCritic, ("walking", "reaching"), {"skill_std": 0.3}),
         (baselines.HBActorCritic, ("reaching",), {})]


@pytest.mark.parametrize("cls,names,options", CASES, ids=[c[0].__name__ for c in CASES])
def test_gradients_reach_only_the_trainable_parts(stand_ins, cls, names, options):
    files, _, _ = stand_ins
    actor, obs = make(cls, files, names, **options)
    assert "high_level" in assert_gradients_skip_the_frozen_skills(actor, obs, N, D)


@pytest.mark.parametrize("cls,names,options", CASES, ids=[c[0].__name__ for c in CASES])
def test_every_baseline_exports_to_torchscript_and_onnx(stand_ins, tmp_path, cls, names, options):
    import onnxruntime

    from humanoid_gym.rl.export import export_onnx

    files, _, _ = stand_ins
    actor, obs = make(cls, files, names, **options)
    actor.eval()
    with torch.no_grad():
        expected = actor(obs)
    torch.jit.script(actor.as_jit()).save(str(tmp_path / "p.pt"))
    jit = torch.jit.load(str(tmp_path / "p.pt"))
    torch.testing.assert_close(jit(obs["policy"]), expected, rtol=1e-5, atol=1e-5)
    session = onnxruntime.InferenceSession(export_onnx(actor.as_onnx(), str(tmp_path / "p.onnx")))
    out = session.run(None, {"obs": obs["policy"][:1].numpy()})[0]
    np.testing.assert_allclose(out[0], expected[0].numpy(), rtol=1e-4, atol=1e-4)
