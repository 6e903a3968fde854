"""SkillBench task envs: every scene builds and steps for every robot; scripted states give the
paper's Error ~ 0 and success; goals are heading-relative; object resets are complete."""

import math
from types import SimpleNamespace

import mujoco
import pytest
import torch

import humanoid_gym.envs  # noqa: F401
from humanoid_gym.evaluation.skillbench import skillbench_tasks
from humanoid_gym.utils import task_registry
from humanoid_gym.utils.math import world_to_heading, yaw_quat
from tests.helpers import ROBOTS

# every catalog task of every robot: a new task or robot needs no edit here
TASKS = [name for robot in ROBOTS for name in skillbench_tasks(robot)]
_envs = {}


def make(task, num_envs=2):
    """One small CPU env per task, shared by the tests of this file."""
    if task not in _envs:
        env_cfg, _ = task_registry.get_cfgs(task)
        env_cfg.noise.add_noise = False
        env_cfg.domain_rand.push_robots = False
        _envs[task], _ = task_registry.make_env(task, SimpleNamespace(num_envs=num_envs, device="cpu", seed=0), env_cfg)
    env = _envs[task]
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    return env


def refresh(env):
    env.sim.forward()
    env.read_state()


@pytest.mark.parametrize("task", TASKS)
def test_every_task_scene_builds_and_steps(task):
    env, _ = task_registry.make_env(task, SimpleNamespace(num_envs=2, device="cpu", seed=0))
    d = mujoco.MjModel.from_xml_path(env.cfg.asset.file).nu  # one action per actuator of the robot's model
    assert env.num_actions == d and env.goal_dim > 0
    for _ in range(3):
        obs, rew, dones, extras = env.step(torch.zeros(2, d))
    assert obs["policy"].shape == (2, env.goal_dim + 3 * d + 6)  # [goal | proprio], the skill contract's order
    assert torch.isfinite(obs["policy"]).all() and torch.isfinite(obs["critic"]).all()
    assert int(env.bad_world_count) == 0 and not dones.any()
    # rewards are only the task's terms, each at most its scale per second
    assert 0 <= len(env.reward_scales) <= 2
    assert ((rew >= 0) & (rew <= sum(env.reward_scales.values()) + 1e-6)).all()
    err = env.evaluation_error()
    assert err.shape == (2,) and torch.isfinite(err).all()
    assert not env.success().any()  # nothing is solved by standing still
    assert env.cfg.evaluation.success_threshold > 0


def test_box_on_its_goal_gives_zero_error_and_stays_there():
    for task in ("h1_boxpush", "h1_boxtransfer"):
        env = make(task)
        assert (env.evaluation_error() > 0.1).all()  # the goal is away from the spawn
        env.sim.qpos[:, env.box_qadr : env.box_qadr + 3] = env.box_goal
        env.sim.qpos[:, env.box_qadr + 3 : env.box_qadr + 7] = torch.tensor([1.0, 0, 0, 0])
        refresh(env)
        assert env.evaluation_error().max() < 1e-6 and env.success().all()
        torch.testing.assert_close(env.reward_functions["box_pos"](), torch.ones(2))
        for _ in range(20):  # it rests on the (back) table
            env.step(torch.zeros(2, env.num_actions))
        assert env.evaluation_error().max() < 0.01 and env.success().all(), task


@pytest.mark.parametrize("task", ["h1_packagelift", "h1_packagecarry"])
def test_package_at_its_goal_gives_zero_error(task):
    env = make(task)
    assert not env.success().any()
    env.sim.qpos[:, env.box_qadr : env.box_qadr + 3] = env.box_goal
    refresh(env)
    assert env.evaluation_error().max() < 1e-6 and env.success().all()


def test_package_lift_measures_height_only():
    env = make("h1_packagelift")
    env.sim.qpos[:, env.box_qadr : env.box_qadr + 3] = env.box_goal + torch.tensor([0.3, -0.2, 0.0])
    refresh(env)
    assert env.evaluation_error().max() < 1e-6
    assert (env.box_goal[:, 2] - env.box_spawn[:, 2] >= 0.3 - 1e-6).all()  # lift by U(0.3, 0.6)


