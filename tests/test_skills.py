"""Reaching, squatting and stepping: registrations, reference numbers, goal sampling, heading-frame
targets re-anchored on the robot, per-env goal timing, and the goal rewards."""

import math

import pytest
import torch

import humanoid_gym.envs  # noqa: F401
from humanoid_gym.envs.skills.contract import SKILL_GOALS
from humanoid_gym.envs.skills.reaching import ReachingEnv, sample_sphere_in_box
from humanoid_gym.envs.skills.squatting import SquattingEnv
from humanoid_gym.envs.skills.stepping import SteppingEnv
from humanoid_gym.utils import task_registry
from humanoid_gym.utils.math import yaw_quat
from tests.helpers import ROBOTS

SKILLS = {"reaching": ReachingEnv, "squatting": SquattingEnv, "stepping": SteppingEnv}
SKILL_TASKS = [f"{robot}_{skill}" for skill in SKILLS for robot in ROBOTS]

# reference §7.4: bodies whose contact ends an episode
TERMINATIONS = {
    "h1_reaching": {"pelvis", "torso", "shoulder", "elbow"},
    "g1_reaching": {"pelvis", "torso", "waist", "shoulder", "elbow", "wrist"},
    "h1_2_reaching": {"pelvis", "torso", "shoulder", "elbow"},
    "h1_squatting": {"pelvis", "torso", "shoulder", "elbow", "hip", "knee"},
    "g1_squatting": {"pelvis", "torso", "waist", "shoulder", "elbow", "hip", "knee"},
    "h1_2_squatting": {"pelvis", "torso", "shoulder", "elbow"},
}
TERMINATIONS.update({t.replace("squatting", "stepping"): v for t, v in list(TERMINATIONS.items()) if "squatting" in t})


def test_all_nine_skill_tasks_are_registered_with_their_robot_and_experiment():
    names = task_registry.task_names()
    for task in SKILL_TASKS:
        assert task in names
        robot, skill = task.rsplit("_", 1)
        assert task_registry.get_task_class(task) is SKILLS[skill]
        env_cfg, train_cfg = task_registry.get_cfgs(task)
        assert train_cfg.runner.experiment_name == task
        assert env_cfg.asset.name == robot
        assert env_cfg.env.episode_length_s == 24.0
        assert env_cfg.goals.resampling_time == 1.0
        assert env_cfg.evaluation.success_threshold == 0.05
        assert set(env_cfg.asset.terminate_after_contacts_on) == TERMINATIONS[task]


def test_per_robot_numbers_follow_the_reference():
    cfg = {t: task_registry.get_cfgs(t)[0] for t in SKILL_TASKS}
    for robot, radius in (("h1", 0.25), ("g1", 0.15), ("h1_2", 0.25)):
        assert cfg[f"{robot}_reaching"].goals.wrist_max_radius == radius
        assert cfg[f"{robot}_stepping"].goals.feet_max_radius == radius
    # squatting: N(base height target, 0.2), upper clip = standing pelvis height - 1 cm (defect 12),
    # lower clip = the lowest squat the model can hold (test_robot_models), G1's the reference's 0.2
    for robot, mean, low, top in (("h1", 0.89, 0.70, 0.971), ("g1", 0.728, 0.2, 0.732), ("h1_2", 1.0, 0.62, 0.955)):
        goals = cfg[f"{robot}_squatting"].goals
        assert (goals.height_mean, goals.height_std, goals.height_range) == (mean, 0.2, [low, top])
    assert cfg["g1_reaching"].goals.left_wrist_box == [[-0.05, 0.15], [-0.05, 0.15], [-0.15, 0.15]]
    assert cfg["g1_reaching"].goals.right_wrist_box == [[-0.05, 0.15], [-0.15, 0.05], [-0.15, 0.15]]
    assert cfg["h1_reaching"].goals.right_wrist_box == [[-0.10, 0.25], [-0.25, 0.10], [-0.25, 0.25]]
    s = cfg["g1_reaching"].rewards.scales
    assert (s.wrist_pos, s.default_joint_pos, s.upper_body_pos) == (10.0, 2.0, 0.5)
    assert cfg["h1_reaching"].rewards.scales.wrist_pos == 5.0
    s = cfg["g1_stepping"].rewards.scales
    assert (s.feet_pos, s.upper_body_pos, s.dof_vel) == (5.0, 1.0, -5e-5)
    assert cfg["h1_squatting"].rewards.scales.squatting == 5.0
    assert cfg["h1_squatting"].rewards.scales.upper_body_pos == 1.0
    assert (cfg["g1_squatting"].rewards.min_feet_dist, cfg["g1_squatting"].rewards.max_feet_dist) == (0.05, 0.25)


