"""Run folders over their life: a run resumed by name can be played, evaluated and resumed again; a
run records how it ended, and -1 prefers runs that ended over one that was killed."""

import os
import shutil
import sys

import yaml

from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import get_args

CPU = ["--device=cpu", "--num_envs=2"]


def _train(*argv):
    from humanoid_gym.scripts.train import train

    return train(get_args(argv=["--task=h1_reaching", "--max_iterations=1", *CPU, *argv]))


def test_a_run_resumed_by_name_plays_evaluates_and_resumes(logs_root, capsys):
    from humanoid_gym.scripts import evaluate, play

    first = _train()
    second = _train("--resume", f"--load_run={os.path.basename(first)}")
    with open(os.path.join(second, runs.CONFIG_FILE)) as f:
        saved = yaml.safe_load(f)
    assert saved["train"]["runner"]["load_run"] == os.path.basename(first)  # it records what it resumed
    name = os.path.basename(second)
    play.play(get_args(argv=["--task=h1_reaching", f"--load_run={name}", "--device=cpu", "--no_video", "--no_export", "--steps=5"],
                       extra=play.EXTRA))
    _, summary = evaluate.evaluate_run(get_args(argv=["--task=h1_reaching", f"--load_run={name}", "--device=cpu",
                                                      "--num_envs=2", "--rollouts=2"], extra=evaluate.EXTRA))
    assert summary["rollouts"] == 2
    third = _train("--resume", f"--load_run={name}")
    assert [it for it, _ in runs.checkpoints(third)][-1] > [it for it, _ in runs.checkpoints(second)][-1]


def test_runs_record_how_they_ended_and_minus_one_skips_a_killed_run(logs_root, capsys):
    finished = _train()
    assert runs.ended_how(finished) == "completed"
    assert not os.path.isdir(os.path.join(finished, "git")) or os.listdir(os.path.join(finished, "git"))
    # a run killed after its first checkpoint: a copy without the record, started later
    killed = finished + "_killed"
    shutil.copytree(finished, killed)
    with open(os.path.join(killed, runs.CONFIG_FILE)) as f:
        record = yaml.safe_load(f)
    del record["ended"]
    record["started"] = "2999-01-01T00:00:00"
    with open(os.path.join(killed, runs.CONFIG_FILE), "w") as f:
        yaml.safe_dump(record, f)
    capsys.readouterr()
    assert runs.find_run("h1_reaching", -1) == finished
    note = capsys.readouterr().out
    assert "did not end" in note and os.path.basename(killed) in note
    assert runs.find_run("h1_reaching", os.path.basename(killed)) == killed  # by name it is still there
    # a config.yaml that is not UTF-8, or empty, in another run: skipped by -1 with one line naming it
    for name, content in (("_latin1", "task: h1_reaching\nnote: caf\xe9\n".encode("latin-1")), ("_empty", b"")):
        bad = finished + name
        shutil.copytree(finished, bad)
        with open(os.path.join(bad, runs.CONFIG_FILE), "wb") as f:
            f.write(content)
    capsys.readouterr()
    assert runs.find_run("h1_reaching", -1) == finished
    note = capsys.readouterr().out
    assert "cannot be read" in note and os.path.basename(finished) + "_latin1" in note and "_empty" in note
    assert runs.find_run("h1_reaching", os.path.basename(finished) + "_empty") == finished + "_empty"
    import pytest

    from humanoid_gym.utils.errors import UserError

    with pytest.raises(UserError, match="is not UTF-8 text"):  # chosen by name, it is one clear line
        runs.load_config(finished + "_latin1")


def test_an_empty_logs_variable_means_the_default_folder(monkeypatch):
    import humanoid_gym

    monkeypatch.delenv("HUMANOID_GYM_LOGS", raising=False)
    default = humanoid_gym.logs_dir()
    monkeypatch.setenv("HUMANOID_GYM_LOGS", "")
    assert humanoid_gym.logs_dir() == default and os.path.isabs(default)


def test_two_runs_started_in_the_same_second_get_their_own_folders(logs_root, monkeypatch):
    from datetime import datetime

    class Frozen(datetime):
        @classmethod
        def now(cls, tz=None):
            return datetime(2026, 1, 2, 3, 4, 5)

    monkeypatch.setattr(runs, "datetime", Frozen)
    first, second = runs.new_run_dir("h1_walking", "x"), runs.new_run_dir("h1_walking", "x")
    assert os.path.basename(first) == "2026-01-02_03-04-05_x"
    assert os.path.basename(second) == "2026-01-02_03-04-05-2_x"


