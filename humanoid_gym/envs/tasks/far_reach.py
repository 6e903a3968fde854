"""FarReach (easy): reach two distant 3-D points with both wrists. Skills: walking + reaching.

Targets are drawn around the robot where it stands when they are drawn: a centre offset shared by
both hands (xy up to `max_center_distance` in any direction, z up to `center_height`) plus, per
hand, reaching's offset on a sphere inside the hand's box; they stay fixed in the world for
`goals.resampling_time` (10 s in training, 5 s in evaluation, as the reference's human.freq 1 / 2).
Goal (6, heading frame): [left wrist − left target, right wrist − right target], as reaching's.
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.tasks.task_env import TaskCfg, TaskCfgPPO, TaskEnv, skill_set


def sphere_points_in_box(radius: float, box, count: int, device) -> torch.Tensor:
    """`count` points uniform on a sphere of `radius`, kept only inside `box` [[lo, hi]] * 3
    (the reference's rejection sampler)."""
    box = torch.as_tensor(box, dtype=torch.float)
    kept, total = [], 0
    for _ in range(64):
        d = torch.randn(4 * count, 3)
        p = radius * d / d.norm(dim=1, keepdim=True).clamp(min=1e-9)
        p = p[((p >= box[:, 0]) & (p <= box[:, 1])).all(dim=1)]
        kept.append(p)
        total += p.shape[0]
        if total >= count:
            return torch.cat(kept)[:count].to(device)
    raise ValueError(f"a sphere of radius {radius} barely meets the box {box.tolist()}")


class FarReachCfg(TaskCfg):
    class env(TaskCfg.env):
        episode_length_s = 24.0

    class goals:
        resampling_time = 10.0  # [s] per env
        # The reference drew rand(0, 1) * d, so its centres were only ahead and to the left; goals
        # are heading-relative here, so they are drawn all around.
        max_center_distance = 2.0  # centre x, y ~ U(−d, d) [m]
        center_height = [0.0, 0.5]  # centre z ~ U(lo, hi) [m]
        wrist_max_radius = 0.25
        left_wrist_box = [[-0.10, 0.25], [-0.10, 0.25], [-0.25, 0.25]]
        right_wrist_box = [[-0.10, 0.25], [-0.25, 0.10], [-0.25, 0.25]]
        pool_size = 16384

    class rewards(TaskCfg.rewards):
        class scales:
            wrist_pos = 5.0

    class evaluation(TaskCfg.evaluation):
        success_threshold = 0.05
        overrides = {"goals": {"resampling_time": 5.0}}


class FarReachCfgPPO(TaskCfgPPO):
    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "reaching")


class FarReachEnv(TaskEnv):
    cfg: FarReachCfg

    def _init_buffers(self) -> None:
        super()._init_buffers()
        g, n, dev = self.cfg.goals, self.num_envs, self.device
        self.goal_interval = max(int(round(g.resampling_time / self.dt)), 1)
        self.wrist_home = self._wrist_home()
        self.offset_pool = torch.stack(
            [sphere_points_in_box(g.wrist_max_radius, box, g.pool_size, dev) for box in (g.left_wrist_box, g.right_wrist_box)]
        )  # (2 hands, pool, 3)
        self._hands = torch.arange(2, device=dev)
        self.wrist_targets = torch.zeros(n, 2, 3, device=dev)

    def _wrist_home(self) -> torch.Tensor:
        """(2, 3) wrists at the default pose relative to the root (upright, yaw 0)."""
        return self._sites_at_default_pose(self.wrist_sites)

    def _sample_targets(self) -> torch.Tensor:
        """(n, 2, 3) world targets around each robot's current xy and heading, at standing height."""
        g, n, dev = self.cfg.goals, self.num_envs, self.device
        d = g.max_center_distance
        centre = torch.stack((uniform_pm(d, n, dev), uniform_pm(d, n, dev), g.center_height[0]
                              + (g.center_height[1] - g.center_height[0]) * torch.rand(n, device=dev)), 1)
        hand = self.offset_pool[self._hands, torch.randint(self.offset_pool.shape[1], (n, 2), device=dev)]
        local = self.wrist_home + centre[:, None] + hand
        base = self.root_pos.clone()
        base[:, 2] = self.cfg.init_state.pos[2]
        return base[:, None] + self.heading_to_world(local)

    def _resample(self, mask: torch.Tensor) -> None:
        self.wrist_targets[:] = torch.where(mask[:, None, None], self._sample_targets(), self.wrist_targets)

    def _reset_goals(self, mask: torch.Tensor) -> None:
        self._resample(mask)

    def _post_physics_step_callback(self) -> None:
        self._resample((self.episode_length_buf % self.goal_interval) == 0)
        super()._post_physics_step_callback()

    def wrist_error(self) -> torch.Tensor:
        """(n, 2, 3) wrist − target, heading frame."""
        return self.to_heading(self.wrist_pos - self.wrist_targets)

    def _goal_obs(self) -> torch.Tensor:
        return self.wrist_error().reshape(self.num_envs, 6)

    def _critic_extras(self) -> torch.Tensor:
        targets = self.to_heading(self.wrist_targets - self.root_pos[:, None]).reshape(self.num_envs, 6)
        phase = ((self.episode_length_buf % self.goal_interval).float() / self.goal_interval)[:, None]
        return torch.cat((targets, phase), dim=1)

    def _reward_wrist_pos(self):
        return self.kernel(self.wrist_error())

    def evaluation_error(self) -> torch.Tensor:
        """Mean |wrist − target| over both hands and xyz [m]."""
        return self.wrist_error().abs().mean(dim=(1, 2))

    def rollout_boundary(self) -> torch.Tensor:
        """One rollout per target: the step before the target changes (or the episode ends)."""
        return ((self.episode_length_buf + 1) % self.goal_interval == 0) | super().rollout_boundary()


def uniform_pm(d: float, n: int, device) -> torch.Tensor:
    return d * (2 * torch.rand(n, device=device) - 1)
