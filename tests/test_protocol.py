"""evaluate.py --protocol: each switch between the paper's protocol and the strict one."""

import pytest
import torch

from humanoid_gym.evaluation.protocol import PROTOCOLS, apply_evaluation_overrides
from humanoid_gym.evaluation.rollouts import RolloutCollector, step_quantities, summarize
from humanoid_gym.evaluation.skillbench import skillbench_tasks
from humanoid_gym.evaluation.tables import markdown_table
from humanoid_gym.scripts.evaluate import EXTRA
from humanoid_gym.utils.cli import get_args
from humanoid_gym.utils.errors import UserError
from tests.helpers import ROBOTS


def _cfg(task, protocol):
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    env_cfg, _ = task_registry.get_cfgs(task)
    apply_evaluation_overrides(env_cfg, protocol)
    return env_cfg


@pytest.mark.parametrize("robot", ROBOTS)
def test_paper_cuts_task_rollouts_to_2_5_s_strict_keeps_the_training_episode(robot):
    for task in skillbench_tasks(robot):  # every task but FarReach, a new one included
        if task.endswith("_farreach"):
            continue
        assert _cfg(task, "paper").env.episode_length_s == 2.5
        assert _cfg(task, "strict").env.episode_length_s == 8.0
    # FarReach: one long episode, a goal every 5 s, under both
    paper, strict = _cfg(f"{robot}_farreach", "paper"), _cfg(f"{robot}_farreach", "strict")
    assert paper.env.episode_length_s == 2000.0 and strict.env.episode_length_s == 24.0
    assert paper.goals.resampling_time == strict.goals.resampling_time == 5.0


# --------------------------------------------------------------------------- falls in the Error
def _two_rollouts_one_fall(**skips):
    """env 0 reaches its goal (Error 0.01) at step 1; env 1 falls at step 1 (Error 0.8 just before)."""
    collector = RolloutCollector(2, **skips)
    z2, zd = torch.zeros(2), torch.zeros(2, 2)
    quantities = step_quantities(torch.zeros(2, 3), torch.ones(2), zd, zd)
    collector.record(quantities, torch.tensor([0.2, 0.8]), z2, z2, z2)
    collector.record(quantities, torch.tensor([0.01, 0.0]), torch.tensor([1.0, 0.0]), torch.tensor([0, 1]), z2)
    return collector.rollouts


def test_paper_counts_a_fall_in_the_error_strict_leaves_it_out():
    rollouts = _two_rollouts_one_fall()
    paper = summarize(rollouts, 0.05, falls_in_error=True, protocol="paper")
    strict = summarize(rollouts, 0.05, falls_in_error=False, protocol="strict")
    assert paper["error_mean"] == pytest.approx((0.01 + 0.8) / 2) and strict["error_mean"] == pytest.approx(0.01)
    assert paper["falls"] == strict["falls"] == 1
    assert paper["success_rate"] == strict["success_rate"] == 0.5  # a fall never succeeds
    assert not paper["mean_success"] and strict["mean_success"]  # the paper's success: mean Error < threshold
    assert [_cfg("h1_boxpush", p).evaluation.__getattribute__(p).falls_in_error for p in PROTOCOLS] == [True, False]


@pytest.mark.parametrize("robot", ROBOTS)
def test_paper_skips_reaching_and_stepping_goals_a_fall_cut_and_scores_squatting_ones(robot):
    # the reference's evaluate.py: RESET_FLAG for reaching and stepping, none for squatting
    falls_in_error = {s: _cfg(f"{robot}_{s}", "paper").evaluation.paper.falls_in_error
                      for s in ("reaching", "stepping", "squatting")}
    assert falls_in_error == {"reaching": False, "stepping": False, "squatting": True}


def test_protocol_is_a_column_of_the_table():
    rows = [("h1_boxpush run", summarize(_two_rollouts_one_fall(), 0.05, True, "paper"))]
    header, _, row = markdown_table(rows).splitlines()
    assert header.startswith("| run | protocol |") and row.startswith("| h1_boxpush run | paper | 0.405 ± 0.395")


# ------------------------------------------------------------------------------ skipped rollouts
def test_skipped_rollouts_are_dropped_per_world_or_by_step():
    assert len(_two_rollouts_one_fall()) == 2
    assert _two_rollouts_one_fall(skip_first_rollouts=1) == []  # each world's first
    assert len(_two_rollouts_one_fall(skip_first_steps=1)) == 2  # they end on step 1, the second
    assert _two_rollouts_one_fall(skip_first_steps=2) == []


@pytest.mark.parametrize("robot", ROBOTS)
def test_the_references_skips_are_the_paper_protocols_only(robot):
    for task in ("packagelift", "packagecarry"):
        cfg = _cfg(f"{robot}_{task}", "paper")
        assert cfg.evaluation.paper.skip_first_rollouts == 1 and cfg.evaluation.strict.skip_first_rollouts == 0
    cabinet = _cfg(f"{robot}_cabinetclose", "paper").evaluation
    assert cabinet.paper.skip_first_steps == (0 if robot == "h1" else 1000) and cabinet.strict.skip_first_steps == 0
    # reaching and FarReach: the reference skipped a goal that a reset cut short
    for task in ("reaching", "farreach"):
        assert _cfg(f"{robot}_{task}", "paper").evaluation.paper.falls_in_error is False


