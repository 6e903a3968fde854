"""Contacts and constraint rows per world that a scene needs, under random actions.

    python lab/contact_budget.py --task=h1_walking --num_envs=4096 --seconds=5

Steps the env with random joint targets (the whole action clip, the harshest case) and prints,
over every step: contacts per world (mean, p99, max), constraint rows per world (nefc: mean,
p99, max), against the configured `nconmax` / `njmax`, and the worlds reset as bad (overflow).
"""

from __future__ import annotations

import torch

from humanoid_gym.utils.cli import get_args, run_main

EXTRA = [{"name": "--seconds", "type": float, "default": 5.0, "help": "simulated seconds of random actions"}]


def main() -> None:
    import warp as wp

    from humanoid_gym.utils import task_registry

    args = get_args("Contacts and constraint rows per world under random actions.", EXTRA)
    env, cfg = task_registry.make_env(args.task, args)
    sim = env.sim
    n = env.num_envs
    nefc = wp.to_torch(sim.data.nefc)
    worldid = wp.to_torch(sim.data.contact.worldid)
    steps = int(args.seconds / env.dt)
    contacts, rows = [], []
    bad_resets = torch.zeros((), device=env.device)
    clip = cfg.normalization.clip_actions
    for _ in range(steps):
        actions = (torch.rand(n, env.num_actions, device=env.device) * 2 - 1) * clip
        _, _, _, extras = env.step(actions)
        bad_resets += extras["log"]["Sim/bad_world_resets"]
        live = int(sim.nacon[0].item())
        per_world = torch.bincount(worldid[:live].long(), minlength=n)[:n]
        contacts.append(per_world.float())
        rows.append(nefc.float().clone())
    c = torch.stack(contacts).flatten()
    r = torch.stack(rows).flatten()

    def stats(x):
        return f"mean {x.mean():.1f}  p99 {torch.quantile(x[:1_000_000], 0.99):.0f}  max {x.max():.0f}"

    print(f"{args.task}: {n} worlds, {steps} env steps of random actions ({args.seconds:g} s)")
    print(f"contacts per world   {stats(c)}   (nconmax {cfg.sim.nconmax}, pooled over worlds)")
    print(f"constraint rows      {stats(r)}   (njmax {cfg.sim.njmax}, hard per world)")
    print(f"worlds reset for a non-finite state or a buffer overflow: {int(bad_resets)}")


if __name__ == "__main__":
    run_main(main)