@pytest.mark.parametrize("task", SKILL_TASKS)
def test_every_skill_env_puts_its_goal_first_in_the_observation(skill_env, task):
    env = skill_env(task)
    skill = task.rsplit("_", 1)[1]
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    env.step(torch.zeros(env.num_envs, env.num_actions))
    obs = env.get_observations()["policy"]
    assert env.goal_dim == SKILL_GOALS[skill].dim  # the skill contract's, which the blended tasks feed
    assert obs.shape == (env.num_envs, env.goal_dim + 3 * env.num_actions + 6)
    error = {"reaching": lambda: env.wrist_error(), "squatting": lambda: env.height_error(),
             "stepping": lambda: env.foot_error()}[skill]()
    assert torch.allclose(obs[:, : env.goal_dim], error.reshape(env.num_envs, -1).clamp(-18, 18), atol=1e-6)
    # homes: wrists in front of the pelvis and feet below it, mirrored left/right at the exact
    # default pose; each env's own homes are taken with the reset's joint noise, so they differ
    assert (env.wrist_home[..., 0] > 0.1).all() and (env.foot_home[..., 2] < -0.6).all()
    wrist, foot = env.wrist_stance, env.foot_stance
    assert wrist[0, 1] > 0.1 and torch.allclose(wrist[0, 1], -wrist[1, 1], atol=1e-4)
    assert foot[0, 1] > 0.05 and torch.allclose(foot[0, 1], -foot[1, 1], atol=1e-4)
    spread = (env.foot_home - foot).norm(dim=-1)
    assert 0.003 < float(spread.max()) < 0.15, "homes are the default stance give or take the reset's joint noise"
    # the pelvis touching anything ends an episode, the feet never do; knees only where §7.4 says
    terminating = {env.body_names[i] for i in env.termination_bodies.tolist()}
    assert "pelvis" in terminating
    assert not terminating & {env.body_names[i] for i in env.foot_bodies.tolist()}
    assert any("knee" in name for name in terminating) == ("knee" in TERMINATIONS[task])


def test_goal_markers_are_the_goals_in_the_world_frame(skill_env):
    """What videos and the viewer draw: the wrist and foot targets as they are; the squat height as
    two points either side of the pelvis (one inside it would be hidden); nothing for walking."""
    reaching, stepping, squatting = (skill_env(f"h1_{skill}") for skill in ("reaching", "stepping", "squatting"))
    assert torch.equal(reaching.goal_markers(), reaching.wrist_targets)
    assert torch.equal(stepping.goal_markers(), stepping.foot_targets)
    n = squatting.num_envs
    points = squatting.goal_markers()
    assert points.shape == (n, 2, 3)
    torch.testing.assert_close(points[..., 2], squatting.height_target[:, None].expand(n, 2))
    left, right = (squatting.to_heading(points[:, k] - squatting.root_pos) for k in (0, 1))
    torch.testing.assert_close(left[:, :2], torch.tensor([0.0, 0.3]).expand(n, 2), atol=1e-5, rtol=0)
    torch.testing.assert_close(right[:, :2], torch.tensor([0.0, -0.3]).expand(n, 2), atol=1e-5, rtol=0)
    assert skill_env("h1_walking").goal_markers().shape == (4, 0, 3)


