"""Rollouts and the paper's metrics: Error and success per rollout, feasibility (Tilt, h, τ, P) over every step.

Pure torch / numpy, no simulator: evaluate.py feeds `RolloutCollector` the env's tensors after each
step; the tests feed it synthetic ones.

- Error: the env's `evaluation_error()` on the last step of a rollout (`rollout_boundary()`),
  success = Error < the env's threshold. A reset that is not a time-out (a fall, or a broken world)
  ends the rollout as a failure. Its Error (the last one before the reset) counts in the Error
  statistics when `falls_in_error` (the paper's protocol: the reference's Error is the last value
  before any reset) and is left out otherwise (the strict protocol); the fall count stands beside it.
  A world the simulator reset as bad (its state left physics: sim/state_bounds.py) ends its rollout
  as a fall that is also counted as `diverged`; its Error and its steps are garbage and count in no
  mean (one such world once scored a package at 4.3e11 m).
- Per-step errors (`env.evaluation_step_errors()`, e.g. walking's |v_x − command| and |v_y − command|):
  mean ± std pooled over every step of the collected rollouts, as the reference's logger printed them.
- Over every step of the collected rollouts: Tilt = mean (|roll| + |pitch|) / 2 [rad], h = mean root
  height [m], τ = mean |joint torque| [N·m], P = mean |τ · q̇| per joint [W] (true mean joint power),
  and P_ref = mean |q̇| · mean |τ|, the product of means the reference implementation reported as
  "power", so numbers can be compared with it.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np
import torch

from humanoid_gym.utils.progress import Progress

STEP_QUANTITIES = ("tilt", "height", "torque", "power", "joint_speed")
STEP_ERROR = "step_error/"  # prefix of a per-step error's sums in Rollout.sums (and of its squares, + "^2")


def step_quantities(base_euler: torch.Tensor, root_height: torch.Tensor, torques: torch.Tensor,
                    dof_vel: torch.Tensor) -> dict[str, torch.Tensor]:
    """Per-env values (n,) of one step: Euler (n, 3), root z (n,), joint torques and velocities (n, d)."""
    return {
        "tilt": 0.5 * (base_euler[:, 0].abs() + base_euler[:, 1].abs()),
        "height": root_height,
        "torque": torques.abs().mean(dim=1),
        "power": (torques * dof_vel).abs().mean(dim=1),
        "joint_speed": dof_vel.abs().mean(dim=1),
    }


@dataclass
class Rollout:
    env: int
    end_step: int  # collector step on which it ended
    error: float
    fell: bool
    steps: int  # steps whose state counts in the feasibility sums
    sums: dict[str, float] = field(default_factory=dict)
    diverged: bool = False  # the simulator reset the world as bad: Error and sums are left out


class RolloutCollector:
    """Cuts each env's stream of steps into rollouts."""

    def __init__(self, num_envs: int, device="cpu", skip_first_rollouts: int = 0, skip_first_steps: int = 0) -> None:
        """Each world's first `skip_first_rollouts` rollouts, and every rollout that ends within the
        first `skip_first_steps` steps, are dropped (counted in `skipped`)."""
        self.num_envs = num_envs
        self.skip_first_rollouts = skip_first_rollouts
        self.skip_first_steps = skip_first_steps
        self.ended = [0] * num_envs  # rollouts ended per world, kept or not
        self.skipped = 0
        self.sums = {k: torch.zeros(num_envs, dtype=torch.float64, device=device) for k in STEP_QUANTITIES}
        self.steps = torch.zeros(num_envs, dtype=torch.long, device=device)
        self.prev_error = torch.zeros(num_envs, dtype=torch.float64, device=device)
        self.rollouts: list[Rollout] = []
        self.step = 0

    def record(self, quantities: dict[str, torch.Tensor], error: torch.Tensor, boundary: torch.Tensor,
               done: torch.Tensor, time_out: torch.Tensor, step_errors: dict[str, torch.Tensor] | None = None,
               diverged: torch.Tensor | None = None) -> None:
        """One env step, with everything read after `env.step()` returned.

        A reset env already shows its next episode, so its step is not counted: a fall ends the
        rollout as failed, a time-out closes a rollout still open (Error of the step before).
        `diverged` (n,): worlds the simulator reset as bad in this step (a fall, marked so)."""
        done, time_out, boundary = done.bool(), time_out.bool(), boundary.bool()
        diverged = torch.zeros_like(done) if diverged is None else diverged.bool() & done
        error = error.to(torch.float64)
        live = ~done
        values = dict(quantities)
        for name, value in (step_errors or {}).items():
            value = value.to(torch.float64)
            values[STEP_ERROR + name], values[STEP_ERROR + name + "^2"] = value, value**2
        for k, value in values.items():
            if k not in self.sums:  # a per-step error's sums start with its first step
                self.sums[k] = torch.zeros_like(self.sums["tilt"])
            self.sums[k] += torch.where(live, value.to(torch.float64), 0.0)
        self.steps += live.long()
        fell = done & ~time_out
        self._close(fell & diverged, self.prev_error, fell=True, diverged=True)
        self._close(fell & ~diverged, self.prev_error, fell=True)
        self._close(live & boundary, error, fell=False)
        self._close(done & time_out & (self.steps > 0), self.prev_error, fell=False)
        self.prev_error = error.clone()
        self.step += 1

    def _close(self, mask: torch.Tensor, error: torch.Tensor, fell: bool, diverged: bool = False) -> None:
        for i in torch.nonzero(mask).flatten().tolist():
            sums = {k: float(total[i]) for k, total in self.sums.items()}
            self.ended[i] += 1
            if self.ended[i] <= self.skip_first_rollouts or self.step < self.skip_first_steps:
                self.skipped += 1
            else:
                self.rollouts.append(Rollout(i, self.step, float(error[i]), fell, int(self.steps[i]), sums, diverged))
            for total in self.sums.values():
                total[i] = 0.0
            self.steps[i] = 0


