"""train.py / play.py end to end on the CPU: checkpoints, resume, export, and clear errors."""

import os
import re
import subprocess
import sys

import numpy as np
import pytest
import torch
import yaml

from humanoid_gym.utils.cli import get_args

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")
FAST = ["--task=h1_walking", "--num_envs=4", "--device=cpu"]


def run_train(*extra):
    from humanoid_gym.scripts.train import train

    return train(get_args(argv=FAST + list(extra)))


def test_two_iterations_write_a_checkpoint_and_resume_continues(logs_root, capsys):
    run = run_train("--max_iterations=2", "--run_name=first")
    assert {"config.yaml", "model_0.pt", "model_1.pt"} <= set(os.listdir(run))
    assert torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["iter"] == 1

    capsys.readouterr()
    resumed = run_train("--max_iterations=2", "--resume", "--load_run=-1", "--run_name=second")
    assert resumed != run
    final = torch.load(os.path.join(resumed, "model_3.pt"), weights_only=False)
    assert final["iter"] == 3  # iterations 2 and 3 ran after the loaded iteration 1
    # one count of env-steps: rsl_rl's block, the checkpoint and config.yaml go on from the first run's
    steps = 4 * 4 * 24  # four iterations of 4 worlds x 24 steps
    assert final["infos"]["env_steps"] == steps
    assert re.findall(r"Total steps:\s+(\d+)", capsys.readouterr().out)[-1] == str(steps)
    assert yaml.safe_load(open(os.path.join(resumed, "config.yaml")))["ended"]["env_steps"] == steps
    first = torch.load(os.path.join(run, "model_1.pt"), weights_only=False)
    assert not torch.equal(first["actor_state_dict"]["mlp.0.weight"], final["actor_state_dict"]["mlp.0.weight"])


def test_failed_run_leaves_nothing_behind(logs_root, monkeypatch):
    from humanoid_gym.rl.runner import Runner

    def crash(self, *args, **kwargs):
        raise RuntimeError("crash before the first checkpoint")

    monkeypatch.setattr(Runner, "learn", crash)
    with pytest.raises(RuntimeError):
        run_train("--max_iterations=2")
    assert not os.path.exists(os.path.join(logs_root, "h1_walking"))


def test_exported_policies_match_the_torch_policy(logs_root):
    import onnxruntime

    from humanoid_gym.scripts.play import play

    run_train("--max_iterations=1")
    args = get_args(argv=FAST + ["--load_run=-1", "--steps=3", "--no_video"], extra=[
        {"name": "--steps", "type": int}, {"name": "--no_video", "action": "store_true"},
        {"name": "--no_export", "action": "store_true"}])
    written = play(args)
    from humanoid_gym.run import load_run

    _, env, runner = load_run(get_args(argv=FAST + ["--load_run=-1"]), default_num_envs=4)
    actor = runner.alg.get_policy()
    obs = torch.randn(16, env.get_observations()["policy"].shape[1])
    with torch.no_grad():
        expected = actor({"policy": obs}).numpy()
    jit = torch.jit.load(written["jit"])
    np.testing.assert_allclose(jit(obs).detach().numpy(), expected, rtol=1e-5, atol=1e-5)
    session = onnxruntime.InferenceSession(written["onnx"])
    for i in range(4):  # the ONNX graph is exported with batch size 1
        out = session.run(None, {"obs": obs[i : i + 1].numpy()})[0]
        np.testing.assert_allclose(out[0], expected[i], rtol=1e-4, atol=1e-4)


@pytest.mark.slow
def test_ctrl_c_in_play_keeps_a_playable_video_and_exits_130(logs_root, monkeypatch, capsys):
    """Ctrl-C during play's video: the mp4 of the frames so far is closed properly, one line says
    so, no traceback, exit status 130; progress lines (no control characters off a terminal)."""
    import imageio

    from humanoid_gym.envs.base.legged_robot import LeggedRobot
    from humanoid_gym.scripts import play
    from humanoid_gym.utils.cli import run_main

    run_train("--max_iterations=1")  # h1_walking: rough ground
    step, calls = LeggedRobot.step, []

    def ctrl_c_at_step_10(self, actions):
        calls.append(1)
        if len(calls) == 10:
            raise KeyboardInterrupt
        return step(self, actions)

    monkeypatch.setattr(LeggedRobot, "step", ctrl_c_at_step_10)
    monkeypatch.setattr(sys, "argv", ["play.py", *FAST, "--num_envs=1", "--load_run=-1", "--steps=400", "--no_export"])
    capsys.readouterr()
    with pytest.raises(SystemExit) as exit_:
        run_main(play.main)
    out, err = capsys.readouterr()
    assert exit_.value.code == 130 and "Traceback" not in err, err
    (message,) = [line for line in out.splitlines() if line.startswith("interrupted")]
    frames = int(message.split("has its first ")[1].split()[0])
    assert message.startswith("interrupted after 9 of 400 steps; ") and frames >= 1
    video = message.split("; ")[1].split(" has its")[0]
    with imageio.get_reader(video) as reader:
        assert reader.count_frames() == frames
        assert reader.get_data(0).std() > 5  # a picture, not a blank frame
    progress = [line for line in out.splitlines() if line.startswith("video: ")]
    assert progress and progress[0].startswith("video: 1/"), out
    assert "ETA" in progress[0] and "\r" not in out and "\x1b" not in out


