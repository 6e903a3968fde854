"""GPU check: the CUDA-graph env step gives the same physics as the eager one (same seeds, no noise)."""

from types import SimpleNamespace

import torch

from humanoid_gym.utils import task_registry


def rollout(capture: bool, steps: int = 40):
    cfg, _ = task_registry.get_cfgs("h1_walking")
    cfg.sim.capture_env_step = capture
    cfg.domain_rand.action_delay = False
    cfg.domain_rand.action_noise = 0.0
    cfg.noise.add_noise = False
    cfg.domain_rand.push_robots = False
    env, _ = task_registry.make_env("h1_walking", SimpleNamespace(num_envs=64, device="cuda:0", seed=3), cfg)
    g = torch.Generator(device="cuda:0").manual_seed(0)
    rew, qpos, resets = [], [], []
    for _ in range(steps):
        a = torch.randn(64, env.num_actions, device="cuda:0", generator=g)
        obs, r, d, ex = env.step(a)
        rew.append(r.sum().item())
        qpos.append(env.sim.qpos.clone())
        resets.append(int(d.sum()))
    env.qpos_trace, env.reset_trace = qpos, resets
    return env, obs, rew


e1, o1, r1 = rollout(False)
e2, o2, r2 = rollout(True)
print("graph captured:", e2.step_graph.captured)
print("max |qpos diff|", (e1.sim.qpos - e2.sim.qpos).abs().max().item())
print("max |policy obs diff|", (o1["policy"] - o2["policy"]).abs().max().item())
print("reward sums eager", [round(x, 3) for x in r1[-3:]], "graph", [round(x, 3) for x in r2[-3:]])
# MuJoCo Warp's contact sums are not bitwise deterministic on the GPU: two eager rollouts drift apart
# too, so the captured one is judged against that drift, step by step
e3, _, _ = rollout(False)


def drift(a, b):
    return [(x - y).abs().max().item() for x, y in zip(a.qpos_trace, b.qpos_trace)]


print("per-step max |qpos diff| eager-graph", " ".join(f"{d:.0e}" for d in drift(e1, e2)))
print("per-step max |qpos diff| eager-eager", " ".join(f"{d:.0e}" for d in drift(e1, e3)))
print("resets eager", e1.reset_trace, "\nresets graph", e2.reset_trace, "\nresets eager", e3.reset_trace)