def test_home_feet_are_the_published_default_stance(skill_env):
    env = skill_env("h1_stepping")
    foot = env.foot_stance  # without the reset's joint noise
    # robots.md: feet 0.406 m apart, ankle-body origin 0.070 m above the sole, pelvis 0.981 m
    assert abs(float(foot[0, 1] - foot[1, 1]) - 0.406) < 0.003
    assert abs(float(foot[0, 2]) - (0.070 - 0.981)) < 0.003


def test_reaching_upper_body_term_keeps_only_the_torso(skill_env):
    reaching, squatting = skill_env("h1_reaching"), skill_env("h1_squatting")
    assert [reaching.dof_names[i] for i in reaching.upper_body_idx.tolist()] == ["torso_joint"]
    names = [squatting.dof_names[i] for i in squatting.upper_body_idx.tolist()]
    assert "torso_joint" in names and "left_elbow_joint" in names and len(names) == 9


# ----------------------------------------------------------------------------------- sampling
def test_reaching_offsets_lie_on_the_sphere_inside_each_hand_box(skill_env):
    env = skill_env("h1_reaching")
    g = env.cfg.goals
    offsets = env.sample_offsets(20000)
    assert offsets.shape == (20000, 2, 3)
    assert torch.allclose(offsets.norm(dim=-1), torch.full((20000, 2), g.wrist_max_radius), atol=1e-5)
    for hand, box in enumerate((g.left_wrist_box, g.right_wrist_box)):
        box = torch.tensor(box)
        p = offsets[:, hand]
        assert ((p >= box[:, 0] - 1e-6) & (p <= box[:, 1] + 1e-6)).all()
        # the samples fill the box's reach on every axis, not a corner of it
        reach_lo = torch.maximum(box[:, 0], torch.tensor(-g.wrist_max_radius))
        reach_hi = torch.minimum(box[:, 1], torch.tensor(g.wrist_max_radius))
        assert (p.min(dim=0).values < reach_lo + 0.02).all() and (p.max(dim=0).values > reach_hi - 0.02).all()
    assert not torch.allclose(offsets[:, 0], offsets[:, 1])  # hands are drawn independently
    # the G1 box and radius the same way
    g1 = task_registry.get_cfgs("g1_reaching")[0].goals
    p = sample_sphere_in_box(g1.wrist_max_radius, g1.right_wrist_box, 5000)
    box = torch.tensor(g1.right_wrist_box)
    assert torch.allclose(p.norm(dim=1), torch.full((5000,), 0.15), atol=1e-5)
    assert ((p >= box[:, 0] - 1e-6) & (p <= box[:, 1] + 1e-6)).all()


def test_wide_reaching_fills_the_shell_and_closes_the_hands_past_the_reference_box():
    wide, ref = (task_registry.get_cfgs(t)[0].goals for t in ("h1_reaching_wide", "h1_reaching"))
    assert task_registry.get_task_class("h1_reaching_wide") is ReachingEnv
    for hand, inward in ((0, -1), (1, 1)):  # the sign of y towards the midline
        box = (wide.left_wrist_box, wide.right_wrist_box)[hand]
        p = sample_sphere_in_box(wide.wrist_max_radius, box, 20000, min_radius=wide.wrist_min_radius)
        r = p.norm(dim=1)
        assert (r >= wide.wrist_min_radius - 1e-6).all() and (r <= wide.wrist_max_radius + 1e-6).all()
        assert r.min() < 0.07 and r.max() > wide.wrist_max_radius - 0.02  # the whole shell, not its surface
        b = torch.tensor(box)
        assert ((p >= b[:, 0] - 1e-6) & (p <= b[:, 1] + 1e-6)).all()
        # towards the midline farther than the reference ever asks (its box stops 0.10 m inward)
        ref_inward = max(inward * y for y in (ref.left_wrist_box, ref.right_wrist_box)[hand][1])
        assert (p[:, 1] * inward).max() > ref_inward + 0.04


