"""Where a trained PackageLift policy puts the hands: rolls a run (C engine, evaluation settings) and
prints every 0.25 s the pelvis height, each wrist's offset from the package's centre (heading frame;
the package is 0.5 × 0.1 × 1.0 m, so its faces are at y ±0.05 and its top at z +0.5), the package's
height, and which contacts end each episode; then each world's largest rise of the package.

    python tools/lift_rollout.py --load_run=<run> [--task=h1_packagelift] [--checkpoint=-1] [--worlds=8]
"""

from __future__ import annotations

import argparse

import torch

from humanoid_gym.registry import load_run
from humanoid_gym.utils.cli import get_args


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--load_run", required=True)
    p.add_argument("--task", default="h1_packagelift")
    p.add_argument("--checkpoint", default="-1")
    p.add_argument("--worlds", type=int, default=8)
    p.add_argument("--seconds", type=float, default=4.0)
    a = p.parse_args()
    args = get_args(argv=[f"--task={a.task}", f"--num_envs={a.worlds}", "--device=cpu", f"--load_run={a.load_run}",
                          f"--checkpoint={a.checkpoint}", "--backend=mujoco", "--headless"])
    env, _, runner, *_ = load_run(args, default_num_envs=a.worlds)
    policy = runner.get_inference_policy(device="cpu")
    obs = env.get_observations()
    z0 = env.box_pos[:, 2].clone()
    rise = torch.zeros(env.num_envs)
    alive = torch.ones(env.num_envs, dtype=torch.bool)
    for step in range(int(a.seconds / env.dt)):
        with torch.no_grad():
            obs, _, dones, extras = env.step(policy(obs))
        for i in (dones.bool() & alive).nonzero().flatten().tolist():
            why = [env.body_names[b] for b, hit in zip(env.termination_bodies.tolist(), env.termination_contact[i].tolist()) if hit]
            print(f"  world {i} ended at {step * env.dt:.2f} s ({'time-out' if extras['time_outs'][i] else ', '.join(why)})")
        alive &= ~dones.bool()
        if not alive.any():
            break
        rise = torch.where(alive, torch.maximum(rise, env.box_pos[:, 2] - z0), rise)
        if step % max(round(0.25 / env.dt), 1) == 0:
            rel = env.to_heading(env.wrist_pos - env.box_pos[:, None])[alive]  # (alive, 2 wrists, xyz)
            print(f"t={step * env.dt:4.2f} s  alive {int(alive.sum())}  pelvis z {env.root_pos[alive, 2].mean():.3f}"
                  f"  wrist - package: x {rel[..., 0].mean():+.2f}  y left {rel[:, 0, 1].mean():+.3f} right {rel[:, 1, 1].mean():+.3f}"
                  f"  z {rel[..., 2].mean():+.2f}  package z {env.box_pos[alive, 2].mean():.3f}")
    print("largest rise of the package while the episode lasted [m]:", " ".join(f"{r:.3f}" for r in rise.tolist()))


if __name__ == "__main__":
    main()
