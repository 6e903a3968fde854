"""CPU training: the threads a run takes, its PPO profile, and the C engine's batched physics as a
training backend; each recorded in the run's config.yaml, kept on a resume."""

import os

import pytest
import torch
import yaml

from humanoid_gym.rl.profiles import PPO_PROFILES, resolve_ppo_profile
from humanoid_gym.utils import task_registry
from humanoid_gym.utils.cli import get_args
from humanoid_gym.utils.errors import UserError

FAST = ["--task=h1_reaching", "--num_envs=4", "--device=cpu", "--max_iterations=2"]


def train(*extra):
    from humanoid_gym.scripts.train import EXTRA
    from humanoid_gym.scripts.train import train as run

    return run(get_args(extra=EXTRA, argv=FAST + list(extra)))


def saved(run):
    with open(os.path.join(run, "config.yaml")) as f:
        return yaml.safe_load(f)


def test_a_run_takes_one_thread_by_default_and_records_it(logs_root):
    torch.set_num_threads(2)
    run = train()
    assert torch.get_num_threads() == 1 and saved(run)["env"]["sim"]["threads"] == 1
    run = train("--threads=2")
    assert torch.get_num_threads() == 2 and saved(run)["env"]["sim"]["threads"] == 2
    torch.set_num_threads(1)


def test_the_cpu_profile_is_resolved_recorded_and_kept_on_resume(logs_root):
    run = train()
    cfg = saved(run)["train"]
    assert cfg["runner"]["profile"] == "cpu"
    for key, value in PPO_PROFILES["cpu"]["algorithm"].items():
        assert cfg["algorithm"][key] == value
    resumed = train("--resume", "--load_run=-1")
    assert saved(resumed)["train"]["runner"]["profile"] == "cpu"
    reference = train("--profile=reference")
    _, classes = task_registry.get_cfgs("h1_reaching")
    assert saved(reference)["train"]["algorithm"]["num_mini_batches"] == classes.algorithm.num_mini_batches
    # asked for on a resume of a cpu-profile run, a profile is applied, not only recorded: the
    # reference's values are the config classes', back over the saved 2 epochs x 1 mini-batch
    moved = saved(train("--resume", f"--load_run={os.path.basename(run)}", "--profile=reference"))["train"]
    assert moved["runner"]["profile"] == "reference"
    for key in PPO_PROFILES["cpu"]["algorithm"]:
        assert moved["algorithm"][key] == getattr(classes.algorithm, key)


def test_profile_resolution_by_device_and_bad_names():
    _, cfg = task_registry.get_cfgs("h1_walking")
    assert resolve_ppo_profile(cfg, "cuda:0") == "reference" and cfg.algorithm.num_mini_batches == 4
    assert resolve_ppo_profile(cfg, "cpu") is None  # resolved already: a saved run keeps its values
    with pytest.raises(UserError, match="unknown PPO profile 'fast'; known: auto, reference, cpu"):
        resolve_ppo_profile(cfg, "cpu", "fast")


def test_training_on_the_c_engine_records_its_backend_and_rebuilds_with_it(logs_root):
    from humanoid_gym.run import resolve

    run = train("--backend=mujoco")
    assert saved(run)["env"]["sim"]["backend"] == "mujoco"
    env_cfg = resolve(get_args(argv=["--task=h1_reaching", f"--load_run={os.path.basename(run)}", "--device=cpu"]),
                      "evaluation protocol").env_cfg
    assert env_cfg.sim.backend == "mujoco"  # rebuilt as trained; --backend=warp evaluates it under Warp


def test_the_c_engine_steps_every_world_in_one_batch(skill_env):
    """The batched engine gives each world its own friction and mass and steps them as a loop of
    one MjData per world would (its design: bit-identical at any thread count)."""
    import mujoco

    from humanoid_gym.sim.plain import PlainSimulator
    from humanoid_gym.sim.scene import build_scene

    warp_env = skill_env("h1_reaching")
    model = build_scene(warp_env.cfg.asset.file, timestep=0.005, contact_force_sensor=True,
                        root_height=warp_env.cfg.init_state.pos[2])
    sim = PlainSimulator(model, 3, "cpu", decimation=2, threads=2)
    sim.geom_friction[1, :, 0] = 0.3
    sim.ctrl[:] = torch.linspace(-0.2, 0.2, model.nu)
    for _ in range(5):
        sim.step()
    for world, friction in ((0, None), (1, 0.3)):  # a loop over worlds, one MjData each
        one = build_scene(warp_env.cfg.asset.file, timestep=0.005, contact_force_sensor=True,
                          root_height=warp_env.cfg.init_state.pos[2])
        if friction is not None:
            one.geom_friction[:, 0] = friction
        data = mujoco.MjData(one)
        data.ctrl[:] = sim.ctrl[world].numpy()
        for _ in range(10):
            mujoco.mj_step(one, data)
        assert torch.allclose(sim.qpos[world], torch.as_tensor(data.qpos, dtype=torch.float32), atol=1e-5)
    assert sim.cfrc_ext.abs().sum() > 0  # contact forces are computed (the sensor asks for them)
    with pytest.raises(ValueError, match="contact_force_sensor"):
        PlainSimulator(build_scene(warp_env.cfg.asset.file, timestep=0.005), 2, "cpu", decimation=2)


def test_a_resumed_run_keeps_its_own_env_count_on_the_cpu(logs_root, capsys):
    """The CPU's small default (16 worlds, for configs of thousands) is for new runs only."""
    from humanoid_gym.scripts.train import train as run

    first = run(get_args(argv=["--task=h1_reaching", "--num_envs=65", "--device=cpu", "--max_iterations=1"]))
    capsys.readouterr()
    resumed = run(get_args(argv=["--task=h1_reaching", "--device=cpu", "--max_iterations=1", "--resume",
                                 f"--load_run={os.path.basename(first)}"]))
    assert saved(resumed)["env"]["env"]["num_envs"] == 65
    assert "resuming with the run's own 65 envs" in capsys.readouterr().out
