"""The env step's random draws keep their distributions: commands and pushes are uniform over the
config's ranges (they are torch's draws, recorded into the GPU's captured step as they are)."""

import math
from types import SimpleNamespace

import torch

from humanoid_gym.utils import task_registry

N, DRAWS = 256, 16


def _uniform_like(x: torch.Tensor, lo: float, hi: float) -> None:
    n = x.numel()
    assert lo <= float(x.min()) and float(x.max()) <= hi, (float(x.min()), float(x.max()), lo, hi)
    sd = (hi - lo) / math.sqrt(12)
    assert abs(float(x.mean()) - (lo + hi) / 2) < 4 * sd / math.sqrt(n)
    assert abs(float(x.std()) / sd - 1) < 0.05


def test_walking_commands_and_pushes_are_uniform_over_their_ranges():
    cfg, _ = task_registry.get_cfgs("h1_walking")
    cfg.sim.backend = "mujoco"
    cfg.terrain.mesh_type = "plane"
    cfg.commands.min_norm_xy = 0.0  # (the small-command cut zeroes a few on purpose)
    env, _ = task_registry.make_env("h1_walking", SimpleNamespace(num_envs=N, device="cpu", seed=4), cfg)
    everyone = torch.ones(N, dtype=torch.bool)
    commands, pushes = [], []
    for _ in range(DRAWS):
        env._resample_commands(everyone)
        commands.append(env.commands.clone())
        env._push_robots(everyone)
        pushes.append(env.push_vel.clone())
    commands, pushes = torch.cat(commands), torch.cat(pushes)
    r, dr = cfg.commands.ranges, cfg.domain_rand
    for column, (lo, hi) in enumerate((env.lin_vel_x_range.tolist(), r.lin_vel_y, r.ang_vel_yaw, r.heading)):
        _uniform_like(commands[:, column], lo, hi)
    for column in range(2):
        _uniform_like(pushes[:, column], -dr.max_push_vel_xy, dr.max_push_vel_xy)
    for column in range(2, 5):
        _uniform_like(pushes[:, column], -dr.max_push_ang_vel, dr.max_push_ang_vel)