def run_rollouts(env, policy, rollouts: int, max_steps: int | None = None, skip_first_rollouts: int = 0,
                 skip_first_steps: int = 0, on_step=None, label: str | None = None):
    """Step `env` with `policy` (obs -> actions; its `reset(dones)`, if it has one, after each
    step) until `rollouts` rollouts have ended (after the skipped ones, see RolloutCollector);
    returns them (metrics.Rollout). `on_step(step)`, if given, runs after each env step (a video's
    frame). With a `label`, rollouts that take more than 10 s report their progress."""
    collector = RolloutCollector(env.num_envs, device=env.device, skip_first_rollouts=skip_first_rollouts,
                                 skip_first_steps=skip_first_steps)
    if max_steps is None:  # every env ends a rollout at least once an episode
        per_env = math.ceil(rollouts / env.num_envs) + skip_first_rollouts + 1
        max_steps = skip_first_steps + per_env * env.max_episode_length
    obs = env.get_observations()
    progress = Progress(rollouts, label, unit="rollouts", every_s=15.0, quiet_s=10.0) if label else None
    reset = getattr(policy, "reset", None)  # a recurrent policy (DreamerV3) starts the ended worlds' next episode
    # no_grad, not inference_mode: buffers the env re-creates here must stay usable outside
    with torch.no_grad(), _line_ended_on_interrupt(progress):
        while len(collector.rollouts) < rollouts and collector.step < max_steps:
            obs, _, dones, extras = env.step(policy(obs))
            if reset is not None:
                reset(dones)
            quantities = step_quantities(env.base_euler, env.root_pos[:, 2], env.torques, env.dof_vel)
            collector.record(quantities, env.evaluation_error(), env.rollout_boundary(), dones, extras["time_outs"],
                             env.evaluation_step_errors(), getattr(env, "bad_world_buf", None))
            if on_step is not None:
                on_step(collector.step)
            if progress is not None:
                progress.update(min(len(collector.rollouts), rollouts))
    if progress is not None:
        progress.finish(min(len(collector.rollouts), rollouts))
    return collector.rollouts[:rollouts]


