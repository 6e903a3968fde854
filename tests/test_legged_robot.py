"""LeggedRobot as rsl_rl drives it: observation contract, masked resets, bad-world recovery, stability."""

import torch


def test_observation_groups_match_the_contract(h1_walking_env):
    env = h1_walking_env
    obs = env.get_observations()
    d = env.num_actions
    assert d == 19
    proprio = 3 * d + 6
    assert obs["policy"].shape == (env.num_envs, env.goal_dim + proprio)
    assert env.goal_dim == 5  # walking: scaled (v_x, v_y, yaw rate), then the gait clock (sin, cos)
    # the policy's proprioception is the defined block, after the goal
    env.cfg.noise.add_noise = False
    try:
        env.compute_observations()
        assert torch.allclose(env.get_observations()["policy"][:, env.goal_dim:], env.proprioception())
    finally:
        env.cfg.noise.add_noise = True
    frame = env.critic_obs.shape[1] // env.cfg.env.critic_frame_stack
    # goal (command 3 + clock 2) + proprio + lin vel (3) + contacts (2) + friction + mass + push (5)
    # + walking extras (clock 2 + d + stance 2)
    assert frame == 5 + proprio + 3 + 2 + 1 + 1 + 5 + (2 + d + 2)
    assert obs["critic"].shape == (env.num_envs, 3 * frame)


def test_reset_of_a_subset_leaves_the_other_worlds_untouched(h1_walking_env):
    env = h1_walking_env
    torch.manual_seed(0)
    for _ in range(5):
        env.step(0.3 * torch.randn(env.num_envs, env.num_actions))
    qpos_before = env.sim.qpos.clone()
    qvel_before = env.sim.qvel.clone()
    steps_before = env.episode_length_buf.clone()
    mask = torch.zeros(env.num_envs, dtype=torch.bool)
    mask[1] = True
    env.reset_idx(mask)
    others = ~mask
    assert torch.equal(env.sim.qpos[others], qpos_before[others])
    assert torch.equal(env.sim.qvel[others], qvel_before[others])
    assert torch.equal(env.episode_length_buf[others], steps_before[others])
    assert env.episode_length_buf[1] == 0
    assert torch.allclose(env.root_pos[1], torch.tensor(env.cfg.init_state.pos))
    joint_offset = env.dof_pos[1] - env.default_dof_pos
    assert joint_offset.abs().max() <= env.cfg.init_state.joint_pos_noise + 1e-6
    assert torch.count_nonzero(env.sim.qvel[1]) == 0


def test_nan_in_one_world_resets_that_world_only(h1_walking_env):
    env = h1_walking_env
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    for _ in range(3):
        env.step(torch.zeros(env.num_envs, env.num_actions))
    steps_before = env.episode_length_buf.clone()
    env.sim.qvel[2, 8] = float("nan")
    obs, rew, dones, extras = env.step(torch.zeros(env.num_envs, env.num_actions))
    assert dones.tolist() == [0, 0, 1, 0]
    assert not bool(extras["time_outs"][2])  # a broken world is a failure, not a time-out
    assert extras["log"]["Sim/bad_world_resets"].item() == 1
    assert env.episode_length_buf[2] == 0
    assert torch.equal(env.episode_length_buf[[0, 1, 3]], steps_before[[0, 1, 3]] + 1)
    assert torch.isfinite(env.sim.qpos).all() and torch.isfinite(env.sim.qvel).all()
    assert torch.isfinite(obs["policy"]).all() and torch.isfinite(obs["critic"]).all()
    assert torch.isfinite(rew).all()


def test_a_nan_observation_of_a_finite_world_reads_zero_and_resets_that_world_next_step(h1_walking_env):
    """rsl_rl stops the whole run at a NaN observation; one world's must not end 4,096 worlds' training."""
    env = h1_walking_env
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    for _ in range(3):
        env.step(torch.zeros(env.num_envs, env.num_actions))
    env.commands[1, 0] = float("nan")  # a goal the observation reads, not the simulated state
    obs, _, dones, extras = env.step(torch.zeros(env.num_envs, env.num_actions))
    assert torch.isfinite(obs["policy"]).all() and torch.isfinite(obs["critic"]).all()
    assert extras["log"]["Sim/nonfinite_observation_worlds"].item() == 1 and not dones.any()
    steps_before = env.episode_length_buf.clone()
    obs, _, dones, extras = env.step(torch.zeros(env.num_envs, env.num_actions))
    assert dones.tolist() == [0, 1, 0, 0] and extras["log"]["Sim/bad_world_resets"].item() == 1
    assert env.episode_length_buf[1] == 0 and torch.isfinite(env.commands).all()  # the reset drew a new goal
    assert torch.equal(env.episode_length_buf[[0, 2, 3]], steps_before[[0, 2, 3]] + 1)
    assert extras["log"]["Sim/nonfinite_observation_worlds"].item() == 0


def test_a_world_reset_as_bad_stays_out_of_the_logged_error_and_rewards(h1_walking_env):
    """A blown-up world runs up absurd sums before it is caught: they must not reach the log."""
    env = h1_walking_env
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    for _ in range(3):
        env.step(torch.zeros(env.num_envs, env.num_actions))
    env.velocity_error_sum[2] = 1e4  # the velocity error of a world spinning at ~2,000 rad/s
    env.sim.qvel[2, 8] = float("nan")
    _, _, dones, extras = env.step(torch.zeros(env.num_envs, env.num_actions))
    assert dones.tolist() == [0, 0, 1, 0] and extras["log"]["Sim/bad_world_resets"].item() == 1
    logged = {k: v.item() for k, v in extras["log"].items() if k.startswith(("Task/", "Episode_Reward/"))}
    assert logged and all(abs(v) < 10 for v in logged.values()), logged


def test_physics_timestep_is_stable_under_random_actions_at_full_gains(h1_walking_env):
    """Random joint targets across the whole action clip for 3 s: no world may blow up."""
    env = h1_walking_env
    torch.manual_seed(1)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    clip = env.cfg.normalization.clip_actions
    bad = 0
    for _ in range(300):
        actions = clip * (2 * torch.rand(env.num_envs, env.num_actions) - 1)
        env.step(actions)
        bad += int(env.bad_world_count)
        assert torch.isfinite(env.sim.qpos).all()
    assert bad == 0


def test_per_term_episode_sums_add_up_log_the_ended_and_reset(h1_walking_env):
    """The (terms, envs) table: each row is its term's scaled sum, the step's reward the sum of the
    rows' increments, the log the mean over the ended worlds, and a reset zeroes the ended worlds."""
    env = h1_walking_env
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    before = env.episode_sum_table.clone()
    _, rew, dones, _ = env.step(torch.zeros(env.num_envs, env.num_actions))
    assert not dones.any()
    step = env.episode_sum_table - before
    torch.testing.assert_close(step.sum(dim=0), rew)
    for i, (name, row) in enumerate(env.episode_sums.items()):
        assert row.data_ptr() == env.episode_sum_table[i].data_ptr()  # a view: writes reach the table
    ended = torch.tensor([True, False, True, False])
    env.extras["log"] = {}
    env._log_episode_sums(ended)
    for i, name in enumerate(env.episode_sums):
        expected = env.episode_sum_table[i][ended].mean() / env.cfg.env.episode_length_s
        torch.testing.assert_close(env.extras["log"][f"Episode_Reward/{name}"], expected)
    env.reset_idx(ended)
    assert (env.episode_sum_table[:, ended] == 0).all() and torch.equal(env.episode_sum_table[:, ~ended],
                                                                         (before + step)[:, ~ended])
