"""When training stops: judged on the evaluation the README tables report, not on the training log.

Every `runner.eval_interval` iterations the current policy (deterministic actions) runs the paper
protocol on evaluation worlds of its own (`Evaluator`), and the result goes to TensorBoard as
Eval/error, Eval/success_rate, Eval/falls, Eval/diverged. `StopRule` reads those evaluations:

- plateau (skills and tasks), counted in env-steps: an evaluation improves on the best when its
  Error is below it by more than `runner.plateau_significance` standard errors of its mean (20
  rollouts are noisy: a fixed relative margin let chance set the best); once
  `runner.plateau_patience_env_steps` have passed without an improvement the run stops, but never
  before `runner.min_env_steps` (each skill's and task's budget). Until
  `runner.idle_floor_env_steps`, evaluations that have not left the env's `idle_error()` (an
  untouched object, a held pose, stepping's feet kept at home) by that many standard errors, or in
  which more than half the rollouts fell, hold the clock: learning has not started there, not
  stopped. The best, its env-steps and the clock are saved in each checkpoint and carried on by a
  resume;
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
    """The stop rule's verdict after each evaluation, counted in env-steps (the same rule at 128 worlds
    as at 16,384) and judged against each evaluation's own noise. Its state (the best evaluation and
    its env-steps) goes into every checkpoint and comes back on a resume (`state_dict`)."""

    def __init__(self, patience_env_steps: int, significance: float = 2.0, threshold: float | None = None,
                 threshold_evaluations: int | None = None, idle_error: float | None = None,
                 min_env_steps: int = 0, idle_floor_env_steps: int = 0, max_fall_fraction: float = 0.5) -> None:
        self.patience_env_steps = max(int(patience_env_steps), 1)
        self.significance = float(significance)
        self.idle_error = idle_error
        self.threshold = threshold if threshold_evaluations else None
        self.threshold_evaluations = int(threshold_evaluations or 0)
        self.min_env_steps = int(min_env_steps or 0)
        self.idle_floor_env_steps = int(idle_floor_env_steps or 0)
        self.max_fall_fraction = float(max_fall_fraction)
        self.best = math.inf  # the last significant improvement's Error
        self.best_env_steps: int | None = None
        self.lowest = math.inf  # the lowest Error seen, significant or not (the stop line names it)
        self.clock_from = 0  # [env-steps] where the patience's clock last started
        self.under_threshold = 0
        self.improved = False  # the last evaluation was a significant improvement (its checkpoint is kept)

    def state_dict(self) -> dict:
        return {"best": self.best, "best_env_steps": self.best_env_steps, "lowest": self.lowest,
                "clock_from": self.clock_from, "under_threshold": self.under_threshold}

    def load_state_dict(self, state: dict) -> None:
        for key in self.state_dict():
            if key in state:
                setattr(self, key, state[key])

    def not_started(self, error: float, fall_fraction: float, sem: float = 0.0) -> bool:
        """An evaluation that says learning has not started yet: most rollouts fell, or the Error has
        not left the env's idle level (an untouched object, a held pose: idle_error()) by more than
        `significance` standard errors."""
        if fall_fraction > self.max_fall_fraction:
            return True
        return (math.isfinite(error) and self.idle_error is not None
                and error > self.idle_error - self.significance * sem)

    def update(self, error: float, fall_fraction: float = 0.0, env_steps: int = 0, sem: float = 0.0) -> str | None:
        """One evaluation: its mean Error, the fraction of its rollouts that fell, the env-steps trained
        so far and the standard error of its mean; the reason to stop now, or None.

        An improvement is an Error below the best by more than `significance` standard errors; the
        plateau ends the run once `patience_env_steps` passed without one, after `min_env_steps`. Before
        `idle_floor_env_steps`, an evaluation that has not started (not_started) holds the clock. A NaN
        Error (no rollout completed) is no improvement and not under the threshold."""
        env_steps = int(env_steps)
        if math.isfinite(error):
            self.lowest = min(self.lowest, error)
        self.improved = math.isfinite(error) and (math.isinf(self.best) or error < self.best - self.significance * sem)
        if self.improved:
            self.best, self.best_env_steps, self.clock_from = error, env_steps, env_steps
        elif self.not_started(error, fall_fraction, sem) and env_steps < self.idle_floor_env_steps:
            self.clock_from = env_steps
        under = self.threshold is not None and error < self.threshold
        self.under_threshold = self.under_threshold + 1 if under else 0
        if self.threshold is not None and self.under_threshold >= self.threshold_evaluations:
            return (f"evaluation Error under the threshold {self.threshold:g} for "
                    f"{self.threshold_evaluations} evaluations in a row")
        if env_steps - self.clock_from >= self.patience_env_steps and env_steps >= self.min_env_steps:
            since = f"since {self.best:.4g} at {self.best_env_steps:,}" if self.best_env_steps is not None else ""
            return (f"evaluation Error plateaued at {self.lowest:.4g} (no improvement beyond {self.significance:g} "
                    f"standard errors in {env_steps - self.clock_from:,} env-steps{', ' + since if since else ''})")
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

    def idle_error(self) -> float | None:
        """The level a policy must leave: the env's own (a held pose, stepping's feet at home), or,
        for an env that says `idle_by_doing_nothing` (tasks), this evaluation of zero actions (the
        default pose held, objects untouched)."""
        return idle_error(self.env, self.rollouts)


def idle_error(env, rollouts: int) -> float | None:
    """`env`'s idle level (Evaluator.idle_error) over `rollouts` rollouts; `env` is reset by it."""
    level = env.idle_error()
    if level is None and getattr(env, "idle_by_doing_nothing", False):
        env.reset_envs(torch.ones(env.num_envs, dtype=torch.bool, device=env.device))
        zeros = torch.zeros(env.num_envs, env.num_actions, device=env.device)
        done, summary = run_protocol(env, lambda obs: zeros, rollouts, "paper", report=False)
        level = summary["error_mean"]
        if not math.isfinite(level) and done:  # every rollout fell (H1 FarReach's zero actions do): their Error
            level = float(sum(r.error for r in done) / len(done))
    return level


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
            if env_steps is not None:  # a run's chunks may differ in worlds: evaluation/curves.py's x-axis
                writer.add_scalar("Eval/env_steps", float(env_steps), it)
        print(f"evaluation at iteration {it}: Error {result['error_mean']:.4g}, success "
              f"{result['success_rate']:.0%}, falls {falls_cell(result)}", flush=True)
        self.evaluations.append((it, result))
        falls = result["falls"] / max(result["rollouts"], 1)
        rule = self.stop_rule
        if writer is not None and rule is not None and rule.idle_error is not None:
            writer.add_scalar("Eval/idle_error", rule.idle_error, it)  # the level the curve must leave
        reason = rule.update(result["error_mean"], falls, env_steps or 0, result.get("error_sem", 0.0)) \
            if rule is not None else None
        stop = agree(reason is not None) if agree is not None else reason is not None
        if stop:
            self.stopped_at, self.stop_reason = it, reason
        return stop

    def checkpoint_infos(self) -> dict:
        """What a checkpoint keeps of the stop rule, so that a resume judges on from the same best."""
        return {"stop_rule": self.stop_rule.state_dict()} if self.stop_rule is not None else {}

    def resume_from(self, infos: dict) -> None:
        """A checkpoint's stop-rule state (none in checkpoints from before it was saved)."""
        state = (infos or {}).get("stop_rule")
        if self.stop_rule is not None and state:
            self.stop_rule.load_state_dict(state)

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
