"""When training stops: judged on the evaluation the README tables report, not on the training log.

Every `runner.eval_interval` iterations the current policy (deterministic actions) runs the paper
protocol on evaluation worlds of its own (`Evaluator`), and the result goes to TensorBoard as
Eval/error, Eval/success_rate, Eval/falls, Eval/diverged. `StopRule` reads those evaluations:

- plateau (skills and tasks): the best Error so far improves when an evaluation is below
  best · (1 − plateau_min_improvement); after `plateau_patience` evaluations in a row without an
  improvement the run stops (its Error has stopped improving); evaluations at or above the env's
  `idle_error()` (the Error of a policy that holds its pose: stepping's feet kept at home) do not
  count, since there learning has not started yet, not stopped, and neither do evaluations in
  which more than half the rollouts fell; and no plateau ends a run before `runner.min_env_steps`
  (each skill's budget, README);
- threshold (tasks, `threshold_evaluations` set): the run stops once that many evaluations in a row
  had a mean Error under the task's paper success threshold.

The training log's Task/error (noise, pushes and randomisation on, sampled actions, 8 s episodes)
never decides. `runner.stop_rule = "none"` trains the fixed budget `max_iterations` (the reference's
way).
"""

from __future__ import annotations

import math

import torch

from humanoid_gym.evaluation.rollouts import run_protocol
from humanoid_gym.evaluation.tables import falls_cell

STOP_RULES = ("evaluation", "none")


class StopRule:
    def __init__(self, plateau_patience: int, plateau_min_improvement: float, threshold: float | None = None,
                 threshold_evaluations: int | None = None, idle_error: float | None = None,
                 min_env_steps: int = 0, max_fall_fraction: float = 0.5) -> None:
        self.plateau_patience = max(int(plateau_patience), 1)
        self.idle_error = idle_error
        self.min_improvement = float(plateau_min_improvement)
        self.threshold = threshold if threshold_evaluations else None
        self.threshold_evaluations = int(threshold_evaluations or 0)
        self.min_env_steps = int(min_env_steps or 0)
        self.max_fall_fraction = float(max_fall_fraction)
        self.best = math.inf
        self.without_improvement = 0
        self.under_threshold = 0

    def not_started(self, error: float, fall_fraction: float) -> bool:
        """An evaluation that says learning has not started yet, so it cannot have stopped: most
        rollouts fell, or the Error is no better than holding the pose (the env's idle_error())."""
        if fall_fraction > self.max_fall_fraction:
            return True
        return math.isfinite(error) and self.idle_error is not None and error >= self.idle_error

    def update(self, error: float, fall_fraction: float = 0.0, env_steps: int | None = None) -> str | None:
        """One evaluation's mean Error, the fraction of its rollouts that fell and the env-steps
        trained so far; the reason to stop now, or None. A NaN Error (no rollout completed) counts
        as no improvement and not under the threshold. The plateau may end a run only after
        `min_env_steps` (None: the budget is not known, so it is taken as met)."""
        first = math.isinf(self.best)  # (inf x 0 would be NaN)
        if math.isfinite(error) and (first or error < self.best * (1.0 - self.min_improvement)):
            self.best, self.without_improvement = error, 0
        else:
            if not self.not_started(error, fall_fraction):
                self.without_improvement += 1
            if error < self.best:  # a small gain still moves the best, not the patience
                self.best = error
        under = self.threshold is not None and error < self.threshold
        self.under_threshold = self.under_threshold + 1 if under else 0
        if self.threshold is not None and self.under_threshold >= self.threshold_evaluations:
            return (f"evaluation Error under the threshold {self.threshold:g} for "
                    f"{self.threshold_evaluations} evaluations in a row")
        budget_met = env_steps is None or env_steps >= self.min_env_steps
        if self.without_improvement >= self.plateau_patience and budget_met:
            return (f"evaluation Error plateaued at {self.best:.4g} (no {self.min_improvement:.0%} improvement "
                    f"in {self.plateau_patience} evaluations)")
        return None


