"""evaluation/rollouts.py on a synthetic trajectory whose numbers are worked out by hand."""

import csv
import io
import math

import pytest
import torch

from humanoid_gym.evaluation.rollouts import RolloutCollector, step_quantities, summarize
from humanoid_gym.evaluation.tables import csv_table, latex_table, markdown_table

# two envs, six steps. env 0: goals end at steps 2 and 5. env 1: falls at step 3 (its state there
# is already the next episode's), starts over, and times out at step 5 without a boundary.
ERRORS = [[0.5, 0.2], [0.4, 0.1], [0.03, 0.05], [0.3, 9.9], [0.2, 0.04], [0.10, 7.7]]
BOUNDARY = [[0, 0], [0, 0], [1, 0], [0, 0], [0, 0], [1, 0]]
DONE = [[0, 0], [0, 0], [0, 0], [0, 1], [0, 0], [0, 1]]
TIME_OUT = [[0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 1]]


def _state(step):
    """env 0: roll 0.1, pitch -0.3, z 1.0, τ (2, -4), q̇ (1, 0.5) every step.
    env 1: roll 0.5, pitch 0.1, z 0.8, τ (1, 1), q̇ (-2, 0); garbage on its reset steps."""
    garbage = DONE[step][1] == 1
    euler = torch.tensor([[0.1, -0.3, 0.7], [5.0, 5.0, 0.0] if garbage else [0.5, 0.1, -1.0]])
    height = torch.tensor([1.0, 100.0 if garbage else 0.8])
    torques = torch.tensor([[2.0, -4.0], [50.0, 50.0] if garbage else [1.0, 1.0]])
    dof_vel = torch.tensor([[1.0, 0.5], [9.0, 9.0] if garbage else [-2.0, 0.0]])
    return euler, height, torques, dof_vel


def _collect():
    collector = RolloutCollector(2)
    for t in range(6):
        collector.record(step_quantities(*_state(t)), torch.tensor(ERRORS[t]), torch.tensor(BOUNDARY[t]),
                         torch.tensor(DONE[t]), torch.tensor(TIME_OUT[t]))
    return collector.rollouts


def test_step_quantities_are_the_paper_definitions():
    q = step_quantities(*_state(0))
    assert q["tilt"].tolist() == pytest.approx([0.2, 0.3])  # (|roll| + |pitch|) / 2
    assert q["torque"].tolist() == pytest.approx([3.0, 1.0])  # mean |τ|
    assert q["power"].tolist() == pytest.approx([2.0, 1.0])  # mean |τ q̇|
    assert q["joint_speed"].tolist() == pytest.approx([0.75, 1.0])


def test_rollouts_are_cut_at_boundaries_falls_and_time_outs():
    rollouts = _collect()
    assert [(r.env, r.end_step, r.fell, r.steps) for r in rollouts] == [
        (0, 2, False, 3), (1, 3, True, 3), (0, 5, False, 3), (1, 5, False, 1)]
    # a fall and a time-out take the Error of the last state before the reset
    assert [r.error for r in rollouts] == pytest.approx([0.03, 0.05, 0.10, 0.04])


def test_summary_on_the_synthetic_trajectory_matches_the_hand_computed_values():
    s = summarize(_collect(), success_threshold=0.05)
    assert (s["rollouts"], s["falls"], s["steps"]) == (4, 1, 10)
    # Error over the rollouts that did not fall: 0.03, 0.10, 0.04
    assert s["error_mean"] == pytest.approx(0.17 / 3)
    assert s["error_std"] == pytest.approx(math.sqrt(((0.03 - 0.17 / 3) ** 2 + (0.10 - 0.17 / 3) ** 2
                                                      + (0.04 - 0.17 / 3) ** 2) / 3))
    assert s["success_rate"] == pytest.approx(0.5)  # 0.03 and 0.04 of 4 rollouts (the fall fails)
    # every counted step: 6 of env 0 and 4 of env 1 (its two reset steps are not)
    assert s["tilt"] == pytest.approx((6 * 0.2 + 4 * 0.3) / 10)
    assert s["height"] == pytest.approx((6 * 1.0 + 4 * 0.8) / 10)
    assert s["torque"] == pytest.approx((6 * 3.0 + 4 * 1.0) / 10)
    assert s["power"] == pytest.approx((6 * 2.0 + 4 * 1.0) / 10)
    assert s["power_ref"] == pytest.approx((6 * 0.75 + 4 * 1.0) / 10 * 2.2)  # mean |q̇| · mean |τ|
    assert math.isnan(summarize(_collect())["success_rate"])  # no threshold, no success rate


