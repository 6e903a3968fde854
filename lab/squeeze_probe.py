"""How close to the midline does a reaching skill bring the wrists when told to squeeze?

In the skill's own env (standing, evaluation settings, C engine or --backend=warp), both wrists are held at targets
SQUEEZE m from the robot's midline, FORWARD m ahead of and 0.1 m under their homes, for 2 s; prints
each wrist's final |y| from the midline. A 0.1 m package (PackageLift) is gripped when a forearm's
box (±0.03 m) reaches its face, i.e. a wrist within 0.08 m of the midline.

    python lab/squeeze_probe.py [--reaching=wide | --reaching=FILE] [--worlds=4]
"""

from __future__ import annotations

import argparse
from types import SimpleNamespace

import torch

from humanoid_gym.rl.skills import default_skill_file
from humanoid_gym.run import skill_file_in_its_env


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--reaching", default=None, help="'wide' (the variant's file) or a skill file; default the shipped reaching")
    p.add_argument("--worlds", type=int, default=4)
    p.add_argument("--seconds", type=float, default=2.0)
    p.add_argument("--backend", choices=("mujoco", "warp"), default="mujoco")
    a = p.parse_args()
    variant = "wide" if a.reaching == "wide" else None
    path = a.reaching if a.reaching not in (None, "wide") else default_skill_file("h1", "reaching", variant)
    world = SimpleNamespace(num_envs=a.worlds, device="cpu", seed=1, backend=a.backend, headless=True)
    _, env, _, skill = skill_file_in_its_env(path, world, "strict")
    skill.eval()
    home = env.wrist_home.expand(env.num_envs, 2, 3)
    print(f"{path}: wrists' |y| from the midline after {a.seconds:.1f} s at held targets (homes at "
          f"{home[0, 0, 1]:+.3f} / {home[0, 1, 1]:+.3f})")
    for squeeze in (0.02, 0.05):
        for forward in (0.10, 0.20):
            offset = torch.zeros(env.num_envs, 2, 3)
            offset[..., 0], offset[..., 2] = forward, -0.10
            offset[:, 0, 1] = squeeze - home[:, 0, 1]
            offset[:, 1, 1] = -squeeze - home[:, 1, 1]
            targets = env._place(env.wrist_home, offset).clone()
            obs, fell = env.get_observations(), torch.zeros(env.num_envs, dtype=torch.bool)
            # held after every step: the env redraws its own targets every goal interval (2 s)
            env.wrist_targets[:] = targets
            for _ in range(int(a.seconds / env.dt)):
                with torch.no_grad():
                    obs, _, dones, extras = env.step(skill(obs["policy"]))
                env.wrist_targets[:] = targets
                fell |= dones.bool() & ~extras["time_outs"].bool()
            y = env.wrist_error()[..., 1] + torch.tensor([squeeze, -squeeze])  # heading frame, from the midline
            print(f"  target |y| {squeeze:.2f}, {forward:.2f} forward: left {y[:, 0].abs().mean():.3f} "
                  f"({y[:, 0].abs().min():.3f}-{y[:, 0].abs().max():.3f}), right {y[:, 1].abs().mean():.3f} "
                  f"({y[:, 1].abs().min():.3f}-{y[:, 1].abs().max():.3f}), falls {int(fell.sum())}/{env.num_envs}")


if __name__ == "__main__":
    main()
