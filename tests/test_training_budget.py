"""runner.stop_rule: training is judged on periodic paper-protocol evaluations (Eval/* in
TensorBoard) and stops on a plateau, or for tasks under the threshold; "none" trains the budget."""

import glob
import math
import os

import pytest
import torch
import yaml

from humanoid_gym.envs.catalog import H1SquattingCfg, H1SquattingCfgPPO
from humanoid_gym.envs.skills.squatting import SquattingEnv
from humanoid_gym.evaluation.evaluator import StopRule
from humanoid_gym.utils import task_registry
from humanoid_gym.utils.cli import get_args


class ShortSquattingCfg(H1SquattingCfg):
    class env(H1SquattingCfg.env):
        episode_length_s = 0.24  # every iteration (24 steps per env) ends episodes


class EvaluateEveryIterationPPO(H1SquattingCfgPPO):
    class runner(H1SquattingCfgPPO.runner):
        eval_interval = 1
        eval_worlds = 2
        eval_rollouts = 2
        plateau_patience = 1
        plateau_min_improvement = 1.0  # nothing after the first evaluation counts as an improvement
        min_env_steps = 0  # (squatting's own budget would keep this short run going)


class FixedBudgetPPO(EvaluateEveryIterationPPO):
    class runner(EvaluateEveryIterationPPO.runner):
        stop_rule = "none"


def test_plateau_rule_stops_after_patience_evaluations_without_a_relative_improvement():
    rule = StopRule(plateau_patience=3, plateau_min_improvement=0.05)
    # 0.100 -> 0.090 improves (below 0.095); 0.089, 0.088, 0.087 are gains under 5 %: three in a row
    assert [rule.update(e) for e in (0.1, 0.09, 0.089, 0.088)] == [None] * 4
    assert "plateaued at 0.087" in rule.update(0.087)
    rule = StopRule(plateau_patience=2, plateau_min_improvement=0.05)
    assert all(rule.update(0.1 * 0.9 ** k) is None for k in range(20))  # 10 % better every time: never
    assert rule.update(math.nan) is None and rule.update(math.nan) is not None  # no completed rollout twice


def test_plateau_does_not_count_evaluations_at_the_idle_error():
    """Stepping that stands but does not step yet (Error at its feet-at-home level) goes on training."""
    rule = StopRule(plateau_patience=2, plateau_min_improvement=0.05, idle_error=0.08)
    assert all(rule.update(e) is None for e in (0.19, 0.1, 0.094, 0.093, 0.093, 0.094, 0.093, 0.08))
    assert rule.update(0.07) is None and rule.update(0.069) is None  # under it: the patience counts
    assert "plateaued at 0.068" in rule.update(0.068)
    nan = StopRule(plateau_patience=2, plateau_min_improvement=0.05, idle_error=0.08)
    assert nan.update(math.nan) is None and nan.update(math.nan) is not None  # NaN still counts


def test_plateau_does_not_count_evaluations_in_which_most_rollouts_fell():
    """A walking run whose every evaluation falls (Error flat at the fall level) is not stopped."""
    rule = StopRule(plateau_patience=2, plateau_min_improvement=0.05)
    assert all(rule.update(0.534, fall_fraction=1.0) is None for _ in range(50))
    assert rule.update(0.534, fall_fraction=0.5) is None  # half or fewer fell: the patience counts
    assert "plateaued" in rule.update(0.534, fall_fraction=0.0)


def test_plateau_waits_for_the_minimum_budget_of_env_steps():
    rule = StopRule(plateau_patience=1, plateau_min_improvement=0.05, min_env_steps=1_000_000)
    assert rule.update(0.1, env_steps=100_000) is None
    assert all(rule.update(0.1, env_steps=k * 100_000) is None for k in range(2, 10))
    assert "plateaued" in rule.update(0.1, env_steps=1_000_000)


def test_skills_state_their_minimum_budget():
    budgets = {t: task_registry.get_cfgs(t)[1].runner.min_env_steps for t in
               ("h1_walking", "h1_stepping", "h1_reaching", "h1_squatting", "h1_buttonpress")}
    assert all(budgets[t] >= 1_000_000 for t in budgets)


def test_threshold_rule_needs_k_evaluations_in_a_row_under_the_threshold():
    rule = StopRule(plateau_patience=100, plateau_min_improvement=0.05, threshold=0.1, threshold_evaluations=3)
    assert [rule.update(e) for e in (0.5, 0.09, 0.2, 0.09, 0.08)] == [None] * 5  # the 0.2 broke the run of three
    assert "under the threshold 0.1 for 3 evaluations" in rule.update(0.07)
    skill = StopRule(plateau_patience=100, plateau_min_improvement=0.05, threshold=0.1, threshold_evaluations=None)
    assert all(skill.update(e) is None for e in (0.05 * 0.9 ** k for k in range(10)))  # skills: no threshold stop