def test_squat_heights_are_a_gaussian_clipped_to_the_reachable_range(skill_env):
    env = skill_env("h1_squatting")
    z = env.sample_heights(20000)
    lo, hi = env.cfg.goals.height_range
    assert float(z.min()) == pytest.approx(lo) and float(z.max()) == pytest.approx(hi)
    # P(N(0.89, 0.2) > 0.971) = 0.342: that much mass sits at the upper clip
    at_top = float((z >= hi - 1e-6).float().mean())
    assert abs(at_top - 0.342) < 0.02
    assert abs(float(z.median()) - 0.89) < 0.01  # both clips are beyond the median
    assert abs(float((z <= lo + 1e-6).float().mean()) - 0.171) < 0.02  # P(N(0.89, 0.2) < 0.70)


def test_stepping_moves_one_foot_on_the_circle_and_keeps_the_other(skill_env):
    env = skill_env("h1_stepping")
    offsets = env.sample_offsets(20000)
    norms = offsets.norm(dim=-1)  # (count, 2 feet)
    still = norms < 1e-9
    assert (still.sum(dim=1) == 1).all()  # exactly one foot stays
    assert torch.allclose(norms[~still], torch.full((20000,), 0.25), atol=1e-6)
    assert abs(float(still[:, 1].float().mean()) - 0.5) < 0.02  # the left foot moves half the time
    moving = offsets[~still]
    angles = torch.atan2(moving[:, 1], moving[:, 0])
    counts = torch.histc(angles, bins=4, min=-math.pi, max=math.pi)
    assert (counts > 0.2 * 20000).all()  # every direction
    # feet kept at the stance score the mean |offset| component (r/pi with exact homes) plus what the
    # homes' joint noise adds: the stop rule's idle level
    assert abs(float(offsets.abs().mean()) - 0.25 / math.pi) < 0.002
    assert 0.25 / math.pi < env.idle_error() < 0.25 / math.pi + 0.05


# ------------------------------------------------------------------------- targets and frames
def _place_world_like_world0(env, world, yaw, xy):
    """World `world` gets world 0's joints, translated to `xy` and turned by `yaw`."""
    s = env.sim
    s.qpos[world, 7:] = s.qpos[0, 7:]
    s.qpos[world, 0:2] = torch.tensor(xy)
    s.qpos[world, 2] = s.qpos[0, 2]
    s.qpos[world, 3:7] = yaw_quat(torch.tensor(yaw))
    s.qpos[0, 3:7] = torch.tensor([1.0, 0.0, 0.0, 0.0])
    s.forward()
    env.read_state()


@pytest.mark.parametrize("task", ["h1_reaching", "h1_stepping"])
def test_targets_sit_around_the_reset_robot_in_its_heading_frame(skill_env, monkeypatch, task):
    env = skill_env(task)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    yaw = 2.0
    _place_world_like_world0(env, 1, yaw, [1.5, -0.7])
    if task == "h1_reaching":
        home, offset = env.wrist_home, torch.tensor([[0.2, 0.1, -0.1], [0.0, -0.2, 0.15]])
        targets, error = lambda: env.wrist_targets, env.wrist_error
    else:
        home, offset = env.foot_home, torch.tensor([[0.0, 0.0], [0.15, -0.2]])
        targets, error = lambda: env.foot_targets, env.foot_error
    monkeypatch.setattr(env, "sample_offsets", lambda count: offset.expand(count, *offset.shape).clone())
    same = home.clone()
    same[1] = same[0]  # world 1 is world 0 moved and turned, its homes included
    monkeypatch.setattr(env, "wrist_home" if task == "h1_reaching" else "foot_home", same)
    home = same[0]
    env.redraw_goals(torch.ones(env.num_envs, dtype=torch.bool))  # as a reset of these poses would

    # world 1's targets are world 0's, turned by the yaw about world 1's root and moved with it
    c, s_ = math.cos(yaw), math.sin(yaw)
    rot = torch.tensor([[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]])
    rel0 = targets()[0] - env.root_pos[0]
    rel1 = targets()[1] - env.root_pos[1]
    assert torch.allclose(rel1, rel0 @ rot.T, atol=1e-5)
    offset3 = torch.nn.functional.pad(offset, (0, 3 - offset.shape[1]))
    assert torch.allclose(rel0, home + offset3, atol=1e-5)  # world 0 faces +x: heading = world
    # the goal the policy sees does not depend on where the robot stands or which way it faces
    assert torch.allclose(error()[1], error()[0], atol=1e-5)
    assert torch.allclose(env._goal_obs()[1], env._goal_obs()[0], atol=1e-5)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))


