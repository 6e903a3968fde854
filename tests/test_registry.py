"""The registry: one object at legged_gym's address (`from humanoid_gym.utils import get_args,
task_registry`), importable first, above envs/ and rl/, every catalog name registered; a legged_gym
user's train and play scripts run as written; one config resolution per run, whose layers
`--print_config` shows; misspelt keys refused wherever a config is written."""

import dataclasses
import os
import pkgutil
import re
import subprocess
import sys
from types import SimpleNamespace

import pytest
import yaml
from helpers import run_script

import humanoid_gym.utils
from humanoid_gym import ROOT_DIR
from humanoid_gym.utils.errors import UserError

UP_IMPORT = re.compile(r"^\s*(from|import) humanoid_gym(\.registry| import registry|\.utils import .*task_registry)",
                       re.M)
CPU = ["--device=cpu", "--num_envs=2"]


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
    from humanoid_gym.run import update_cfg_from_args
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


# ------------------------------------------------------------------- a legged_gym user's scripts
LEGGED_GYM_TRAIN = '''
from humanoid_gym.envs import *
from humanoid_gym.utils import get_args, task_registry


def train(args):
    env, env_cfg = task_registry.make_env(name=args.task, args=args)
    ppo_runner, train_cfg = task_registry.make_alg_runner(env=env, name=args.task, args=args)
    ppo_runner.learn(num_learning_iterations=train_cfg.runner.max_iterations, init_at_random_ep_len=True)


if __name__ == "__main__":
    args = get_args()
    train(args)
'''

# legged_gym's play.py, but for rsl_rl 5's step, which returns (obs, rewards, dones, extras)
LEGGED_GYM_PLAY = '''
import torch

from humanoid_gym.envs import *
from humanoid_gym.utils import get_args, task_registry


def play(args):
    env_cfg, train_cfg = task_registry.get_cfgs(name=args.task)
    env_cfg.env.num_envs = min(env_cfg.env.num_envs, 50)
    env_cfg.terrain.num_rows = 5
    env_cfg.terrain.num_cols = 5
    env_cfg.terrain.curriculum = False
    env_cfg.noise.add_noise = False
    env_cfg.domain_rand.randomize_friction = False
    env_cfg.domain_rand.push_robots = False
    env, _ = task_registry.make_env(name=args.task, args=args, env_cfg=env_cfg)
    obs = env.get_observations()
    train_cfg.runner.resume = True
    ppo_runner, train_cfg = task_registry.make_alg_runner(env=env, name=args.task, args=args, train_cfg=train_cfg)
    policy = ppo_runner.get_inference_policy(device=env.device)
    total = torch.zeros(env.num_envs)
    for i in range(10):
        actions = policy(obs.detach())
        obs, rews, dones, infos = env.step(actions.detach())
        total += rews.cpu()
    print(f"played 10 steps on {env.num_envs} envs: return {total.mean().item():.3f}")


if __name__ == "__main__":
    args = get_args()
    play(args)
'''


@pytest.fixture(scope="module")
def legged_gym_run(tmp_path_factory):
    """A legged_gym-style train.py run (2 iterations), then its play.py with --load_run: (logs, run, play's stdout)."""
    tmp = tmp_path_factory.mktemp("legged_gym_user")
    (tmp / "train.py").write_text(LEGGED_GYM_TRAIN)
    (tmp / "play.py").write_text(LEGGED_GYM_PLAY)
    env = dict(os.environ, HUMANOID_GYM_LOGS=str(tmp / "logs"), PYTHONPATH=ROOT_DIR)
    flags = ["--task=h1_walking", *CPU]

    def run(script, *argv):
        done = subprocess.run([sys.executable, script, *flags, *argv], capture_output=True, text=True, env=env,
                              cwd=tmp, timeout=900)
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-4000:]
        return done.stdout

    run("train.py", "--max_iterations=2")
    (run_name,) = os.listdir(tmp / "logs" / "h1_walking")
    played = run("play.py", f"--load_run={run_name}")
    return tmp / "logs", tmp / "logs" / "h1_walking" / run_name, played


