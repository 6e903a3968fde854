"""envs/base/episode_measures.py promises the logged episode means: each reward term's sum per
second and the env's Error, averaged over the worlds whose episode (or, for the Error, rollout) ended
this step, never over a world reset as bad, held where nothing ended, in buffers updated in place;
an env with no Error logs none and says so when asked; by default a rollout ends on the step before
an episode times out."""

from types import SimpleNamespace

import pytest
import torch

from humanoid_gym.envs.base.episode_measures import EpisodeMeasures

N, LENGTH_S = 4, 20.0


class Measured(EpisodeMeasures):
    """The mixin over the few things of LeggedRobot's it reads, with distinct sums per world."""

    def __init__(self, terms=("tracking", "torques")):
        self.device = torch.device("cpu")
        self.episode_sum_table = torch.arange(len(terms) * N, dtype=torch.float).reshape(len(terms), N) + 1
        self.episode_sums = {name: self.episode_sum_table[i] for i, name in enumerate(terms)}
        self.cfg = SimpleNamespace(env=SimpleNamespace(episode_length_s=LENGTH_S))
        self.extras = {"log": {}}
        self._ended_means = {}
        self.max_episode_length = 100
        self.episode_length_buf = torch.zeros(N, dtype=torch.long)

    def step_log(self, ended, bad=None):
        self.extras["log"] = {}
        self._log_episode_sums(torch.tensor(ended), None if bad is None else torch.tensor(bad))
        return self.extras["log"]


class WithError(Measured):
    def __init__(self):
        super().__init__()
        self.error = torch.tensor([0.1, 0.2, 0.4, 0.8])

    def evaluation_error(self):
        return self.error


def test_reward_terms_average_per_second_over_the_ended_good_worlds():
    env = Measured()
    log = env.step_log([True, True, False, True], bad=[False, True, False, False])
    for i, name in enumerate(env.episode_sums):  # worlds 0 and 3: ended and not blown up
        expected = (env.episode_sum_table[i, 0] + env.episode_sum_table[i, 3]) / 2 / LENGTH_S
        torch.testing.assert_close(log[f"Episode_Reward/{name}"], expected)


def test_the_error_averages_over_ended_and_rollout_ending_worlds_but_no_bad_one():
    env = WithError()
    env.episode_length_buf[2] = env.max_episode_length - 1  # its rollout ends after this step
    log = env.step_log([True, True, False, False], bad=[False, True, False, False])
    torch.testing.assert_close(log["Task/error"], (env.error[0] + env.error[2]) / 2)


def test_a_step_where_only_bad_worlds_ended_keeps_the_last_means():
    env = WithError()
    first = {k: v.clone() for k, v in env.step_log([True, False, False, False]).items()}
    env.episode_sum_table.mul_(10)
    env.error = env.error * 10
    # a step where nothing ended would log zeros, one where only garbage ended the garbage
    for ended, bad in (([False] * N, None), ([False, True, False, False], [False, True, False, False])):
        log = env.step_log(ended, bad)
        assert log.keys() == first.keys()
        for key, value in first.items():
            torch.testing.assert_close(log[key], value)


def test_the_logged_means_are_buffers_updated_in_place():
    """A captured step graph reads the buffers it was captured with: a new tensor per step would
    leave it logging the first step's means."""
    env = WithError()
    log = env.step_log([True, False, False, False])
    error, reward = log["Task/error"], log["Episode_Reward/tracking"]
    env.step_log([False, True, False, False])
    torch.testing.assert_close(error, env.error[1])
    torch.testing.assert_close(reward, env.episode_sum_table[0, 1] / LENGTH_S)


def test_an_env_without_an_error_logs_none_and_says_so():
    env = Measured()
    log = env.step_log([True] * N)
    assert "Task/error" not in log and any(k.startswith("Episode_Reward/") for k in log)
    with pytest.raises(NotImplementedError, match="Measured defines no evaluation_error"):
        env.evaluation_error()
    # what evaluate.py and the stop rule read of an env that defines nothing more
    assert env.idle_error() is None and env.evaluation_step_errors() == {}


def test_an_env_without_reward_terms_logs_no_episode_rewards():
    env = WithError()
    env.episode_sums = {}
    log = env.step_log([True] * N)
    assert list(log) == ["Task/error"]


def test_by_default_a_rollout_ends_on_the_step_before_a_time_out_with_that_world_s_error(h1_walking_env):
    env = h1_walking_env  # walking keeps the default rollout_boundary
    assert type(env).rollout_boundary is EpisodeMeasures.rollout_boundary
    zero = torch.zeros(env.num_envs, env.num_actions)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    env.step(zero)
    env.episode_length_buf[0] = int(env.max_episode_length) - 2
    _, _, dones, extras = env.step(zero)
    assert env.rollout_boundary().tolist() == [True] + [False] * (env.num_envs - 1) and not dones.any()
    torch.testing.assert_close(extras["log"]["Task/error"], env.evaluation_error()[0])
    _, _, dones, extras = env.step(zero)
    assert dones.tolist() == [1] + [0] * (env.num_envs - 1) and extras["time_outs"][0]
    logged = float(extras["log"]["Task/error"])  # world 0's Error before its reset
    _, _, dones, extras = env.step(zero)
    assert not dones.any() and logged > 0
    assert float(extras["log"]["Task/error"]) == logged  # nothing ended: the last mean stands
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