def test_targets_stay_anchored_on_the_reset_robot_until_the_next_reset(skill_env):
    env = skill_env("h1_reaching")
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    root = env.root_pos.clone()
    assert torch.allclose(env.wrist_targets - root[:, None], env.wrist_home + env.wrist_offsets, atol=1e-5)
    # the robot moves and turns; a goal change still places the target around where it was reset
    _place_world_like_world0(env, 1, 0.5, [0.3, 0.2])
    env._resample_goals(torch.ones(env.num_envs, dtype=torch.bool))
    assert torch.allclose(env.wrist_targets[1] - root[1], env.wrist_home[1] + env.wrist_offsets[1], atol=1e-5)
    # a reset re-anchors on the robot as it stands then
    env.reset_idx(torch.tensor([False, True, False, False]))
    assert torch.allclose(env.anchor_pos[1], env.root_pos[1]) and torch.allclose(env.anchor_yaw[1], env.heading[1])
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))


def test_goals_change_every_second_on_each_envs_own_clock(skill_env):
    env = skill_env("h1_squatting")
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    assert env.goal_interval == 100
    env.episode_length_buf[:] = torch.tensor([100, 37, 200, 99])
    env.height_target[:] = -1.0  # a value no draw gives (a draw may repeat a clipped height)
    env._post_physics_step_callback()
    changed = env.height_target != -1.0
    assert changed.tolist() == [True, False, True, False]
    # a rollout ends on the step before its goal changes, and on an episode's last step
    env.episode_length_buf[:] = torch.tensor([99, 37, 199, env.max_episode_length - 1])
    assert env.rollout_boundary().tolist() == [True, False, True, True]
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))


# ------------------------------------------------------------------------------------ rewards
def _shift_targets(env, skill, d):
    """Put the targets at the current wrists / pelvis / feet, then `d` metres away (z, or x)."""
    if skill == "reaching":
        env.wrist_targets[:] = env.wrist_pos
        env.wrist_targets[..., 2] += d
        return env.reward_functions["wrist_pos"](), d / 3  # 2 of 6 components off by d
    if skill == "squatting":
        env.height_target[:] = env.root_pos[:, 2] + d
        return env.reward_functions["squatting"](), d
    env.foot_targets[:] = env.foot_pos
    env.foot_targets[:, 0, :2] += d * torch.stack((torch.cos(env.heading), torch.sin(env.heading)), dim=1)
    return env.reward_functions["feet_pos"](), d / 4  # the left foot off by d along its heading: 1 of 4 components


@pytest.mark.parametrize("skill", list(SKILLS))
def test_goal_reward_is_one_at_zero_error_and_falls_as_the_error_grows(skill_env, skill):
    env = skill_env(f"h1_{skill}")
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    previous = None
    for d in (0.0, 0.01, 0.05, 0.1, 0.3):
        reward, mean_abs = _shift_targets(env, skill, d)
        assert torch.allclose(reward, torch.full_like(reward, math.exp(-4 * mean_abs)), atol=1e-5)
        assert torch.allclose(env.evaluation_error(), torch.full_like(reward, mean_abs), atol=1e-5)
        if previous is not None:
            assert (reward < previous).all()
        previous = reward
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