def test_tasks_stop_on_the_threshold_and_skills_do_not():
    _, skill = task_registry.get_cfgs("h1_reaching")
    _, task = task_registry.get_cfgs("h1_buttonpress")
    assert skill.runner.stop_rule == task.runner.stop_rule == "evaluation"
    assert skill.runner.threshold_evaluations is None and task.runner.threshold_evaluations == 3


def test_training_evaluates_logs_eval_and_stops_on_the_plateau(logs_root, capsys):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    from humanoid_gym.scripts.train import train

    task_registry.register("h1_squatting_eval_stop", SquattingEnv, ShortSquattingCfg(), EvaluateEveryIterationPPO())
    task_registry.register("h1_squatting_budget", SquattingEnv, ShortSquattingCfg(), FixedBudgetPPO())
    run = train(get_args(argv=["--task=h1_squatting_eval_stop", "--num_envs=4", "--device=cpu", "--max_iterations=20"]))
    # evaluations at iterations 0 and 1; the second is no improvement: stop, saved there
    assert sorted(f for f in os.listdir(run) if f.startswith("model_")) == ["model_0.pt", "model_1.pt"]
    out = capsys.readouterr().out
    assert out.count("evaluation at iteration") == 2
    assert "stopped at iteration 1 (192 env-steps): evaluation Error plateaued" in out
    ended = yaml.safe_load(open(os.path.join(run, "config.yaml")))["ended"]
    assert ended["how"].startswith("stopped: evaluation Error plateaued") and ended["env_steps"] == 2 * 4 * 24
    # the checkpoint keeps them too: a resumed run counts on from there, tables report them
    assert torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["infos"]["env_steps"] == 192
    events = EventAccumulator(glob.glob(os.path.join(run, "events.out.tfevents.*"))[0])
    events.Reload()
    errors = [e.value for e in events.Scalars("Eval/error")]
    assert len(errors) == 2 and all(e >= 0 for e in errors)  # squatting's Error: |Δz| in metres
    assert len(events.Scalars("Eval/success_rate")) == 2

    run = train(get_args(argv=["--task=h1_squatting_budget", "--num_envs=4", "--device=cpu", "--max_iterations=4"]))
    assert "model_3.pt" in os.listdir(run)
    assert yaml.safe_load(open(os.path.join(run, "config.yaml")))["ended"]["how"] == "completed"


def test_a_resumed_run_counts_its_env_steps_on(logs_root):
    from humanoid_gym.scripts.train import train

    task_registry.register("h1_squatting_resumed_budget", SquattingEnv, ShortSquattingCfg(), FixedBudgetPPO())
    fast = ["--task=h1_squatting_resumed_budget", "--num_envs=4", "--device=cpu", "--max_iterations=1"]
    first = train(get_args(argv=fast))
    second = train(get_args(argv=fast + ["--resume", f"--load_run={os.path.basename(first)}"]))
    last = max(f for f in os.listdir(second) if f.startswith("model_"))
    assert torch.load(os.path.join(second, last), weights_only=False)["infos"]["env_steps"] == 2 * 4 * 24


def test_the_stop_returns_from_learn_after_saving_and_closes_the_writer_normally(tmp_path, monkeypatch):
    from types import SimpleNamespace

    from rsl_rl.utils.logger import Logger  # what a W&B or Neptune writer is stopped or aborted by

    closed = []
    monkeypatch.setattr(Logger, "stop_logging_writer", lambda self: closed.append("stopped"))
    monkeypatch.setattr(Logger, "abort_logging_writer", lambda self: closed.append("aborted"))
    task_registry.register("h1_squatting_stop_in_learn", SquattingEnv, ShortSquattingCfg(), EvaluateEveryIterationPPO())
    env, _ = task_registry.make_env("h1_squatting_stop_in_learn", SimpleNamespace(num_envs=4, device="cpu", seed=0))
    runner, _ = task_registry.make_alg_runner(env, "h1_squatting_stop_in_learn", log_dir=str(tmp_path))
    assert runner.learn(20) is None
    assert runner.stopped_at == 1 and len(runner.evaluations) == 2
    assert runner.alg.actor.training  # back in training mode after each evaluation
    assert closed == ["stopped"]  # a finished run for the writer, not an aborted one


def test_an_unknown_stop_rule_is_one_clear_error():
    from types import SimpleNamespace

    from humanoid_gym.utils.errors import UserError

    class Typo(EvaluateEveryIterationPPO):
        class runner(EvaluateEveryIterationPPO.runner):
            stop_rule = "plateau"

    task_registry.register("h1_squatting_typo_rule", SquattingEnv, ShortSquattingCfg(), Typo())
    env, _ = task_registry.make_env("h1_squatting_typo_rule", SimpleNamespace(num_envs=2, device="cpu", seed=0))
    with pytest.raises(UserError, match="runner.stop_rule is one of evaluation, none, not 'plateau'"):
        task_registry.make_alg_runner(env, "h1_squatting_typo_rule", log_root=None)
