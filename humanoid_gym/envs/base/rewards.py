"""The reward machinery: the scaled sum of the terms `cfg.rewards.scales` switches on, and their
per-term episode sums.

A scale `<name>` (scaled by the policy dt) switches on the env's `_reward_<name>()` method where it
has one (legged_gym's convention: a user's subclass adds or replaces a term so), else the function
of that name in the env's table (`reward_table()`: the `reward_terms` of each class it is made of;
envs/base/reward_terms.py holds the shared ones), each a function of (state, cfg).
"""

from __future__ import annotations

import functools
from typing import ClassVar

import torch

from humanoid_gym.envs.base import reward_terms as shared


class RewardTerms:
    """Mixed into LeggedRobot: the scaled sum, its per-term episode sums, and the table of terms."""

    # each class's own terms; an env's table is theirs over its bases (reward_table)
    reward_terms: ClassVar[dict[str, shared.RewardTerm]] = shared.SHARED_TERMS
    kernel = staticmethod(shared.kernel)

    @classmethod
    def reward_table(cls) -> dict[str, shared.RewardTerm]:
        """Scale name -> term function: the `reward_terms` of every class this env is made of, a
        subclass's entry over its base's."""
        table: dict[str, shared.RewardTerm] = {}
        for klass in reversed(cls.__mro__):
            table.update(vars(klass).get("reward_terms", {}))
        return table

    def _prepare_rewards(self) -> None:
        self.reward_functions = {}
        table = self.reward_table()
        for name in self.reward_scales:
            fn = getattr(self, f"_reward_{name}", None)
            if fn is None and name in table:
                fn = functools.partial(table[name], self, self.cfg)
            if fn is None:
                raise AttributeError(f"{type(self).__name__} has a scale for '{name}' but no _reward_{name}() "
                                     "and no such entry in its reward_terms")
            self.reward_functions[name] = fn
        names = list(self.reward_functions)
        self._reward_scale_column = torch.tensor([self.reward_scales[n] for n in names], device=self.device)[:, None]
        # one (terms, envs) table: a step adds every term at once and a reset logs and zeroes them at
        # once (a few kernels, not three per term); episode_sums[name] are its rows (views)
        self.episode_sum_table = torch.zeros(len(names), self.num_envs, device=self.device)
        self.episode_sums = {name: self.episode_sum_table[i] for i, name in enumerate(names)}

    def _compute_reward(self, bad: torch.Tensor) -> None:
        """Sum of scaled terms; worlds flagged bad (non-finite, overflowed) get zero."""
        if not self.reward_functions:
            self.rew_buf = torch.zeros(self.num_envs, device=self.device)
            return
        terms = torch.stack([fn().float() for fn in self.reward_functions.values()]) * self._reward_scale_column
        terms = torch.where(bad, 0.0, terms)
        self.episode_sum_table += terms
        self.rew_buf = terms.sum(dim=0)
        if self.cfg.rewards.only_positive_rewards:
            self.rew_buf = torch.clamp(self.rew_buf, min=0.0)

    def _reward_indices(self) -> None:
        """The joint index tensors of the shared terms that are on (built once, with the others)."""
        dev = self.device
        if "default_joint_pos" in self.reward_scales:
            idx = self.joint_group("hip_yaw_roll")
            self.hip_yaw_roll_idx = torch.as_tensor(idx, device=dev)
            self.hip_yaw_roll_left = torch.as_tensor(["left" in self.dof_names[i] for i in idx], device=dev)
        if "upper_body_pos" in self.reward_scales:
            self.upper_body_idx = torch.as_tensor(self._upper_body_joints(), device=dev)

    def _upper_body_joints(self) -> list[int]:
        """The joint groups `rewards.upper_body_joint_groups` names (waist and arms; reaching: waist)."""
        return sorted({i for g in self.cfg.rewards.upper_body_joint_groups for i in self.joint_group(g)})

    def joint_group(self, group: str) -> list[int]:
        """Indices (in dof order) of the joints of `asset.joint_groups[group]`."""
        keys = self.cfg.asset.joint_groups.get(group)
        if keys is None:
            raise KeyError(f"no joint group '{group}' in asset.joint_groups ({', '.join(self.cfg.asset.joint_groups)})")
        return [i for i, n in enumerate(self.dof_names) if any(k in n for k in keys)]