# ---------------------------------------------------------------------------------- FootballShoot
def test_footballshoot_error_mean_abs_under_paper_distance_under_strict(skill_env):
    env = skill_env("h1_footballshoot")
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    delta = env.ball_pos - env.ball_goal
    assert _cfg("h1_footballshoot", "paper").evaluation.error == "mean_abs"
    assert _cfg("h1_footballshoot", "strict").evaluation.error == "distance"
    try:
        env.cfg.evaluation.error = "mean_abs"
        assert torch.allclose(env.evaluation_error(), delta.abs().mean(dim=1))
        env.cfg.evaluation.error = "distance"
        error = env.evaluation_error()
        assert torch.allclose(error, delta.norm(dim=1))
        assert (error > env.cfg.evaluation.success_threshold).all()  # a ball that never moved fails
    finally:
        env.cfg.evaluation.error = "distance"


# --------------------------------------------------------------------------------------- FarReach
def test_farreach_reference_sampler_draws_ahead_left_at_the_reference_heights(skill_env):
    env = skill_env("h1_farreach")
    torch.manual_seed(0)
    assert _cfg("h1_farreach", "paper").goals.centre_sampler == "reference"
    assert _cfg("h1_farreach", "strict").goals.centre_sampler == "all_around"
    try:
        env.cfg.goals.centre_sampler = "reference"
        c = env.sample_centres(20000)
        assert (c[:, :2] >= 0).all() and (c[:, :2] < 2.0).all()
        assert (c[:, 2] >= 0).all() and (c[:, 2] <= 0.5).all()
        assert (c[:, 2] == 0.5).float().mean().item() == pytest.approx(0.75, abs=0.02)  # rand · 2 clamped at 0.5
        env.cfg.goals.centre_sampler = "all_around"
        c = env.sample_centres(20000)
        assert (c[:, :2] < -1.0).any(dim=0).all() and (c[:, 2] < 0.5).all()
    finally:
        env.cfg.goals.centre_sampler = "all_around"


def test_an_unknown_farreach_sampler_is_one_clear_error():
    from types import SimpleNamespace

    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    env_cfg, _ = task_registry.get_cfgs("h1_farreach")
    env_cfg.goals.centre_sampler = "quadrant"
    with pytest.raises(UserError, match="centre_sampler is 'all_around' or 'reference'"):
        task_registry.make_env("h1_farreach", SimpleNamespace(num_envs=1, device="cpu"), env_cfg)


# ---------------------------------------------------------------------------------------- walking
def test_walking_holds_heading_under_paper_and_keeps_yaw_rate_zero_under_strict(h1_walking_env):
    from humanoid_gym.utils.math import yaw_quat

    env, commands = h1_walking_env, h1_walking_env.cfg.commands
    saved = (commands.fixed, commands.heading_command)
    try:
        for protocol, expect_hold in (("paper", True), ("strict", False)):
            c = _cfg("h1_walking", protocol).commands
            commands.fixed, commands.heading_command = c.fixed, c.heading_command
            env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
            yaw = torch.tensor([0.6, -0.6, 0.2, 3.0])
            env.sim.qpos[:, 3:7] = yaw_quat(yaw)
            env.step(torch.zeros(env.num_envs, env.num_actions))
            assert torch.allclose(env.commands[:, :2], torch.tensor([1.0, 0.0]).expand(env.num_envs, 2))
            if expect_hold:  # back towards heading 0, through the heading controller's clip
                wrapped = torch.atan2(torch.sin(env.heading), torch.cos(env.heading))
                assert torch.allclose(env.commands[:, 2], torch.clamp(-0.5 * wrapped, -1, 1), atol=1e-5)
                assert env.commands[3, 2] == pytest.approx(-1.0)  # heading 3 rad: clipped
            else:
                assert (env.commands[:, 2] == 0).all()
    finally:
        commands.fixed, commands.heading_command = saved
        env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))


def test_an_unknown_protocol_is_one_clear_error():
    with pytest.raises(UserError, match="--protocol"):
        get_args(argv=["--task=h1_walking", "--protocol=loose"], extra=EXTRA)
    assert get_args(argv=["--task=h1_walking"], extra=EXTRA).protocol == "paper"


def test_evaluation_config_switches_training_randomisation_off_before_the_protocol():
    from humanoid_gym.evaluation.protocol import evaluation_config
    from humanoid_gym.utils import task_registry

    env_cfg, _ = task_registry.get_cfgs("h1_buttonpress")
    assert env_cfg.noise.add_noise and env_cfg.domain_rand.push_robots and env_cfg.domain_rand.randomize_friction
    evaluation_config(env_cfg, "paper")
    assert not (env_cfg.noise.add_noise or env_cfg.domain_rand.push_robots or env_cfg.domain_rand.randomize_friction)
    assert env_cfg.env.episode_length_s == 2.5  # the paper protocol's task episodes