def _cli(script, *args, env_extra=None):
    env = dict(os.environ, **(env_extra or {}))
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, script), *args], capture_output=True, text=True,
                          env=env, cwd="/")


def test_unknown_task_prints_one_line_listing_known_tasks(logs_root):
    result = _cli("train.py", "--task=h1_flying", "--device=cpu")
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1
    assert "unknown task 'h1_flying'" in lines[0] and "h1_walking" in lines[0]
    assert not os.path.exists(logs_root)


def test_missing_load_run_says_where_it_looked(logs_root):
    result = _cli("play.py", "--task=h1_walking", "--load_run=nope", "--device=cpu")
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1
    assert os.path.join(str(logs_root), "h1_walking", "nope") in lines[0]


@pytest.mark.parametrize("task", ["g1_walking", "h1_2_walking"])
def test_two_iteration_training_on_the_other_robots(logs_root, task):
    from humanoid_gym.scripts.train import train

    run = train(get_args(argv=[f"--task={task}", "--num_envs=4", "--device=cpu", "--max_iterations=2"]))
    assert {"config.yaml", "model_0.pt", "model_1.pt"} <= set(os.listdir(run))
    saved = torch.load(os.path.join(run, "model_1.pt"), weights_only=False)
    assert saved["actor_state_dict"]["mlp.6.weight"].shape[0] == 21  # 21 joint targets


def test_a_chunk_without_optimiser_state_resumes(logs_root, capsys):
    from lab.slim_chunk import slim

    run = run_train("--max_iterations=1", "--run_name=first")
    before, after = slim(os.path.join(run, "model_0.pt"))
    assert after < before / 2  # Adam's moments are two thirds of a PPO checkpoint
    resumed = run_train("--max_iterations=1", "--resume", f"--load_run={os.path.basename(run)}")
    assert "model_0.pt holds no optimiser state; the optimiser starts afresh" in capsys.readouterr().out
    assert torch.load(os.path.join(resumed, "model_1.pt"), weights_only=False)["iter"] == 1
    # play and evaluate never use the optimiser: they say nothing of it
    from humanoid_gym.scripts import evaluate

    evaluate.evaluate_run(get_args(argv=["--task=h1_walking", f"--load_run={os.path.basename(run)}", "--device=cpu",
                                         "--num_envs=2", "--rollouts=1"], extra=evaluate.EXTRA))
    assert "optimiser state" not in capsys.readouterr().out


def test_play_of_a_stepping_skill_traces_its_feet(logs_root, capsys):
    """A stepping run's play writes the foot trace (lift and distance to the goal of both feet) and
    says how high each foot went; another skill's does not."""
    from humanoid_gym.scripts.play import EXTRA, play
    from humanoid_gym.scripts.train import train

    run = train(get_args(argv=["--task=h1_stepping", "--num_envs=2", "--device=cpu", "--max_iterations=1"]))
    argv = ["--task=h1_stepping", f"--load_run={os.path.basename(run)}", "--device=cpu", "--steps=30", "--no_video", "--no_export"]
    written = play(get_args(argv=argv, extra=EXTRA))
    assert os.path.getsize(written["foot_trace"]) > 10_000
    line = next(t for t in capsys.readouterr().out.splitlines() if t.startswith("played 30 steps"))
    lifts = [float(x) for x in re.findall(r"foot max ([0-9.]+) cm", line)]
    assert len(lifts) == 2 and all(0.0 <= x < 100.0 for x in lifts)
    walking = run_train("--max_iterations=1")
    assert "foot_trace" not in play(get_args(argv=["--task=h1_walking", f"--load_run={os.path.basename(walking)}",
                                                   "--device=cpu", "--steps=3", "--no_video", "--no_export"], extra=EXTRA))