@contextmanager
def _line_ended_on_interrupt(progress):
    """A Ctrl-C in the rollouts ends the in-place progress line, so the shell's prompt starts clean."""
    try:
        yield
    except KeyboardInterrupt:
        if progress is not None:
            progress.end_line()
        raise


def summarize(rollouts: list[Rollout], success_threshold: float | None = None, falls_in_error: bool = False,
              protocol: str = "") -> dict:
    """Error mean ± std (over every rollout if `falls_in_error`, else over those without a fall),
    success rate and falls (all rollouts; a fall always fails), and the feasibility means over every
    step of all rollouts. A diverged rollout is a fall whose Error and steps count in no mean.
    `mean_success`: mean Error < threshold, the paper's success of a run."""
    completed = np.array([r.error for r in rollouts if (falls_in_error or not r.fell) and not r.diverged],
                         dtype=np.float64)
    falls = sum(r.fell for r in rollouts)
    measured = [r for r in rollouts if not r.diverged]
    steps = sum(r.steps for r in measured)
    mean = {k: (sum(r.sums[k] for r in measured) / steps if steps else math.nan) for k in STEP_QUANTITIES}
    if success_threshold is None or not rollouts:
        success = math.nan
    else:
        success = sum((not r.fell) and r.error < success_threshold for r in rollouts) / len(rollouts)
    error_mean = float(completed.mean()) if completed.size else math.nan
    step_errors = {}
    for key in sorted({k for r in rollouts for k in r.sums if k.startswith(STEP_ERROR) and not k.endswith("^2")}):
        total = sum(r.sums.get(key, 0.0) for r in measured)
        squares = sum(r.sums.get(key + "^2", 0.0) for r in measured)
        m = total / steps if steps else math.nan
        step_errors[key.removeprefix(STEP_ERROR)] = (m, math.sqrt(max(squares / steps - m * m, 0.0)) if steps else math.nan)
    return {
        "protocol": protocol,
        "falls_in_error": falls_in_error,
        "rollouts": len(rollouts),
        "falls": falls,
        "diverged": sum(r.diverged for r in rollouts),  # of the falls
        "error_mean": error_mean,
        "error_std": float(completed.std()) if completed.size else math.nan,
        # the standard error of error_mean: the stop rule's measure of an evaluation's noise
        "error_sem": float(completed.std() / math.sqrt(completed.size)) if completed.size else math.nan,
        "success_rate": success,
        "success_threshold": success_threshold,
        "mean_success": (success_threshold is not None and not math.isnan(error_mean) and error_mean < success_threshold),
        "tilt": mean["tilt"],
        "height": mean["height"],
        "torque": mean["torque"],
        "power": mean["power"],
        "power_ref": mean["joint_speed"] * mean["torque"],
        "steps": steps,
        "step_errors": step_errors,  # name -> (mean, std) over every step
    }


def run_protocol(env, policy, rollouts: int, protocol: str = "paper", report: bool = True) -> tuple[list[Rollout], dict]:
    """`rollouts` rollouts of `policy` on `env` under the rules of its config's `evaluation.<protocol>`
    (first rollouts or steps skipped, falls counted in the Error or not) and their summary: what
    evaluate.py and training's periodic evaluation both measure. `report`: progress past 10 s."""
    rules = getattr(env.cfg.evaluation, protocol)
    found = run_rollouts(env, policy, rollouts, skip_first_rollouts=rules.skip_first_rollouts,
                         skip_first_steps=rules.skip_first_steps, label=f"{protocol} protocol" if report else None)
    return found, summarize(found, env.cfg.evaluation.success_threshold, falls_in_error=rules.falls_in_error,
                            protocol=protocol)
