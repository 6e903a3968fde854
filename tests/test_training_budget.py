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
        plateau_patience_env_steps = 1  # the second evaluation ends it, unless it improved...
        plateau_significance = 1e9  # ...which nothing after the first evaluation counts as
        min_env_steps = 0  # (squatting's own budget would keep this short run going)
        idle_floor_env_steps = 0  # (a random policy's falls would hold the clock)


class FixedBudgetPPO(EvaluateEveryIterationPPO):
    class runner(EvaluateEveryIterationPPO.runner):
        stop_rule = "none"


def test_plateau_patience_is_counted_in_env_steps_whatever_the_evaluation_spacing():
    """128 worlds evaluate ~100x as often per env-step as 16,384: the same patience in env-steps."""
    for spacing in (3_072, 393_216):  # 100 iterations x 24 steps at 128 and at 16,384 worlds
        rule = StopRule(patience_env_steps=10_000_000)
        steps = [spacing * k for k in range(1, 10_000_000 // spacing + 3)]
        verdicts = [rule.update(0.1, env_steps=n) for n in steps]
        stopped = steps[next(i for i, v in enumerate(verdicts) if v is not None)]
        assert stopped - steps[0] >= 10_000_000 > stopped - steps[0] - spacing  # the first evaluation past it
        assert "plateaued at 0.1" in verdicts[steps.index(stopped)]


def test_an_improvement_must_exceed_two_standard_errors_of_the_evaluation():
    """BoxPush's 20-rollout mean has a standard error of ~0.011 m: 0.100 -> 0.097 is noise, 0.070 is not."""
    rule = StopRule(patience_env_steps=100)
    assert rule.update(0.100, env_steps=0, sem=0.011) is None
    assert rule.update(0.097, env_steps=60, sem=0.011) is None  # within the noise: the clock runs on
    assert rule.best == 0.100 and rule.best_env_steps == 0
    assert "plateaued at 0.097" in rule.update(0.099, env_steps=100, sem=0.011)
    rule = StopRule(patience_env_steps=100)
    assert rule.update(0.100, env_steps=0, sem=0.011) is None
    assert rule.update(0.070, env_steps=60, sem=0.011) is None and rule.best_env_steps == 60
    assert rule.update(0.069, env_steps=100, sem=0.011) is None  # 40 env-steps since the improvement
    assert rule.update(math.nan, env_steps=160) is not None  # no completed rollout: no improvement


def test_evaluations_at_the_idle_level_hold_the_clock_until_the_floor():
    """PackageLift at its untouched level (0.466) is a run that has not started: not stopped before
    the floor, and stopped after it if it never leaves that level."""
    rule = StopRule(patience_env_steps=100, idle_error=0.466, idle_floor_env_steps=1_000)
    assert all(rule.update(0.466 + d, env_steps=n, sem=0.019) is None
               for d, n in zip((0.0, -0.02, 0.01, -0.03) * 5, range(50, 1_000, 50)))
    assert rule.update(0.46, env_steps=1_000, sem=0.019) is None  # from the floor the clock runs (from 950)
    assert "plateaued" in rule.update(0.46, env_steps=1_050, sem=0.019)
    # an evaluation below the idle level by more than two standard errors has started: it counts
    started = StopRule(patience_env_steps=100, idle_error=0.466, idle_floor_env_steps=1_000)
    assert started.update(0.40, env_steps=50, sem=0.019) is None
    assert "plateaued" in started.update(0.40, env_steps=150, sem=0.019)


def test_evaluations_in_which_most_rollouts_fell_hold_the_clock_until_the_floor():
    rule = StopRule(patience_env_steps=100, idle_floor_env_steps=10_000)
    assert all(rule.update(0.534, fall_fraction=1.0, env_steps=n) is None for n in range(100, 10_000, 100))
    assert "plateaued" in rule.update(0.534, fall_fraction=1.0, env_steps=10_000)  # at the floor
    half = StopRule(patience_env_steps=100, idle_floor_env_steps=10_000)
    assert half.update(0.534, fall_fraction=1.0, env_steps=100) is None
    assert half.update(0.534, fall_fraction=0.5, env_steps=150) is None  # half or fewer fell: it counts
    assert "plateaued" in half.update(0.534, fall_fraction=0.5, env_steps=200)


def test_plateau_waits_for_the_minimum_budget_of_env_steps():
    rule = StopRule(patience_env_steps=1, min_env_steps=1_000_000)
    assert rule.update(0.1, env_steps=100_000) is None
    assert all(rule.update(0.1, env_steps=k * 100_000) is None for k in range(2, 10))
    assert "plateaued" in rule.update(0.1, env_steps=1_000_000)


def test_the_stop_rule_state_survives_a_resume():
    """The best, its env-steps and the clock travel in the checkpoint: a resumed chunk does not
    start its patience afresh from a new best."""
    rule = StopRule(patience_env_steps=1_000, threshold=0.05, threshold_evaluations=3)
    for error, n in ((0.3, 100), (0.1, 200), (0.04, 300), (0.099, 400)):
        rule.update(error, env_steps=n, sem=0.001)
    resumed = StopRule(patience_env_steps=1_000, threshold=0.05, threshold_evaluations=3)
    resumed.load_state_dict(rule.state_dict())
    assert (resumed.best, resumed.best_env_steps, resumed.clock_from) == (0.04, 300, 300)
    assert "plateaued at 0.04" in resumed.update(0.05, env_steps=1_300, sem=0.001)


def test_skills_state_their_minimum_budget():
    budgets = {t: task_registry.get_cfgs(t)[1].runner.min_env_steps for t in
               ("h1_walking", "h1_stepping", "h1_reaching", "h1_squatting", "h1_buttonpress")}
    assert all(budgets[t] >= 1_000_000 for t in budgets)


def test_threshold_rule_needs_k_evaluations_in_a_row_under_the_threshold():
    rule = StopRule(patience_env_steps=10**9, threshold=0.1, threshold_evaluations=3)
    assert [rule.update(e) for e in (0.5, 0.09, 0.2, 0.09, 0.08)] == [None] * 5  # the 0.2 broke the run of three
    assert "under the threshold 0.1 for 3 evaluations" in rule.update(0.07)
    skill = StopRule(patience_env_steps=10**9, threshold=0.1, threshold_evaluations=None)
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
    # the stop rule's best and its env-steps are in the checkpoint; a resume judges on from them, so
    # its first evaluation (no improvement on the carried best) ends it at once
    assert torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["infos"]["stop_rule"]["best_env_steps"] == 96
    resumed = train(get_args(argv=["--task=h1_squatting_eval_stop", "--num_envs=4", "--device=cpu", "--max_iterations=5",
                                   "--resume", f"--load_run={os.path.basename(run)}"]))
    assert "stopped at iteration 2 (288 env-steps): evaluation Error plateaued" in capsys.readouterr().out
    assert sorted(f for f in os.listdir(resumed) if f.startswith("model_")) == ["model_2.pt"]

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


def test_every_task_has_an_idle_level_and_an_untouched_box_is_it():
    """Tasks measure their idle level by doing nothing (the default pose held, objects untouched):
    BoxPush's untouched box scores its distance to the goal, not a success."""
    from types import SimpleNamespace

    from humanoid_gym.envs.tasks.task_env import TaskEnv
    from humanoid_gym.evaluation.evaluator import Evaluator
    from humanoid_gym.evaluation.protocol import evaluation_config

    tasks = [n for n in task_registry.task_names() if issubclass(task_registry.get_task_class(n), TaskEnv)]
    assert len(tasks) >= 24 and all(task_registry.get_task_class(n).idle_by_doing_nothing for n in tasks)
    cfg, _ = task_registry.get_cfgs("h1_boxpush")
    evaluation_config(cfg, "paper")
    cfg.sim.backend = "mujoco"
    env, _ = task_registry.make_env("h1_boxpush", SimpleNamespace(num_envs=2, device="cpu", seed=1), cfg)
    idle = Evaluator(env, rollouts=2).idle_error()
    assert math.isfinite(idle) and idle > cfg.evaluation.success_threshold


class KeepTheBestPPO(EvaluateEveryIterationPPO):
    class runner(EvaluateEveryIterationPPO.runner):
        save_interval = 1000  # rsl_rl itself saves only the first and the last
        plateau_significance = 0.0  # every lower Error is an improvement
        plateau_patience_env_steps = 10**9


def test_each_improving_evaluation_keeps_its_checkpoint(tmp_path):
    """A task's best evaluation falls between save_interval's checkpoints (H1 PackageLift's 0.069 m at
    3,799 was lost between 3,500 and 4,000): every significant improvement saves its policy."""
    from types import SimpleNamespace

    task_registry.register("h1_squatting_keep_best", SquattingEnv, ShortSquattingCfg(), KeepTheBestPPO())
    env, _ = task_registry.make_env("h1_squatting_keep_best", SimpleNamespace(num_envs=4, device="cpu", seed=3))
    runner, _ = task_registry.make_alg_runner(env, "h1_squatting_keep_best", log_dir=str(tmp_path))
    runner.learn(6)
    best, improving = math.inf, set()
    for it, summary in runner.evaluations:
        if summary["error_mean"] < best:
            best, improving = summary["error_mean"], improving | {it}
    saved = {int(f[6:-3]) for f in os.listdir(tmp_path) if f.startswith("model_") and f.endswith(".pt")}
    assert improving <= saved and len(improving) >= 1
    assert saved - improving <= {0, 5}  # beside them only rsl_rl's first and last


def test_the_in_training_evaluation_env_steps_eagerly_beside_a_captured_training_env():
    # a second captured step graph in the process faulted on the GPU (docs/gpu.md, illegal memory access
    # at the first evaluation); the training env keeps its graph
    from types import SimpleNamespace

    task_registry.register("h1_squatting_eval_eager", SquattingEnv, ShortSquattingCfg(), EvaluateEveryIterationPPO())
    env, _ = task_registry.make_env("h1_squatting_eval_eager", SimpleNamespace(num_envs=2, device="cpu", seed=0))
    from humanoid_gym.run import make_evaluator

    evaluator, _ = make_evaluator(env, task_registry.get_cfgs("h1_squatting_eval_eager")[1])
    assert env.cfg.sim.capture_env_step is True
    assert evaluator.env.cfg.sim.capture_env_step is False and evaluator.env.num_envs == 2
