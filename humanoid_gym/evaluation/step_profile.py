"""Where the time of an eager env step and of a PPO iteration goes, part by part (benchmark.py
--parts). Each part is one of the env's methods, timed with a device sync before and after; a part
called inside another counts for the outer one. The syncs make the parts add up to more than the
captured step costs: their shares say what to make cheaper, not what a run pays.
"""

from __future__ import annotations

import time
from collections import defaultdict

import torch

from humanoid_gym.sim import synchronize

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
OTHER = "other (glue, copies)"


def _timed(owner, attr: str, part: str, totals: dict, depth: list, sync) -> None:
    fn = getattr(owner, attr)

    def wrapper(*a, **k):
        if depth[0]:
            return fn(*a, **k)
        depth[0] += 1
        sync()
        start = time.perf_counter()
        try:
            return fn(*a, **k)
        finally:
            sync()
            totals[part] += time.perf_counter() - start
            depth[0] -= 1

    setattr(owner, attr, wrapper)


def profile(env, runner, steps: int, ppo_iterations: int = 2) -> dict:
    """{"step_parts": {part: seconds per env step}, "env_steps_per_s", "ppo_iteration_s",
    "ppo_update_s"} of `env` (built eager) stepped by `runner`'s policy; the env's methods stay
    wrapped afterwards (a profiled env is for profiling only)."""
    def sync():
        synchronize(env.device)

    totals: dict[str, float] = defaultdict(float)
    depth = [0]
    policy = runner.get_inference_policy(device=str(env.device))
    obs = env.get_observations()
    for _ in range(10):  # warm-up: first calls allocate and compile
        with torch.inference_mode():
            obs, *_ = env.step(policy(obs))
    for path, part in ENV_PARTS.items():
        _timed(env.sim if path.startswith("sim.") else env, path.split(".")[-1], part, totals, depth, sync)
    sync()
    start = time.perf_counter()
    for _ in range(steps):
        with torch.inference_mode():
            sync()
            t = time.perf_counter()
            actions = policy(obs)
            sync()
            totals["policy inference"] += time.perf_counter() - t
            obs, *_ = env.step(actions)
    sync()
    wall = time.perf_counter() - start
    parts = {part: s / steps for part, s in totals.items()}
    parts[OTHER] = max(wall - sum(totals.values()), 0.0) / steps

    learning: dict[str, float] = defaultdict(float)
    _timed(runner.alg, "update", "update", learning, [0], sync)
    runner.alg.train_mode()
    runner.learn(1)  # warm-up
    learning.clear()
    sync()
    t = time.perf_counter()
    runner.learn(ppo_iterations)
    sync()
    return {"step_parts": parts, "env_steps_per_s": env.num_envs * steps / wall,
            "ppo_iteration_s": (time.perf_counter() - t) / ppo_iterations,
            "ppo_update_s": learning["update"] / ppo_iterations}


def parts_table(result: dict) -> str:
    """The parts, largest first: ms per env step and share of the step."""
    parts = result["step_parts"]
    total = sum(parts.values())
    lines = ["| part | ms per env step | share |", "|---|---:|---:|"]
    for part, s in sorted(parts.items(), key=lambda kv: -kv[1]):
        lines.append(f"| {part} | {1000 * s:.3f} | {100 * s / total:.0f}% |")
    return "\n".join(lines)
