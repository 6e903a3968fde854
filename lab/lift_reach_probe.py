"""Can PackageLift's two skills grip and lift the package when fed ideal subgoals?

No high level: reaching gets the true wrist errors to scripted targets beside the package's two long
faces (clamped to ±1 as the task clamps them), squatting the error to a squat target; the legs take
squatting's action, the rest reaching's. Prints the robot's and package's state every 0.5 s, then how
close the wrists came to their targets and to the package, and how far the package rose.

  --plan=centre  targets at the package's centre ±SIDE in y, squat to SQUAT_Z, for the whole run
  --plan=grip    0-1 s hands open (±OPEN) at GRIP_Z beside the package, squatting to SQUAT_Z;
                 1-2 s hands close (±SQUEEZE, inside the faces, so the PD squeezes);
                 2-4 s hands rise by LIFT, standing up

    python lab/lift_reach_probe.py [--reaching=wide | --reaching=FILE | --reaching_run=h1_reaching_wide/<run>]
"""

from __future__ import annotations

import argparse
from types import SimpleNamespace

import torch

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.rl.skills import load_skill, resolve_skills
from humanoid_gym.utils import task_registry


def probe_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--reaching", default=None, help="'wide' (the shipped variant) or a skill file; default the shipped reaching")
    p.add_argument("--reaching_run", default=None, help="a reaching run, <experiment>/<run> under logs/ (its latest checkpoint)")
    p.add_argument("--plan", choices=("centre", "grip"), default="grip")
    p.add_argument("--squat_z", type=float, default=0.85, help="squat target of the pelvis [m]")
    p.add_argument("--side", type=float, default=0.08, help="centre plan: wrist targets' offset from the centre in y [m]")
    p.add_argument("--grip_z", type=float, default=0.85, help="grip plan: height of the wrist targets [m]")
    p.add_argument("--grip_dx", type=float, default=-0.15, help="grip plan: x of the targets from the package's centre [m]")
    p.add_argument("--open", type=float, default=0.20, help="grip plan: |y| of the open hands from the package's centre [m]")
    p.add_argument("--squeeze", type=float, default=0.02, help="grip plan: |y| of the closed hands' targets [m]")
    p.add_argument("--lift", type=float, default=0.45, help="grip plan: how far the hands rise [m]")
    p.add_argument("--worlds", type=int, default=8)
    p.add_argument("--seconds", type=float, default=4.0)
    return p.parse_args()


def reaching_spec(a: argparse.Namespace) -> dict:
    spec = {"clamp": [-1.0, 1.0]}
    if a.reaching_run:
        spec["run"] = a.reaching_run
    elif a.reaching == "wide":
        spec["variant"] = "wide"
    elif a.reaching:
        spec["file"] = a.reaching
    return spec


def targets_at(a: argparse.Namespace, box: torch.Tensor, t: float) -> tuple[torch.Tensor, float]:
    """(world targets (n, 2, 3), pelvis squat target) of the plan at time t."""
    target = box[:, None].repeat(1, 2, 1)
    if a.plan == "centre":
        y, squat = a.side, a.squat_z
    else:
        target[..., 0] += a.grip_dx
        target[..., 2] = a.grip_z
        y, squat = (a.open, a.squat_z) if t < 1.0 else (a.squeeze, a.squat_z)
        if t >= 2.0:
            target[..., 2] += a.lift
            squat = 0.99
    target[:, 0, 1] += y
    target[:, 1, 1] -= y
    return target, squat


def main() -> None:
    a = probe_args()
    env, _ = task_registry.make_env("h1_packagelift", SimpleNamespace(num_envs=a.worlds, device="cpu", seed=0,
                                                                        backend="mujoco", headless=True))
    env.cfg.env.episode_length_s = 1e3  # one rollout per world, no timeout
    env.max_episode_length = int(1e6)
    specs = resolve_skills({"reaching": reaching_spec(a), "squatting": {"clamp": [-1.0, 1.0]}}, "h1", env.num_actions)
    reaching, squatting = (load_skill(n, specs[n], "h1", env.num_actions).eval() for n in ("reaching", "squatting"))
    print(f"reaching from {specs['reaching']['weights']}, plan {a.plan}")
    legs = torch.tensor([any(k in n for k in ("hip", "knee", "ankle")) for n in env.dof_names])
    env.get_observations()
    box0, steps = env.box_pos.clone(), int(a.seconds / env.dt)
    best = torch.full((env.num_envs,), float("inf"))
    gap = torch.full((env.num_envs, 2), float("inf"))  # each wrist's closest |y| to the package's midline
    rise = torch.zeros(env.num_envs)
    fell = torch.zeros(env.num_envs, dtype=torch.bool)
    for step in range(steps):
        t = step * env.dt
        target, squat_z = targets_at(a, box0, t)
        wrist_goal = obs_fn.wrist_goal(env.wrist_pos, target, env.heading).clamp(-1, 1)
        squat_goal = (env.root_pos[:, 2] - squat_z)[:, None].clamp(-1, 1)
        proprio = env.proprioception()
        with torch.no_grad():
            action = torch.where(legs, squatting(torch.cat((squat_goal, proprio), 1)),
                                 reaching(torch.cat((wrist_goal, proprio), 1)))
        _, _, dones, _ = env.step(action)
        for i in (dones.bool() & ~fell).nonzero().flatten().tolist():
            why = ', '.join(env.termination_contact_names(i)) or 'no termination contact'
            print(f"  world {i} ended at t={t:.2f} s ({why})")
        fell |= dones.bool()
        alive = ~fell
        best = torch.where(alive, torch.minimum(best, (env.wrist_pos - target).norm(dim=-1).mean(1)), best)
        gap = torch.where(alive[:, None], torch.minimum(gap, (env.wrist_pos[..., 1] - env.box_pos[:, None, 1]).abs()), gap)
        rise = torch.where(alive, torch.maximum(rise, env.box_pos[:, 2] - box0[:, 2]), rise)
        if step % 25 == 0:
            rel = env.wrist_pos - env.box_pos[:, None]
            print(f"t={t:3.1f} s  pelvis z {env.root_pos[:, 2].mean():.3f}  wrist-target {(env.wrist_pos - target).norm(dim=-1).mean():.3f}"
                  f"  wrist-package y {rel[:, 0, 1].mean():+.3f}/{rel[:, 1, 1].mean():+.3f} x {rel[..., 0].mean():+.2f}"
                  f"  wrist z {env.wrist_pos[..., 2].mean():.2f}  package z {env.box_pos[:, 2].mean():.3f}"
                  f" (tilt {(1 - env.sim.qpos[:, env.box_qadr + 3].abs()).mean():.3f})  ended {int(fell.sum())}")
    print(f"closest mean wrist-target distance: {best.mean():.3f} m (best world {best.min():.3f})")
    print(f"closest |y| of a wrist to the package's midline: {gap.mean():.3f} m (faces at ±{env.cfg.box.size[1] / 2:.3f})")
    print(f"package rise: mean {rise.mean():.3f} m, max {rise.max():.3f}; worlds over 0.1 m {int((rise > 0.1).sum())}/{env.num_envs}"
          f"; episodes ended {int(fell.sum())}")


if __name__ == "__main__":
    main()
