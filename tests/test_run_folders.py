"""A run folder as the scripts meet it: broken files are one line, the newest run is chosen by
its start time, committed chunks are read but never written, outputs go where --out says."""

import os
import shutil

import pytest
import yaml
from helpers import edit_saved, one_error, run_script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")
CPU = ["--device=cpu", "--num_envs=2"]




def _truncate(path):
    with open(path, "rb") as f:
        data = f.read()
    with open(path, "wb") as f:
        f.write(data[: len(data) // 3])


def test_load_run_naming_a_checkpoint_file_says_how_to_name_it(run_copy, monkeypatch, capsys):
    checkpoint = sorted(f for f in os.listdir(run_copy) if f.startswith("model_"))[-1]
    one_error(run_script("play", "--task=h1_walking", f"--load_run={os.path.join(run_copy, checkpoint)}", *CPU,
                         monkeypatch=monkeypatch, capsys=capsys),
              "names a run folder, not a checkpoint", f"--load_run={run_copy}", "--checkpoint=")


@pytest.mark.parametrize("script, argv", [
    ("play", ["--no_video", "--no_export", "--steps=1"]),
    ("evaluate", ["--rollouts=1"]),
    ("export_skill", []),
    ("train", ["--resume", "--max_iterations=1"]),
])
def test_a_truncated_checkpoint_is_one_line(script, argv, run_copy, monkeypatch, capsys, tmp_path):
    _truncate(os.path.join(run_copy, "model_0.pt"))
    before = sorted(os.listdir(os.path.dirname(run_copy)))
    # export_skill writes elsewhere: the shipped walking.pt it would refuse to replace is not the point here
    flags = [f"--out={tmp_path / 'walking.pt'}"] if script == "export_skill" else CPU
    one_error(run_script(script, "--task=h1_walking", *flags, *argv, monkeypatch=monkeypatch, capsys=capsys),
              "model_0.pt cannot be read", "truncated")
    assert sorted(os.listdir(os.path.dirname(run_copy))) == before  # no new run folder left behind


def test_a_wrong_typed_config_value_names_the_key(run_copy, monkeypatch, capsys):
    path = os.path.join(run_copy, "config.yaml")
    saved = yaml.safe_load(open(path))
    saved["env"]["control"]["decimation"] = "two"
    yaml.safe_dump(saved, open(path, "w"), sort_keys=False)
    one_error(run_script("play", "--task=h1_walking", "--no_video", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "env.control.decimation", "'two'", "int")


def test_a_wrong_typed_value_inside_a_mapping_names_the_key(run_copy, monkeypatch, capsys):
    path = os.path.join(run_copy, "config.yaml")
    saved = yaml.safe_load(open(path))
    saved["env"]["init_state"]["default_joint_angles"]["hip_pitch"] = "minus"
    yaml.safe_dump(saved, open(path, "w"), sort_keys=False)
    one_error(run_script("play", "--task=h1_walking", "--no_video", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "env.init_state.default_joint_angles.hip_pitch", "'minus'", "a number")


def test_invalid_yaml_is_one_line(run_copy, monkeypatch, capsys):
    with open(os.path.join(run_copy, "config.yaml"), "a") as f:
        f.write("env: [unclosed\n")
    one_error(run_script("evaluate", "--task=h1_walking", "--rollouts=1", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "config.yaml is not valid YAML")


def test_runs_store_project_paths_relative_and_old_absolute_paths_still_load(run_copy, monkeypatch, capsys):
    path = os.path.join(run_copy, "config.yaml")
    saved = yaml.safe_load(open(path))
    assert saved["env"]["asset"]["file"] == os.path.join("resources", "robots", "h1", "h1.xml")
    saved["env"]["asset"]["file"] = "/home/someone/old_checkout/resources/robots/h1/h1.xml"  # a moved repo
    yaml.safe_dump(saved, open(path, "w"), sort_keys=False)
    code, out, err = run_script("play", "--task=h1_walking", "--no_video", "--no_export", "--steps=2", *CPU,
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert "played 2 steps" in out


def test_newest_run_is_chosen_by_start_time_not_by_name(run_copy, monkeypatch):
    from humanoid_gym.utils import runs

    older = os.path.join(os.path.dirname(run_copy), "zz_copied_old_run")
    shutil.copytree(run_copy, older)
    saved = yaml.safe_load(open(os.path.join(older, "config.yaml")))
    saved["started"] = "2020-01-01T00:00:00.000000"
    yaml.safe_dump(saved, open(os.path.join(older, "config.yaml"), "w"), sort_keys=False)
    assert runs.find_run("h1_walking", -1) == run_copy
    assert runs.find_run("h1_walking", "-1") == run_copy


def test_a_missing_run_lists_the_newest_runs_there(run_copy, monkeypatch, capsys):
    root = os.path.dirname(run_copy)
    for i, name in enumerate(["a_old", "b_old", "c_old", "d_old", "e_old", "f_old"]):
        shutil.copytree(run_copy, os.path.join(root, name))
        saved = yaml.safe_load(open(os.path.join(root, name, "config.yaml")))
        saved["started"] = f"2020-01-0{i + 1}T00:00:00.000000"
        yaml.safe_dump(saved, open(os.path.join(root, name, "config.yaml"), "w"), sort_keys=False)
    code, _, err = run_script("play", "--task=h1_walking", "--load_run=nope", *CPU, monkeypatch=monkeypatch,
                              capsys=capsys)
    assert code == 2 and len(err) == 1
    listed = err[0].split("the newest runs there: ")[1].split(", ")
    assert listed == [os.path.basename(run_copy), "f_old", "e_old", "d_old", "c_old"]


def test_a_newest_run_with_broken_yaml_is_called_so(run_copy, capsys):
    from humanoid_gym.utils import runs

    broken = os.path.join(os.path.dirname(run_copy), "broken")
    shutil.copytree(run_copy, broken)
    with open(os.path.join(broken, "config.yaml"), "a") as f:
        f.write("env: [unclosed\n")
    os.utime(os.path.join(broken, "config.yaml"))  # newest by its file time: its record cannot be read
    assert runs.find_run("h1_walking", -1) == run_copy
    out = capsys.readouterr().out
    assert "config.yaml cannot be read as a run record: broken" in out and "killed" not in out


def test_a_resumed_run_continues_with_its_saved_config_edits_included(run_copy, monkeypatch, capsys):
    """As play.py and evaluate.py rebuild a run: its config.yaml wins over the task's config
    classes, and the flags given win over both."""
    edit_saved(run_copy, "env.rewards.tracking_sigma", 3.5)  # the task's config says 5.0
    edit_saved(run_copy, "train.runner.max_iterations", 7)
    code, out, err = run_script("train", "--task=h1_walking", "--resume", "--max_iterations=1", *CPU,
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    resumed = out.splitlines()[-1].removeprefix("done: ")
    assert resumed != run_copy
    saved = yaml.safe_load(open(os.path.join(resumed, "config.yaml")))
    assert saved["env"]["rewards"]["tracking_sigma"] == 3.5
    assert saved["train"]["runner"]["max_iterations"] == 1
    assert "model_1.pt" in os.listdir(resumed)


def test_a_committed_chunk_resumes_from_its_path_without_copying_it_into_logs(run_copy, tmp_path, monkeypatch, capsys):
    """`--load_run=runs/<task>/<run>` (a chunk committed outside logs/): the new run goes to logs/,
    the chunk stays as it was."""
    chunk = tmp_path / "runs" / "h1_walking" / os.path.basename(run_copy)
    shutil.move(run_copy, chunk)
    before = sorted(os.listdir(chunk))
    monkeypatch.chdir(tmp_path)
    code, out, err = run_script("train", "--task=h1_walking", "--resume", "--max_iterations=1", *CPU,
                                f"--load_run=runs/h1_walking/{chunk.name}", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    resumed = out.splitlines()[-1].removeprefix("done: ")
    assert os.path.dirname(resumed) == str(tmp_path / "logs" / "h1_walking")
    assert "model_1.pt" in os.listdir(resumed)
    assert sorted(os.listdir(chunk)) == before
    one_error(run_script("train", "--task=h1_walking", "--resume", *CPU, "--load_run=runs/h1_walking/nothing",
                         monkeypatch=monkeypatch, capsys=capsys), "not found", str(tmp_path / "runs" / "h1_walking" / "nothing"))


# ------------------------------------------------------------------------ memory that cannot fit
def test_evaluate_and_play_never_write_into_a_committed_chunk(run_copy, tmp_path, monkeypatch, capsys):
    """A chunk under the project's runs/ is tracked: its tables and exports go under logs/ instead."""
    from humanoid_gym.utils import runs

    project = tmp_path / "project"
    chunk = project / "runs" / "h1_walking" / os.path.basename(run_copy)
    shutil.copytree(run_copy, chunk)
    monkeypatch.setattr(runs, "ROOT_DIR", str(project))
    before = sorted(os.listdir(chunk))
    code, out, err = run_script("evaluate", "--task=h1_walking", f"--load_run={chunk}", "--rollouts=1", *CPU,
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    code, _, err = run_script("play", "--task=h1_walking", f"--load_run={chunk}", "--steps=2", "--no_video", *CPU,
                              monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert sorted(os.listdir(chunk)) == before
    elsewhere = os.path.join(os.environ["HUMANOID_GYM_LOGS"], "h1_walking", os.path.basename(run_copy))
    assert os.listdir(os.path.join(elsewhere, "evaluation")) and os.listdir(os.path.join(elsewhere, "exported"))


@pytest.mark.parametrize("kind", ["a file", "read-only"])
def test_an_out_that_cannot_be_written_is_one_line_before_any_rollout(kind, run_copy, tmp_path, monkeypatch, capsys):
    target = tmp_path / "table.md" if kind == "a file" else "/proc/humanoid_gym_out"
    if kind == "a file":
        target.write_text("x")
    for script in ("evaluate", "play"):
        line = one_error(run_script(script, "--task=h1_walking", f"--load_run={os.path.basename(run_copy)}",
                                    f"--out={target}", *CPU, monkeypatch=monkeypatch, capsys=capsys), str(target))
        assert ("is a file" in line) if kind == "a file" else ("cannot write into" in line)


def test_a_gpu_chunk_resumed_on_the_cpu_gets_a_hint_of_num_envs(run_copy, monkeypatch, capsys):
    path = os.path.join(run_copy, "config.yaml")
    saved = yaml.safe_load(open(path))
    saved["env"]["env"]["num_envs"] = 4096  # as a GPU chunk records it
    yaml.safe_dump(saved, open(path, "w"), sort_keys=False)
    code, out, err = run_script("train", "--task=h1_walking", "--resume", f"--load_run={os.path.basename(run_copy)}",
                                "--device=cpu", "--print_config", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert "resuming with the run's own 4096 envs" in out and "--num_envs=128 --profile=cpu" in out
