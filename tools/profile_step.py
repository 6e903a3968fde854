"""Where the time of an env step and a PPO iteration goes, part by part (eager step, synced timers).

    python tools/profile_step.py --task=h1_walking --num_envs=4096

Each part is timed with a device sync before and after, so the parts add up to more than the
captured step costs; their shares show what to make cheaper. Prints ms per env step (and per PPO
iteration for the rollout/update split).
"""

from __future__ import annotations

import time
from collections import defaultdict

from humanoid_gym.utils.cli import get_args, run_main

EXTRA = [{"name": "--steps", "type": int, "default": 100, "help": "timed env steps"}]

ENV_PARTS = {  # method of the env (or its simulator) -> part name
    "sim.step": "physics",
    "read_state": "state views",
    "_post_physics_step_callback": "goals / pushes",
    "_check_termination": "termination",
    "_compute_reward": "rewards",
    "_log_episode_sums": "episode logging",
    "reset_idx": "reset",
    "compute_observations": "observations",
}


def main() -> None:
    import torch
    import warp as wp

    from humanoid_gym.utils import task_registry

    args = get_args("Per-part time of the env step and the PPO iteration.", EXTRA)
    env_cfg, _ = task_registry.get_cfgs(args.task)
    env_cfg.sim.capture_env_step = False
    env, env_cfg = task_registry.make_env(args.task, args, env_cfg)
    runner, train_cfg = task_registry.make_alg_runner(env, args.task, args, log_root=None)
    dev = env.device
    totals: dict[str, float] = defaultdict(float)
    depth = [0]

    def sync():
        if dev.type == "cuda":
            wp.synchronize()
            torch.cuda.synchronize(dev)

    def timed(owner, attr, part):
        fn = getattr(owner, attr)

        def wrapper(*a, **k):
            if depth[0]:  # a part inside another part counts for the outer one only
                return fn(*a, **k)
            depth[0] += 1
            sync()
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                sync()
                totals[part] += time.perf_counter() - t
                depth[0] -= 1

        setattr(owner, attr, wrapper)

    policy = runner.get_inference_policy(device=str(dev))
    obs = env.get_observations()
    for _ in range(10):  # warm-up
        with torch.inference_mode():
            obs, *_ = env.step(policy(obs))
    for path, part in ENV_PARTS.items():
        owner = env.sim if path.startswith("sim.") else env
        timed(owner, path.split(".")[-1], part)
    sync()
    start = time.perf_counter()
    for _ in range(args.steps):
        with torch.inference_mode():
            sync()
            t = time.perf_counter()
            actions = policy(obs)
            sync()
            totals["policy inference"] += time.perf_counter() - t
            obs, *_ = env.step(actions)
    sync()
    wall = time.perf_counter() - start
    n = env.num_envs
    print(f"{args.task}, {n} envs on {torch.cuda.get_device_name(dev) if dev.type == 'cuda' else 'cpu'}: "
          f"eager env step + policy, {args.steps} steps, {n * args.steps / wall:,.0f} env-steps/s")
    print("| part | ms per env step | share |")
    print("|---|---:|---:|")
    rest = wall - sum(totals.values())
    for part, s in sorted(list(totals.items()) + [("other (glue, copies)", rest)], key=lambda kv: -kv[1]):
        print(f"| {part} | {1000 * s / args.steps:.3f} | {100 * s / wall:.0f}% |")

    # PPO iteration: rollout vs update
    ppo = defaultdict(float)
    update = runner.alg.update

    def timed_update(*a, **k):
        sync()
        t = time.perf_counter()
        out = update(*a, **k)
        sync()
        ppo["update"] += time.perf_counter() - t
        return out

    runner.alg.update = timed_update
    runner.alg.train_mode()
    runner.learn(1)
    ppo.clear()
    sync()
    t = time.perf_counter()
    iters = 2
    runner.learn(iters)
    sync()
    total = (time.perf_counter() - t) / iters
    upd = ppo["update"] / iters
    print(f"PPO iteration ({train_cfg.runner.num_steps_per_env} steps x {n} envs): {total:.3f} s = "
          f"rollout {total - upd:.3f} s + update {upd:.3f} s")


if __name__ == "__main__":
    run_main(main)
