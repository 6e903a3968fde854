"""runner.stop_at_threshold / stop_at_error: training ends once the logged Task/error is below the stop level."""

import os

from humanoid_gym.envs.catalog import H1SquattingCfg, H1SquattingCfgPPO
from humanoid_gym.envs.skills.squatting import SquattingEnv
from humanoid_gym.registry import stop_level
from humanoid_gym.utils.cli import get_args
from humanoid_gym.utils import task_registry


class ShortSquattingCfg(H1SquattingCfg):
    class env(H1SquattingCfg.env):
        episode_length_s = 0.24  # every iteration (24 steps per env) ends episodes


class StopEarlyPPO(H1SquattingCfgPPO):
    class runner(H1SquattingCfgPPO.runner):
        stop_at_error = 100.0  # any Error is below it
        stop_patience = 3


class NoStopPPO(StopEarlyPPO):
    class runner(StopEarlyPPO.runner):
        stop_at_error = None
        stop_at_threshold = False


def test_the_stop_level_is_the_threshold_by_default_or_a_number_or_none():
    env_cfg, train_cfg = task_registry.get_cfgs("h1_reaching")
    assert stop_level(train_cfg, env_cfg) == 0.05
    assert stop_level(StopEarlyPPO(), env_cfg) == 100.0
    assert stop_level(NoStopPPO(), env_cfg) is None


def test_training_stops_once_the_error_has_stayed_below_the_stop_level(logs_root):
    from humanoid_gym.scripts.train import train

    task_registry.register("h1_squatting_stop_early", SquattingEnv, ShortSquattingCfg(), StopEarlyPPO())
    task_registry.register("h1_squatting_no_stop", SquattingEnv, ShortSquattingCfg(), NoStopPPO())
    run = train(get_args(argv=["--task=h1_squatting_stop_early", "--num_envs=4", "--device=cpu", "--max_iterations=20"]))
    checkpoints = sorted(f for f in os.listdir(run) if f.startswith("model_"))
    assert checkpoints == ["model_0.pt", "model_2.pt"]  # stopped after its 3rd iteration, saved there
    run = train(get_args(argv=["--task=h1_squatting_no_stop", "--num_envs=4", "--device=cpu", "--max_iterations=4"]))
    assert "model_3.pt" in os.listdir(run)


def test_the_stop_returns_from_learn_after_saving_and_closes_the_writer_normally(tmp_path, monkeypatch, capsys):
    from types import SimpleNamespace

    from humanoid_gym.rl.logger import CompactLogger

    closed = []
    monkeypatch.setattr(CompactLogger, "stop_logging_writer", lambda self: closed.append("stopped"))
    monkeypatch.setattr(CompactLogger, "abort_logging_writer", lambda self: closed.append("aborted"))
    task_registry.register("h1_squatting_stop_in_learn", SquattingEnv, ShortSquattingCfg(), StopEarlyPPO())
    env, _ = task_registry.make_env("h1_squatting_stop_in_learn", SimpleNamespace(num_envs=4, device="cpu", seed=0))
    runner, _ = task_registry.make_alg_runner(env, "h1_squatting_stop_in_learn", log_dir=str(tmp_path))
    assert runner.learn(20) is None
    assert runner.stopped_at == 2 and runner.current_learning_iteration == 2 and runner.iterations_below == 3
    assert sorted(f for f in os.listdir(tmp_path) if f.startswith("model_")) == ["model_0.pt", "model_2.pt"]
    assert closed == ["stopped"]  # a finished run for the writer, not an aborted one
    assert "stopped after iteration 3: Task/error below 100 for 3 iterations" in capsys.readouterr().out