class Evaluator:
    """The paper protocol on `env` (built with the protocol's overrides): every call resets all its
    worlds and collects `rollouts` rollouts with `policy` (rollouts.run_protocol), returning their summary."""

    def __init__(self, env, rollouts: int) -> None:
        self.env, self.rollouts = env, rollouts

    def __call__(self, policy) -> dict:
        env = self.env
        env.reset_envs(torch.ones(env.num_envs, dtype=torch.bool, device=env.device))
        return run_protocol(env, policy, self.rollouts, "paper", report=False)[1]


class PeriodicEvaluation:
    """The step both learners (rl/runner.Runner, rl/dreamer.DreamerV3Runner) take after each
    iteration's log: every `interval` iterations the paper-protocol evaluation of the current policy
    with `evaluator`, logged (Eval/* in the learner's writer, a console line), and `stop_rule`'s
    verdict. One learn() is one `start()`; after it `evaluations` holds (iteration, summary) of each
    evaluation, `stopped_at` the iteration after which the rule ended it (None: it did not) and
    `stop_reason` why. Without an evaluator it does nothing (runner.stop_rule "none", or an env that
    has no Error)."""

    def __init__(self, evaluator: Evaluator | None, stop_rule: StopRule | None, interval: int) -> None:
        self.evaluator, self.stop_rule, self.interval = evaluator, stop_rule, max(int(interval), 1)
        self.start()

    def start(self) -> None:
        self.evaluations: list[tuple[int, dict]] = []
        self.stopped_at: int | None = None
        self.stop_reason: str | None = None

    def due(self, it: int) -> bool:
        return self.evaluator is not None and (it + 1) % self.interval == 0

    def after_iteration(self, it: int, policy, writer, env_steps: int | None = None, agree=None) -> bool:
        """After iteration `it` (`env_steps` trained): evaluate `policy()` (a callable that makes the
        inference policy) when due; True when the stop rule ends the run here. `agree(stop)`, if
        given, turns this process's verdict into every process's (a distributed run's rank 0 decides)."""
        if not self.due(it):
            return False
        result = self.evaluator(policy())
        if writer is not None:
            for key in ("error_mean", "success_rate", "falls", "diverged"):
                writer.add_scalar(f"Eval/{key.removesuffix('_mean')}", result[key], it)
            if env_steps is not None:  # a run's chunks may differ in worlds: tools/plot_eval.py's x-axis
                writer.add_scalar("Eval/env_steps", float(env_steps), it)
        print(f"evaluation at iteration {it}: Error {result['error_mean']:.4g}, success "
              f"{result['success_rate']:.0%}, falls {falls_cell(result)}", flush=True)
        self.evaluations.append((it, result))
        falls = result["falls"] / max(result["rollouts"], 1)
        reason = self.stop_rule.update(result["error_mean"], falls, env_steps) if self.stop_rule is not None else None
        stop = agree(reason is not None) if agree is not None else reason is not None
        if stop:
            self.stopped_at, self.stop_reason = it, reason
        return stop

    def stopped_line(self, env_steps: int) -> str:
        return f"stopped at iteration {self.stopped_at} ({env_steps:,} env-steps): {self.stop_reason}"


class EvaluatedLearner:
    """Mixed into a learner that holds a PeriodicEvaluation as `periodic`: its last learn()'s verdict."""

    periodic: PeriodicEvaluation

    @property
    def stopped_at(self) -> int | None:
        """The iteration after which the stop rule ended the last learn() (None: it did not)."""
        return self.periodic.stopped_at

    @property
    def stop_reason(self) -> str | None:
        return self.periodic.stop_reason

    @property
    def evaluations(self) -> list[tuple[int, dict]]:
        """(iteration, evaluation/rollouts.summarize dict) of each evaluation of the last learn()."""
        return self.periodic.evaluations
