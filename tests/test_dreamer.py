"""DreamerV3 (--method=dreamerv3, rl/dreamer.py) on the CPU: a few hundred env-steps of a small
model on h1_buttonpress (states) and h1_boxpush (64x48 RGB), through train.py, evaluate.py and
play.py as a user runs them."""

import os

import pytest
import torch

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default

pytest.importorskip("sheeprl", reason="the dreamer extra: pip install -e '.[dreamer]'")

from humanoid_gym.rl import methods  # noqa: E402
from humanoid_gym.utils.cli import get_args  # noqa: E402
from tests.helpers import run_script  # noqa: E402

WORLDS = 4
STEPS = 8  # env steps of every world an iteration
ITERATIONS = 8  # 8 x 8 x 4 = 256 env-steps, the first 32 random


class SmallDreamerV3Cfg(methods.DreamerV3Cfg):
    """The published recipe at a size a 2-core CPU trains in seconds."""

    class options(methods.DreamerV3Cfg.options):
        batch_size = 2
        sequence_length = 8
        learning_starts = 32
        sheeprl_overrides = [
            "algo.dense_units=32", "algo.mlp_layers=1", "algo.world_model.recurrent_model.recurrent_state_size=32",
            "algo.world_model.transition_model.hidden_size=32", "algo.world_model.representation_model.hidden_size=32",
            "algo.world_model.discrete_size=4", "algo.world_model.stochastic_size=4",
            "algo.world_model.encoder.cnn_channels_multiplier=4", "algo.critic.bins=15",
            "algo.world_model.reward_model.bins=15", "algo.world_model.optimizer.lr=1e-3"]


class ActionLog:
    """Wraps an env's step: the actions every step got."""

    def __init__(self, env) -> None:
        self.env, self.actions = env, []
        self._step = env.step
        env.step = self

    def __call__(self, actions):
        self.actions.append(actions.detach().clone())
        return self._step(actions)


@pytest.fixture(scope="module", params=[("h1_buttonpress", None), ("h1_boxpush", "rgb")], ids=["states", "rgb"])
def dreamer_run(request, tmp_path_factory):
    """(task, run folder, runner, the actions the env got) of a short DreamerV3 run."""
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym import registry
    from humanoid_gym import run as run_module
    from humanoid_gym.scripts.train import EXTRA, train

    task, vision = request.param
    made = {}
    build = run_module.build_runner

    def keep(env, train_cfg, *args, **kwargs):
        made["runner"], made["log"] = build(env, train_cfg, *args, **kwargs), ActionLog(env)
        return made["runner"]

    logs = str(tmp_path_factory.mktemp("dreamer") / "logs")
    argv = [f"--task={task}", "--method=dreamerv3", f"--num_envs={WORLDS}", "--device=cpu",
            f"--max_iterations={ITERATIONS}", *([f"--vision={vision}"] if vision else [])]
    with pytest.MonkeyPatch.context() as patch:  # undone after training: later rebuilds read config.yaml alone
        patch.setenv("HUMANOID_GYM_LOGS", logs)
        patch.setitem(methods.METHODS, "dreamerv3", SmallDreamerV3Cfg)
        patch.setattr(registry.task_registry.train_cfgs[task].runner, "num_steps_per_env", STEPS)
        patch.setattr(run_module, "build_runner", keep)
        run = train(get_args(argv=argv, extra=EXTRA))
    yield task, run, made["runner"], made["log"].actions


def test_a_dreamer_run_is_recorded_like_the_others(dreamer_run):
    from humanoid_gym.utils import runs

    task, run, runner, _ = dreamer_run
    assert "dreamerv3" in os.path.basename(run)
    saved = runs.load_config(run)
    assert saved["train"]["method"]["name"] == "dreamerv3"
    assert saved["train"]["method"]["options"]["batch_size"] == 2  # the recipe the run trained with
    assert saved["env"]["env"]["final_observations"] is True
    assert any(f.startswith("events.out.tfevents") for f in os.listdir(run))
    assert any(f.endswith(".diff") for f in os.listdir(os.path.join(run, "git")))  # the commit it ran, as PPO's
    assert runs.checkpoints(run)[-1][0] == ITERATIONS - 1
    assert runner.env_steps == WORLDS * STEPS * ITERATIONS
    assert runner.gradient_steps > 0  # the replay ratio's steps after the random ones


