"""evaluate.py: the protocol's code path on real envs, and train -> evaluate end to end (CPU)."""

import csv
import os

import pytest
import torch

from humanoid_gym.envs.base.legged_robot import LeggedRobot
from humanoid_gym.evaluation.protocol import apply_evaluation_overrides, parse_command
from humanoid_gym.evaluation.rollouts import run_rollouts, summarize
from humanoid_gym.scripts.evaluate import EXTRA, evaluate, run_specs
from humanoid_gym.utils.cli import get_args

FAST = ["--num_envs=4", "--device=cpu"]

# targets that follow the robot: the goal is met by construction on every step
MEET = {
    "reaching": lambda env: env.wrist_targets.copy_(env.wrist_pos),
    "squatting": lambda env: env.height_target.copy_(env.root_pos[:, 2]),
    "stepping": lambda env: env.foot_targets.copy_(env.foot_pos),
}


@pytest.mark.parametrize("skill", list(MEET))
def test_a_goal_met_by_construction_gives_zero_error_and_success(skill_env, monkeypatch, skill):
    env = skill_env(f"h1_{skill}")
    torch.manual_seed(0)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    compute_observations = env.compute_observations

    def meet_then_observe():  # the last thing a step does, after physics, goal changes and resets
        MEET[skill](env)
        compute_observations()

    monkeypatch.setattr(env, "compute_observations", meet_then_observe)
    zero = torch.zeros(env.num_envs, env.num_actions)
    rollouts = run_rollouts(env, lambda obs: zero, rollouts=4)
    assert len(rollouts) == 4 and {r.env for r in rollouts} == {0, 1, 2, 3}  # one goal of each env
    assert all(not r.fell and r.steps == env.goal_interval - 1 for r in rollouts)
    summary = summarize(rollouts, env.cfg.evaluation.success_threshold)
    assert summary["error_mean"] == 0.0 and summary["success_rate"] == 1.0 and summary["falls"] == 0
    assert 0.8 < summary["height"] < 1.0 and summary["torque"] > 0 and summary["power"] > 0
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))


def test_an_unmet_goal_fails(skill_env):
    env = skill_env("h1_squatting")
    torch.manual_seed(0)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    env.height_target[:] = 0.3  # a deep squat that a robot holding its default pose misses
    zero = torch.zeros(env.num_envs, env.num_actions)
    rollouts = run_rollouts(env, lambda obs: zero, rollouts=4)
    assert all(r.error > 0.3 for r in rollouts)
    assert summarize(rollouts, 0.05)["success_rate"] == 0.0
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))


def test_walking_error_is_the_mean_velocity_error_of_the_episode(h1_walking_env):
    env = h1_walking_env
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    total = torch.zeros(env.num_envs)
    for _ in range(5):
        env.step(torch.zeros(env.num_envs, env.num_actions))
        total += (env.base_lin_vel[:, :2] - env.commands[:, :2]).abs().mean(dim=1)
    assert torch.allclose(env.evaluation_error(), total / 5, atol=1e-5)
    assert env.cfg.evaluation.success_threshold == 0.2
    # beside it, the reference logger's per-step errors, v_x and v_y apart
    per_step = env.evaluation_step_errors()
    assert torch.allclose(per_step["v_x"], (env.base_lin_vel[:, 0] - env.commands[:, 0]).abs())
    assert torch.allclose(per_step["v_y"], (env.base_lin_vel[:, 1] - env.commands[:, 1]).abs())
    assert env.evaluation_step_errors() and not LeggedRobot.evaluation_step_errors(env)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))


def test_walking_is_evaluated_at_a_fixed_one_metre_per_second_forward():
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    env_cfg, _ = task_registry.get_cfgs("h1_walking")
    apply_evaluation_overrides(env_cfg)
    assert env_cfg.commands.fixed == [1.0, 0.0, 0.0, 0.0] and env_cfg.commands.heading_command is True  # paper
    env_cfg, _ = task_registry.get_cfgs("h1_walking")
    apply_evaluation_overrides(env_cfg, "strict")
    assert env_cfg.commands.fixed == [1.0, 0.0, 0.0] and env_cfg.commands.heading_command is False


def test_run_lists_name_several_runs():
    args = get_args(argv=["--runs=h1_reaching:-1,h1_squatting:my_run:3", "--checkpoint=7"], extra=EXTRA)
    assert run_specs(args) == [("h1_reaching", "-1", 7), ("h1_squatting", "my_run", 3)]
    args = get_args(argv=["--task=h1_stepping", "--load_run=a,b"], extra=EXTRA)
    assert run_specs(args) == [("h1_stepping", "a", None), ("h1_stepping", "b", None)]


