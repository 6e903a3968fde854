"""rl/logger.py promises one compact console line per iteration (rsl_rl's numbering, env-steps/s, the
recent episodes' mean reward and length, the logged Error once an episode has ended, the ETA), rsl_rl's
full block on a run's first and last iteration and every `full_log_interval` (every one when
verbose), no escape codes off a terminal, a quiet writer start, the runner's `after_iteration` step
after each log, and no aborted writer when the stop rule (StopTraining) ends the loop."""

import re

import pytest
import torch
from rsl_rl.utils.logger import Logger

from humanoid_gym.rl.logger import CompactLogger, StopTraining, iteration_line

STEPS, ENVS = 24, 4  # num_steps_per_env and worlds: an iteration is STEPS * ENVS env-steps


def make(tmp_path, **options):
    logger = CompactLogger(str(tmp_path), {"num_steps_per_env": STEPS, "algorithm": {}}, {}, ENVS, False, 1, 0,
                           "cpu", **options)
    logger.init_logging_writer()
    return logger


def log(logger, it, total, start=0, errors=(), collect=0.25, learn=0.75):
    # what the runner's rollout leaves: the steps' log dicts (rsl_rl's log clears them)
    logger.ep_extras.extend({"Task/error": torch.tensor(e)} for e in errors)
    logger.log(it, start, total, collect, learn, {"value": 0.5}, 1e-3, torch.ones(3), None)
    logger.writer.flush()


def test_the_compact_line_carries_what_it_was_given():
    line = iteration_line(4, 10, 12345.6, [1.0, 2.0, 4.5], [10, 20], 0.1234, 3725, progress="kl 0.01")
    assert line.startswith("it 4/10  12,346 steps/s  kl 0.01  ")  # the learner's words after the rate
    assert "reward 2.50" in line and "ep len 15" in line and "error 0.123" in line
    assert line.endswith("ETA 1:02:05")


def test_before_any_episode_ended_the_line_says_so_instead_of_a_zero():
    line = iteration_line(0, 3, 100.0, [], [], None, 0)
    assert "no episode ended yet" in line
    assert "reward" not in line and "ep len" not in line and "error" not in line


def test_full_blocks_on_the_first_every_interval_and_the_last_iteration_compact_lines_between(tmp_path, capsys):
    logger = make(tmp_path, full_log_interval=3)
    capsys.readouterr()
    for it in range(7):
        log(logger, it, 7)
    out = capsys.readouterr().out
    assert "\x1b[" not in out  # captured stdout is not a terminal
    blocks = re.findall(r"Learning iteration (\d+)/7", out)
    compact = re.findall(r"^it (\d+)/7 ", out, flags=re.M)
    # the first, each third (iterations 3 and 6 done) and the last
    assert blocks == ["0", "2", "5", "6"] and compact == ["1", "3", "4"]


def test_a_resumed_run_starts_with_a_full_block_and_verbose_gives_one_each_iteration(tmp_path, capsys):
    resumed = make(tmp_path / "resumed", full_log_interval=100)
    for it in range(10, 13):
        log(resumed, it, 20, start=10)
    out = capsys.readouterr().out
    assert re.findall(r"Learning iteration (\d+)", out) == ["10"]
    assert re.findall(r"^it (\d+)/20 ", out, flags=re.M) == ["11", "12"]
    verbose = make(tmp_path / "verbose", full_log_interval=100, verbose=True)
    for it in range(3):
        log(verbose, it, 20)
    out = capsys.readouterr().out
    assert re.findall(r"Learning iteration (\d+)", out) == ["0", "1", "2"] and not re.search(r"^it ", out, re.M)


def test_the_compact_line_has_the_iteration_s_rate_reward_and_error(tmp_path, capsys):
    logger = make(tmp_path)
    log(logger, 0, 10)
    logger.rewbuffer.extend([3.0, 5.0])  # two episodes ended, as process_env_step records them
    logger.lenbuffer.extend([40.0, 60.0])
    capsys.readouterr()
    log(logger, 1, 10, errors=(0.2, 0.3), collect=0.5, learn=1.5)
    (line,) = capsys.readouterr().out.splitlines()
    assert logger.error == pytest.approx(0.25)  # the mean over the iteration's logged steps
    rate = STEPS * ENVS / 2.0
    assert line.startswith(f"it 1/10  {rate:,.0f} steps/s  ")
    assert "reward 4.00" in line and "ep len 50" in line and "error 0.250" in line
    assert line.endswith("ETA 0:00:12")  # 1 s + 2 s for the first two iterations, 8 to go


def test_the_error_means_nothing_until_an_episode_has_ended(tmp_path, capsys):
    """The env's logged Error is held at 0 until the first episode ends: it must not be shown."""
    logger = make(tmp_path)
    log(logger, 0, 10)
    capsys.readouterr()
    log(logger, 1, 10, errors=(0.0, 0.0))
    line = capsys.readouterr().out
    assert logger.error is None and "no episode ended yet" in line and "error" not in line


def test_after_iteration_runs_after_each_log_with_its_iteration(tmp_path):
    logger = make(tmp_path)
    seen = []
    logger.after_iteration = lambda it: seen.append((it, logger.ep_extras == []))
    for it in range(3):
        log(logger, it, 3, errors=(0.1,))
    assert seen == [(0, True), (1, True), (2, True)]  # after rsl_rl's log, which clears the extras


def test_the_writer_starts_quietly_and_leaves_no_empty_git_folder(tmp_path, capsys):
    make(tmp_path / "quiet")
    assert capsys.readouterr().out == ""
    git = tmp_path / "quiet" / "git"
    assert not git.exists() or any(git.iterdir())
    make(tmp_path / "verbose", verbose=True)
    assert capsys.readouterr().out != ""  # rsl_rl's own note on the code state, kept for --verbose


def test_only_the_stop_rule_s_exception_leaves_the_writer_unaborted(tmp_path, monkeypatch):
    aborted = []
    monkeypatch.setattr(Logger, "abort_logging_writer", lambda self: aborted.append(True))
    logger = make(tmp_path)
    for error, expected in ((StopTraining(), []), (KeyboardInterrupt(), [True])):
        try:  # as rsl_rl's learn() calls it: from its handler of any exception
            raise error
        except BaseException:
            logger.abort_logging_writer()
        assert aborted == expected