def test_collect_chunks_keeps_one_chunk_per_task_and_method(tmp_path):
    import subprocess

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    import torch

    project = tmp_path / "project"
    (project / "lab").mkdir(parents=True)
    for tool in ("collect_chunks.sh", "slim_chunk.py"):
        shutil.copy(os.path.join(root, "lab", tool), project / "lab")

    def run_folder(parent, name, iteration, resume=False):
        folder = parent / name
        folder.mkdir(parents=True)
        (folder / "config.yaml").write_text(f"task: h1_packagelift\ntrain:\n  runner:\n    resume: {str(resume).lower()}\n")
        (folder / f"events.out.tfevents.{name}").write_text("curve")
        torch.save({"actor_state_dict": {"w": torch.ones(3)}, "optimizer_state_dict": {"state": {}}, "iter": iteration,
                    "infos": {"env_steps": 10}}, folder / f"model_{iteration}.pt")
        return folder

    def collect(folder):
        subprocess.run(["bash", str(project / "lab" / "collect_chunks.sh"), str(folder)], check=True, capture_output=True,
                       env={**os.environ, "PYTHON": sys.executable})
        return sorted(p.name for p in (project / "runs" / "h1_packagelift").iterdir())

    logs = tmp_path / "logs" / "h1_packagelift"
    assert collect(run_folder(logs, "2026-01-01_00-00-00_skillblender", 5)) == ["2026-01-01_00-00-00_skillblender"]
    # PPO beside the blender: both stay
    assert collect(run_folder(logs, "2026-01-01_00-00-01_ppo", 7)) == ["2026-01-01_00-00-00_skillblender",
                                                                       "2026-01-01_00-00-01_ppo"]
    # a newer blender chunk (resumed from it) replaces the older one only, and carries its curve on
    assert collect(run_folder(logs, "2026-01-02_00-00-00-2_skillblender", 9, resume=True)) == [
        "2026-01-01_00-00-01_ppo", "2026-01-02_00-00-00-2_skillblender"]

    def events(name):
        return sorted(p.name for p in (project / "runs" / "h1_packagelift" / name).glob("events.out.tfevents.*"))

    assert events("2026-01-02_00-00-00-2_skillblender") == ["events.out.tfevents.2026-01-01_00-00-00_skillblender",
                                                            "events.out.tfevents.2026-01-02_00-00-00-2_skillblender"]
    # a chunk keeps its networks, iteration and env-steps, not the optimiser state
    chunk = torch.load(project / "runs" / "h1_packagelift" / "2026-01-02_00-00-00-2_skillblender" / "model_9.pt")
    assert chunk["iter"] == 9 and chunk["infos"]["env_steps"] == 10 and "optimizer_state_dict" not in chunk
    # what lab/gpu_runs.sh packs for an entry `task+method` (a method from scratch): <task>__<method>.tgz
    import tarfile

    tags = subprocess.run(["bash", "-c", f"source <(sed -n '/^task_of()/,/^suffix_of()/p' {root}/lab/gpu_runs.sh); "
                           "e=h1_packagelift+ppo; echo $(task_of $e) $(tag_of $e) $(suffix_of $e)"],
                          check=True, capture_output=True, text=True).stdout.split()
    assert tags == ["h1_packagelift", "h1_packagelift__ppo", "_ppo"]
    returned = tmp_path / "files_at"
    returned.mkdir()
    folder = run_folder(tmp_path / "device", "2026-01-03_00-00-00_ppo", 11)
    with tarfile.open(returned / f"{tags[1]}.tgz", "w:gz") as tgz:
        tgz.add(folder, arcname=folder.name)
    assert collect(returned) == ["2026-01-02_00-00-00-2_skillblender", "2026-01-03_00-00-00_ppo"]
    # that PPO run started from scratch: the replaced PPO chunk's curve is not its own
    assert events("2026-01-03_00-00-00_ppo") == ["events.out.tfevents.2026-01-03_00-00-00_ppo"]