def test_closed_doors_give_zero_error_and_reset_opens_them():
    env = make("h1_cabinetclose")
    torch.testing.assert_close(env.door_angles, torch.ones(2, 2))
    assert not env.success().any()
    env.sim.qpos[:, env.door_qadr] = 0.0
    refresh(env)
    assert env.evaluation_error().max() < 1e-6 and env.success().all()
    for _ in range(10):
        env.step(torch.zeros(2, env.num_actions))
    assert env.evaluation_error().max() < 0.01
    # a door pushed beyond its range is held by its limit
    env.sim.qpos[:, env.door_qadr] = 1.5
    env.sim.qvel[:, env.door_dadr] = 3.0
    for _ in range(20):
        env.step(torch.zeros(2, env.num_actions))
    assert (env.door_angles < 0.5 * math.pi + 0.02).all()
    env.reset_idx(torch.tensor([True, False]))
    assert env.door_angles[0].tolist() == [1.0, 1.0] and env.door_angles[1].min() > 1.4


def test_ball_rests_on_the_ground_and_in_the_goal_succeeds():
    env = make("h1_footballshoot")
    r = env.cfg.ball.radius
    for _ in range(20):
        env.step(torch.zeros(2, env.num_actions))
    assert (env.ball_pos[:, 2] - r).abs().max() < 0.005  # spawned resting, not half-buried
    assert not env.success().any()
    # the goal point is where a ball's centre fits: in front of the back wall, between the posts
    assert torch.allclose(env.ball_goal[:, 0], torch.tensor(5.0 - 0.025 - r))
    assert (env.ball_goal[:, 1].abs() <= 2.0 - 0.025 - r).all() and (env.ball_goal[:, 2] >= r).all()
    env.sim.qpos[:, env.ball_qadr : env.ball_qadr + 3] = env.ball_goal
    refresh(env)
    assert env.evaluation_error().max() < 1e-6 and env.success().all()
    # reaching the goal is not an early reset (the reference's punished success)
    _, _, dones, _ = env.step(torch.zeros(2, env.num_actions))
    assert not dones.any()


def test_wrists_on_their_targets_give_zero_error():
    env = make("h1_farreach")
    assert not env.success().any()
    env.wrist_targets[:] = env.wrist_pos
    assert env.evaluation_error().max() < 1e-6 and env.success().all()
    torch.testing.assert_close(env.reward_functions["wrist_pos"](), torch.ones(2))
    torch.testing.assert_close(env._goal_obs(), torch.zeros(2, 6))

    env = make("h1_buttonpress")
    face = env.cfg.wall.centre[0] - 0.5 * env.cfg.wall.size[0]
    torch.testing.assert_close(env.button[:, 0], torch.full((2,), face))  # on the wall face
    assert not env.success().any()
    env.button[:] = env.wrist_pos[:, 0] + torch.tensor([0.2, 0.0, 0.0])  # depth does not count
    assert env.evaluation_error().max() < 1e-6 and env.success().all()


def test_farreach_targets_change_per_env_and_the_rollout_ends_just_before():
    env = make("h1_farreach")
    k = env.goal_interval
    assert k == round(env.cfg.goals.resampling_time / env.dt)
    env.episode_length_buf[:] = torch.tensor([k - 2, 5])
    targets = env.wrist_targets.clone()
    env.step(torch.zeros(2, env.num_actions))
    assert env.rollout_boundary().tolist() == [True, False]
    env.step(torch.zeros(2, env.num_actions))
    assert not torch.allclose(env.wrist_targets[0], targets[0])
    torch.testing.assert_close(env.wrist_targets[1], targets[1])
    # targets are placed around the robot: within reach + centre offset, around the standing height
    offset = env.wrist_targets[0] - env.root_pos[0]
    assert offset[:, :2].abs().max() <= env.cfg.goals.max_center_distance + 0.6
    assert env.cfg.evaluation.overrides["goals"]["resampling_time"] == 5.0


