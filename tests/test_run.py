"""run.py: a run resolved once from the flags into a frozen Run, then built from it."""

import copy
import dataclasses
import os
import shutil

import pytest
import torch
import yaml

from humanoid_gym.utils.cli import get_args


def _train_args(*flags):
    from humanoid_gym.rl.train_flags import EXTRA, check_command_line
    from humanoid_gym.utils.cli import TRAIN_FLAGS

    return get_args(argv=list(flags), extra=EXTRA, flags=TRAIN_FLAGS, check=check_command_line)


def test_resolve_reads_the_flags_and_writes_none_of_them_back(run_copy):
    from humanoid_gym.rl.train_flags import check_flags
    from humanoid_gym.run import resolve

    cases = [
        (_train_args("--task=h1_walking", "--device=cpu"), None),  # a new run: the CPU's default worlds
        (_train_args("--task=h1_walking", "--device=cpu", "--resume", f"--load_run={run_copy}"), None),
        (get_args(argv=["--task=h1_walking", "--device=cpu", f"--load_run={run_copy}"]), "evaluation protocol"),
    ]
    for args, protocol in cases:
        before = copy.deepcopy(vars(args))
        if protocol is None:
            method, skills, vision = check_flags(args)
            run = resolve(args, method=method, skills=skills, vision=vision)
        else:
            run = resolve(args, protocol, default_num_envs=3)
        assert vars(args) == before, protocol
        assert run.device == "cpu" and isinstance(run.seed, int)
    new, resumed, rebuilt = (resolve(a, p, default_num_envs=3) if p else resolve(a) for a, p in cases)
    assert new.env_cfg.env.num_envs == 16 and new.checkpoint is None  # CPU_NUM_ENVS
    assert resumed.env_cfg.env.num_envs == 2  # the run's own worlds
    assert resumed.checkpoint == rebuilt.checkpoint == os.path.join(run_copy, "model_0.pt")
    assert rebuilt.env_cfg.env.num_envs == 3 and not rebuilt.env_cfg.noise.add_noise


def test_a_run_is_frozen():
    from humanoid_gym.run import resolve

    run = resolve(_train_args("--task=h1_reaching", "--device=cpu"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        run.seed = 3


def test_the_runner_loads_the_checkpoint_the_run_names_not_the_newest_one(run_copy):
    """Nothing is located a second time: a run that ends after resolve does not change what is built."""
    from humanoid_gym.run import resolve

    run = resolve(get_args(argv=["--task=h1_walking", "--device=cpu", "--load_run=-1"]), "evaluation protocol",
                  default_num_envs=2)
    assert run.checkpoint == os.path.join(run_copy, "model_0.pt")
    newer = os.path.join(os.path.dirname(run_copy), "2099-01-01_00-00-00")
    shutil.copytree(run_copy, newer)
    state = torch.load(os.path.join(newer, "model_0.pt"), weights_only=False)
    state["iter"] = 7
    torch.save(state, os.path.join(newer, "model_7.pt"))
    env = run.make_env()
    runner = run.make_runner(env)
    named = torch.load(run.checkpoint, weights_only=False)["iter"]
    assert runner.current_learning_iteration == named + 1 != 8  # model_<it>.pt goes on at it + 1
    assert env.num_envs == 2 and env.cfg is run.env_cfg


def test_a_dynamics_variant_is_its_own_task_trained_and_rebuilt_with_the_same_flag(logs_root, monkeypatch, capsys):
    from helpers import run_script

    from humanoid_gym.rl.skill_files import default_skill_file

    code, out, err = run_script("train", "--task=h1_reaching", "--variant=reference", "--device=cpu", "--num_envs=2",
                                "--max_iterations=1", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    (run,) = os.listdir(logs_root / "h1_reaching_reference")
    saved = yaml.safe_load(open(logs_root / "h1_reaching_reference" / run / "config.yaml"))
    assert saved["task"] == "h1_reaching_reference"
    assert (saved["env"]["asset"]["variant"], saved["env"]["sim"]["dt"], saved["env"]["control"]["decimation"]) \
        == ("reference", 0.002, 5)
    code, out, err = run_script("play", "--task=h1_reaching", "--variant=reference", "--device=cpu", "--steps=2",
                                "--no_video", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0 and "played 2 steps of h1_reaching_reference" in out, err
    # the project's dynamics are the task itself: no run of it exists here
    code, _, err = run_script("play", "--task=h1_reaching", "--variant=project", "--device=cpu", "--steps=2",
                              "--no_video", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2 and len(err) == 1 and "h1_reaching" in err[0], err
    code, _, err = run_script("evaluate", f"--skill={default_skill_file('h1', 'reaching')}", "--variant=reference",
                              "--device=cpu", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2 and len(err) == 1 and "drop --variant" in err[0], err
