"""rl/profiles.py promises that a named PPO profile sets exactly the values its table entry names
(and runner.profile) over the config classes' values, whatever a saved run held before; that "auto"
picks the device's profile; that a resolved saved run asked for nothing keeps its values; and that
an unknown name is one UserError that changes nothing."""

import pytest
import torch

from humanoid_gym.envs.base.base_config import to_dict
from humanoid_gym.rl.profiles import PPO_PROFILES, resolve_ppo_profile
from humanoid_gym.utils import task_registry
from humanoid_gym.utils.errors import UserError

TASK = "h1_walking"


def fresh():
    return task_registry.get_cfgs(TASK)[1]


def leaves(tree, prefix=()):
    """{(group, ..., key): value} of a nested dict."""
    out = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(leaves(value, prefix + (key,)))
        else:
            out[prefix + (key,)] = value
    return out


def profiled_keys():
    """Every (group, key) some profile sets: the ones a profile asked for must put back first."""
    return sorted({(g, k) for p in PPO_PROFILES.values() for g, values in p.items() for k in values})


@pytest.mark.parametrize("name", list(PPO_PROFILES))
def test_a_profile_changes_exactly_the_values_it_names(name):
    cfg = fresh()
    before = leaves(to_dict(cfg))
    assert resolve_ppo_profile(cfg, "cpu", name) == name
    after = leaves(to_dict(cfg))
    changed = {path for path in before if before[path] != after[path]}
    named = {(g, k) for g, values in PPO_PROFILES[name].items() for k, v in values.items()
             if before[(g, k)] != v}  # a profile value equal to the class's changes nothing
    assert changed == named | {("runner", "profile")}
    for group, values in PPO_PROFILES[name].items():
        for key, value in values.items():
            assert after[(group, key)] == value
    assert after[("runner", "profile")] == name


@pytest.mark.parametrize("previous", list(PPO_PROFILES))
@pytest.mark.parametrize("name", list(PPO_PROFILES))
def test_a_profile_asked_for_on_a_resumed_run_replaces_every_saved_profile_value(previous, name):
    """A run saved under `previous` (its values in config.yaml), resumed with --profile=name: no
    value of the earlier profile may survive where the new one does not set it."""
    saved = fresh()
    resolve_ppo_profile(saved, "cpu", previous)
    resumed = fresh()  # the saved run rebuilt: its values written over the config classes'
    for group, key in profiled_keys():
        setattr(getattr(resumed, group), key, getattr(getattr(saved, group), key))
    resumed.runner.profile = previous
    resolve_ppo_profile(resumed, "cpu", name)
    expected = fresh()
    resolve_ppo_profile(expected, "cpu", name)  # the same profile on a new run
    assert to_dict(resumed) == to_dict(expected)


@pytest.mark.parametrize("device,name", [("cpu", "cpu"), (torch.device("cpu"), "cpu"),
                                         ("cuda:0", "reference"), ("cuda", "reference")])
def test_auto_resolves_to_the_device_s_profile_as_asking_for_it_would(device, name):
    cfg = fresh()
    assert cfg.runner.profile == "auto"  # the config classes' default, which this test is about
    assert resolve_ppo_profile(cfg, device) == name
    asked = fresh()
    resolve_ppo_profile(asked, device, name)
    assert to_dict(cfg) == to_dict(asked)
    # "auto" asked for on the command line is the same as the default
    explicit = fresh()
    assert resolve_ppo_profile(explicit, device, "auto") == name and to_dict(explicit) == to_dict(cfg)


def test_a_resolved_run_asked_for_nothing_keeps_even_hand_edited_profile_values():
    cfg = fresh()
    resolve_ppo_profile(cfg, "cpu")
    for group, key in profiled_keys():  # a saved run's values that no profile has
        setattr(getattr(cfg, group), key, getattr(getattr(cfg, group), key) * 3)
    saved = to_dict(cfg)
    assert resolve_ppo_profile(cfg, "cuda:0") is None  # another device does not re-resolve it
    assert to_dict(cfg) == saved


def test_an_unknown_profile_is_one_user_error_naming_every_known_one_and_changes_nothing():
    cfg = fresh()
    resolve_ppo_profile(cfg, "cpu", "cpu")
    saved = to_dict(cfg)
    with pytest.raises(UserError) as error:
        resolve_ppo_profile(cfg, "cpu", "gpu")
    message = str(error.value)
    assert "'gpu'" in message and "\n" not in message
    assert all(known in message for known in ["auto", *PPO_PROFILES])
    assert to_dict(cfg) == saved  # checked before anything was reset


def test_a_new_run_applies_the_profile_its_config_classes_name():
    """A task whose PPO class says `runner.profile = "cpu_5x2"` gets those values on a new run (not
    only the name), and an unknown name there is the same one-line error as on the command line."""
    cfg = fresh()
    cfg.runner.profile = "cpu_5x2"
    assert resolve_ppo_profile(cfg, "cuda:0", new_run=True) == "cpu_5x2"
    for group, values in PPO_PROFILES["cpu_5x2"].items():
        assert all(getattr(getattr(cfg, group), key) == value for key, value in values.items())
    cfg.runner.profile = "gpu"
    with pytest.raises(UserError, match="unknown PPO profile 'gpu'"):
        resolve_ppo_profile(cfg, "cuda:0", new_run=True)
