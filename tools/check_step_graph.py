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
    rew = []
    for _ in range(steps):
        a = torch.randn(64, env.num_actions, device="cuda:0", generator=g)
        obs, r, d, ex = env.step(a)
        rew.append(r.sum().item())
    return env, obs, rew


e1, o1, r1 = rollout(False)
e2, o2, r2 = rollout(True)
print("graph captured:", e2.step_graph.captured)
print("max |qpos diff|", (e1.sim.qpos - e2.sim.qpos).abs().max().item())
print("max |policy obs diff|", (o1["policy"] - o2["policy"]).abs().max().item())
print("reward sums eager", [round(x, 3) for x in r1[-3:]], "graph", [round(x, 3) for x in r2[-3:]])
