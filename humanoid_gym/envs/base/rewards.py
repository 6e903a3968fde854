"""The reward machinery and the regularisers every env shares (legged_gym / SkillBlender definitions).

`cfg.rewards.scales.<name>` switches on `_reward_<name>()` (legged_gym's convention), scaled by the
policy dt; a subclass adds its own terms as methods of the same name. Each term's docstring states
its formula.
"""

from __future__ import annotations

import torch


class RewardTerms:
    """Mixed into LeggedRobot: the scaled sum, its per-term episode sums, and the shared terms."""

    @staticmethod
    def kernel(delta: torch.Tensor, k: float = 4.0) -> torch.Tensor:
        """exp(−k · mean |Δ|) over every dimension but the first: the reference's goal kernel."""
        return torch.exp(-k * delta.abs().flatten(1).mean(dim=1))

    def _prepare_rewards(self) -> None:
        self.reward_functions = {}
        for name in self.reward_scales:
            fn = getattr(self, f"_reward_{name}", None)
            if fn is None:
                raise AttributeError(f"{type(self).__name__} has a scale for '{name}' but no _reward_{name}()")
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

    def _reward_torques(self):
        """sum(tau^2) over actuators: torque penalty (negative scale)."""
        return torch.sum(self.torques**2, dim=1)

    def _reward_dof_vel(self):
        """sum(dq^2) over joints: joint velocity penalty (negative scale)."""
        return torch.sum(self.dof_vel**2, dim=1)

    def _reward_dof_acc(self):
        """sum(((dq_last - dq) / dt)^2) over joints: joint acceleration penalty (negative scale)."""
        return torch.sum(((self.last_dof_vel - self.dof_vel) / self.dt) ** 2, dim=1)

    def _reward_orientation(self):
        """0.5 * (exp(-10 * (|roll| + |pitch|)) + exp(-20 * |projected_gravity_xy|)): base kept upright."""
        roll_pitch = torch.abs(self.base_euler[:, :2]).sum(dim=1)
        return 0.5 * (torch.exp(-10.0 * roll_pitch) + torch.exp(-20.0 * torch.norm(self.projected_gravity[:, :2], dim=1)))

    def _reward_collision(self):
        """count of penalized_bodies with contact force |F| > 0.1 (0 if none): penalty (negative scale)."""
        if len(self.penalized_bodies) == 0:
            return torch.zeros(self.num_envs, device=self.device)
        forces = torch.norm(self.contact_forces[:, self.penalized_bodies], dim=-1)
        return (forces > 0.1).float().sum(dim=1)

    def _reward_action_smoothness(self):
        """sum((a - a_1)^2) + sum((a - 2*a_1 + a_2)^2) + 0.05 * sum(|a|): penalty (negative scale)."""
        a, a1, a2 = self.actions, self.last_actions, self.last_last_actions
        return (
            torch.sum((a - a1) ** 2, dim=1)
            + torch.sum((a - 2 * a1 + a2) ** 2, dim=1)
            + 0.05 * torch.sum(torch.abs(a), dim=1)
        )

    def _reward_base_acc(self):
        """exp(-3 * |root_vel_last - root_vel|), the 6-D free-joint velocity: small base acceleration."""
        return torch.exp(-3.0 * torch.norm(self.last_root_vel - self.root_vel, dim=1))

    def _reward_feet_distance(self):
        """0.5*(exp(-100|clamp(d-min_feet_dist,-0.5,0)|) + exp(-100|clamp(d-max_feet_dist,0,0.5)|)), d: feet xy."""
        d = torch.norm(self.foot_pos[:, 0, :2] - self.foot_pos[:, 1, :2], dim=1)
        r = self.cfg.rewards
        low = torch.exp(-100 * torch.abs(torch.clamp(d - r.min_feet_dist, -0.5, 0.0)))
        high = torch.exp(-100 * torch.abs(torch.clamp(d - r.max_feet_dist, 0.0, 0.5)))
        return 0.5 * (low + high)

    def _reward_feet_contact_forces(self):
        """sum over feet of clamp(|F| - max_contact_force, 0, 400): excess force penalty (negative scale)."""
        forces = torch.norm(self.contact_forces[:, self.foot_bodies], dim=-1)
        return torch.clamp(forces - self.cfg.rewards.max_contact_force, 0.0, 400.0).sum(dim=1)

    def _reward_default_joint_pos(self):
        """exp(-100 * clamp(|dq_hip_L| + |dq_hip_R| - 0.1, 0, 50)) - 0.01 * |dq|; dq_hip: hip yaw/roll q - q0."""
        dq = self.dof_pos - self.default_dof_pos
        hips = dq[:, self.hip_yaw_roll_idx]
        left = self.hip_yaw_roll_left
        y = torch.norm(hips * left, dim=1) + torch.norm(hips * ~left, dim=1)
        return torch.exp(-100 * torch.clamp(y - 0.1, 0, 50)) - 0.01 * torch.norm(dq, dim=1)

    def _reward_upper_body_pos(self):
        """exp(-4 * mean|q - q_default|) over rewards.upper_body_joint_groups (kernel): upper body at default."""
        idx = self.upper_body_idx
        return self.kernel(self.dof_pos[:, idx] - self.default_dof_pos[idx])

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
