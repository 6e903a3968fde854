"""envs/base/config_layers.py promises that `ConfigLayers`, fed one snapshot per layer of a config's
resolution, marks every value that differs from the base class with the last layer that changed it
(later layers win, a value put back to the base's is unmarked), and writes the result as YAML that
reads back to exactly the last snapshot, with a legend of the layers that set something and where
each is written. (The `--print_config` command line itself: test_print_config.py.)"""

import os

import yaml

from humanoid_gym import ROOT_DIR
from humanoid_gym.envs.base.base_config import derive, to_dict
from humanoid_gym.envs.base.config_layers import ConfigLayers, class_layer, source_of
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg, LeggedRobotCfgPPO


def _layers():
    return ConfigLayers(LeggedRobotCfg, LeggedRobotCfgPPO), LeggedRobotCfg(), LeggedRobotCfgPPO()


def test_a_later_layer_wins_and_is_named():
    layers, env, train = _layers()
    env.control.decimation += 1
    env.sim.dt *= 2
    layers.record("one", env, train, source="one.py")
    env.control.decimation += 1  # changed again: "two" set the value the run gets
    layers.record("two", env)  # the PPO config unchanged by this layer
    train.runner.max_iterations += 5
    layers.record("three", train_cfg=train)
    assert layers.marks("env") == {("control", "decimation"): "two", ("sim", "dt"): "one"}
    assert layers.marks("train") == {("runner", "max_iterations"): "three"}


def test_a_value_put_back_is_named_by_the_layer_that_put_it_back_or_unmarked_at_the_base():
    layers, env, train = _layers()
    base_scale = env.control.action_scale
    env.control.action_scale, env.control.decimation = base_scale * 2, env.control.decimation + 1
    layers.record("a", env, train)
    env.control.action_scale = base_scale * 3
    env.control.decimation = LeggedRobotCfg.control.decimation  # back to the base class's value
    layers.record("b", env, train)
    env.control.action_scale = base_scale * 2  # a's value again, but b's was in force before c
    layers.record("c", env, train)
    assert layers.marks("env") == {("control", "action_scale"): "c"}
    assert layers.marks("train") == {}


def test_a_key_the_base_class_lacks_is_marked_by_the_layer_that_added_it():
    layers, env, train = _layers()
    layers.record("task", env, train)
    env.init_state.default_joint_angles["knee"] = 0.3  # a free-form dict: empty in the base class
    layers.record("robot: test", env)
    assert layers.marks("env") == {("init_state", "default_joint_angles", "knee"): "robot: test"}


def test_the_yaml_reads_back_exactly_and_marks_only_changed_values():
    layers, env, train = _layers()
    # strings YAML would read as another type or cut at a comment if they were written bare
    env.asset.name, env.asset.file, env.asset.variant = "yes", "a: b # c.xml", "1.0"
    env.init_state.default_joint_angles = {"null": 0.1, "hip": -0.2}
    env.asset.reference_foot_box = [0.1, None, float(3)]
    train.runner.run_name = ""
    layers.record("layer one", env, train)
    text = layers.yaml()
    assert yaml.safe_load(text) == {"env": to_dict(env), "train": to_dict(train)}
    assert set(layers.marks("env")) == {("asset", "name"), ("asset", "file"), ("asset", "variant"),
                                        ("asset", "reference_foot_box"), ("init_state", "default_joint_angles", "null"),
                                        ("init_state", "default_joint_angles", "hip")}
    assert layers.marks("train") == {}  # run_name is the base class's ""
    # one marked line per marked value, and the mark is a comment, not part of the value
    assert sum(line.endswith("  # layer one") for line in text.splitlines()) == 6


def test_the_legend_lists_only_layers_that_set_something_in_the_order_applied():
    layers, env, train = _layers()
    layers.record("task: Mine", env, train, source="mine.py")  # changes nothing
    env.control.decimation += 1
    layers.record("robot: r", env)
    train.runner.max_iterations += 1
    layers.record("command line", env, train, source="argv")
    text = layers.yaml(header="first line\n\nthird")
    lines = text.splitlines()
    assert lines[:3] == ["# first line", "#", "# third"]
    legend = [line for line in lines if line.startswith("#   ")]
    assert legend == ["#   robot: r", "#   command line  (argv)"]
    assert "mine.py" not in text


def test_only_a_class_made_with_a_layer_names_it_and_its_subclasses_are_task_classes():
    robot_cls = derive(LeggedRobotCfg, "XCfg", {"control": {"decimation": 3}}, layer="robot: x")

    class MineCfg(robot_cls):
        pass

    assert class_layer(robot_cls) == "robot: x"
    assert class_layer(MineCfg) == "task: MineCfg"  # the mark is the class's own, not inherited
    assert source_of(MineCfg) == os.path.relpath(__file__, ROOT_DIR)
    with open(os.path.join(ROOT_DIR, source_of(LeggedRobotCfg))) as f:
        assert "class LeggedRobotCfg(" in f.read()
    assert source_of(int) == ""  # a built-in has no source file


def _get(tree, path):
    for key in path:
        tree = tree[key] if isinstance(tree, dict) and key in tree else None
    return tree


def test_every_registered_value_is_marked_by_the_last_class_or_registry_that_changed_it():
    from humanoid_gym.envs.catalog import CATALOG
    from humanoid_gym.registry import config_layers
    from humanoid_gym.utils import task_registry

    for entry in CATALOG:
        layers = config_layers()
        env_cfg, train_cfg = task_registry.env_cfgs[entry.name], task_registry.train_cfgs[entry.name]
        layers.record_classes(env_cfg, train_cfg)
        for part, registered, robot_cls in (("env", env_cfg, entry.env_cfg), ("train", train_cfg, entry.train_cfg)):
            # the robot's class derives from the skill's or task's own (envs/robots/robot.py)
            final, robot, task = to_dict(registered), to_dict(robot_cls()), to_dict(robot_cls.__bases__[0]())
            for path, mark in layers.marks(part).items():
                if _get(final, path) != _get(robot, path):
                    assert mark == "registry", (entry.name, path, mark)
                elif _get(robot, path) != _get(task, path):
                    assert mark == f"robot: {entry.robot.name}", (entry.name, path, mark)
                else:
                    assert mark.startswith("task: "), (entry.name, path, mark)
        for label, source in layers.sources.items():
            if label.startswith("task: "):  # a config class written in the project, found by its file
                with open(os.path.join(ROOT_DIR, source)) as f:
                    assert f"class {label[len('task: '):]}(" in f.read(), (entry.name, label, source)
