"""A blended task end to end on the CPU: train h1_farreach on stand-in skills, then play, export and
evaluate it with the skill files gone (the task run is self-contained); a missing skill is one
clear line."""

import os
import subprocess
import sys

import pytest
import torch
import yaml

from humanoid_gym.rl.skills import FrozenSkill, proprio_dim, save_skill
from humanoid_gym.utils.cli import get_args

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FAST = ["--task=h1_farreach", "--num_envs=4", "--device=cpu"]


def stand_in_skill(skill, goal_dim, path):
    arch = {"skill": skill, "robot": "h1", "num_actions": 19, "goal_dim": goal_dim,
            "obs_dim": goal_dim + proprio_dim(19), "hidden_dims": [32, 32], "activation": "elu",
            "obs_normalization": True}
    net = FrozenSkill(arch)
    for p in net.mlp.parameters():
        p.data.mul_(0.3)  # small actions: the robot stands for the few steps the test runs
    return save_skill(net, str(path)), net


@pytest.fixture(scope="module")
def farreach_run(tmp_path_factory):
    """(run folder, the walking stand-in) of a 2-iteration h1_farreach run whose skill files are gone."""
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.scripts.train import train
    from humanoid_gym.utils import task_registry

    tmp = tmp_path_factory.mktemp("farreach")
    patch = pytest.MonkeyPatch()
    patch.setenv("HUMANOID_GYM_LOGS", str(tmp / "logs"))
    # walking with the gait clock in its goal (env.gait_clock), so the blend feeds it the task's clock
    walking_file, walking = stand_in_skill("walking", 5, tmp / "walking.pt")
    reaching_file, _ = stand_in_skill("reaching", 6, tmp / "reaching.pt")
    with pytest.MonkeyPatch.context() as config:
        config.setattr(task_registry.train_cfgs["h1_farreach"].policy, "skills",
                       {"walking": {"file": walking_file, "clamp": [-2.0, 2.0]},
                        "reaching": {"file": reaching_file, "clamp": [-0.5, 0.5]}})
        run = train(get_args(argv=FAST + ["--max_iterations=2"]))
    os.remove(walking_file)
    os.remove(reaching_file)
    yield run, walking
    patch.undo()


def test_training_learns_the_high_level_net_and_stores_the_frozen_skills(farreach_run):
    run, walking = farreach_run
    assert {"config.yaml", "model_0.pt", "model_1.pt"} <= set(os.listdir(run))
    saved = yaml.safe_load(open(os.path.join(run, "config.yaml")))
    assert saved["train"]["policy"]["skills"]["reaching"]["arch"]["goal_dim"] == 6
    first = torch.load(os.path.join(run, "model_0.pt"), weights_only=False)["actor_state_dict"]
    last = torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["actor_state_dict"]
    assert not torch.equal(first["mlp.high_level.0.weight"], last["mlp.high_level.0.weight"])
    for key, value in walking.state_dict().items():  # frozen: the file's weights, unchanged
        torch.testing.assert_close(last[f"mlp.skills.0.{key}"], value)


def test_a_task_run_plays_and_exports_without_its_skill_files(farreach_run):
    from humanoid_gym.run import load_run
    from humanoid_gym.scripts.play import EXTRA, play

    written = play(get_args(argv=FAST + ["--load_run=-1", "--steps=20", "--no_video", "--num_envs=1"], extra=EXTRA))
    assert os.path.getsize(written["blend_weights"]) > 10_000  # the PNG of the per-joint weights
    jit = torch.jit.load(written["jit"])
    _, env, runner = load_run(get_args(argv=FAST + ["--load_run=-1"]), default_num_envs=2)
    actor = runner.alg.get_policy()
    obs = env.get_observations()
    assert runner.actor_groups() == ["policy", "gait_clock"]  # the clocked walking skill's clock
    with torch.no_grad():
        x = torch.cat([obs[g] for g in runner.actor_groups()], dim=1)
        torch.testing.assert_close(jit(x), actor(obs), rtol=1e-5, atol=1e-5)


