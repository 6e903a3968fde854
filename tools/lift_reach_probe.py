"""How close can PackageLift's two skills bring the wrists to the package, with ideal subgoals?

The trained high level is bypassed: reaching gets the true wrist errors to points beside the package's
two long faces (its centre, ±SIDE in y), clamped to ±1 as the task clamps them, squatting the error to
a squat target, and the legs take squatting's action, the rest reaching's. Prints the robot's and
package's state every 0.5 s and the closest mean wrist-to-target distance reached.

    python tools/lift_reach_probe.py --load_run=<h1_packagelift run> [--squat_z=0.70] [--side=0.08]
"""

from __future__ import annotations

import argparse

import torch

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.evaluation.protocol import apply_evaluation_overrides
from humanoid_gym.registry import load_run
from humanoid_gym.utils.cli import get_args


def main() -> None:
    own = argparse.ArgumentParser(add_help=False)
    own.add_argument("--load_run", required=True)
    own.add_argument("--squat_z", type=float, default=0.70, help="squat target of the pelvis [m]")
    own.add_argument("--side", type=float, default=0.08, help="wrist targets' offset from the centre in y [m]")
    mine, _ = own.parse_known_args()
    args = get_args(argv=["--task=h1_packagelift", f"--load_run={mine.load_run}", "--device=cpu", "--num_envs=8",
                          "--backend=mujoco"])

    def edit(cfg):
        apply_evaluation_overrides(cfg, "paper")
        cfg.env.episode_length_s = 8.0

    env, _, runner, *_ = load_run(args, default_num_envs=8, edit_env_cfg=edit)
    actor = runner.alg.get_policy()
    reaching, squatting = (actor.mlp.skills[actor.skill_names.index(n)] for n in ("reaching", "squatting"))
    legs = torch.tensor([any(k in n for k in ("hip", "knee", "ankle")) for n in env.dof_names])
    obs, best = env.get_observations(), torch.full((env.num_envs,), float("inf"))
    for t in range(300):
        proprio = obs["policy"][:, -actor.mlp.proprio_dim:]
        target = env.box_pos[:, None].repeat(1, 2, 1)
        target[:, 0, 1] += mine.side
        target[:, 1, 1] -= mine.side
        wrist_goal = obs_fn.wrist_goal(env.wrist_pos, target, env.heading).clamp(-1, 1)
        squat_goal = (env.root_pos[:, 2] - mine.squat_z)[:, None].clamp(-1, 1)
        with torch.no_grad():
            action = torch.where(legs, squatting(torch.cat((squat_goal, proprio), 1)),
                                 reaching(torch.cat((wrist_goal, proprio), 1)))
        obs, _, dones, _ = env.step(action)
        distance = (env.wrist_pos - target).norm(dim=-1).mean(1)
        best = torch.minimum(best, distance)
        if t % 50 == 0:
            box_x = env.to_heading(env.box_pos - env.root_pos)[:, 0].mean()
            wrist_x = env.to_heading(env.wrist_pos - env.root_pos[:, None])[..., 0].mean()
            print(f"t={t * env.dt:3.1f} s  pelvis z {env.root_pos[:, 2].mean():.3f}  wrist-target {distance.mean():.3f}  "
                  f"wrist z {env.wrist_pos[..., 2].mean():.2f}  package x {box_x:.2f}  wrist x {wrist_x:.2f}  "
                  f"resets {int(dones.sum())}")
    print(f"closest mean wrist-target distance: {best.mean():.3f} m (best world {best.min():.3f})")


if __name__ == "__main__":
    main()
