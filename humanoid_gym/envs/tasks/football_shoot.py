"""FootballShoot (medium): walk to a ball and kick it towards a goal point. Skills: walking + stepping.

Ball: sphere of radius 0.2 m (as the reference's), mass U(0.3, 0.5) kg per world, spawned resting
on the ground (the reference spawned it half-buried at z = 0.1). Goal frame: back wall 5 m ahead and
two side posts, fixed boxes. The goal point lies where the ball's centre can be in the goal: in
front of the back wall by the ball's radius, between the posts, z in [radius, 0.5].
Reaching the goal does not end the episode (the reference reset the env there, which cut off all
further reward: success was punished); the ball simply keeps earning ball_pos while it stays.
Goal (6, heading frame): ball − goal (3); torso − ball (3).
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.base.reward_terms import kernel
from humanoid_gym.envs.tasks.football_shoot_config import FootballShootCfg, FootballShootCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import TaskEnv, uniform
from humanoid_gym.utils.errors import UserError


def torso_pos(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|ball_spawn_xy - torso_xy|) (kernel): torso over where the ball was put down."""
    return kernel((s.ball_spawn - s.torso_pos)[:, :2])


def ball_pos(s, cfg) -> torch.Tensor:
    """exp(-1 * mean|ball_pos - ball_goal|) (kernel, k=1.0): ball to the goal."""
    return kernel(s.ball_pos - s.ball_goal, k=1.0)


class FootballShootEnv(TaskEnv):
    cfg: FootballShootCfg
    # its reward terms (envs/base/rewards.py: a scale finds its term here or in a base class's table)
    reward_terms = {"torso_pos": torso_pos, "ball_pos": ball_pos}

    def _add_scene_objects(self, spec) -> None:
        f, b = self.cfg.goal_frame, self.cfg.ball
        for part in ("back", "left", "right"):
            size, centre = getattr(f, part)
            self.add_fixed_box(spec, f"goal_{part}", size, centre, rgba=(0.9, 0.9, 0.9, 1.0))
        start = [0.5 * (b.spawn_x[0] + b.spawn_x[1]), 0.0, b.radius]
        mass = 0.5 * (b.mass_range[0] + b.mass_range[1])
        self.add_free_body(spec, "ball", "sphere", b.radius, start, mass, (0.95, 0.95, 0.95, 1.0), b.friction)

    def _find_indices(self) -> None:
        super()._find_indices()
        self.ball_qadr, self.ball_dadr = self._free_joint("ball")
        self.ball_body = self.sim.body_id("ball")
        f, r = self.cfg.goal_frame, self.cfg.ball.radius
        (back_size, back_centre), (post_size, post_centre) = f.back, f.left
        self.goal_x = back_centre[0] - 0.5 * back_size[0] - r
        self.goal_half_width = post_centre[1] - 0.5 * post_size[1] - r

    def _init_buffers(self) -> None:
        super()._init_buffers()
        if self.cfg.evaluation.error not in ("distance", "mean_abs"):
            raise UserError(f"evaluation.error is 'distance' or 'mean_abs', not {self.cfg.evaluation.error!r}")
        n, dev = self.num_envs, self.device
        self.ball_goal = torch.zeros(n, 3, device=dev)
        self.ball_spawn = torch.zeros(n, 3, device=dev)
        self.ball_mass = torch.full((n, 1), 0.5 * sum(self.cfg.ball.mass_range), device=dev)
        self._identity_quat = torch.tensor([1.0, 0.0, 0.0, 0.0], device=dev).expand(n, 4)

    def _randomize_objects(self) -> bool:
        self.ball_mass = uniform(self.cfg.ball.mass_range, self.num_envs, self.device)[:, None]
        self.set_object_mass(self.ball_body, self.ball_mass[:, 0])
        return True

    @property
    def ball_pos(self) -> torch.Tensor:
        return self.sim.qpos[:, self.ball_qadr : self.ball_qadr + 3]

    def _reset_objects(self, mask: torch.Tensor) -> None:
        b = self.cfg.ball
        spawn = self._spawn_points(b.spawn_x, b.spawn_y, b.radius)
        self.ball_spawn[:] = torch.where(mask[:, None], spawn, self.ball_spawn)
        self._write_free_object(mask, self.ball_qadr, self.ball_dadr, spawn, self._identity_quat)

    def _reset_goals(self, mask: torch.Tensor) -> None:
        n, dev, w = self.num_envs, self.device, self.goal_half_width
        goal = torch.stack((torch.full((n,), self.goal_x, device=dev), uniform((-w, w), n, dev), uniform(self.cfg.goal.z, n, dev)), 1)
        self.ball_goal[:] = torch.where(mask[:, None], goal, self.ball_goal)

    def _goal_obs(self) -> torch.Tensor:
        return torch.cat((self.to_heading(self.ball_pos - self.ball_goal), self.to_heading(self.torso_pos - self.ball_pos)), dim=1)

    def goal_markers(self) -> torch.Tensor:
        return self.ball_goal[:, None]

    def _critic_extras(self) -> torch.Tensor:
        ball_vel = self.sim.qvel[:, self.ball_dadr : self.ball_dadr + 3]
        return torch.cat((self.to_heading(self.ball_goal - self.root_pos), self.to_heading(ball_vel), self.ball_mass), dim=1)

    def evaluation_error(self) -> torch.Tensor:
        """[m] ||ball − goal||, or the reference's mean |ball − goal| over xyz (`evaluation.error`)."""
        delta = self.ball_pos - self.ball_goal
        if self.cfg.evaluation.error == "mean_abs":
            return delta.abs().mean(dim=1)
        return torch.norm(delta, dim=1)
