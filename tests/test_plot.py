"""evaluation/curves.py reads a run's TensorBoard chunks into curves; scripts/plot.py draws them."""

import os

import pytest
import yaml
from helpers import run_script

from humanoid_gym.evaluation import curves


def _chunk(run_dir, start_step: int, scalars: dict, suffix: str) -> None:
    from torch.utils.tensorboard import SummaryWriter

    writer = SummaryWriter(run_dir, filename_suffix=suffix)
    for tag, values in scalars.items():
        for step, value in values.items():
            writer.add_scalar(tag, value, start_step + step)
    writer.close()


@pytest.fixture()
def two_chunk_run(tmp_path):
    """A run of 4 worlds x 24 steps an iteration: iterations 0-4 in a first chunk (evaluated at 1 and,
    with its env-steps logged, at 3), then 5-6 in a resumed chunk (evaluated at 6)."""
    run = tmp_path / "h1_reaching" / "2026-01-01_00-00-00"
    run.mkdir(parents=True)
    (run / "config.yaml").write_text(yaml.safe_dump({"env": {"env": {"num_envs": 4}},
                                                     "train": {"runner": {"num_steps_per_env": 24}}}))
    every = {i: 1.0 for i in range(5)}
    _chunk(str(run), 0, {"Train/mean_reward": {i: float(i) for i in range(5)}, "Task/error": {i: 0.5 for i in range(5)},
                         "Perf/collection_time": every, "Perf/learning_time": {i: 0.5 for i in range(5)},
                         "Eval/error": {1: 0.3, 3: 0.2}, "Eval/env_steps": {3: 999.0}, "Eval/idle_error": {1: 0.4}}, ".a")
    _chunk(str(run), 5, {"Train/mean_reward": {0: 5.0, 1: 6.0}, "Perf/collection_time": {0: 1.0, 1: 1.0},
                         "Eval/error": {1: 0.1}}, ".b")
    return str(run)


def test_eval_curve_counts_env_steps_across_chunks(two_chunk_run):
    steps, minutes, errors = curves.eval_curve(two_chunk_run)
    assert errors == pytest.approx([0.3, 0.2, 0.1])
    # (1 - 0 + 1) x 24 x 4; logged; the 5 first iterations' 480 + (6 - 5 + 1) x 96
    assert steps == [192, 999, 672]
    assert all(m >= 0 for m in minutes) and minutes == sorted(minutes)
    # the resumed chunk ran on 8 worlds: its iterations count double
    assert curves.eval_curve(two_chunk_run, [4, 8])[0] == [192, 999, 480 + 2 * 24 * 8]
    assert curves.idle_level(two_chunk_run) == pytest.approx(0.4)
    assert len(curves.chunks(two_chunk_run)) == 2 and curves.events_seconds(two_chunk_run) >= 0


def test_training_curve_sums_rsl_rl_s_clock(two_chunk_run):
    seconds, reward, error = curves.training_curve([two_chunk_run])
    assert seconds == pytest.approx([1.5, 3.0, 4.5, 6.0, 7.5, 8.5, 9.5])
    assert reward == pytest.approx([0, 1, 2, 3, 4, 5, 6])
    assert error[:5] == pytest.approx([0.5] * 5)


def test_plot_writes_both_pngs_and_bad_input_is_one_line(two_chunk_run, tmp_path, monkeypatch, capsys):
    pytest.importorskip("matplotlib")
    out = tmp_path / "eval.png"
    code, stdout, err = run_script("plot", "eval", f"A={two_chunk_run}", f"--out={out}", "--threshold=0.05",
                                   monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert os.path.getsize(out) > 0 and "3 evaluations of 1 run(s)" in stdout
    code, stdout, err = run_script("plot", "training", two_chunk_run, f"--out={tmp_path / 't.png'}",
                                   monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0 and "7 iterations" in stdout, err
    for argv, said in ((["eval", f"A={tmp_path}/nothing", f"--out={tmp_path / 'x.png'}"], "not a run folder"),
                       (["eval", f"A={two_chunk_run}@4,x", f"--out={tmp_path / 'x.png'}"], "whole numbers"),
                       (["eval", f"A={two_chunk_run}@4", f"--out={tmp_path / 'x.png'}"], "2 chunks of events, 1 world"),
                       (["curves", two_chunk_run, "--out=x.png"], "invalid choice"),
                       (["training", two_chunk_run, "--out=x.jpg"], "is a .png file")):
        code, _, err = run_script("plot", *argv, monkeypatch=monkeypatch, capsys=capsys)
        assert code == 2 and len(err) == 1 and said in err[0], (argv, err)
    assert not (tmp_path / "x.png").exists()
