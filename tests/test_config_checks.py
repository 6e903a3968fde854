"""Misspelt keys are refused wherever a config is written (robot overrides, method options, a saved
config.yaml); the robot data names real joints and restates no default."""

import dataclasses

import pytest
import yaml

from humanoid_gym.utils.errors import UserError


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