def test_tables_show_the_summary():
    s = summarize(_collect(), success_threshold=0.05)
    rows = [("h1_reaching run_a", s), ("h1_stepping run_b", {**s, "idle_error": 0.08})]
    md = markdown_table(rows).splitlines()
    assert len(md) == 4 and "Tilt" in md[0] and "P_ref" in md[0] and md[0].endswith("| idle |")
    assert "| h1_reaching run_a | – | 0.057 ± 0.031 | 50% | 1/4 | 0.240 | 0.920 | 2.20 | 1.60 | 1.87 | – |" == md[2]
    assert md[3].endswith("| 1.87 | 0.080 |")  # the level an untouched object or a held pose scores
    assert s["error_sem"] == pytest.approx(s["error_std"] / math.sqrt(3))  # three rollouts completed
    tex = latex_table(rows)
    assert r"h1\_reaching run\_a & -- & 0.057 $\pm$ 0.031 & 50\% & 1/4" in tex and r"\bottomrule" in tex
    parsed = list(csv.DictReader(io.StringIO(csv_table(rows))))
    assert [r["run"] for r in parsed] == ["h1_reaching run_a", "h1_stepping run_b"]
    assert float(parsed[0]["power_ref"]) == pytest.approx(s["power_ref"])


def test_per_step_errors_are_pooled_over_every_live_step_and_shown_in_every_table():
    # env 0 lives all six steps with |Δv_x| = 0.1 * t; env 1's reset steps (3, 5) do not count
    collector = RolloutCollector(2)
    for t in range(6):
        step_errors = {"v_x": torch.tensor([0.1 * t, 1.0]), "v_y": torch.tensor([0.0, 0.5])}
        collector.record(step_quantities(*_state(t)), torch.tensor(ERRORS[t]), torch.tensor(BOUNDARY[t]),
                         torch.tensor(DONE[t]), torch.tensor(TIME_OUT[t]), step_errors)
    s = summarize(collector.rollouts, success_threshold=0.05)
    # live steps: env 0 all six (0 .. 0.5), env 1 four (1.0 each): mean (1.5 + 4) / 10
    v_x_mean, v_x_std = s["step_errors"]["v_x"]
    values = [0.1 * t for t in range(6)] + [1.0] * 4
    assert v_x_mean == pytest.approx(sum(values) / 10)
    assert v_x_std == pytest.approx(float(torch.tensor(values, dtype=torch.float64).std(unbiased=False)))
    assert s["step_errors"]["v_y"] == pytest.approx((0.2, math.sqrt(0.4 * 0.6) * 0.5))  # 0 six times, 0.5 four times
    rows = [("h1_walking run", s)]
    md = markdown_table(rows).splitlines()
    assert md[0].endswith("| per step |Δ| |") and md[2].endswith(f"| v_x {v_x_mean:.3f} ± {v_x_std:.3f}, v_y 0.200 ± 0.245 |")
    assert r"v\_x" in latex_table(rows) and r"per step $|\Delta|$" in latex_table(rows)
    parsed = list(csv.DictReader(io.StringIO(csv_table(rows))))[0]
    assert float(parsed["step_error_v_x_mean"]) == pytest.approx(v_x_mean)
    # a table without per-step errors keeps its columns
    assert "per step" not in markdown_table([("h1_reaching run", summarize(_collect(), 0.05))])


def test_a_world_reset_as_diverged_is_a_fall_whose_error_and_steps_count_in_no_mean():
    # env 1's fall at step 3 is the simulator resetting a blown-up world (its last Error, 0.05, stands
    # in for the 4.3e11 m one such world once scored)
    collector = RolloutCollector(2)
    for t in range(6):
        collector.record(step_quantities(*_state(t)), torch.tensor(ERRORS[t]), torch.tensor(BOUNDARY[t]),
                         torch.tensor(DONE[t]), torch.tensor(TIME_OUT[t]),
                         diverged=torch.tensor([False, t == 3]))
    assert [(r.env, r.fell, r.diverged) for r in collector.rollouts] == [
        (0, False, False), (1, True, True), (0, False, False), (1, False, False)]
    s = summarize(collector.rollouts, success_threshold=0.05, falls_in_error=True)
    assert (s["falls"], s["diverged"]) == (1, 1)
    # falls count in the paper protocol's Error, a diverged world does not: 0.03, 0.10, 0.04
    assert s["error_mean"] == pytest.approx(0.17 / 3)
    assert summarize(_collect(), 0.05, falls_in_error=True)["error_mean"] == pytest.approx(0.22 / 4)
    assert s["steps"] == 7 and s["tilt"] == pytest.approx((6 * 0.2 + 1 * 0.3) / 7)  # its 3 steps are out
    assert "| 1/4 (1 diverged) |" in markdown_table([("h1_packagelift run", s)])
    assert list(csv.DictReader(io.StringIO(csv_table([("run", s)]))))[0]["diverged"] == "1"


def test_a_finite_state_beyond_physics_is_unphysical():
    from humanoid_gym.sim.state_bounds import MAX_COORDINATE, MAX_SPEED, unphysical

    qpos, qvel = torch.zeros(5, 3), torch.zeros(5, 2)
    qpos[1, 0] = 4.3e11  # finite, and a package no scene can throw that far
    qvel[2, 1] = 2 * MAX_SPEED
    qpos[3, 2] = float("nan")
    qpos[4, 0], qvel[4, 0] = 0.5 * MAX_COORDINATE, 0.5 * MAX_SPEED  # fast and far, but within bounds
    assert unphysical(qpos, qvel).tolist() == [False, True, True, True, False]
