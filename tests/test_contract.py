"""One home for the skill contract and the goal machinery: skill envs and the blender read the same
goal sizes; FarReach uses reaching's goal clock, sampler, reward kernel and heading-frame helper."""

import math

import torch

from humanoid_gym.envs.base.legged_robot import LeggedRobot
from humanoid_gym.envs.skills.contract import CLOCK_DIM, CLOCK_GROUP, SKILL_GOALS, goal_obs_dims, skill_set
from humanoid_gym.envs.skills.goal_skill import TimedGoals
from humanoid_gym.envs.skills.reaching import ReachingEnv, WristGoals
from humanoid_gym.envs.tasks.far_reach import FarReachEnv
from humanoid_gym.rl.skills import SKILL_GOAL_DIMS


def test_skill_envs_and_the_blender_share_the_goal_sizes(skill_env):
    assert SKILL_GOAL_DIMS == {name: goal.dim for name, goal in SKILL_GOALS.items()}
    for skill, goal in SKILL_GOALS.items():
        env = skill_env(f"h1_{skill}")
        clock = CLOCK_DIM if goal.clock else 0  # walking's goal ends with its gait clock (env.gait_clock)
        assert env.skill == skill and env.goal_dim == goal.dim + clock == goal_obs_dims(skill)[-1]
        obs = env.get_observations()
        assert obs["policy"].shape[1] == goal.dim + clock + 3 * env.num_actions + 6
        if clock:
            torch.testing.assert_close(obs["policy"][:, goal.dim : goal.dim + clock], obs[CLOCK_GROUP])


def test_a_skill_env_whose_goal_breaks_the_contract_is_refused_when_built():
    import pytest

    from humanoid_gym.envs.skills.squatting import SquattingEnv
    from humanoid_gym.utils import task_registry

    class TwoNumberSquat(SquattingEnv):  # a squat goal of 2 numbers: the contract says 1
        def _goal_obs(self):
            return super()._goal_obs().repeat(1, 2)

    env_cfg, _ = task_registry.get_cfgs("h1_squatting")
    env_cfg.env.num_envs = 1
    with pytest.raises(ValueError, match="TwoNumberSquat: goal of 2, the squatting contract says 1"):
        TwoNumberSquat(env_cfg, "cpu")


def test_the_gait_clock_follows_episode_time(skill_env):
    env = skill_env("h1_walking")
    env.episode_length_buf[:] = torch.arange(env.num_envs)
    phase = 2 * math.pi * torch.arange(env.num_envs) * env.dt / env.cfg.rewards.cycle_time
    torch.testing.assert_close(env.gait_clock(), torch.stack((phase.sin(), phase.cos()), 1))


def test_skill_set_takes_the_contract_clamps():
    assert skill_set("walking", "reaching", walking=[-1.0, 1.0]) == {
        "walking": {"clamp": [-1.0, 1.0]},
        "reaching": {"clamp": list(SKILL_GOALS["reaching"].clamp)},
    }


def test_a_skill_variant_is_its_own_shipped_file_trained_by_its_own_task(tmp_path, monkeypatch):
    import pytest
    import yaml

    from humanoid_gym.rl.skill_files import skill_source
    from humanoid_gym.rl.skills import skill_file_target
    from humanoid_gym.utils.errors import UserError

    monkeypatch.setenv("HUMANOID_GYM_SKILLS", str(tmp_path))
    skills = skill_set("reaching", "squatting", variants={"reaching": "wide"})
    assert skills["reaching"]["variant"] == "wide" and "variant" not in skills["squatting"]
    with pytest.raises(UserError) as missing:
        skill_source(skills["reaching"], "h1", "reaching")
    assert str(tmp_path / "h1" / "reaching_wide.pt") in str(missing.value)
    assert "--task=h1_reaching_wide" in str(missing.value)
    (tmp_path / "h1").mkdir()
    for name in ("reaching_wide.pt", "squatting.pt"):
        (tmp_path / "h1" / name).write_bytes(b"")
    assert skill_source(skills["reaching"], "h1", "reaching") == str(tmp_path / "h1" / "reaching_wide.pt")
    assert skill_source(skills["squatting"], "h1", "squatting") == str(tmp_path / "h1" / "squatting.pt")
    # a run of h1_reaching_wide is written to that file, as the skill reaching
    for task, file in (("h1_reaching_wide", "reaching_wide.pt"), ("h1_reaching", "reaching.pt")):
        run = tmp_path / task
        run.mkdir()
        (run / "config.yaml").write_text(yaml.safe_dump({"task": task, "env": {"asset": {"name": "h1"}}, "train": {}}))
        assert skill_file_target(str(run)) == (str(tmp_path / "h1" / file), "reaching", "h1")
        assert skill_file_target(str(run), skill="reaching")[0] == str(tmp_path / "h1" / file)


def test_farreach_uses_the_goal_skill_machinery():
    assert issubclass(FarReachEnv, TimedGoals) and issubclass(FarReachEnv, WristGoals)
    for name in ("wrist_error", "sample_offsets", "evaluation_error", "_goal_obs"):
        assert getattr(FarReachEnv, name) is getattr(ReachingEnv, name) is getattr(WristGoals, name)
    # the wrists' reward term: WristGoals' one function in both tables
    assert FarReachEnv.reward_table()["wrist_pos"] is ReachingEnv.reward_table()["wrist_pos"] \
        is WristGoals.reward_terms["wrist_pos"]
    for name in ("rollout_boundary", "_goal_phase", "_post_physics_step_callback"):
        assert getattr(FarReachEnv, name) is getattr(TimedGoals, name)
    for name in ("to_heading", "heading_to_world", "kernel"):  # one definition, the base's
        assert getattr(FarReachEnv, name) is getattr(ReachingEnv, name) is getattr(LeggedRobot, name), name


def test_farreach_targets_lie_around_the_robot(skill_env):
    env = skill_env("h1_farreach")
    g = env.cfg.goals
    local = env.to_heading(env.wrist_targets - env.root_pos[:, None]) - env.wrist_home
    reach = g.max_center_distance + g.wrist_max_radius + 1e-4
    assert (local[..., :2].abs() <= reach).all()
