"""The SkillBench table by one command: the committed finished runs' rows are their saved evaluations,
a run still training is evaluated now, and every row says where its env-steps were trained."""

import csv
import glob
import os
import re
import shutil

import pytest
from helpers import run_script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CPU = ["--device=cpu", "--num_envs=2", "--backend=mujoco", "--threads=1"]


def table_rows(out_dir, robot="h1"):
    with open(os.path.join(out_dir, f"skillbench_{robot}.csv"), newline="") as f:
        return list(csv.DictReader(f))


def test_committed_finished_runs_give_their_saved_rows(tmp_path, monkeypatch, capsys):
    from humanoid_gym.evaluation.skillbench import find_records, read_saved, reference_env_steps

    finished = [r for r in find_records("h1") if r.saved and not r.needs_evaluation()]
    if not finished:
        pytest.skip("no finished H1 run with a saved evaluation under runs/")
    code, out, err = run_script("skillbench", "--saved_only", f"--out={tmp_path}", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    rows = {(r["task"], r["iteration"]): r for r in table_rows(tmp_path)}
    for record in finished:
        it = max(record.saved)
        saved, cells = read_saved(record.saved[it]), rows[(record.task, str(it))]
        assert f"{saved['error_mean']:.3f} ± {saved['error_std']:.3f}" in cells["Error"]
        assert ("✓" in cells["Error"]) == (saved["error_mean"] < saved["success_threshold"])
        assert cells["falls"] == f"{saved['falls']}/{saved['rollouts']}"
        share = float(cells["of the reference's"])
        assert share == pytest.approx(saved["env_steps"] / reference_env_steps(record.task), abs=5e-4)
        assert 0 < share < 1 and "unrecorded" not in cells["trained on"], cells  # each has its hardware.yaml
        assert os.path.isfile(os.path.join(ROOT, cells["row from"]))
        assert cells["ended"] != "training", cells  # a finished run's config.yaml says how it ended
    assert "| task | method |" in out


@pytest.mark.slow
def test_a_run_still_training_is_evaluated_now_with_its_hardware(tmp_path, monkeypatch, capsys):
    """Train two iterations of H1 ButtonPress, resume for two more: the table evaluates its newest
    checkpoint and gives both processes' env-steps to this machine's CPU, none unrecorded."""
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(tmp_path / "logs"))
    code, _, err = run_script("train", "--task=h1_buttonpress", "--max_iterations=2", *CPU,
                              monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    [first] = glob.glob(str(tmp_path / "logs" / "h1_buttonpress" / "*"))
    code, _, err = run_script("train", "--task=h1_buttonpress", "--max_iterations=2", "--resume",
                              f"--load_run={first}", *CPU, monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    root = tmp_path / "runs" / "h1_buttonpress"
    second = max(glob.glob(str(tmp_path / "logs" / "h1_buttonpress" / "*")))
    shutil.copytree(second, root / os.path.basename(second))
    code, out, err = run_script("skillbench", f"--runs_root={tmp_path / 'runs'}", "--rollouts=2",
                                f"--out={tmp_path / 'out'}", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    [cells] = table_rows(tmp_path / "out")
    assert cells["row from"] == "evaluated now" and cells["iteration"] == "3" and cells["ended"] == "completed"
    # both processes on this machine's CPU: 4 iterations x 2 worlds x 24 steps, nothing unrecorded
    assert re.fullmatch(r"CPU, 1 of \d+ threads 192", cells["trained on"]), cells["trained on"]
    assert cells["falls"].endswith("/2")


def test_bad_input_is_one_line(tmp_path, monkeypatch, capsys):
    for argv, expected in ((["--runs_root=" + str(tmp_path / "none")], "no such folder"),
                           (["--runs_root=" + str(tmp_path)], "no run folders of h1's SkillBench tasks"),
                           (["--robot=h2"], "invalid choice")):
        code, _, err = run_script("skillbench", *argv, f"--out={tmp_path / 'out'}", monkeypatch=monkeypatch, capsys=capsys)
        assert code == 2 and len(err) == 1 and err[0].startswith("error: ") and expected in err[0], err
    assert not (tmp_path / "out" / "skillbench_h1.md").exists()


def test_idle_levels_are_what_doing_nothing_scores(monkeypatch, capsys):
    """--idle: each task's Error with zero actions under the paper protocol; an untouched button sits
    far above its threshold, and the table has the task's own threshold."""
    import humanoid_gym.evaluation.skillbench as skillbench

    monkeypatch.setattr(skillbench, "skillbench_tasks", lambda robot: [f"{robot}_buttonpress"])  # one task: seconds
    code, out, err = run_script("skillbench", "--robot=h1", "--idle", "--rollouts=1", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    row = next(line for line in out.splitlines() if line.startswith("| h1_buttonpress |"))
    idle, threshold = (float(cell) for cell in row.strip("| ").split(" | ")[1:])
    assert threshold == 0.05 and idle > 4 * threshold