def test_collect_chunks_keeps_the_curve_of_a_run_resumed_here_several_times(tmp_path):
    """A CPU run resumed from logs/ after each plateau stop: the chunk of the last carries every
    stretch's events, following each config.yaml's train.runner.load_run (a name or a path)."""
    import subprocess

    import torch

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    project = tmp_path / "project"
    (project / "lab").mkdir(parents=True)
    for tool in ("collect_chunks.sh", "slim_chunk.py"):
        shutil.copy(os.path.join(root, "lab", tool), project / "lab")
    logs = tmp_path / "logs" / "h1_boxpush"
    unrelated = logs / "2025-12-31_00-00-00_ppo"  # an older run of the same method that no one resumed
    before = None
    for name in (unrelated.name, "2026-01-01_00-00-00_ppo", "2026-01-01_01-00-00_ppo", "2026-01-01_02-00-00_ppo"):
        folder = logs / name
        folder.mkdir(parents=True)
        resumed = "" if before is None or name == "2026-01-01_00-00-00_ppo" else f"    load_run: {before}\n"
        (folder / "config.yaml").write_text("task: h1_boxpush\ntrain:\n  runner:\n"
                                            f"    resume: {str(bool(resumed)).lower()}\n{resumed}")
        (folder / f"events.out.tfevents.{name}").write_text("curve")
        torch.save({"actor_state_dict": {"w": torch.ones(3)}, "iter": 1, "infos": {"env_steps": 1}}, folder / "model_1.pt")
        # the second resume names its run by path, as --load_run=logs/<task>/<run> does
        before = str(folder) if name == "2026-01-01_00-00-00_ppo" else name
    subprocess.run(["bash", str(project / "lab" / "collect_chunks.sh"), str(logs / "2026-01-01_02-00-00_ppo")],
                   env={**os.environ, "PYTHON": sys.executable},
                   check=True, capture_output=True)
    chunk = project / "runs" / "h1_boxpush" / "2026-01-01_02-00-00_ppo"
    assert sorted(p.name for p in chunk.glob("events.out.tfevents.*")) == [
        f"events.out.tfevents.2026-01-01_0{h}-00-00_ppo" for h in range(3)]
    assert sorted(p.name for p in chunk.iterdir()) == ["config.yaml", *sorted(p.name for p in chunk.glob("events*")),
                                                       "model_1.pt"]


def test_a_checkpoint_that_cannot_be_written_is_one_error_and_leaves_nothing_truncated(logs_root, monkeypatch):
    """A full disk: torch.save writes part of the file, then fails. The run ends with one UserError
    naming the folder and the space needed, records that ending, and no model_<it>.pt is truncated."""
    import pytest
    import torch

    from humanoid_gym.utils.errors import UserError

    real_save, calls = torch.save, []

    def full_disk(obj, f, *a, **k):
        calls.append(str(f))
        if len(calls) > 1:  # the first checkpoint fits, the next does not
            with open(f, "wb") as out:
                out.write(b"partial")
            raise RuntimeError("[enforce fail at inline_container.cc] . PytorchStreamWriter failed writing file")
        return real_save(obj, f, *a, **k)

    monkeypatch.setattr(torch, "save", full_disk)
    with pytest.raises(UserError, match=r"could not write model_1\.pt in .*: it needs about [0-9.]+ MB, [0-9.]+ MB are free"):
        _train("--max_iterations=2", "--seed=1")
    run = max((os.path.join(runs.experiment_dir("h1_reaching"), d) for d in os.listdir(runs.experiment_dir("h1_reaching"))),
              key=os.path.getmtime)
    assert calls[-1].endswith("model_1.pt.tmp")  # written under a temporary name
    assert sorted(os.listdir(run)) == sorted(f for f in os.listdir(run) if not f.endswith(".tmp"))
    assert [it for it, _ in runs.checkpoints(run)] == [0]  # the good one only; nothing half-written
    assert runs.ended_how(run).startswith("failed: could not write model_1.pt")


def test_keep_checkpoints_keeps_the_newest(tmp_path):
    for it in (0, 100, 200, 300):
        (tmp_path / f"model_{it}.pt").write_bytes(b"x")
    runs.drop_old_checkpoints(str(tmp_path), 2)
    assert [it for it, _ in runs.checkpoints(str(tmp_path))] == [200, 300]


def test_a_run_folder_removed_for_want_of_a_checkpoint_says_so(logs_root, capsys):
    folder = runs.RunFolder("h1_reaching", "early")
    folder.save_config("h1_reaching", {}, {})
    folder.close()  # a Ctrl-C before the first iteration
    assert not os.path.exists(folder.path)
    assert f"no checkpoint was written: removed {folder.path}" in capsys.readouterr().out


def test_a_run_path_not_found_lists_the_runs_beside_it(logs_root, tmp_path):
    import pytest

    from humanoid_gym.utils.errors import UserError

    chunks = tmp_path / "runs" / "h1_reaching"
    (chunks / "2026-01-01_00-00-00").mkdir(parents=True)
    with pytest.raises(UserError, match=r"the newest runs there: 2026-01-01_00-00-00$"):
        runs.find_run("h1_reaching", str(chunks / "2026-01-02_00-00-00"))
