"""utils/config_check.py promises that a value read back from a run's config.yaml that cannot be what
the config class holds there (a string for a whole number, a number for a switch, a word among a
mapping of joint angles) is one UserError naming the file, the dotted key, the value and an example
of what fits, while what a hand edit may legitimately write (1 for a float, null for an optional
value, a new joint in a mapping of numbers) passes; and that a run's numbers are finite and its seed
one numpy can take. (Non-positive time steps and the scripts' one-line errors: test_config_numbers.py.)"""

import math
import re

import numpy as np
import pytest

from humanoid_gym.utils.cli import SEED_LIMIT
from humanoid_gym.utils.config_check import check_saved_types, check_values
from humanoid_gym.utils.errors import UserError


@pytest.fixture(scope="module")
def h1_cfg():
    from humanoid_gym.utils import task_registry

    return task_registry.get_cfgs("h1_walking")[0]  # H1's joint angles: a mapping of numbers


def _leaf(cfg, dotted):
    for key in dotted.split("."):
        cfg = cfg[key] if isinstance(cfg, dict) else getattr(cfg, key)
    return cfg


def _nested(dotted, value):
    for key in reversed(dotted.split(".")):
        value = {key: value}
    return value


@pytest.mark.parametrize("dotted, value", [
    ("control.decimation", "two"),  # the hand edit the module was written for
    ("control.decimation", 2.5),  # a fraction where a count is held
    ("control.decimation", True),  # a switch is not a number
    ("init_state.random_yaw", 1),  # nor a number a switch
    ("init_state.pos", "0 0 1"),
    ("asset.name", 3),
    ("control", None),  # a whole group cannot be nulled
])
def test_a_value_of_the_wrong_type_is_one_error_naming_the_file_and_key(h1_cfg, dotted, value):
    with pytest.raises(UserError) as caught:
        check_saved_types(h1_cfg, _nested(dotted, value), "run/config.yaml", "env.")
    message = str(caught.value)
    assert message.startswith(f"run/config.yaml: 'env.{dotted}' is {value!r} "), message
    if dotted != "control":  # the error shows what the config holds there, as an example of what fits
        assert f"like {_leaf(h1_cfg, dotted)!r}" in message, message


@pytest.mark.parametrize("dotted, value", [
    ("control.action_scale", 1),  # a whole number where a float is held: yaml and users write 1
    ("asset.file", None),  # null for a path: optional
    ("asset.reference_foot_box", [0.1, 0.05, 0.02, 0.0, 0.0, -0.02]),  # a list where None is held
    ("init_state.default_joint_angles.new_joint", 0.2),  # a joint the robot's mapping did not name
    ("runner.load_run", "2026-01-01_00-00-00"),  # a run's name or its index
    ("runner.load_run", 3),
    ("control.no_such_key", "x"),  # unknown keys are the loader's to refuse, not this check's
])
def test_what_a_hand_edit_may_write_passes(h1_cfg, dotted, value):
    from humanoid_gym.utils import task_registry

    part = "train" if dotted.startswith("runner") else "env"
    cfg = task_registry.get_cfgs("h1_walking")[1] if part == "train" else h1_cfg
    check_saved_types(cfg, _nested(dotted, value), "run/config.yaml", f"{part}.")


@pytest.mark.parametrize("angle", ["bent", True, None, [0.1]])
def test_an_entry_of_a_mapping_of_numbers_must_stay_a_number(h1_cfg, angle):
    joint = next(iter(h1_cfg.init_state.default_joint_angles))
    saved = {"init_state": {"default_joint_angles": {joint: angle}}}
    with pytest.raises(UserError, match=rf"^w: 'env\.init_state\.default_joint_angles\.{joint}' is "
                                        rf"{re.escape(repr(angle))}, but the config expects a number"):
        check_saved_types(h1_cfg, saved, "w", "env.")


def test_a_hand_edited_config_yaml_is_refused_before_it_is_written_in():
    from humanoid_gym.run import config_dicts
    from humanoid_gym.utils import task_registry

    env, train = config_dicts(*task_registry.get_cfgs("h1_walking"))
    env["control"]["decimation"] = "two"
    with pytest.raises(UserError, match=r"^logs/x/config\.yaml: 'env\.control\.decimation' is 'two'"):
        task_registry.get_cfgs("h1_walking", saved={"env": env, "train": train}, where="logs/x/config.yaml")
    assert task_registry.env_cfgs["h1_walking"].control.decimation != "two"


def _configs():
    from humanoid_gym.run import config_dicts
    from humanoid_gym.utils import task_registry

    return config_dicts(*task_registry.get_cfgs("h1_walking"))


def test_the_shipped_config_passes_and_a_non_finite_number_anywhere_is_named():
    env, train = _configs()
    check_values(env, train, "h1_walking")
    env["init_state"]["pos"][1] = math.nan  # inside a list: named by its index
    with pytest.raises(UserError, match=r"^here: 'env\.init_state\.pos\[1\]' is nan; config numbers must be finite$"):
        check_values(env, train, "here")
    env, train = _configs()
    joint = next(iter(env["init_state"]["default_joint_angles"]))
    env["init_state"]["default_joint_angles"][joint] = -math.inf
    with pytest.raises(UserError, match=rf"'env\.init_state\.default_joint_angles\.{joint}' is -inf"):
        check_values(env, train, "here")


def test_a_seed_passes_exactly_when_numpy_can_take_it():
    env, train = _configs()
    for seed in (-1, 0, SEED_LIMIT - 1):  # -1: draw one
        train["seed"] = seed
        check_values(env, train, "cfg")
        if seed >= 0:
            np.random.RandomState(seed)  # np.random.seed's range (run.set_seed), without the global state
    for seed in (-2, SEED_LIMIT):
        with pytest.raises(ValueError):
            np.random.RandomState(seed)
        train["seed"] = seed
        with pytest.raises(UserError, match=rf"^cfg: 'train\.seed' must be -1 .*\(got {seed}\)$"):
            check_values(env, train, "cfg")
