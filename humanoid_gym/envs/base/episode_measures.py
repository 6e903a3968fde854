"""What an episode scored: per-term reward means and the env's Error, as training logs them and
evaluate.py reads them (LeggedRobot's part; the skills and tasks define the Error).
"""

from __future__ import annotations

import torch


class EpisodeMeasures:
    """Mixed into LeggedRobot: the logged means of ended episodes and the evaluation hooks."""

    def _log_episode_sums(self, mask: torch.Tensor, bad: torch.Tensor | None = None) -> None:
        # a world reset as bad (non-finite, overflowed) spent its last steps in a blown-up state: its
        # sums are garbage (one such world once logged a walking Error of 43 m/s among ~1) and stay
        # out of the logged means; Sim/bad_world_resets counts it
        good = ~bad if bad is not None else torch.ones_like(mask)
        if self.episode_sums:  # every term's mean at once, over the (terms, envs) table
            held = self._mean_of_ended("reward", self.episode_sum_table / self.cfg.env.episode_length_s, mask & good)
            for i, name in enumerate(self.episode_sums):
                self.extras["log"][f"Episode_Reward/{name}"] = held[i]
        if type(self).evaluation_error is not EpisodeMeasures.evaluation_error:
            # at each rollout's end, and where an episode ends early (a fall ends the rollout too)
            ended = (self.rollout_boundary() | mask) & good
            self.extras["log"]["Task/error"] = self._mean_of_ended("error", self.evaluation_error(), ended)

    def _mean_of_ended(self, key: str, values: torch.Tensor, ended: torch.Tensor) -> torch.Tensor:
        """Mean of `values` (..., num_envs) over the envs where `ended`, held until more end: rsl_rl
        averages a log value over every step, and a step where nothing ended would otherwise count as
        a zero. The buffer is updated in place so a captured step graph keeps it current."""
        if key not in self._ended_means:
            self._ended_means[key] = torch.zeros(values.shape[:-1], device=self.device)
        held = self._ended_means[key]
        count = ended.sum()
        held.copy_(torch.where(count > 0, (values * ended).sum(dim=-1) / count.clamp(min=1), held))
        return held

    def evaluation_error(self) -> torch.Tensor:
        """(num_envs,) the env's Error now, in its own units (metres, m/s, rad); read by evaluate.py
        at the steps where `rollout_boundary()` is True."""
        raise NotImplementedError(f"{type(self).__name__} defines no evaluation_error()")

    def idle_error(self) -> float | None:
        """The mean Error a policy gets by holding its pose, where that is well above what the skill
        should reach (stepping: feet kept at home); the stop rule's plateau does not count evaluations
        at or above it. None: no such level."""
        return None

    def evaluation_step_errors(self) -> dict[str, torch.Tensor]:
        """Errors (num_envs,) of this step that evaluate.py averages over every step beside the
        Error (walking: the reference's per-step velocity errors); none by default."""
        return {}

    def rollout_boundary(self) -> torch.Tensor:
        """(num_envs,) True on the step after which a rollout ends: by default the last step of an
        episode (the next step times out)."""
        return self.episode_length_buf >= self.max_episode_length - 1
