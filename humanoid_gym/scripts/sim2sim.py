"""Check a trained policy in another simulator: its ONNX export driving the same env on plain MuJoCo
on the CPU (as many worlds, 1 ms physics, elliptic cones, more solver iterations by default), beside the
same policy's numbers in the training simulator.

    python humanoid_gym/scripts/sim2sim.py --task=h1_walking --load_run=-1 [--rollouts=10] [--video]
"""

from __future__ import annotations

import copy
import os

from humanoid_gym.evaluation.protocol import apply_evaluation_overrides
from humanoid_gym.utils.cli import RUN_FLAGS, get_args, run_main

EXTRA = [
    {"name": "--rollouts", "type": int, "default": 10, "min": 1, "help": "rollouts in each simulator (default: %(default)s)"},
    {"name": "--dt", "type": float, "default": None, "help": "plain MuJoCo's physics step [s] (default: 0.001)"},
    {"name": "--integrator", "choices": ["euler", "implicitfast", "implicit"], "default": None,
     "help": "plain MuJoCo's integrator (default: implicitfast)"},
    {"name": "--cone", "choices": ["pyramidal", "elliptic"], "default": None, "help": "friction cone (default: elliptic)"},
    {"name": "--iterations", "type": int, "default": None, "min": 1, "help": "solver iterations (default: 50)"},
    {"name": "--video", "action": "store_true", "help": "write an mp4 of the plain-MuJoCo rollouts"},
    {"name": "--video_steps", "type": int, "default": 500, "min": 1, "help": "policy steps in the mp4 (default: %(default)s)"},
]
EXAMPLE = "python humanoid_gym/scripts/sim2sim.py --task=h1_walking --load_run=-1 --rollouts=10"
DEFAULT_NUM_ENVS = 4


def check_config(args):
    from humanoid_gym.sim2sim import Sim2SimCfg  # torch, warp and mujoco: after the flags are parsed

    cfg = Sim2SimCfg()
    for flag in ("dt", "integrator", "cone", "iterations"):
        if getattr(args, flag) is not None:
            setattr(cfg.sim, flag, getattr(args, flag))
    return cfg


def sim2sim(args) -> dict:
    # torch, warp and mujoco load here, after the flags are parsed: a bad flag answers at once
    from humanoid_gym import sim2sim as s2s
    from humanoid_gym.evaluation.rollouts import run_rollouts, summarize
    from humanoid_gym.evaluation.tables import markdown_table, write_tables
    from humanoid_gym.rl.export import export_onnx
    from humanoid_gym.run import load_run, run_for_config
    from humanoid_gym.sim.render import WorldVideo

    check = check_config(args)
    run, env, runner = load_run(args, default_num_envs=DEFAULT_NUM_ENVS, edit_env_cfg=apply_evaluation_overrides)
    env_cfg, run_dir, checkpoint = run.env_cfg, run.run_dir, run.checkpoint
    plain_cfg = s2s.plain_mujoco_cfg(env_cfg, check)  # refuses a bad --dt or a vision run before any rollout
    tag = os.path.splitext(os.path.basename(checkpoint))[0]
    out_dir = os.path.join(run_dir, "exported")
    onnx_path = os.path.join(out_dir, f"{tag}_policy.onnx")
    if not os.path.isfile(onnx_path):  # play.py writes it; a run that was never played is exported here
        export_onnx(runner.exportable_policy(), onnx_path)

    warp = run_rollouts(env, runner.get_inference_policy(device=str(env.device)), args.rollouts,
                        label="MuJoCo Warp (training simulator)")
    # the same env class on plain MuJoCo, as many worlds on the CPU and built from the same seed, so
    # both simulators score the same goals (one world there once drew other squat heights: the mean
    # root height then differed by 0.1 m while both tracked their own targets)
    plain_env = run_for_config(run.task, plain_cfg, _cpu_worlds(args, env.num_envs)).make_env()
    video = WorldVideo(plain_env.sim) if args.video else None

    def film(step):
        if video is not None and step <= args.video_steps:
            video.capture(markers=plain_env.goal_markers()[0].cpu().numpy())
    plain = run_rollouts(plain_env, s2s.OnnxPolicy(onnx_path, runner.actor_groups()), args.rollouts, on_step=film,
                         label="plain MuJoCo (ONNX)")

    threshold = env_cfg.evaluation.success_threshold
    train, other = env_cfg.sim, plain_cfg.sim
    rows = [
        (f"MuJoCo Warp (training): dt {train.dt * 1000:g} ms, {train.cone}, {train.iterations} it",
         summarize(warp, threshold)),
        (f"MuJoCo (CPU, ONNX): dt {other.dt * 1000:g} ms, {other.cone}, {other.iterations} it",
         summarize(plain, threshold)),
    ]
    written = {}
    eval_dir = os.path.join(run_dir, "sim2sim")
    write_tables(eval_dir, tag, rows)
    written["tables"] = os.path.join(eval_dir, f"{tag}.md")
    if video is not None:
        written["video"] = os.path.join(out_dir, f"{tag}_sim2sim.mp4")
        video.save(written["video"], fps=1.0 / plain_env.dt)
    print(f"{args.task} {os.path.basename(run_dir)} {tag}: {args.rollouts} rollouts in each simulator "
          f"(Warp: {env.num_envs} envs on {env.device}; plain MuJoCo: {plain_env.num_envs} on the CPU)")
    print(markdown_table(rows), end="")
    for kind, path in written.items():
        print(f"  {kind}: {path}")
    return {"warp": rows[0][1], "plain": rows[1][1], **written}


def _cpu_worlds(args, num_envs: int):
    plain = copy.copy(args)
    plain.num_envs, plain.device = num_envs, "cpu"
    return plain


def main() -> None:
    sim2sim(get_args("Run a policy's ONNX export in plain MuJoCo at other physics settings, beside the training "
                     "simulator's numbers.", EXTRA, flags=tuple(f for f in RUN_FLAGS if f != "backend"), example=EXAMPLE,
                     defaults={"num_envs": DEFAULT_NUM_ENVS, "load_run": -1}))


if __name__ == "__main__":
    run_main(main)
