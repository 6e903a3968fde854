"""Watch a trained policy: records an mp4 of env 0 and exports the policy to TorchScript and ONNX.

    python humanoid_gym/scripts/play.py --task=h1_walking --load_run=-1

A blended task's rollout also gives the blend weights of env 0 as a PNG, a stepping skill's the foot
trace (each foot's lift and distance to its goal, and a line: does the moving foot lift?).
"""

from __future__ import annotations

import os

from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import RUN_FLAGS, get_args, run_main
from humanoid_gym.utils.errors import UserError
from humanoid_gym.utils.progress import Progress

EXTRA = [
    {"name": "--steps", "type": int, "default": 500, "min": 1, "help": "policy steps to run (default: %(default)s)"},
    {"name": "--no_video", "action": "store_true", "help": "skip the mp4"},
    {"name": "--no_export", "action": "store_true", "help": "skip TorchScript/ONNX export"},
    {"name": "--out", "type": str, "default": None,
     "help": "folder for the exports and the video (default: the run's exported/; a committed chunk's, or a "
             "read-only run's, under logs/<task>/<run>/exported)"},
]
EXAMPLE = "python humanoid_gym/scripts/play.py --task=h1_walking --load_run=-1"


def play(args) -> dict:
    # torch, warp and mujoco load here, after the flags are parsed: a bad flag answers at once
    import numpy as np
    import torch

    from humanoid_gym.rl.export import export_policy
    from humanoid_gym.run import load_run, print_run_config
    from humanoid_gym.sim.render import WorldVideo
    from humanoid_gym.utils.plots import foot_lift_summary, plot_blend_weights, plot_foot_trace

    if getattr(args, "print_config", False):  # the config load_run would build, by layer; nothing is built
        print_run_config(args, default_num_envs=1)
        return {}
    run, env, runner = load_run(args, default_num_envs=1)
    env_cfg, run_dir, checkpoint = run.env_cfg, run.run_dir, run.checkpoint
    policy = runner.get_inference_policy(device=str(env.device))
    # made before anything runs: the run's exported/ (a committed chunk's goes under logs/), or --out
    out_dir = runs.output_dir(run_dir, "exported", getattr(args, "out", None))
    tag = os.path.splitext(os.path.basename(checkpoint))[0]
    written = {}
    if not args.no_export:
        written.update(export_policy(runner, out_dir, tag))

    v = env_cfg.viewer
    world = int(v.ref_env)  # the world the video shows and the blend weights are kept of
    if not 0 <= world < env.num_envs:
        raise UserError(f"viewer.ref_env is {world}, but the env has {env.num_envs} worlds (--num_envs)")
    video, frames = None, 0
    if not args.no_video:
        video = WorldVideo(env.sim, world=world, view=None if v.follow else (v.pos, v.lookat))
        stride = video.frame_stride(env.dt)
        written["video"] = os.path.join(out_dir, f"{tag}.mp4")
        os.makedirs(out_dir, exist_ok=True)
        video.record(written["video"], fps=1.0 / (stride * env.dt))
        progress = Progress(-(-args.steps // stride), "video")
    obs = env.get_observations()
    total_reward = torch.zeros(env.num_envs, device=env.device)
    blend_weights = []  # a blended task's per-joint skill weights of env 0, step by step
    feet = [] if hasattr(env, "foot_error") else None  # a stepping skill's foot heights and goal distances
    step = 0
    try:
        with torch.inference_mode():
            for step in range(args.steps):
                obs, rew, dones, _ = env.step(policy(obs))
                policy.reset(dones)
                total_reward += rew
                if getattr(policy, "blend_weights", None) is not None:
                    blend_weights.append(policy.blend_weights[world].cpu())
                if feet is not None:
                    feet.append((env.foot_pos[world, :, 2].cpu().numpy(), env.foot_error()[world].norm(dim=-1).cpu().numpy()))
                if video is not None and step % stride == 0:
                    video.capture(env.vision.view(world) if env.vision is not None else None,
                                  markers=env.goal_markers()[world].cpu().numpy())
                    frames += 1
                    progress.update(frames)
    except KeyboardInterrupt:  # Ctrl-C: keep the video so far, a playable file; run_main exits 130
        where = ""
        if video is not None:
            video.close()
            progress.end_line()
            where = f"; {written['video']} has its first {frames} frames"
        print(f"interrupted after {step} of {args.steps} steps{where}", flush=True)
        raise
    if video is not None:
        video.close()
        progress.finish(frames)
    if blend_weights:
        written["blend_weights"] = plot_blend_weights(
            torch.stack(blend_weights), policy.skill_names, env.dof_names, env.dt,
            os.path.join(out_dir, f"{tag}_blend_weights.png"))
    lifts = ""
    if feet:
        heights, distances = (np.stack(part) for part in zip(*feet))
        title = f"{run.task} {os.path.basename(os.path.dirname(checkpoint))} {os.path.basename(checkpoint)}"
        written["foot_trace"] = plot_foot_trace(heights, distances, env.dt, title, os.path.join(out_dir, f"{tag}_feet.png"))
        lifts = f"; {foot_lift_summary(heights)}"
    print(f"played {args.steps} steps of {run.task} from {checkpoint}: mean return {total_reward.mean().item():.3f}{lifts}")
    for kind, path in written.items():
        print(f"  {kind}: {path}")
    return written


def main() -> None:
    play(get_args("Play a trained policy: record an mp4 of env 0 (viewer.ref_env), export TorchScript and ONNX.", EXTRA,
                  flags=(*RUN_FLAGS, "print_config"), example=EXAMPLE, defaults={"num_envs": 1, "load_run": -1}))


if __name__ == "__main__":
    run_main(main)
