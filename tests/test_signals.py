"""Ctrl-C, kill -INT and SIGTERM stop a run as a user expects: the last iteration saved, how it
ended recorded, exit status 130."""

import os
import sys

import pytest
import yaml
from helpers import interrupt_after, run_script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")
CPU = ["--device=cpu", "--num_envs=2"]




def test_ctrl_c_saves_exits_130_and_a_drawn_seed_is_recorded(logs_root, monkeypatch, capsys):
    from humanoid_gym.rl.logger import CompactLogger

    log = CompactLogger.log

    def ctrl_c_after_the_first_iteration(self, *args, **kwargs):
        log(self, *args, **kwargs)
        raise KeyboardInterrupt

    monkeypatch.setattr(CompactLogger, "log", ctrl_c_after_the_first_iteration)
    code, out, err = run_script("train", "--seed=-1", "--max_iterations=5", *CPU, monkeypatch=monkeypatch,
                                capsys=capsys)
    assert code == 130, err
    assert not any("Traceback" in line for line in err), err
    (run,) = (logs_root / "h1_walking").iterdir()
    assert "model_0.pt" in os.listdir(run) and f"interrupted: saved {run / 'model_0.pt'}" in out
    drawn = [line for line in out.splitlines() if line.startswith("seed: ")]
    assert drawn == [f"seed: {drawn[0].split()[1]} (drawn for --seed=-1)"]
    assert yaml.safe_load(open(run / "config.yaml"))["train"]["seed"] == int(drawn[0].split()[1])


# ------------------------------------------------------------------------------- no NaN gets in
@pytest.mark.slow
def test_sigint_stops_and_saves_a_run_started_with_sigint_ignored(tmp_path):
    """A background run (`cmd &` in a script, nohup, setsid) inherits SIGINT ignored; `kill -INT` and
    `timeout --signal=INT` must still stop it with its checkpoint saved."""
    import signal

    logs = tmp_path / "logs"
    env = dict(os.environ, HUMANOID_GYM_LOGS=str(logs), PYTHONUNBUFFERED="1")
    # after the first compact line: an iteration is done
    code, out = interrupt_after([sys.executable, os.path.join(SCRIPTS, "train.py"), "--task=h1_reaching", *CPU], "it ",
                                120, env=env, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    assert code == 130, out[-2000:]
    assert "interrupted: saved" in out
    run = next((logs / "h1_reaching").iterdir())
    assert any(f.name.startswith("model_") for f in run.iterdir())


@pytest.mark.slow
def test_sigterm_stops_a_run_as_ctrl_c_does(tmp_path):
    """A scheduler's kill saves the iterations since the last checkpoint and records the ending."""
    import signal

    import yaml

    logs = tmp_path / "logs"
    env = dict(os.environ, HUMANOID_GYM_LOGS=str(logs), PYTHONUNBUFFERED="1")
    code, out = interrupt_after([sys.executable, os.path.join(SCRIPTS, "train.py"), "--task=h1_reaching", *CPU], "it ",
                                120, sig=signal.SIGTERM, env=env)
    assert code == 130 and "interrupted: saved" in out, out[-2000:]
    run = next((logs / "h1_reaching").iterdir())
    assert yaml.safe_load((run / "config.yaml").read_text())["ended"]["how"] == "interrupted"


@pytest.mark.slow
def test_sigusr1_saves_a_checkpoint_and_training_goes_on(tmp_path):
    """`kill -USR1` (what lab/gpu_runs.sh sends before it packs) writes model_<it>.pt after the
    iteration under way, between save_interval's, and the run goes on to its end."""
    import signal

    import yaml

    logs = tmp_path / "logs"
    env = dict(os.environ, HUMANOID_GYM_LOGS=str(logs), PYTHONUNBUFFERED="1")
    code, out = interrupt_after([sys.executable, os.path.join(SCRIPTS, "train.py"), "--task=h1_reaching",
                                 "--max_iterations=8", *CPU], "it 2/8", 180, sig=signal.SIGUSR1, env=env)
    assert code == 0, out[-2000:]
    saved = [line.split("model_")[1].split(".pt")[0] for line in out.splitlines() if line.startswith("saved on request: ")]
    assert len(saved) == 1 and 1 <= int(saved[0]) < 7, out[-2000:]  # not save_interval's 0 or the last
    run = next((logs / "h1_reaching").iterdir())
    assert (run / f"model_{saved[0]}.pt").is_file() and (run / "model_7.pt").is_file()
    assert yaml.safe_load((run / "config.yaml").read_text())["ended"]["how"] == "completed"
