"""Throughput of a task at several env counts, printed as a table:

    python humanoid_gym/scripts/benchmark.py --task=h1_walking --num_envs_list=1024,4096,8192

Columns (env-steps/s; one env step = `decimation` physics steps): physics alone (the captured
step graph), the full env step (actions -> physics -> observations, rewards, resets), env +
policy inference, and a whole PPO iteration (rollout + update), plus device memory in use.
Each env count runs in a fresh process so memory figures do not mix. `--method=dreamerv3` replaces the
PPO column by DreamerV3's (rl/dreamer.py, its default S model): env-steps/s of acting (actor, env,
replay buffer), gradient steps/s, and the env-steps/s of training at its replay ratio. `--vision=rgb` (depth,
segmentation, points; comma-separated) turns the head camera's groups on at the config's resolution
and adds world-renders/s of the render alone (refit + trace + read-out, every world). `--parts`
instead splits the eager env step and a PPO iteration into their parts (evaluation/step_profile.py).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

from humanoid_gym.utils.cli import get_args, run_main
from humanoid_gym.utils.errors import UserError

FLAGS = ("task", "num_envs", "device", "threads", "verbose")
EXAMPLE = "python humanoid_gym/scripts/benchmark.py --task=h1_walking --num_envs_list=1024,4096,8192"
EXTRA = [
    {"name": "--num_envs_list", "type": str, "default": None, "help": "comma-separated env counts"},
    {"name": "--steps", "type": int, "default": 200, "min": 1, "help": "timed env steps per measurement (default: 200)"},
    {"name": "--ppo_iterations", "type": int, "default": 3, "min": 1, "help": "timed PPO iterations (default: 3)"},
    {"name": "--eager", "action": "store_true", "help": "do not record the env step as a CUDA graph (it is by default on CUDA)"},
    {"name": "--graph", "action": "store_true", "help": "record the env step as one CUDA graph (the default on CUDA)"},
    {"name": "--variant", "type": str, "default": "project", "choices": ("project", "reference"),
     "help": "robot dynamics: the project's MJCF or the reference's (armature 0, its feet, 2 ms steps) (default: project)"},
    {"name": "--vision", "type": str, "default": None,
     "help": "head camera groups to render, e.g. rgb or rgb,depth (default: none)"},
    {"name": "--terrain", "type": str, "default": None, "choices": ("plane", "heightfield", "boxes"),
     "help": "ground: flat, or the rough tile grid as a heightfield or as boxes (default: the task's)"},
    {"name": "--terrain_tiles", "type": str, "default": None,
     "help": "rough grid ROWSxCOLS, e.g. 4x10 (default: the task's; boxes need a small grid)"},
    {"name": "--backend", "type": str, "default": None, "choices": ("warp", "mujoco"),
     "help": "simulator: MuJoCo Warp or MuJoCo's C engine (CPU, batched) (default: the task's, warp)"},
    {"name": "--profile", "type": str, "default": None,
     "help": "PPO settings timed (rl/profiles.py): auto (cpu on a CPU device, else reference), cpu, reference (default: auto)"},
    {"name": "--method", "type": str, "default": None, "choices": ("ppo", "dreamerv3"),
     "help": "the learner timed after the env: PPO (default) or DreamerV3 (default 16 envs)"},
    {"name": "--parts", "action": "store_true",
     "help": "where the eager env step and a PPO iteration spend their time, part by part (synced timers), "
             "at --num_envs (or the list's first count)"},
    {"name": "--single", "action": "store_true", "help": "(internal) measure one env count, print JSON"},
]


def _rate(fn, steps: int, num_envs: int, sync) -> float:
    for _ in range(max(steps // 10, 5)):  # warm-up
        fn()
    sync()
    start = time.perf_counter()
    for _ in range(steps):
        fn()
    sync()
    return num_envs * steps / (time.perf_counter() - start)


def build(args, eager: bool = False):
    """(env, env_cfg, runner, train_cfg) as the flags say (run.resolve: method, variant, worlds,
    backend, threads, PPO profile), no run folder, no in-training evaluation."""
    # torch, warp and mujoco load here, after the flags are parsed: a bad flag answers at once
    from humanoid_gym.envs.base.vision_groups import parse_groups
    from humanoid_gym.run import resolve

    def edit(env_cfg) -> None:
        if args.terrain:
            env_cfg.terrain.mesh_type = args.terrain
        if args.terrain_tiles:
            env_cfg.terrain.num_rows, env_cfg.terrain.num_cols = parse_tiles(args.terrain_tiles)
        if args.graph or args.eager:
            env_cfg.sim.capture_env_step = bool(args.graph)
        if eager:
            env_cfg.sim.capture_env_step = False

    run = resolve(args, method=args.method, vision=parse_groups(args.vision) if args.vision else None,
                  edit_env_cfg=edit)
    # the in-training evaluation is no part of an iteration's cost, and its env and idle rollouts
    # took setup time (G1 walking's row did not start within 110 s on a cold H200)
    run.train_cfg.runner.stop_rule = "none"
    env = run.make_env()
    return env, env.cfg, run.make_runner(env), run.train_cfg


def measure(args) -> dict:
    import torch

    from humanoid_gym.sim import synchronize

    t0 = time.perf_counter()
    env, env_cfg, runner, train_cfg = build(args)
    setup_s = time.perf_counter() - t0
    n, dev = env.num_envs, env.device

    def sync():
        synchronize(dev)

    policy = runner.get_inference_policy(device=str(dev))
    actions = torch.zeros(n, env.num_actions, device=dev)
    obs = [env.get_observations()]

    def env_step():
        env.step(actions)

    def env_and_policy():
        with torch.inference_mode():
            obs[0], _, _, _ = env.step(policy(obs[0]))

    result = {
        "num_envs": n,
        "graph": bool(env_cfg.sim.capture_env_step),
        "device": str(dev),
        "setup_s": setup_s,
        "physics": _rate(env.sim.step, args.steps, n, sync),
        "vision": ",".join(env_cfg.vision.groups),
        "terrain": env_cfg.terrain.mesh_type if env_cfg.terrain.mesh_type == "plane" else
        f"{env_cfg.terrain.mesh_type} {env_cfg.terrain.num_rows}x{env_cfg.terrain.num_cols} tiles, {env.sim.mj_model.ngeom} geoms",
        "renders": _rate(env.vision.cameras.render, args.steps, n, sync) if env.vision is not None else None,
        "env_step": _rate(env_step, args.steps, n, sync),
        "env_policy": _rate(env_and_policy, args.steps, n, sync),
    }
    result["variant"] = args.variant
    result["backend"] = env_cfg.sim.backend
    result["threads"] = env_cfg.sim.threads
    result["profile"] = train_cfg.runner.profile
    if train_cfg.method.name == "dreamerv3":
        result.update(_dreamer_rates(runner, args.ppo_iterations, sync))
    else:
        runner.alg.train_mode()
        runner.learn(1)  # warm-up (allocations, autotuning)
        sync()
        start = time.perf_counter()
        runner.learn(args.ppo_iterations)
        sync()
        per_iteration = (time.perf_counter() - start) / args.ppo_iterations
        result["ppo_iteration_s"] = per_iteration
        result["ppo"] = n * train_cfg.runner.num_steps_per_env / per_iteration
    if dev.type == "cuda":
        free, total = torch.cuda.mem_get_info(dev)
        result["memory_gb"] = (total - free) / 1e9
        result["card"] = torch.cuda.get_device_name(dev)
    else:
        result["memory_gb"] = float("nan")
        result["card"] = "cpu"
    return result


def _dreamer_rates(runner, iterations: int, sync) -> dict:
    """DreamerV3's acting env-steps/s (its actor, not the random warm-up), gradient steps/s, and
    the env-steps/s both make at its replay ratio (gradient steps per env step)."""
    n, steps = runner.env.num_envs, runner.steps_per_iteration
    runner.random_until, runner.train_from = 0, float("inf")  # the actor acts; no gradient step while timing it
    runner.learn(-(-int(runner.options.sequence_length) // steps))  # warm-up; every world's buffer holds a sequence
    sync()
    start = time.perf_counter()
    runner.learn(iterations)
    sync()
    acting = n * steps * iterations / (time.perf_counter() - start)
    runner.train_steps(2)  # warm-up
    sync()
    start = time.perf_counter()
    runner.train_steps(iterations * 4)
    sync()
    gradient = iterations * 4 / (time.perf_counter() - start)
    ratio = float(runner.options.replay_ratio)
    return {"dreamer_acting": acting, "dreamer_gradient": gradient, "dreamer_ratio": ratio,
            "dreamer_training": 1.0 / (1.0 / acting + ratio / gradient)}


def _memory_cell(gb: float) -> str:
    """Device memory is read from CUDA; the CPU has no such figure (n/a, not a NaN)."""
    return "n/a" if gb != gb else f"{gb:.2f}"


def table(results: list[dict], task: str) -> str:
    mode = "env step as one CUDA graph" if results[0]["graph"] and results[0]["card"] != "cpu" else "eager env step"
    r0 = results[0]
    sim = f"{r0.get('backend', 'warp')}, {r0.get('threads', 1)} thread(s), PPO profile {r0.get('profile', 'reference')}"
    head = (f"{task} ({r0.get('variant', 'project')} dynamics, {r0.get('terrain', 'plane')}, {sim}) on {r0['card']} "
            f"({r0['device']}, {mode}); env-steps/s")
    vision = results[0].get("vision")
    if vision:
        head += f"; head camera {vision}, renders = world-renders/s of the render alone"
    dreamer = "dreamer_acting" in results[0]
    learner = (f" DreamerV3 acting | gradient steps/s | training at replay ratio {results[0]['dreamer_ratio']:g} |"
               if dreamer else " PPO iteration | s / iteration |")
    lines = [
        head,
        "| envs | physics |" + (" renders |" if vision else "") + " env step | env + policy |" + learner + " memory GB |",
        "|---:|---:|" + ("---:|" if vision else "") + "---:|---:|" + ("---:|---:|---:|" if dreamer else "---:|---:|") + "---:|",
    ]
    for r in results:
        renders = f" {r['renders']:,.0f} |" if vision else ""
        learned = (f" {r['dreamer_acting']:,.0f} | {r['dreamer_gradient']:,.2f} | {r['dreamer_training']:,.1f} |" if dreamer
                   else f" {r['ppo']:,.0f} | {r['ppo_iteration_s']:.2f} |")
        lines.append(f"| {r['num_envs']} | {r['physics']:,.0f} |{renders} {r['env_step']:,.0f} | {r['env_policy']:,.0f} |"
                     f"{learned} {_memory_cell(r['memory_gb'])} |")
    return "\n".join(lines)


def print_parts(args, count: int) -> None:
    """--parts: one process, the eager step (a captured one has no parts to time)."""
    import torch

    from humanoid_gym.evaluation.step_profile import parts_table, profile

    if args.method == "dreamerv3":
        raise UserError("--parts profiles PPO's iteration: drop --method=dreamerv3")
    args.num_envs = count
    env, _, runner, train_cfg = build(args, eager=True)
    result = profile(env, runner, args.steps)
    dev = env.device
    card = torch.cuda.get_device_name(dev) if dev.type == "cuda" else "cpu"
    print(f"{args.task}, {env.num_envs} envs on {card}: eager env step + policy, {args.steps} steps, "
          f"{result['env_steps_per_s']:,.0f} env-steps/s")
    print(parts_table(result))
    total, update = result["ppo_iteration_s"], result["ppo_update_s"]
    print(f"PPO iteration ({train_cfg.runner.num_steps_per_env} steps x {env.num_envs} envs): {total:.3f} s = "
          f"rollout {total - update:.3f} s + update {update:.3f} s")


def parse_tiles(text: str) -> tuple[int, int]:
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.strip().isdigit() and int(p) > 0 for p in parts):
        raise UserError(f"--terrain_tiles is ROWSxCOLS with positive integers, like 4x10 (got '{text}')")
    return int(parts[0]), int(parts[1])


def parse_counts(text: str) -> list[int]:
    try:
        counts = [int(c) for c in text.split(",") if c.strip()]
    except ValueError:
        raise UserError(f"--num_envs_list must be comma-separated integers, like 1024,4096 (got '{text}')") from None
    if not counts or min(counts) < 1:
        raise UserError(f"--num_envs_list needs env counts of at least 1 (got '{text}')")
    return counts


def main() -> None:
    args = get_args("Benchmark env and training throughput (env-steps/s).", EXTRA, flags=FLAGS, example=EXAMPLE)
    if args.single:
        print("BENCHMARK_JSON " + json.dumps(measure(args)))
        return
    counts = parse_counts(args.num_envs_list) if args.num_envs_list else [args.num_envs or 16]
    if args.parts:
        print_parts(args, counts[0])
        return
    if args.terrain_tiles:
        parse_tiles(args.terrain_tiles)
    results = []
    for count in counts:
        cmd = [sys.executable, os.path.abspath(__file__), "--single", f"--task={args.task}", f"--num_envs={count}",
               f"--device={args.device}", f"--steps={args.steps}", f"--ppo_iterations={args.ppo_iterations}",
               f"--variant={args.variant}"]
        cmd += ["--eager"] if args.eager else []
        cmd += ["--graph"] if args.graph else []
        cmd += ["--verbose"] if args.verbose else []
        cmd += [f"--vision={args.vision}"] if args.vision else []
        cmd += [f"--terrain={args.terrain}"] if args.terrain else []
        cmd += [f"--terrain_tiles={args.terrain_tiles}"] if args.terrain_tiles else []
        cmd += [f"--method={args.method}"] if args.method else []
        cmd += [f"--backend={args.backend}"] if args.backend else []
        cmd += [f"--threads={args.threads}"] if args.threads else []
        cmd += [f"--profile={args.profile}"] if args.profile else []
        proc = subprocess.run(cmd, capture_output=True, text=True)
        line = [ln for ln in proc.stdout.splitlines() if ln.startswith("BENCHMARK_JSON ")]
        if proc.returncode != 0 or not line:
            print(proc.stderr[-2000:], file=sys.stderr)
            raise SystemExit(f"benchmark at {count} envs failed (exit {proc.returncode})")
        results.append(json.loads(line[0][len("BENCHMARK_JSON "):]))
        print(f"{count} envs done: {results[-1]['env_step']:,.0f} env-steps/s", flush=True)
    print(table(results, args.task))


if __name__ == "__main__":
    run_main(main)
