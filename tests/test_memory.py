"""sim/memory.py and the runner's rollout estimate: what a run will allocate is known before it is,
and a run that cannot fit is one line with the estimate and what is free."""

from types import SimpleNamespace

import pytest
import torch
from tensordict import TensorDict

from humanoid_gym import RESOURCES_DIR
from humanoid_gym.sim import build_scene, memory
from humanoid_gym.utils.errors import UserError

H1 = f"{RESOURCES_DIR}/robots/h1/h1.xml"


def test_the_per_world_estimate_is_what_mujoco_warp_allocates():
    import mujoco_warp as mjw
    import warp as wp

    model = build_scene(H1, timestep=0.005, root_height=1.0)
    per_world = memory.world_bytes(model, nconmax=32, njmax=192)
    with wp.ScopedDevice("cpu"):
        data = mjw.make_data(model, nworld=16, nconmax=32, njmax=192)
    allocated = sum(a.capacity or 0 for a in _arrays(data))
    assert allocated == pytest.approx(16 * per_world, rel=0.01)
    # the batched model fields add their float32 copy per world
    assert memory.world_bytes(model, 32, 192, ("body_mass",)) == per_world + 4 * model.nbody


def _arrays(obj):
    import dataclasses

    import warp as wp

    if isinstance(obj, wp.array):
        yield obj
    elif dataclasses.is_dataclass(obj):
        for f in dataclasses.fields(obj):
            yield from _arrays(getattr(obj, f.name))


def test_a_run_that_cannot_fit_names_the_estimate_and_what_is_free(monkeypatch):
    monkeypatch.setattr(memory, "free_bytes", lambda device: 1_500_000_000)
    memory.check_fits(1_000_000_000, torch.device("cpu"), "the thing", "use less")  # fits
    with pytest.raises(UserError) as e:
        memory.check_fits(2_300_000_000_000, torch.device("cpu"), "the thing", "use less")
    assert str(e.value) == "the thing needs about 2.3 TB of cpu memory, but 1.5 GB is free: use less"


def test_free_cpu_memory_is_read_from_the_kernel():
    total = next(int(line.split()[1]) * 1024 for line in open("/proc/meminfo") if line.startswith("MemTotal:"))
    assert 0 < memory.free_bytes(torch.device("cpu")) <= total


def test_the_rollout_estimate_counts_every_observation_group_and_the_per_step_values():
    from humanoid_gym.rl.runner import rollout_bytes

    obs = TensorDict({"policy": torch.zeros(4, 10), "critic": torch.zeros(4, 20),
                      "depth": torch.zeros(4, 1, 3, 2, dtype=torch.float16)}, batch_size=[4])
    env = SimpleNamespace(num_envs=4, num_actions=3, get_observations=lambda: obs)
    # per world and step: 30 floats and 6 halves of observations; actions, mean and std (3 each)
    # and reward, done, value, log prob, return, advantage, 4 bytes each
    assert rollout_bytes(env, num_steps=24) == 24 * 4 * (30 * 4 + 6 * 2 + 4 * (9 + 6))
