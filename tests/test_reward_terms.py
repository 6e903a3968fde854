"""The shared reward terms (envs/base/reward_terms.py), each on a state built by hand with its value
worked out by hand; an env's `_reward_<name>` method still wins over its table (legged_gym's way)."""

import math
from types import SimpleNamespace

import pytest
import torch

from humanoid_gym.envs.base import reward_terms

T = torch.tensor
CFG = SimpleNamespace(rewards=SimpleNamespace(min_feet_dist=0.2, max_feet_dist=0.5, max_contact_force=100.0))


def state(**fields) -> SimpleNamespace:
    return SimpleNamespace(num_envs=2, device=torch.device("cpu"), dt=0.01, **fields)


# name -> (state, expected value per world)
CASES = {
    "torques": (state(torques=T([[1.0, 2.0], [0.0, 3.0]])), [5.0, 9.0]),
    "dof_vel": (state(dof_vel=T([[1.0, -1.0], [0.5, 0.0]])), [2.0, 0.25]),
    # (0.01 rad/s change in 0.01 s)^2 = 1; (0.02 / 0.01)^2 = 4
    "dof_acc": (state(dof_vel=T([[0.0], [0.0]]), last_dof_vel=T([[0.01], [0.02]])), [1.0, 4.0]),
    # upright: 0.5 * (1 + 1); tilted by roll 0.1 with gravity's xy 0.05: 0.5 * (e^-1 + e^-1)
    "orientation": (state(base_euler=T([[0.0, 0.0, 3.0], [0.1, 0.0, 0.0]]),
                          projected_gravity=T([[0.0, 0.0, -1.0], [0.0, 0.05, -1.0]])), [1.0, math.exp(-1.0)]),
    # body 1 pushed at 0.5 N (counts), body 2 at 0.05 N (does not); body 0 is not penalised
    "collision": (state(penalized_bodies=[1, 2],
                        contact_forces=T([[[9.0, 0, 0], [0, 0, 0.5], [0, 0, 0.05]], [[0, 0, 0], [0, 0, 0], [0, 0, 0]]])),
                  [1.0, 0.0]),
    # a = 1, a_1 = 0, a_2 = 0: 1 + 1 + 0.05; constant a = 1: 0 + 0 + 0.05
    "action_smoothness": (state(actions=T([[1.0], [1.0]]), last_actions=T([[0.0], [1.0]]),
                                last_last_actions=T([[0.0], [1.0]])), [2.05, 0.05]),
    "base_acc": (state(root_vel=T([[0.0] * 6, [1.0] + [0.0] * 5]), last_root_vel=T([[0.0] * 6, [0.0] * 6])),
                 [1.0, math.exp(-3.0)]),
    # feet 0.3 m apart (inside [0.2, 0.5]): 1; 0.1 m apart: 0.5 * (e^-10 + 1)
    "feet_distance": (state(foot_pos=T([[[0.0, 0.0, 0.0], [0.0, 0.3, 0.0]], [[0.0, 0.0, 0.1], [0.1, 0.0, 0.0]]])),
                      [1.0, 0.5 * (math.exp(-10.0) + 1.0)]),
    # feet bodies 0 and 2: 150 N over a 100 N limit counts 50; 700 N is capped at 400
    "feet_contact_forces": (state(foot_bodies=T([0, 2]), contact_forces=T([[[0, 0, 150.0], [0, 0, 999.0], [0, 0, 50.0]],
                                                                       [[0, 0, 700.0], [0, 0, 0.0], [0, 0, 0.0]]])),
                            [50.0, 400.0]),
    # joints 0 (left hip) and 1 (right hip) of 3: at default 1; left hip 0.3 off: e^-20 - 0.01 * 0.3
    "default_joint_pos": (state(dof_pos=T([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0]]), default_dof_pos=T([0.0, 0.0, 0.0]),
                                hip_yaw_roll_idx=T([0, 1]), hip_yaw_roll_left=T([True, False])),
                          [1.0, math.exp(-20.0) - 0.003]),
    # upper body joints 1 and 2, mean |Δq| 0.25 in world 2: e^-1
    "upper_body_pos": (state(dof_pos=T([[9.0, 0.5, -0.5], [0.0, 0.5, 0.0]]), default_dof_pos=T([0.0, 0.5, -0.5]),
                             upper_body_idx=T([1, 2])), [1.0, math.exp(-1.0)]),
}


def test_every_shared_term_has_a_hand_built_case():
    assert sorted(CASES) == sorted(reward_terms.SHARED_TERMS)


@pytest.mark.parametrize("name", sorted(CASES))
def test_a_shared_term_on_a_state_built_by_hand(name):
    s, expected = CASES[name]
    value = reward_terms.SHARED_TERMS[name](s, CFG)
    assert value.shape == (2,)
    torch.testing.assert_close(value, T(expected), rtol=1e-5, atol=1e-6)


def test_collision_without_penalised_bodies_is_zero():
    value = reward_terms.collision(state(penalized_bodies=[], contact_forces=torch.ones(2, 3, 3)), CFG)
    assert value.tolist() == [0.0, 0.0]


def test_a_subclass_s_reward_method_wins_over_the_table_and_a_scale_needs_a_term():
    """legged_gym's convention: `_reward_<name>` of a user's subclass is the term of that scale."""
    from humanoid_gym.envs.catalog import H1SquattingCfg
    from humanoid_gym.envs.skills.squatting import SquattingEnv

    class DoubledTorques(SquattingEnv):
        def _reward_torques(self):
            return 2.0 * reward_terms.torques(self, self.cfg)

    cfg = H1SquattingCfg()
    cfg.env.num_envs = 2
    env = DoubledTorques(cfg=cfg, device="cpu")
    env.step(torch.zeros(2, env.num_actions))
    torch.testing.assert_close(env.reward_functions["torques"](), 2.0 * reward_terms.torques(env, env.cfg))
    torch.testing.assert_close(env.reward_functions["dof_vel"](), reward_terms.dof_vel(env, env.cfg))

    class Misspelt(H1SquattingCfg):
        class rewards(H1SquattingCfg.rewards):
            class scales(H1SquattingCfg.rewards.scales):
                torqes = -1e-5

    cfg = Misspelt()
    cfg.env.num_envs = 2
    with pytest.raises(AttributeError, match="scale for 'torqes' but no _reward_torqes"):
        SquattingEnv(cfg=cfg, device="cpu")