def test_run_lists_take_run_folder_paths_with_their_own_task(tmp_path):
    import yaml

    from humanoid_gym.utils.errors import UserError

    folder = tmp_path / "runs" / "h1_boxpush" / "2026-01-01_00-00-00_ppo"
    folder.mkdir(parents=True)
    (folder / "config.yaml").write_text(yaml.safe_dump({"task": "h1_boxpush", "env": {}, "train": {}}))
    args = get_args(argv=[f"--runs={folder}:9,h1_reaching:-1"], extra=EXTRA)
    assert run_specs(args) == [("h1_boxpush", str(folder), 9), ("h1_reaching", "-1", None)]
    with pytest.raises(UserError, match="no run folder"):
        run_specs(get_args(argv=[f"--runs={tmp_path}/runs/nothing_here"], extra=EXTRA))


def _train(task):
    from humanoid_gym.scripts.train import train

    run = train(get_args(argv=[f"--task={task}", *FAST, "--max_iterations=2"]))
    assert {"config.yaml", "model_0.pt", "model_1.pt"} <= set(os.listdir(run))
    return run


def test_reaching_and_squatting_train_and_evaluate_in_one_table(logs_root, tmp_path):
    runs = {task: _train(task) for task in ("h1_reaching", "h1_squatting")}
    actor = torch.load(os.path.join(runs["h1_reaching"], "model_1.pt"), weights_only=False)["actor_state_dict"]
    assert actor["mlp.0.weight"].shape[1] == 6 + 3 * 19 + 6  # [goal | proprio]
    out = tmp_path / "table"
    args = get_args(argv=["--runs=h1_reaching:-1,h1_squatting", "--rollouts=4", *FAST, f"--out={out}"], extra=EXTRA)
    rows = evaluate(args)
    assert [label.split()[0] for label, _ in rows] == ["h1_reaching", "h1_squatting"]
    for (label, summary), (task, run) in zip(rows, runs.items()):
        assert summary["rollouts"] == 4 and summary["steps"] > 0
        # with --out, each run's tables go there (<task>_<run>/), not into the run folder
        own = out / f"{task}_{os.path.basename(run)}"
        assert not os.path.exists(os.path.join(run, "evaluation"))
        files = set(os.listdir(own))
        assert files == {"model_1_paper.md", "model_1_paper.csv", "model_1_paper.tex", "model_1_paper_rollouts.csv"}
        with open(own / "model_1_paper_rollouts.csv") as f:
            assert len(list(csv.DictReader(f))) == 4
    combined = (out / "evaluation_paper.md").read_text().splitlines()
    assert len(combined) == 4 and combined[2].startswith("| h1_reaching ") and combined[3].startswith("| h1_squatting")
    assert "model_1 (192 env-steps) | paper |" in combined[2]


def test_stepping_trains_and_evaluates(logs_root):
    run = _train("h1_stepping")
    actor = torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["actor_state_dict"]
    assert actor["mlp.0.weight"].shape[1] == 4 + 3 * 19 + 6
    (label, summary), = evaluate(get_args(argv=["--task=h1_stepping", "--load_run=-1", "--rollouts=2", *FAST],
                                          extra=EXTRA))
    assert label.startswith("h1_stepping") and summary["rollouts"] == 2
    assert os.path.isfile(os.path.join(run, "evaluation", "model_1_paper.tex"))
    (label, summary), = evaluate(get_args(argv=["--task=h1_stepping", "--rollouts=2", "--protocol=strict", *FAST],
                                          extra=EXTRA))
    assert summary["protocol"] == "strict" and not summary["falls_in_error"]
    assert os.path.isfile(os.path.join(run, "evaluation", "model_1_strict.md"))


def test_walking_can_be_evaluated_at_a_turn_or_sideways_command():
    """--command holds (v_x, v_y, yaw rate) through the rollout; the heading controller stays off."""
    from types import SimpleNamespace

    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry
    from humanoid_gym.utils.errors import UserError

    env_cfg, _ = task_registry.get_cfgs("h1_walking")
    apply_evaluation_overrides(env_cfg, "paper", "flat", parse_command("0,0,0.5"))
    env, _ = task_registry.make_env("h1_walking", SimpleNamespace(num_envs=2, device="cpu", seed=0), env_cfg)
    for _ in range(3):
        env.step(torch.zeros(env.num_envs, env.num_actions))
    assert torch.allclose(env.commands[:, :3], torch.tensor([0.0, 0.0, 0.5]).expand(2, 3))
    with pytest.raises(UserError, match="three numbers"):
        parse_command("0.5,0")
    reaching_cfg, _ = task_registry.get_cfgs("h1_reaching")
    with pytest.raises(UserError, match="walking"):
        apply_evaluation_overrides(reaching_cfg, "paper", None, [1.0, 0.0, 0.0])
