"""The reward terms that are functions of (state, cfg), every one in an env's table (the shared ones
in envs/base/reward_terms.py, walking's in envs/skills/walking_rewards.py, the goal terms beside their
env), each on a state built by hand with its value worked out by hand; an env's `_reward_<name>`
method still wins over its table (legged_gym's way)."""

import math
from types import SimpleNamespace

import pytest
import torch

from humanoid_gym.envs.base import reward_terms
from humanoid_gym.envs.skills import reaching, squatting, stepping, walking_rewards
from humanoid_gym.envs.tasks import button_press, cabinet_close, football_shoot, task_env

T = torch.tensor
CFG = SimpleNamespace(rewards=SimpleNamespace(min_feet_dist=0.2, max_feet_dist=0.5, max_contact_force=100.0,
                                             tracking_sigma=5.0, target_feet_height=0.1, max_knee_dist=0.25,
                                             base_height_target=0.89))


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


def velocity(cmd, lin, ang, **more) -> SimpleNamespace:
    """Two worlds' command (v_x, v_y, yaw rate) and base-frame velocities."""
    return state(commands=T([[*c, 0.0] for c in cmd]), base_lin_vel=T(lin), base_ang_vel=T(ang), **more)


STILL = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
WALKING_CASES = {
    # 0.01 m in 0.01 s: 1 m/s, sqrt 1 for the foot in contact; the lifted foot's 2 m/s does not count
    "foot_slip": (state(foot_pos=T([[[0.01, 0, 0], [0.02, 0, 0]], [[0.0, 0, 0], [0.0, 0, 0]]]),
                        last_foot_pos=torch.zeros(2, 2, 3), foot_contact=T([[True, False], [True, True]])), [1.0, 0.0]),
    # on the command: 1; 0.2 m/s off in y: exp(-5 * 0.04)
    "tracking_lin_vel": (velocity([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 0.2, 0.0]], STILL),
                         [1.0, math.exp(-0.2)]),
    "tracking_ang_vel": (velocity([[0.0, 0.0, 0.5], [0.0, 0.0, 0.5]], STILL, [[0.0, 0.0, 0.5], [0.0, 0.0, 0.0]]),
                         [1.0, math.exp(-1.25)]),
    # still: 1; v_z 0.1 and roll rate 0.2: 0.5 * (e^-0.1 + e^-1)
    "vel_mismatch_exp": (velocity(STILL, [[0.0, 0.0, 0.0], [0.0, 0.0, 0.1]], [[0.0, 0.0, 0.0], [0.2, 0.0, 0.0]]),
                         [1.0, 0.5 * (math.exp(-0.1) + math.exp(-1.0))]),
    # 0.8 of a 1 m/s command: 1.2; backwards against it: -2 (a command of 0.05 m/s would give 0)
    "low_speed": (velocity([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]], [[0.8, 0.0, 0.0], [-0.8, 0.0, 0.0]], STILL), [1.2, -2.0]),
    # on the command: 0.5 * 2; 0.1 m/s off: 0.5 * (e^-1 + 1) - 0.02
    "track_vel_hard": (velocity([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]], [[1.0, 0.0, 0.0], [0.9, 0.0, 0.0]], STILL),
                       [1.0, 0.5 * (math.exp(-1.0) + 1.0) - 0.02]),
}
def goal(**fields) -> SimpleNamespace:
    """A state whose goal error methods return the given tensors."""
    return state(**{k: (lambda v=v: v) if k.endswith("_error") else v for k, v in fields.items()})


E1 = math.exp(-1.0)
# the goal terms are the reference's kernel exp(-4 * mean |error|): on the goal 1, at a mean 0.25 off e^-1
GOAL_CASES = {
    (reaching, "wrist_pos"): (goal(wrist_error=T([[[0.0] * 3] * 2, [[0.25] * 3, [-0.25] * 3]])), [1.0, E1]),
    (squatting, "squatting"): (goal(height_error=T([0.0, -0.25])), [1.0, E1]),
    (stepping, "feet_pos"): (goal(foot_error=T([[[0.0, 0.0]] * 2, [[0.5, 0.0], [0.0, 0.5]]])), [1.0, E1]),
    (button_press, "wrist_button_distance"): (goal(left_wrist_error=T([[0.0] * 3, [0.25] * 3])), [1.0, E1]),
    # the right arm's joints 1 and 2 of 3; joint 0 (the left arm) does not count
    (button_press, "right_arm_default"): (state(dof_pos=T([[5.0, 0.1, 0.2], [0.0, 0.35, 0.2]]),
                                                default_dof_pos=T([0.0, 0.1, 0.2]), right_arm_idx=T([1, 2])),
                                          [1.0, math.exp(-0.5)]),
    (cabinet_close, "wrist_arti_obj_distance"): (goal(wrist_error=T([[0.0] * 6, [0.25] * 6])), [1.0, E1]),
    (cabinet_close, "arti_obj_dof"): (state(door_angles=T([[0.0, 0.0], [0.5, 0.0]])), [1.0, E1]),
    # torso over the ball's spawn (xy only: its height does not count)
    (football_shoot, "torso_pos"): (state(ball_spawn=T([[1.0, 2.0, 0.1], [0.25, 0.25, 0.1]]),
                                          torso_pos=T([[1.0, 2.0, 1.0], [0.0, 0.0, 1.0]])), [1.0, E1]),
    # k = 1: a mean 1 m off is e^-1
    (football_shoot, "ball_pos"): (state(ball_pos=T([[3.0, 0.0, 0.1], [4.0, 1.0, 1.0]]),
                                         ball_goal=T([[3.0, 0.0, 0.1], [3.0, 0.0, 0.0]])), [1.0, E1]),
    # rewarded axes x, y only (BoxPush): z off by a metre does not count
    (task_env, "box_pos"): (state(box_pos=T([[1.0, 0.0, 9.0], [1.25, 0.25, 0.0]]), box_goal=T([[1.0, 0.0, 0.0]] * 2),
                                  box_axes=T([0, 1])), [1.0, E1]),
    (task_env, "wrist_box_distance"): (goal(wrist_box_error=T([[0.0] * 6, [-0.25] * 6])), [1.0, E1]),
}
def gait(stance, **fields) -> SimpleNamespace:
    """A state whose gait clock has the feet `stance` down."""
    return state(_stance_mask=lambda: T(stance), **fields)


