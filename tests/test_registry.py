"""The registry: one object at legged_gym's address (`from humanoid_gym.utils import get_args,
task_registry`), importable first, above envs/ and rl/, every catalog name registered, the command
line entering a config in one place, a saved run's method kept. (legged_gym's scripts:
test_legged_gym_scripts.py; --print_config: test_print_config.py; misspelt keys:
test_config_checks.py; resolving a run: test_run.py.)"""

import os
import pkgutil
import re
import subprocess
import sys
from types import SimpleNamespace

import pytest

import humanoid_gym.utils
from humanoid_gym import ROOT_DIR
from humanoid_gym.utils.errors import UserError

UP_IMPORT = re.compile(r"^\s*(from|import) humanoid_gym(\.registry| import registry|\.utils import .*task_registry)",
                       re.M)


def run_python(code: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=ROOT_DIR)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd="/", timeout=300)


# ------------------------------------------------------------------------------- one address
def test_importing_the_registry_first_registers_every_name():
    done = run_python(
        "from humanoid_gym.utils import get_args, task_registry\n"
        "names = task_registry.task_names()\n"
        "assert 'h1_walking' in names and 'h1_2_packagecarry' in names, names\n"
        "print(len(names))"
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "37"  # 3 robots x (4 skills + 8 tasks), and the variant h1_reaching_wide


def test_the_registry_has_one_address():
    from humanoid_gym import registry
    from humanoid_gym.utils import task_registry

    assert task_registry is registry.task_registry
    for old in ("humanoid_gym/utils/task_registry.py", "humanoid_gym/loading.py"):
        assert not os.path.exists(os.path.join(ROOT_DIR, old)), old


def test_utils_modules_load_neither_envs_nor_rl():
    modules = ["humanoid_gym.utils"] + [f"humanoid_gym.utils.{m.name}"
                                        for m in pkgutil.iter_modules(humanoid_gym.utils.__path__)]
    for module in modules:
        done = run_python(
            f"import sys, {module}\n"
            "from humanoid_gym.utils import get_args\n"
            "up = [m for m in sys.modules if m.split('.')[:2] in (['humanoid_gym', 'envs'], ['humanoid_gym', 'rl'])]\n"
            "assert not up, up"
        )
        assert done.returncode == 0, f"{module}: {done.stderr}"


def test_nothing_below_the_registry_imports_it():
    """utils/__init__.py is legged_gym's address of the registry (loaded on first use); no other
    module of envs/, rl/, sim/ or utils/ imports it."""
    address = os.path.join(ROOT_DIR, "humanoid_gym", "utils", "__init__.py")
    for folder in ("envs", "rl", "sim", "utils"):
        for root, _, files in os.walk(os.path.join(ROOT_DIR, "humanoid_gym", folder)):
            for f in files:
                path = os.path.join(root, f)
                if f.endswith(".py") and path != address:
                    assert not UP_IMPORT.search(open(path).read()), path


def test_every_catalog_entry_is_registered_with_its_name_as_experiment():
    from humanoid_gym.envs.catalog import CATALOG
    from humanoid_gym.utils import task_registry

    assert sorted(e.name for e in CATALOG) == task_registry.task_names()
    for e in CATALOG:
        env_cfg, train_cfg = task_registry.get_cfgs(e.name)
        assert train_cfg.runner.experiment_name == e.name
        assert e.name.startswith(env_cfg.asset.name + "_")


def test_a_subclass_changing_one_number_registers_a_task_that_builds():
    from humanoid_gym.envs.catalog import H1WalkingCfg, H1WalkingCfgPPO
    from humanoid_gym.envs.skills.walking import WalkingEnv
    from humanoid_gym.utils import task_registry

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


def test_command_line_values_enter_a_config_in_one_place():
    """--num_envs wins; without it the CPU gets CPU_NUM_ENVS worlds instead of a GPU-sized config's
    thousands; the run flags and --seed go into the PPO config."""
    from humanoid_gym.legged_gym_api import update_cfg_from_args
    from humanoid_gym.utils import task_registry
    from humanoid_gym.utils.cli import CPU_NUM_ENVS, get_args

    env_cfg, train_cfg = task_registry.get_cfgs("h1_walking")
    update_cfg_from_args(env_cfg, train_cfg, get_args(argv=["--device=cpu", "--max_iterations=3", "--seed=7",
                                                            "--run_name=x", "--resume"]))
    assert env_cfg.env.num_envs == CPU_NUM_ENVS == 16
    assert (train_cfg.runner.max_iterations, train_cfg.seed, train_cfg.runner.run_name, train_cfg.runner.resume) \
        == (3, 7, "x", True)
    update_cfg_from_args(env_cfg, None, get_args(argv=["--device=cpu", "--num_envs=3"]))
    assert env_cfg.env.num_envs == 3
    called = subprocess.run(["grep", "-rnE", r"apply_train_args|num_envs = 16|num_envs > 64",
                             os.path.join(ROOT_DIR, "humanoid_gym")], capture_output=True, text=True)
    assert called.stdout == "", called.stdout


def test_a_resumed_run_keeps_its_method_and_says_so_when_another_is_asked_for():
    """get_cfgs with a saved config and --method applies the method once and refuses one the run was
    not trained with (train.py's resume); without --method the saved one is taken."""
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.utils import task_registry

    env_cfg, train_cfg = task_registry.get_cfgs("h1_packagelift")  # SkillBlender, both skills
    saved = {"task": "h1_packagelift", "env": to_dict(env_cfg), "train": to_dict(train_cfg)}
    where = "/somewhere/logs/h1_packagelift/run_x/config.yaml"
    assert task_registry.get_cfgs("h1_packagelift", saved=saved, where=where)[1].method.name == "skillblender"
    assert task_registry.get_cfgs("h1_packagelift", saved=saved, method="skillblender", where=where)[1].method.name \
        == "skillblender"
    with pytest.raises(UserError, match=r"run /somewhere/logs/h1_packagelift/run_x trained skillblender, not ppo"):
        task_registry.get_cfgs("h1_packagelift", saved=saved, method="ppo", where=where)
    with pytest.raises(UserError, match="trained skillblender, not skillblender w/o squatting"):
        task_registry.get_cfgs("h1_packagelift", saved=saved, skills=["reaching"], where=where)