def test_the_actor_s_actions_reach_the_env_with_its_shape_and_bounds(dreamer_run):
    _, _, runner, actions = dreamer_run
    bound = runner.options.action_bound
    assert len(actions) == STEPS * ITERATIONS
    for a in actions:
        assert a.shape == (WORLDS, runner.env.num_actions) and torch.isfinite(a).all()
        assert a.abs().max() <= bound + 1e-5
    random, learned = actions[0], actions[-1]  # uniform over the box, then the actor's (not constant)
    assert random.abs().max() > 0.3 * bound and learned.std() > 0


def test_the_world_model_loss_falls_on_a_fixed_batch(dreamer_run):
    _, _, runner, _ = dreamer_run
    batch = runner.sample_batch()
    losses = [runner.world_model_step(batch) for _ in range(30)]
    assert sum(losses[-5:]) < 0.9 * sum(losses[:5]), losses


def test_a_dreamer_run_evaluates_plays_exports_and_resumes(dreamer_run, monkeypatch, capsys):
    task, run, _, _ = dreamer_run
    monkeypatch.setenv("HUMANOID_GYM_LOGS", os.path.dirname(os.path.dirname(run)))
    name = os.path.basename(run)
    code, out, err = run_script("evaluate", f"--task={task}", f"--load_run={name}", "--rollouts=2",
                                "--num_envs=2", "--device=cpu", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert "dreamerv3" in out and "| " in out  # the table names the method
    code, out, err = run_script("play", f"--task={task}", f"--load_run={name}", "--steps=5", "--no_video",
                                "--device=cpu", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    exported = os.path.join(run, "exported")
    assert {f"model_{ITERATIONS - 1}_policy.pt", f"model_{ITERATIONS - 1}_policy.onnx"} <= set(os.listdir(exported))
    code, out, err = run_script("train", f"--task={task}", "--resume", f"--load_run={name}", "--max_iterations=1",
                                f"--num_envs={WORLDS}", "--device=cpu", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert f"at iteration {ITERATIONS}" in out


def test_the_exported_onnx_step_matches_the_torch_policy(dreamer_run):
    onnxruntime = pytest.importorskip("onnxruntime")
    from humanoid_gym.rl.export import export_onnx
    from humanoid_gym.sim2sim import OnnxPolicy

    task, run, runner, _ = dreamer_run
    if runner.cnn_keys:
        pytest.skip("sim2sim's ONNX runner feeds the policy group only (vision runs stay in MuJoCo Warp)")
    path = export_onnx(runner.exportable_policy(), os.path.join(run, "check.onnx"))
    assert [i.name for i in onnxruntime.InferenceSession(path).get_inputs()][-4:] == \
        ["is_first", "recurrent_state", "stochastic_state", "prev_action"]
    torch_policy, onnx_policy = runner.get_inference_policy(), OnnxPolicy(path)
    env = runner.env
    with torch.inference_mode():
        obs = env.get_observations()
        for _ in range(4):  # the recurrent state carries over between steps in both
            a = torch_policy(obs)
            assert torch.allclose(a, onnx_policy(obs), atol=1e-4)
            obs, _, dones, _ = env.step(a)
            torch_policy.reset(dones)
            onnx_policy.reset(dones)


def test_dreamer_trains_skills_too_and_other_methods_still_refuse_them():
    from humanoid_gym.registry import task_registry
    from humanoid_gym.run import run_folder_name
    from humanoid_gym.utils.errors import UserError

    env_cfg, train_cfg = task_registry.get_cfgs("h1_reaching", method="dreamerv3")
    assert env_cfg.env.num_envs == 16 and env_cfg.env.final_observations  # the paper's 16 worlds
    assert run_folder_name(env_cfg, train_cfg).startswith("dreamerv3")
    with pytest.raises(UserError, match="ppo or dreamerv3"):
        task_registry.get_cfgs("h1_reaching", method="mcp")


def test_a_run_that_ends_before_its_first_gradient_step_says_so(tmp_path, monkeypatch, capsys):
    from humanoid_gym import registry
    from humanoid_gym.scripts.train import EXTRA, train

    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(tmp_path / "logs"))
    monkeypatch.setitem(methods.METHODS, "dreamerv3", SmallDreamerV3Cfg)
    monkeypatch.setattr(registry.task_registry.train_cfgs["h1_buttonpress"].runner, "num_steps_per_env", STEPS)
    train(get_args(argv=["--task=h1_buttonpress", "--method=dreamerv3", f"--num_envs={WORLDS}", "--device=cpu",
                         "--max_iterations=1"], extra=EXTRA))
    out = capsys.readouterr().out
    # 1 x 8 x 4 = 32 env-steps: the replay buffer is full only at the end, too late for a gradient step
    assert "note: no gradient step yet: DreamerV3 trains from 32 env-steps on" in out
