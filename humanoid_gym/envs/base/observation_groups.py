"""What an env hands its policy and critic: the observation groups (LeggedRobot's part).

`policy` = [goal | proprio] (envs/skills/contract.py), with the training noise when it is on;
`critic` = 3 stacked privileged frames; `gait_clock` = the gait phase clock; the vision groups when
cfg.vision names any. The quantities themselves are pure functions in envs/observations.py.
"""

from __future__ import annotations

import math

import torch
from tensordict import TensorDict

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.base.clock import CLOCK_GROUP


class ObservationGroups:
    """Mixed into LeggedRobot; `_goal_obs()` and `_critic_extras()` are the subclasses' hooks."""

    def proprioception(self) -> torch.Tensor:
        """[q - q_default, dq * 0.05, last action, base angular velocity, projected gravity]: 3d + 6
        (envs/observations.py, which the sim-to-sim runner calls too)."""
        return obs_fn.proprioception(self.dof_pos, self.dof_vel, self.default_dof_pos, self.actions,
                                     self.base_ang_vel, self.projected_gravity, self.cfg.normalization.obs_scales)

    def _proprio_noise_std(self) -> torch.Tensor:
        ns, sc, level = self.cfg.noise.noise_scales, self.cfg.normalization.obs_scales, self.cfg.noise.noise_level
        d = self.num_dofs
        return torch.cat(
            (
                torch.full((d,), ns.dof_pos * sc.dof_pos),
                torch.full((d,), ns.dof_vel * sc.dof_vel),
                torch.zeros(d),
                torch.full((3,), ns.ang_vel * sc.ang_vel),
                torch.full((3,), ns.gravity * sc.gravity),
            )
        ).to(self.device) * level

    def _policy_observation(self, goal: torch.Tensor | None = None, proprio: torch.Tensor | None = None) -> torch.Tensor:
        """[goal | proprio] of the current state, with the training noise when it is on."""
        goal = self._goal_obs() if goal is None else goal
        proprio = self.proprioception() if proprio is None else proprio
        if self.cfg.noise.add_noise:
            proprio = proprio + torch.randn_like(proprio) * self.proprio_noise_std
        return obs_fn.policy_observation(goal, proprio)

    def compute_observations(self) -> None:
        """Every observation group from the named state (legged_gym's name; the last thing a step does)."""
        proprio = self.proprioception()
        goal = self._goal_obs()
        critic_frame = torch.cat(
            (
                goal,
                proprio,
                self.base_lin_vel * self.cfg.normalization.obs_scales.lin_vel,
                self.foot_contact.float(),
                self.friction_coeffs,
                self.added_mass,
                self.push_vel,
                self._critic_extras(),
            ),
            dim=-1,
        )
        self.policy_obs = self._policy_observation(goal, proprio)

        k = self.cfg.env.critic_frame_stack
        if self.critic_history is None:
            self.critic_history = critic_frame[:, None].repeat(1, k, 1)
        else:
            self.critic_history = torch.cat((self.critic_history[:, 1:], critic_frame[:, None]), dim=1)
            # a new episode starts with its history filled by its first frame
            fresh = getattr(self, "_critic_history_reset", None)
            if fresh is not None:
                self.critic_history = torch.where(fresh[:, None, None], critic_frame[:, None], self.critic_history)
                self._critic_history_reset = None
        self.critic_obs = self.critic_history.reshape(self.num_envs, -1)

    def get_observations(self) -> TensorDict:
        return TensorDict(
            {"policy": self.policy_obs.clone(), "critic": self.critic_obs.clone(), CLOCK_GROUP: self.gait_clock(),
             **self._vision_groups()},
            batch_size=[self.num_envs],
            device=self.device,
        )

    def gait_phase(self) -> torch.Tensor:
        """(n,) episode time in gait cycles (rewards.cycle_time): walking's gait reference runs on it."""
        return self.episode_length_buf * self.dt / self.cfg.rewards.cycle_time

    def gait_clock(self) -> torch.Tensor:
        """(n, 2) [sin, cos] of 2 pi gait_phase(): the clock a walking skill with one is fed."""
        phase = 2 * math.pi * self.gait_phase()
        return torch.stack((torch.sin(phase), torch.cos(phase)), dim=1)

    def _vision_groups(self) -> dict:
        """cfg.vision's groups, rendered in the last step (envs/base/vision.py)."""
        return {} if self.vision is None else self.vision.groups()

    @property
    def goal_dim(self) -> int:
        return self._goal_obs().shape[1]

    def _goal_obs(self) -> torch.Tensor:
        """The goal that comes first in the policy observation (relative, heading frame)."""
        return torch.zeros(self.num_envs, 0, device=self.device)

    def _critic_extras(self) -> torch.Tensor:
        return torch.zeros(self.num_envs, 0, device=self.device)
