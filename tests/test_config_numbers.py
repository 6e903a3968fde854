"""Numbers that cannot run never get in: NaN, infinite or non-positive values in the config classes,
the PPO config or a saved config.yaml are one line naming the key; more worlds than the memory
holds are refused before anything is allocated."""

import os

import pytest
from helpers import edit_saved, one_error, run_script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")
CPU = ["--device=cpu", "--num_envs=2"]




@pytest.mark.parametrize("group, key, value, expected", [
    ("rewards", "tracking_sigma", float("nan"), "'env.rewards.tracking_sigma' is nan"),
    ("rewards.scales", "base_height", float("inf"), "'env.rewards.scales.base_height' is inf"),
    ("sim", "dt", float("nan"), "'env.sim.dt' is nan"),
    ("sim", "dt", 0.0, "'env.sim.dt' must be positive"),
    ("control", "decimation", 0, "'env.control.decimation' must be positive"),
    ("env", "num_envs", -4, "'env.env.num_envs' must be positive"),
])
def test_a_bad_number_in_the_config_classes_is_one_line(group, key, value, expected, logs_root, monkeypatch,
                                                       capsys):
    from humanoid_gym.utils import task_registry

    cfg = task_registry.env_cfgs["h1_walking"]
    for name in group.split("."):
        cfg = getattr(cfg, name)
    monkeypatch.setattr(cfg, key, value)
    one_error(run_script("train", "--max_iterations=1", "--device=cpu", monkeypatch=monkeypatch, capsys=capsys),
              "the config of h1_walking", expected)
    assert not logs_root.exists()


def test_a_bad_number_in_the_ppo_config_is_one_line(logs_root, monkeypatch, capsys):
    from humanoid_gym.utils import task_registry

    monkeypatch.setattr(task_registry.train_cfgs["h1_walking"].algorithm, "learning_rate", float("nan"))
    one_error(run_script("train", "--max_iterations=1", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "'train.algorithm.learning_rate' is nan")
    assert not logs_root.exists()


@pytest.mark.parametrize("script, argv, key, value, expected", [
    ("play", ["--no_video", "--no_export", "--steps=1"], "env.rewards.tracking_sigma", float("nan"), "is nan"),
    ("play", ["--no_video", "--no_export", "--steps=1"], "env.sim.dt", float("nan"), "is nan"),
    ("evaluate", ["--rollouts=1"], "env.control.decimation", 0, "must be positive"),
    ("train", ["--resume", "--max_iterations=1"], "env.rewards.scales.base_height", float("nan"), "is nan"),
])
def test_a_bad_number_in_a_saved_config_names_the_file_and_key(script, argv, key, value, expected, run_copy,
                                                               monkeypatch, capsys):
    edit_saved(run_copy, key, value)
    before = sorted(os.listdir(os.path.dirname(run_copy)))
    one_error(run_script(script, "--task=h1_walking", *CPU, *argv, monkeypatch=monkeypatch, capsys=capsys),
              os.path.join(run_copy, "config.yaml"), f"'{key}' {expected}")
    assert sorted(os.listdir(os.path.dirname(run_copy))) == before


def test_a_world_count_that_cannot_fit_is_one_line_before_anything_is_allocated(logs_root, monkeypatch, capsys):
    line = one_error(run_script("train", "--num_envs=100000000", "--max_iterations=1", "--device=cpu",
                                monkeypatch=monkeypatch, capsys=capsys),
                     "the simulation of 100,000,000 worlds", "of cpu memory, but", "is free", "--num_envs")
    assert " TB " in line  # ~66 kB a world
    assert not (logs_root / "h1_walking").exists()