def test_goal_vectors_are_in_the_heading_frame():
    env = make("h1_boxpush")
    yaw = torch.tensor([0.5 * math.pi, -0.3])
    env.sim.qpos[:, 3:7] = yaw_quat(yaw)
    refresh(env)
    world = env.box_pos - env.box_goal
    expected = torch.stack((world[0, 1], -world[0, 0], world[0, 2]))  # yaw 90 deg: (dy, -dx, dz)
    torch.testing.assert_close(env._goal_obs()[0, :3], expected, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(env._goal_obs()[1, :3], world_to_heading(yaw[1], world[1]), atol=1e-5, rtol=1e-5)


def test_goal_markers_are_the_task_goals_in_the_world_frame():
    """What videos and the viewer draw: the point the object or the wrists must reach."""
    goals = {"h1_boxpush": lambda env: env.box_goal[:, None], "h1_buttonpress": lambda env: env.button[:, None],
             "h1_footballshoot": lambda env: env.ball_goal[:, None], "h1_farreach": lambda env: env.wrist_targets,
             "h1_cabinetclose": lambda env: env.wrist_targets.expand(2, 2, 3)}
    for task, goal in goals.items():
        env = make(task)
        assert torch.equal(env.goal_markers(), goal(env)), task


def test_box_reset_restores_position_orientation_and_velocity():
    env = make("h1_boxpush")
    q, v = env.box_qadr, env.box_dadr
    env.sim.qpos[:, q : q + 3] += torch.tensor([0.2, 0.1, 0.3])
    env.sim.qpos[:, q + 3 : q + 7] = torch.tensor([0.7071, 0.7071, 0.0, 0.0])  # on its side
    env.sim.qvel[:, v : v + 6] = 2.0
    env.reset_idx(torch.tensor([True, False]))
    quat = env.sim.qpos[0, q + 3 : q + 7]
    assert quat[1:3].abs().max() < 1e-6 and abs(quat.norm() - 1) < 1e-6  # upright, yaw only
    assert env.sim.qvel[0, v : v + 6].abs().max() == 0
    torch.testing.assert_close(env.box_pos[0], env.box_spawn[0])
    assert env.sim.qvel[1, v : v + 6].abs().min() == 2.0  # the other world is untouched
    assert (env.box_spawn[:, 0] >= 0.55).all() and (env.box_spawn[:, 0] <= 0.65).all()


def test_object_masses_are_drawn_per_world():
    env = make("h1_packagelift", num_envs=2)
    masses = env.sim.body_mass[:, env.box_body]
    assert ((masses >= 0.1) & (masses <= 2.0)).all() and masses[0] != masses[1]
    torch.testing.assert_close(masses, env.box_mass[:, 0])


def test_farreach_paper_targets_stay_anchored_at_the_reset_pose_as_the_reference():
    from humanoid_gym.evaluation.protocol import apply_evaluation_overrides

    env_cfg, _ = task_registry.get_cfgs("h1_farreach")
    assert env_cfg.goals.anchor == "current"  # training: goals around where the robot stands
    apply_evaluation_overrides(env_cfg, "paper")
    assert env_cfg.goals.anchor == "reset" and env_cfg.goals.centre_sampler == "reference"
    env_cfg.noise.add_noise, env_cfg.domain_rand.push_robots = False, False
    env, _ = task_registry.make_env("h1_farreach", SimpleNamespace(num_envs=2, device="cpu", seed=0), env_cfg)
    start = env.sim.qpos.clone()
    start_pos, start_yaw = env.root_pos.clone(), env.heading.clone()

    def targets_with_the_robot(moved: bool, seed: int = 1) -> torch.Tensor:
        env.sim.qpos[:] = start
        if moved:  # 1.5 m further and turned by 90 degrees since its reset
            env.sim.qpos[:, 0] += 1.5
            env.sim.qpos[:, 3:7] = torch.tensor([0.7071068, 0.0, 0.0, 0.7071068])
        env.sim.forward()
        env.read_state()
        torch.manual_seed(seed)
        env._resample_goals(torch.ones(2, dtype=torch.bool))
        return env.wrist_targets.clone()

    moved = targets_with_the_robot(True)
    torch.testing.assert_close(moved, targets_with_the_robot(False))  # where the robot went plays no part
    local = world_to_heading(start_yaw[:, None], moved - start_pos[:, None]) - env.wrist_home
    g, reach = env.cfg.goals, env.cfg.goals.wrist_max_radius + 0.25
    # the reference sampler: the centre in [0, d) ahead and to the left of the reset pose, plus the hand's offset
    assert ((local[..., :2] > -reach) & (local[..., :2] < g.max_center_distance + reach)).all()
    env.cfg.goals.anchor = "current"  # the training anchor follows the robot: 1.5 m further
    shift = targets_with_the_robot(True) - targets_with_the_robot(False)
    assert (shift[..., 0] > 1.0).all() or (shift.norm(dim=-1) > 1.0).all()
