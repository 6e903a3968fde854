"""Does the moving foot lift? A stepping run's feet heights over a few goals, as a PNG and a line.

    python tools/foot_trace.py --load_run=<run> [--checkpoint=-1] [--steps=400] --out=docs/h1_stepping_feet.png

One world under the evaluation protocol (training randomisation off), the policy deterministic.
Height is each foot site's z above its lowest value in the rollout (the sole on the ground); the
summary gives, per foot, the highest lift and the share of steps it is more than 2 cm up.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="h1_stepping")
    parser.add_argument("--load_run", required=True)
    parser.add_argument("--checkpoint", type=int, default=-1)
    parser.add_argument("--steps", type=int, default=400)
    parser.add_argument("--out", required=True)
    a = parser.parse_args()
    import torch

    from humanoid_gym.run import load_run
    from humanoid_gym.utils.cli import get_args

    args = get_args(argv=[f"--task={a.task}", f"--load_run={a.load_run}", f"--checkpoint={a.checkpoint}", "--device=cpu"])
    run, env, runner = load_run(args, default_num_envs=1)
    checkpoint = run.checkpoint
    policy = runner.get_inference_policy(device="cpu")
    obs = env.get_observations()
    heights, moving = [], []
    for _ in range(a.steps):
        with torch.no_grad():
            obs, _, _, _ = env.step(policy(obs))
        heights.append(env.foot_pos[0, :, 2].numpy().copy())
        moving.append((env.foot_error()[0].norm(dim=-1)).numpy().copy())
    h = np.array(heights)
    h = h - h.min(axis=0)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.arange(a.steps) * env.dt
    fig, ax = plt.subplots(2, 1, figsize=(9, 4.5), sharex=True)
    for k, name in enumerate(("left", "right")):
        ax[0].plot(t, 100 * h[:, k], label=f"{name} foot")
        ax[1].plot(t, 100 * np.array(moving)[:, k], label=f"{name} foot")
    ax[0].set_ylabel("height [cm]")
    ax[1].set_ylabel("|foot − target| [cm]")
    ax[1].set_xlabel("time [s] (a new goal every 1 s)")
    for axis in ax:
        axis.legend(fontsize=8)
        axis.grid(alpha=0.3)
    ax[0].set_title(f"{a.task} {os.path.basename(os.path.dirname(checkpoint))} {os.path.basename(checkpoint)}", fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=110)
    lifts = ", ".join(f"{name} max {100 * h[:, k].max():.1f} cm, up > 2 cm {np.mean(h[:, k] > 0.02):.0%} of steps"
                      for k, name in enumerate(("left", "right")))
    print(f"{os.path.basename(checkpoint)}: {lifts}; wrote {a.out}")


if __name__ == "__main__":
    sys.exit(main())