@pytest.mark.slow
def test_a_legged_gym_user_s_train_and_play_scripts_run(legged_gym_run):
    from humanoid_gym.utils import runs

    logs, run, played = legged_gym_run
    assert {"config.yaml", "model_0.pt", "model_1.pt"} <= set(os.listdir(run))
    saved = runs.load_config(str(run))
    assert saved["task"] == "h1_walking" and saved["env"]["env"]["num_envs"] == 2
    assert saved["train"]["runner"]["max_iterations"] == 2
    assert runs.ended_how(str(run)) == "process exited"  # so -1 takes it
    assert f"resuming from {run / 'model_1.pt'} at iteration 2" in played
    assert "played 10 steps on 2 envs: return " in played
    assert os.listdir(logs / "h1_walking") == [run.name]  # play's runner made no run that stays


def test_play_and_evaluate_print_config_marks_the_saved_run_and_the_protocol(legged_gym_run, monkeypatch, capsys):
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.run import resolve
    from humanoid_gym.utils.cli import get_args

    logs, run, _ = legged_gym_run
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(logs))
    code, out, err = run_script("play", "--task=h1_walking", "--device=cpu", "--print_config",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    rebuilt = resolve(get_args(argv=["--task=h1_walking", "--device=cpu"]), "evaluation protocol")
    env_cfg, train_cfg = rebuilt.env_cfg, rebuilt.train_cfg
    assert yaml.safe_load(out) == {"env": to_dict(env_cfg), "train": to_dict(train_cfg)}
    lines = out.splitlines()
    assert "    max_iterations: 2  # saved run" in lines  # train.py's --max_iterations=2
    assert "    num_envs: 1  # command line" in lines  # play's default
    assert "    add_noise: false  # evaluation protocol" in lines
    assert not os.path.exists(run / "exported")  # nothing was built or written

    code, out, err = run_script("evaluate", "--task=h1_walking", "--device=cpu", "--print_config",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    lines = out.splitlines()
    assert "    fixed: [1.0, 0.0, 0.0, 0.0]  # evaluation protocol: paper" in lines  # walking at 1 m/s
    assert "    num_envs: 4  # command line" in lines
    assert not os.path.exists(run / "evaluation")


# --------------------------------------------------------------------------------- --print_config
def test_print_config_round_trips_and_names_the_robot_and_method_layers(monkeypatch, capsys):
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.rl.profiles import resolve_ppo_profile
    from humanoid_gym.run import update_cfg_from_args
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


# ------------------------------------------------------------------------------- misspelt keys
def test_robot_overrides_refuse_unknown_keys_at_every_level():
    from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfgPPO
    from humanoid_gym.envs.catalog import CATALOG, check_robots
    from humanoid_gym.envs.robots.g1 import G1
    from humanoid_gym.envs.robots.h1 import H1
    from humanoid_gym.envs.robots.robot import robot_configs
    from humanoid_gym.envs.skills.walking import WalkingCfg

    typo = dataclasses.replace(H1, overrides={"walking": {"rewards": {"base_hieght_target": 1.0}}})
    with pytest.raises(UserError, match=r"rewards\.base_hieght_target.*base_height_target"):
        robot_configs(typo, "walking", WalkingCfg, LeggedRobotCfgPPO)
    check_robots(CATALOG)  # the shipped robots name only their own skills and tasks
    for table in ("overrides", "ppo_overrides", "subgoal_clamps"):
        typo = dataclasses.replace(G1, **{table: {**getattr(G1, table), "walkng": {}}})
        entries = [e._replace(robot=typo) if e.robot is G1 else e for e in CATALOG]
        with pytest.raises(UserError, match=rf"^robot g1: {table} key 'walkng' is none of its skills or tasks; "
                                            r"did you mean walking\?$"):
            check_robots(entries)


def test_a_misspelt_method_option_is_refused():
    from humanoid_gym.rl.methods import MCPCfg, apply_method
    from humanoid_gym.utils import task_registry

    class MyMCPCfg(MCPCfg):
        class options(MCPCfg.options):
            skil_std = 0.2

    _, train_cfg = task_registry.get_cfgs("h1_buttonpress")
    train_cfg.method = MyMCPCfg()  # a task's own `class method(MCPCfg)`
    with pytest.raises(UserError, match=r"unknown option 'method\.options\.skil_std'; did you mean skill_std\?"):
        apply_method(train_cfg, "h1_buttonpress", "mcp")


def test_a_saved_config_rebuilds_and_a_typo_in_it_is_refused(tmp_path):
    from humanoid_gym.run import config_dicts
    from humanoid_gym.utils import runs, task_registry

    env, train = config_dicts(*task_registry.get_cfgs("g1_reaching"))
    env["rewards"]["scales"]["wrist_pos"] = 3.0
    env["env"]["send_timeouts"] = True  # saved by runs from before the key was retired
    env_cfg, _ = task_registry.get_cfgs("g1_reaching", saved={"env": env, "train": train})
    assert env_cfg.rewards.scales.wrist_pos == 3.0
    walk_env, walk_train = config_dicts(*task_registry.get_cfgs("h1_walking"))
    walk_env["terrain"]["mesh_type"] = "plane"  # a walking run trained on flat ground is rebuilt flat
    assert task_registry.get_cfgs("h1_walking", saved={"env": walk_env, "train": walk_train})[0].terrain.mesh_type == "plane"
    env["rewards"]["scales"]["wrist_poss"] = 1.0
    with pytest.raises(UserError, match=r"^run/config\.yaml: unknown config key 'env\.rewards\.scales\.wrist_poss'; "
                                        r"did you mean wrist_pos"):
        task_registry.get_cfgs("g1_reaching", saved={"env": env, "train": train}, where="run/config.yaml")
    task_env, task_train = config_dicts(*task_registry.get_cfgs("g1_buttonpress"))
    task_train["method"]["options"] = {"skill_std": 0.5}  # an MCP option in a SkillBlender run
    with pytest.raises(UserError, match=r"'train\.method\.options\.skill_std'; there are none"):
        task_registry.get_cfgs("g1_buttonpress", saved={"env": task_env, "train": task_train})

    runs.save_config(str(tmp_path), "g1_reaching", *config_dicts(*task_registry.get_cfgs("g1_reaching")))
    saved = yaml.safe_load(open(tmp_path / "config.yaml"))
    saved["endd"] = {"how": "completed"}
    yaml.safe_dump(saved, open(tmp_path / "config.yaml", "w"))
    with pytest.raises(UserError, match=r"unknown top-level key 'endd'; did you mean ended\?"):
        runs.load_config(str(tmp_path))


@pytest.mark.parametrize("task, waist", [("h1_walking", "torso_joint"), ("g1_walking", "waist_yaw_joint"),
                                         ("h1_2_reaching", "torso_joint")])
def test_joint_groups_come_from_the_robot_data(skill_env, task, waist):
    env = skill_env(task)
    names = [env.dof_names[i] for i in env.joint_group("waist")]
    assert names == [waist]
    arms = [env.dof_names[i] for i in env.joint_group("arms")]
    assert len(arms) == 8 and all("shoulder" in n or "elbow" in n for n in arms)
    upper = [env.dof_names[i] for i in env.upper_body_idx.tolist()]
    assert upper == ([waist] if task.endswith("reaching") else sorted([waist] + arms, key=env.dof_names.index))


def test_no_robot_entry_restates_a_default():
    """A robot's overrides hold only numbers that differ from the skill's or task's own config class, so
    changing a default is one edit (a restated one would silently keep the old value for that robot)."""
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.envs.catalog import CATALOG

    def leaves(tree, path=()):
        for key, value in tree.items():
            if isinstance(value, dict) and value:
                yield from leaves(value, path + (key,))
            else:
                yield path + (key,), value

    def lookup(tree, path):
        for key in path:
            if not isinstance(tree, dict) or key not in tree:
                return object()  # not in the base: a value of the robot's own
            tree = tree[key]
        return tree

    restated = {}
    for entry in CATALOG:
        key = entry.name[len(entry.robot.name) + 1:]
        base = to_dict(entry.env_cfg.__bases__[0]())
        for path, value in leaves(entry.robot.overrides.get(key, {})):
            if lookup(base, path) == value:
                restated.setdefault(entry.robot.name, []).append(f"{key}: {'.'.join(path)} = {value}")
    assert not restated, restated


def test_a_resumed_run_keeps_its_method_and_says_so_when_another_is_asked_for():
    """get_cfgs with a saved config and --method applies the method once and refuses one the run was
    not trained with (train.py's resume); without --method the saved one is taken."""
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.utils import task_registry
    from humanoid_gym.utils.errors import UserError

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
