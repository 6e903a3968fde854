"""evaluation/tables.py: the cells every table writes."""

import math

from humanoid_gym.evaluation.tables import env_steps_text, error_cell, falls_cell, markdown_grid


def test_cells_say_a_missing_value_as_a_dash():
    assert env_steps_text(None) == env_steps_text(0) == "–"
    assert env_steps_text(192) == "192" and env_steps_text(8_300_000) == "8.3M"
    assert error_cell({"error_mean": 0.04216, "error_std": math.nan}, "±") == "0.042 ± –"
    assert falls_cell({"falls": 3, "rollouts": 20}) == "3/20"
    assert falls_cell({"falls": 3, "rollouts": 20, "diverged": 1}) == "3/20 (1 diverged)"


def test_a_markdown_grid_aligns_numbers_right():
    grid = markdown_grid(["run", "Error"], [["a", "0.1"], ["b", "0.2"]]).splitlines()
    assert grid == ["| run | Error |", "|---|---:|", "| a | 0.1 |", "| b | 0.2 |"]
