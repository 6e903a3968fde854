"""The registry: importable first (legged_gym's habit), above envs/ and rl/, every catalog name
registered, and subclassing a registered config registers a new task that builds."""

import os
import pkgutil
import re
import subprocess
import sys
from types import SimpleNamespace

import pytest

import humanoid_gym.utils
from humanoid_gym import ROOT_DIR

UP_IMPORT = re.compile(r"^\s*(from|import) humanoid_gym(\.utils\.task_registry|\.registry| import registry)", re.M)


def run_python(code: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=ROOT_DIR)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd="/", timeout=300)


def test_importing_the_registry_first_registers_every_name():
    done = run_python(
        "from humanoid_gym.utils.task_registry import task_registry\n"
        "names = task_registry.task_names()\n"
        "assert 'h1_walking' in names and 'h1_2_packagecarry' in names, names\n"
        "print(len(names))"
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "36"


def test_utils_modules_load_neither_envs_nor_rl():
    modules = [f"humanoid_gym.utils.{m.name}" for m in pkgutil.iter_modules(humanoid_gym.utils.__path__)]
    assert "humanoid_gym.utils.task_registry" in modules
    for module in modules:
        done = run_python(
            f"import sys, {module}\n"
            "up = [m for m in sys.modules if m.split('.')[:2] in (['humanoid_gym', 'envs'], ['humanoid_gym', 'rl'])]\n"
            "assert not up, up"
        )
        assert done.returncode == 0, f"{module}: {done.stderr}"


def test_nothing_below_the_registry_imports_it():
    for folder in ("envs", "rl", "sim"):
        for root, _, files in os.walk(os.path.join(ROOT_DIR, "humanoid_gym", folder)):
            for f in files:
                if f.endswith(".py"):
                    text = open(os.path.join(root, f)).read()
                    assert not UP_IMPORT.search(text), os.path.join(root, f)


def test_every_catalog_entry_is_registered_with_its_name_as_experiment():
    from humanoid_gym.envs.catalog import CATALOG
    from humanoid_gym.utils.task_registry import task_registry

    assert sorted(e.name for e in CATALOG) == task_registry.task_names()
    for e in CATALOG:
        env_cfg, train_cfg = task_registry.get_cfgs(e.name)
        assert train_cfg.runner.experiment_name == e.name
        assert e.name.startswith(env_cfg.asset.name + "_")


def test_a_subclass_changing_one_number_registers_a_task_that_builds():
    from humanoid_gym.envs.catalog import H1WalkingCfg, H1WalkingCfgPPO
    from humanoid_gym.envs.skills.walking import WalkingEnv
    from humanoid_gym.utils.task_registry import task_registry

    class MyH1WalkingCfg(H1WalkingCfg):
        class rewards(H1WalkingCfg.rewards):
            base_height_target = 0.95

    task_registry.register("my_h1_walking", WalkingEnv, MyH1WalkingCfg(), H1WalkingCfgPPO())
    try:
        env_cfg, train_cfg = task_registry.get_cfgs("my_h1_walking")
        assert env_cfg.rewards.base_height_target == 0.95
        assert env_cfg.rewards.scales.tracking_lin_vel == H1WalkingCfg.rewards.scales.tracking_lin_vel
        assert task_registry.get_cfgs("h1_walking")[0].rewards.base_height_target == 0.89
        env, _ = task_registry.make_env("my_h1_walking", SimpleNamespace(num_envs=2, device="cpu", seed=0))
        assert env.cfg.rewards.base_height_target == 0.95
        env.step(env.get_observations()["policy"][:, :0].new_zeros(2, env.num_actions))
    finally:
        for table in (task_registry.task_classes, task_registry.env_cfgs, task_registry.train_cfgs):
            table.pop("my_h1_walking", None)


def test_robot_overrides_refuse_unknown_keys():
    import pytest

    from humanoid_gym.envs.robots.h1 import H1
    from humanoid_gym.envs.robots.robot import robot_configs
    from humanoid_gym.envs.skills.walking import WalkingCfg
    from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfgPPO
    from humanoid_gym.utils.errors import UserError
    import dataclasses

    typo = dataclasses.replace(H1, overrides={"walking": {"rewards": {"base_hieght_target": 1.0}}})
    with pytest.raises(UserError, match=r"rewards\.base_hieght_target.*base_height_target"):
        robot_configs(typo, "walking", WalkingCfg, LeggedRobotCfgPPO)


def test_a_saved_config_rebuilds_and_a_typo_in_it_is_refused():
    import pytest

    from humanoid_gym.registry import config_dicts
    from humanoid_gym.utils.errors import UserError
    from humanoid_gym.utils.task_registry import task_registry

    env, train = config_dicts(*task_registry.get_cfgs("g1_reaching"))
    env["rewards"]["scales"]["wrist_pos"] = 3.0
    env["env"]["send_timeouts"] = True  # saved by runs from before the key was retired
    env_cfg, _ = task_registry.get_cfgs("g1_reaching", saved={"env": env, "train": train})
    assert env_cfg.rewards.scales.wrist_pos == 3.0
    walk_env, walk_train = config_dicts(*task_registry.get_cfgs("h1_walking"))
    walk_env["terrain"]["mesh_type"] = "plane"  # a walking run trained on flat ground is rebuilt flat
    assert task_registry.get_cfgs("h1_walking", saved={"env": walk_env, "train": walk_train})[0].terrain.mesh_type == "plane"
    env["rewards"]["scales"]["wrist_poss"] = 1.0
    with pytest.raises(UserError, match=r"'rewards\.scales\.wrist_poss'.*wrist_pos"):
        task_registry.get_cfgs("g1_reaching", saved={"env": env, "train": train})


@pytest.mark.parametrize("task, waist", [("h1_walking", "torso_joint"), ("g1_walking", "waist_yaw_joint"),
                                         ("h1_2_reaching", "torso_joint")])
def test_joint_groups_come_from_the_robot_data(skill_env, task, waist):
    env = skill_env(task)
    names = [env.dof_names[i] for i in env.joint_group("waist")]
    assert names == [waist]
    arms = [env.dof_names[i] for i in env.joint_group("arms")]
    assert len(arms) == 8 and all("shoulder" in n or "elbow" in n for n in arms)
    upper = [env.dof_names[i] for i in env._upper_body_joints()]
    assert upper == ([waist] if task.endswith("reaching") else sorted([waist] + arms, key=env.dof_names.index))
