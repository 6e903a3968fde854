"""Walking: track a commanded base velocity (v_x, v_y, yaw rate), with the humanoid-gym gait shaping.

Goal in the policy observation: the scaled command (v_x * 2, v_y * 2, yaw rate * 1), which is
what the blender feeds as walking's subgoal, then (env.gait_clock) the gait clock
[sin 2 pi phase, cos 2 pi phase] that the gait rewards follow (envs/skills/contract.py).
"""

from __future__ import annotations

import math

import torch

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.skills.skill_env import SkillEnv
from humanoid_gym.envs.skills.walking_config import WalkingCfg, WalkingCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.skills.walking_rewards import WALKING_TERMS
from humanoid_gym.utils.math import wrap_to_pi


class WalkingEnv(SkillEnv):
    cfg: WalkingCfg
    skill = "walking"
    reward_terms = WALKING_TERMS

    def _init_buffers(self) -> None:
        super()._init_buffers()
        n, dev = self.num_envs, self.device
        self.commands = torch.zeros(n, 4, device=dev)  # v_x, v_y, yaw rate, heading
        self.velocity_error_sum = torch.zeros(n, device=dev)  # for evaluation_error()
        self.velocity_error_steps = torch.zeros(n, device=dev)
        self.feet_air_time = torch.zeros(n, 2, device=dev)
        self.feet_height = torch.zeros(n, 2, device=dev)
        self.last_contacts = torch.zeros(n, 2, dtype=torch.bool, device=dev)
        # v_x's range as a tensor: the curriculum widens it inside a captured step
        self.lin_vel_x_range = torch.tensor(self.cfg.commands.ranges.lin_vel_x, dtype=torch.float, device=dev)
        self.global_steps = torch.zeros((), dtype=torch.long, device=dev)
        self._fixed_commands: dict[tuple, torch.Tensor] = {}
        self._tracking_sum = torch.zeros((), device=dev)  # mean tracking of the episodes ended since the last check
        self._tracking_count = torch.zeros((), device=dev)
        self._init_gait_joints()

    def _init_gait_joints(self) -> None:
        """Gait reference joints by name: (hip pitch, knee, ankle pitch) per leg.

        The swing offset of each joint has the sign of its default angle (hip flexes further,
        knee bends further, ankle keeps the foot parallel), so the same rule fits every robot.
        """
        def find(side, key):
            for i, n in enumerate(self.dof_names):
                if side in n and key in n and "roll" not in n:
                    return i
            raise KeyError(f"no {side} {key} joint among {self.dof_names}")

        legs = []
        for side in ("left", "right"):
            legs.append([find(side, "hip_pitch"), find(side, "knee"), find(side, "ankle")])
        self.gait_idx = torch.as_tensor(legs, device=self.device)  # (2 legs, 3 joints)
        sign = torch.sign(self.default_dof_pos[self.gait_idx])
        self.gait_gain = sign * torch.tensor([1.0, 2.0, 1.0], device=self.device)  # hip : knee : ankle = 1 : 2 : 1
        self._command_scale = obs_fn.command_scale(self.cfg.normalization.obs_scales, self.device)

    # ------------------------------------------------------------------------------- commands
    def _resample_commands(self, mask: torch.Tensor) -> None:
        r, n, dev = self.cfg.commands.ranges, self.num_envs, self.device

        def uniform(lo_hi):
            return lo_hi[0] + (lo_hi[1] - lo_hi[0]) * torch.rand(n, device=dev)

        new = torch.stack((uniform(self.lin_vel_x_range), uniform(r.lin_vel_y), uniform(r.ang_vel_yaw), uniform(r.heading)), 1)
        small = torch.norm(new[:, :2], dim=1) <= self.cfg.commands.min_norm_xy
        new[:, :2] *= (~small)[:, None]
        self.commands[:] = torch.where(mask[:, None], new, self.commands)

    def _post_physics_step_callback(self) -> None:
        # velocity error under the command the actions were chosen for, before any resampling
        self.velocity_error_sum += (self.base_lin_vel[:, :2] - self.commands[:, :2]).abs().mean(dim=1)
        self.velocity_error_steps += 1
        interval = max(int(round(self.cfg.commands.resampling_time / self.dt)), 1)
        self._resample_commands((self.episode_length_buf % interval) == 0)
        self._apply_fixed_command(torch.ones_like(self.reset_buf))
        if self.cfg.commands.heading_command:
            err = wrap_to_pi(self.commands[:, 3] - self.heading)
            lo, hi = self.cfg.commands.heading_yaw_clip or self.cfg.commands.ranges.ang_vel_yaw
            self.commands[:, 2] = torch.clamp(0.5 * err, lo, hi)
        self.global_steps += 1
        super()._post_physics_step_callback()

    def idle_error(self) -> float | None:
        """Standing still under the fixed evaluation command: |v_x| and |v_y| of it, averaged as
        evaluation_error() averages the two (0.5 m/s at the 1 m/s command)."""
        fixed = self.cfg.commands.fixed
        return None if fixed is None else (abs(fixed[0]) + abs(fixed[1])) / 2

    def _apply_fixed_command(self, mask: torch.Tensor) -> None:
        fixed = self.cfg.commands.fixed
        if fixed is not None:
            k = len(fixed)
            key = tuple(float(v) for v in fixed)  # the viewer changes it between steps
            if key not in self._fixed_commands:  # made once: a host copy inside a captured step fails
                self._fixed_commands[key] = torch.tensor(key, device=self.device)
            value = self._fixed_commands[key]
            self.commands[:, :k] = torch.where(mask[:, None], value, self.commands[:, :k])

    def _reset_goals(self, mask: torch.Tensor) -> None:
        self._resample_commands(mask)
        self._apply_fixed_command(mask)
        zero = torch.zeros((), device=self.device)
        m = mask[:, None]
        self.feet_air_time[:] = torch.where(m, zero, self.feet_air_time)
        self.feet_height[:] = torch.where(m, zero, self.feet_height)
        self.last_contacts[:] = torch.where(m, False, self.last_contacts)
        self.velocity_error_sum[:] = torch.where(mask, zero, self.velocity_error_sum)
        self.velocity_error_steps[:] = torch.where(mask, zero, self.velocity_error_steps)

    # ------------------------------------------------------------------------------ curricula
    def _update_curricula(self, mask: torch.Tensor) -> None:
        super()._update_curricula(mask)
        c = self.cfg.commands
        if not c.curriculum or "tracking_lin_vel" not in self.episode_sums or c.fixed is not None:
            return
        # per-step tracking over the whole episode length: a fall counts as its missing steps
        tracking = self.episode_sums["tracking_lin_vel"] / (self.max_episode_length * self.reward_scales["tracking_lin_vel"])
        self._tracking_sum += (tracking * mask).sum()
        self._tracking_count += mask.sum()
        check = (self.global_steps % self.max_episode_length == 0) & (self._tracking_count > 0)
        good = check & (self._tracking_sum / self._tracking_count.clamp(min=1) > c.curriculum_threshold)
        lo, hi = self.lin_vel_x_range[0], self.lin_vel_x_range[1]
        new_lo = torch.clamp(lo - c.curriculum_step, -c.max_curriculum, 0.0)
        new_hi = torch.clamp(hi + c.curriculum_step, 0.0, c.max_curriculum)
        if not c.curriculum_clips:
            new_lo, new_hi = torch.minimum(new_lo, lo), torch.maximum(new_hi, hi)
        self.lin_vel_x_range[0] = torch.where(good, new_lo, lo)
        self.lin_vel_x_range[1] = torch.where(good, new_hi, hi)
        self._tracking_sum.copy_(torch.where(check, 0.0, self._tracking_sum))
        self._tracking_count.copy_(torch.where(check, 0.0, self._tracking_count))
        self.extras["log"]["Curriculum/max_command_x"] = self.lin_vel_x_range[1].clone()

    def _expected_travel(self) -> torch.Tensor:
        """Half the distance the last command asked for over an episode (the reference's rule)."""
        return torch.norm(self.commands[:, :2], dim=1) * self.cfg.env.episode_length_s * 0.5

    def evaluation_error(self) -> torch.Tensor:
        """Mean |v_xy − command_xy| (base frame, m/s) over the episode so far."""
        return self.velocity_error_sum / self.velocity_error_steps.clamp(min=1)

    def evaluation_step_errors(self) -> dict[str, torch.Tensor]:
        """|v_x − command_x| and |v_y − command_y| (base frame, m/s) now: the reference logger's
        vel_x_err and vel_y_err, which it averaged over every step."""
        d = (self.base_lin_vel[:, :2] - self.commands[:, :2]).abs()
        return {"v_x": d[:, 0], "v_y": d[:, 1]}

    # ------------------------------------------------------------------------------------ gait
    def _stance_mask(self) -> torch.Tensor:
        """(n, 2): left stands while sin(2 pi phase) >= 0, right while < 0, both near the switch."""
        s = torch.sin(2 * math.pi * self.gait_phase())
        stance = torch.stack((s >= 0, s < 0), dim=1)
        return stance | (torch.abs(s) < 0.1)[:, None]

    def _reference_dof_pos(self) -> torch.Tensor:
        """Default pose plus a sinusoidal swing of the leg that is in the air."""
        s = torch.sin(2 * math.pi * self.gait_phase())
        swing = torch.stack((torch.clamp(-s, min=0), torch.clamp(s, min=0)), dim=1)  # left, right
        swing = swing * (torch.abs(s) >= 0.1)[:, None]
        ref = self.default_dof_pos.expand(self.num_envs, -1).clone()
        offset = self.cfg.rewards.target_joint_pos_scale * swing[:, :, None] * self.gait_gain
        ref[:, self.gait_idx.flatten()] += offset.reshape(self.num_envs, -1)
        return ref

    # ---------------------------------------------------------------------------- observations
    def _goal_obs(self) -> torch.Tensor:
        goal = obs_fn.walking_goal(self.commands, self._command_scale)
        return torch.cat((goal, self.gait_clock()), dim=1) if self.cfg.env.gait_clock else goal

    def _critic_extras(self) -> torch.Tensor:
        return torch.cat(
            (
                self.gait_clock(),
                self.dof_pos - self._reference_dof_pos(),
                self._stance_mask().float(),
            ),
            dim=1,
        )
