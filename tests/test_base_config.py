"""Config classes: instantiation, to_dict, update_from_dict refusing unknown keys, derive."""

import pytest

from humanoid_gym.envs.base.base_config import BaseConfig, derive, to_dict, update_from_dict
from humanoid_gym.utils.errors import UserError


class Cfg(BaseConfig):
    class rewards:
        base_height_target = 0.9
        only_positive_rewards = True

        class scales:
            tracking_lin_vel = 1.0

    class env:
        num_envs = 8


def test_update_from_dict_writes_known_keys():
    cfg = Cfg()
    update_from_dict(cfg, {"rewards": {"scales": {"tracking_lin_vel": 2.0}}, "env": {"num_envs": 4}})
    assert cfg.rewards.scales.tracking_lin_vel == 2.0 and cfg.env.num_envs == 4
    assert Cfg.rewards.scales.tracking_lin_vel == 1.0  # the class is untouched


def test_update_from_dict_names_the_full_path_and_the_nearest_keys():
    with pytest.raises(UserError) as e:
        update_from_dict(Cfg(), {"rewards": {"scales": {"traking_lin_vel": 2.0}}})
    assert "'rewards.scales.traking_lin_vel'" in str(e.value)
    assert "tracking_lin_vel" in str(e.value)
    with pytest.raises(UserError, match=r"'rewardz'.*rewards"):
        update_from_dict(Cfg(), {"rewardz": {}})
    with pytest.raises(UserError, match=r"'env\.zzz'.*known: num_envs"):
        update_from_dict(Cfg(), {"env": {"zzz": 1}})


def test_derive_is_a_subclass_with_nested_overrides():
    Derived = derive(Cfg, "DerivedCfg", {"rewards": {"base_height_target": 1.0, "scales": {"tracking_lin_vel": 3.0}}})
    assert issubclass(Derived, Cfg) and Derived.__name__ == "DerivedCfg"
    assert issubclass(Derived.rewards.scales, Cfg.rewards.scales)
    assert Derived.env is Cfg.env  # untouched groups are inherited, not copied
    d = to_dict(Derived())
    assert d["rewards"] == {"base_height_target": 1.0, "only_positive_rewards": True, "scales": {"tracking_lin_vel": 3.0}}
    with pytest.raises(UserError, match="rewards.scales.tracking"):
        derive(Cfg, "Bad", {"rewards": {"scales": {"tracking": 1.0}}})
