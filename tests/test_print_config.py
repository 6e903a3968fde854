"""--print_config: the resolved config as YAML, each value marked with the layer that set it; nothing
is built."""

import yaml
from helpers import run_script


# --------------------------------------------------------------------------------- --print_config
def test_print_config_round_trips_and_names_the_robot_and_method_layers(monkeypatch, capsys):
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.legged_gym_api import update_cfg_from_args
    from humanoid_gym.rl.profiles import resolve_ppo_profile
    from humanoid_gym.utils import task_registry
    from humanoid_gym.utils.cli import get_args

    argv = ["--task=g1_buttonpress", "--device=cpu", "--max_iterations=3"]
    code, out, err = run_script("train", *argv, "--method=mcp", "--print_config", monkeypatch=monkeypatch,
                                capsys=capsys)
    assert code == 0, err
    env_cfg, train_cfg = task_registry.get_cfgs("g1_buttonpress", method="mcp")
    update_cfg_from_args(env_cfg, train_cfg, get_args(argv=argv))
    resolve_ppo_profile(train_cfg, "cpu")
    assert yaml.safe_load(out) == {"env": to_dict(env_cfg), "train": to_dict(train_cfg)}
    lines = out.splitlines()
    assert "    z: [0.4, 1.0]  # robot: g1" in lines  # G1's button height, envs/robots/g1.py
    assert "    pos: [0.0, 0.0, 0.75]  # robot: g1" in lines
    assert "      skill_std: 0.5  # method: mcp" in lines  # an MCP option, rl/methods.py
    assert "    max_iterations: 3  # command line" in lines
    assert "    num_envs: 16  # CPU default (no --num_envs)" in lines
    assert "    experiment_name: g1_buttonpress  # registry" in lines
    assert "    action_scale: 0.25" in lines  # the base class's value: no mark
    assert any(line.endswith("# task: ButtonPressCfg") for line in lines)


def test_print_config_builds_nothing(logs_root, monkeypatch, capsys):
    from humanoid_gym.registry import TaskRegistry
    from humanoid_gym.run import Run

    def no_env(*args, **kwargs):
        raise AssertionError("--print_config built an env")

    monkeypatch.setattr(TaskRegistry, "make_env", no_env)
    monkeypatch.setattr(Run, "make_env", no_env)
    code, out, err = run_script("train", "--task=h1_walking", "--device=cpu", "--print_config",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert out.startswith("# train.py --task=h1_walking: a new run")
    assert not logs_root.exists()