def air_time_state() -> SimpleNamespace:
    # the left feet touch down now; world 1's right foot is in stance, world 2's airborne
    return gait([[False, True], [False, False]], foot_contact=T([[True, False], [True, False]]),
                last_contacts=T([[False, False], [False, False]]), feet_air_time=T([[0.3, 0.0], [0.6, 0.2]]))


def clearance_state() -> SimpleNamespace:
    # world 1's left foot swings and reaches 0.1 m this step; world 2's feet swing at 0
    return gait([[False, True], [False, False]], foot_pos=T([[[0, 0, 0.11], [0, 0, 0.0]], [[0, 0, 0.0], [0, 0, 0.0]]]),
                last_foot_pos=T([[[0, 0, 0.1], [0, 0, 0.0]], [[0, 0, 0.0], [0, 0, 0.0]]]),
                feet_height=T([[0.09, 0.0], [0.0, 0.0]]), foot_contact=T([[False, True], [False, False]]))


GAIT_CASES = {
    # on the gait reference: 1; 0.5 rad off in all (0.3, 0.4): e^-1 - 0.1
    "joint_pos": (state(dof_pos=T([[0.1, 0.2], [0.4, 0.6]]), _reference_dof_pos=lambda: T([[0.1, 0.2], [0.1, 0.2]])),
                  [1.0, math.exp(-1.0) - 0.1]),
    "feet_clearance": (clearance_state(), [1.0, 0.0]),
    # contacts as the clock says: 1; both feet against it: -0.3
    "feet_contact_number": (gait([[True, False], [True, False]], foot_contact=T([[True, False], [False, True]])),
                            [1.0, -0.3]),
    # 0.3 s + this step's 0.01 s at touch-down; 0.6 s capped at 0.5
    "feet_air_time": (air_time_state(), [0.31, 0.5]),
    "knee_distance": (state(sim=SimpleNamespace(xpos=T([[[9, 9, 9], [0.0, 0.0, 0.5], [0.0, 0.22, 0.5]],
                                                       [[9, 9, 9], [0.0, 0.0, 0.5], [0.1, 0.0, 0.5]]])),
                            knee_bodies=T([1, 2])), [1.0, 0.5 * (math.exp(-10.0) + 1.0)]),
    # both feet down at 0.05 m under a 0.89 m pelvis: on target; no stance foot: 0.85 + 0.05, 1 cm high
    "base_height": (gait([[True, True], [False, False]], root_pos=T([[0.0, 0.0, 0.89], [0.0, 0.0, 0.85]]),
                         foot_pos=T([[[0, 0, 0.05], [0, 0, 0.05]], [[0, 0, 0.3], [0, 0, 0.3]]])), [1.0, math.exp(-1.0)]),
}
TABLES = {**{("reward_terms", n): (reward_terms.SHARED_TERMS[n], c) for n, c in CASES.items()},
          **{("walking_rewards", n): (walking_rewards.WALKING_TERMS[n], c)
             for n, c in {**WALKING_CASES, **GAIT_CASES}.items()},
          **{(m.__name__.rsplit(".", 1)[-1], n): (vars(m)[n], c) for (m, n), c in GOAL_CASES.items()}}


def test_every_term_function_of_every_registered_env_has_a_hand_built_case():
    """A term added to any env's table without a case here fails this."""
    from humanoid_gym.utils import task_registry

    in_tables = {fn for name in task_registry.task_names()
                 for fn in task_registry.get_task_class(name).reward_table().values()}
    assert in_tables == {fn for fn, _ in TABLES.values()}


def test_the_gait_terms_carry_each_foot_s_air_time_and_swing_height_to_the_next_step():
    s = air_time_state()
    walking_rewards.feet_air_time(s, CFG)
    # touched down (or in stance): back to 0; world 2's airborne right foot keeps counting
    torch.testing.assert_close(s.feet_air_time, T([[0.0, 0.0], [0.0, 0.21]]))
    assert s.last_contacts.tolist() == [[True, False], [True, False]]
    s = clearance_state()
    walking_rewards.feet_clearance(s, CFG)
    # the swing foot keeps its lift (0.10 m); a foot in contact starts again from 0
    torch.testing.assert_close(s.feet_height, T([[0.1, 0.0], [0.0, 0.0]]))


def test_low_speed_is_zero_under_a_tenth_of_a_metre_a_second():
    s = velocity([[0.05, 0.0, 0.0], [0.1, 0.0, 0.0]], [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]], STILL)
    assert walking_rewards.low_speed(s, CFG).tolist() == [0.0, 0.0]


@pytest.mark.parametrize("where", sorted(TABLES), ids="/".join)
def test_a_term_on_a_state_built_by_hand(where):
    term, (s, expected) = TABLES[where]
    value = term(s, CFG)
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