def test_a_task_run_evaluates_with_farreach_rollouts_per_target(farreach_run):
    evaluate_script = pytest.importorskip("humanoid_gym.scripts.evaluate")
    run, _ = farreach_run
    # targets change every 5 s in evaluation; 1 s here, written into the run's config, to keep it short
    saved = yaml.safe_load(open(os.path.join(run, "config.yaml")))
    assert saved["env"]["evaluation"]["overrides"] == {"goals": {"resampling_time": 5.0}}
    saved["env"]["evaluation"]["overrides"]["goals"]["resampling_time"] = 1.0
    with open(os.path.join(run, "config.yaml"), "w") as f:
        yaml.safe_dump(saved, f, sort_keys=False)
    [(_, summary)] = evaluate_script.evaluate(get_args(argv=FAST + ["--load_run=-1", "--rollouts=4"],
                                                       extra=evaluate_script.EXTRA))
    assert summary["rollouts"] == 4 and summary["success_threshold"] == 0.05
    out = os.path.join(run, "evaluation")
    assert {"model_1_paper.md", "model_1_paper_rollouts.csv", "model_1_paper_blend_weights.png"} <= set(os.listdir(out))
    ends = [int(line.split(",")[1]) for line in open(os.path.join(out, "model_1_paper_rollouts.csv")).read().splitlines()[1:]]
    assert all(end <= 99 for end in ends)  # each env's first target (or an earlier fall)


def test_missing_skill_files_are_one_error_that_says_how_to_make_them(logs_root, tmp_path):
    env = dict(os.environ, HUMANOID_GYM_SKILLS=str(tmp_path / "no_skills"))
    result = subprocess.run([sys.executable, os.path.join(ROOT, "humanoid_gym", "scripts", "train.py"),
                             "--task=h1_farreach", "--device=cpu"], capture_output=True, text=True, env=env, cwd="/")
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert lines[0] == "error: 2 skills are missing:", result.stderr
    for skill, line in zip(("walking", "reaching"), lines[1:]):
        assert "skill file missing: " + os.path.join(str(tmp_path), "no_skills", "h1", f"{skill}.pt") in line
        assert f"--task=h1_{skill}" in line and "export_skill.py" in line
    assert not os.path.exists(logs_root)


def test_stand_in_skills_let_a_blended_task_train_before_its_skills_exist(tmp_path, monkeypatch, capsys):
    """export_skill.py --stand_in: untrained files of the robot's four skills, each fitting the
    robot's joint targets; a blended task trains on them; bad input is one line."""
    from helpers import one_error, run_script

    from humanoid_gym.rl.skills import SKILL_GOAL_DIMS, read_skill
    from humanoid_gym.scripts.train import EXTRA, train

    out = tmp_path / "stand_in"
    code, _, err = run_script("export_skill", "--stand_in=g1", f"--out={out}", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert sorted(os.listdir(out / "g1")) == sorted(f"{skill}.pt" for skill in SKILL_GOAL_DIMS)
    monkeypatch.setenv("HUMANOID_GYM_SKILLS", str(out))
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(tmp_path / "logs"))
    run = train(get_args(argv=["--task=g1_buttonpress", "--num_envs=2", "--device=cpu", "--max_iterations=1"], extra=EXTRA))
    assert os.path.isfile(os.path.join(run, "model_0.pt"))
    assert read_skill(str(out / "g1" / "reaching.pt"), "reaching")[0]["num_actions"] == 21
    one_error(run_script("export_skill", "--stand_in=g1", f"--out={out}", monkeypatch=monkeypatch, capsys=capsys),
              "exists: add --replace")
    one_error(run_script("export_skill", "--stand_in=g1", monkeypatch=monkeypatch, capsys=capsys), "--out=DIR")
