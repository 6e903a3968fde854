"""The command line a new user meets: one error line (exit 2) for bad input, nothing left behind,
per-script help, quiet output, runs that can be moved, and -1 as the newest run."""

import os
import re
import subprocess
import sys

import pytest
import torch
from helpers import one_error, run_script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")
CPU = ["--device=cpu", "--num_envs=2"]




@pytest.mark.parametrize("script", ["train", "play", "evaluate", "benchmark"])
@pytest.mark.parametrize("value", ["0", "-5"])
def test_non_positive_num_envs_is_one_line(script, value, logs_root, monkeypatch, capsys):
    one_error(run_script(script, f"--num_envs={value}", "--device=cpu", monkeypatch=monkeypatch, capsys=capsys),
              "--num_envs must be at least 1")
    assert not logs_root.exists()


@pytest.mark.parametrize("device, expected", [("gpu", "unknown device 'gpu'"), ("cuda:0", "CUDA is not available")])
def test_a_device_this_machine_lacks_is_one_line(device, expected, logs_root, monkeypatch, capsys):
    if device.startswith("cuda") and torch.cuda.is_available():
        pytest.skip("this machine has CUDA")
    one_error(run_script("train", f"--device={device}", monkeypatch=monkeypatch, capsys=capsys), expected)


@pytest.mark.parametrize("value", ["0", "-3"])
def test_non_positive_max_iterations_is_refused(value, logs_root, monkeypatch, capsys):
    one_error(run_script("train", f"--max_iterations={value}", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "--max_iterations must be at least 1")
    assert not logs_root.exists()


def test_load_run_without_resume_is_refused(logs_root, monkeypatch, capsys):
    one_error(run_script("train", "--load_run=-1", *CPU, monkeypatch=monkeypatch, capsys=capsys), "add --resume")


def test_a_misspelt_task_gets_did_you_mean(logs_root, monkeypatch, capsys):
    line = one_error(run_script("train", "--task=h1_walkng", *CPU, monkeypatch=monkeypatch, capsys=capsys),
                     "unknown task 'h1_walkng'", "did you mean h1_walking")
    assert "h1_farreach" in line  # and the list of known tasks
    one_error(run_script("train", "--task=H1_WALKING", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "unknown task 'H1_WALKING'; did you mean h1_walking?", "--import=")


def test_an_unwritable_log_folder_is_one_line_and_leaves_nothing(monkeypatch, capsys):
    # root may write anywhere on a normal disk; /proc takes no new folders, like a read-only mount
    monkeypatch.setenv("HUMANOID_GYM_LOGS", "/proc/humanoid_gym_logs")
    one_error(run_script("train", "--max_iterations=1", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "cannot write the run folder", "HUMANOID_GYM_LOGS")


# --------------------------------------------------------------------------- broken run files


def test_missing_skills_are_named_together_with_the_commands_that_make_them(logs_root, monkeypatch, capsys):
    monkeypatch.setenv("HUMANOID_GYM_SKILLS", str(logs_root / "no_skills_here"))
    code, _, err = run_script("train", "--task=h1_packagecarry", *CPU, monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2
    text = "\n".join(err)
    assert text.startswith("error: 3 skills are missing")
    for skill in ("walking", "reaching", "squatting"):
        assert f"--task=h1_{skill}" in text and f"export_skill.py --task=h1_{skill}" in text
    assert not logs_root.exists()


# ------------------------------------------------------------------------------ help and output
def _help(script):
    out = subprocess.run([sys.executable, os.path.join(SCRIPTS, f"{script}.py"), "--help"], capture_output=True,
                         text=True, cwd="/")
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_an_unknown_flag_is_one_line(monkeypatch, capsys):
    one_error(run_script("export_skill", "--num_envs=2", monkeypatch=monkeypatch, capsys=capsys),
              "unrecognized arguments: --num_envs=2", "--help")


def test_each_script_has_its_own_help():
    train, play = _help("train"), _help("play")
    assert "--max_iterations" in train and "--resume" in train
    assert "--max_iterations" not in play and "--resume" not in play and "--headless" not in play
    assert "--no_video" in play and "(default: 1)" in play  # play's true num_envs default
    for text in (train, play):
        assert "example:" in text and "h1_farreach" in text and "g1_packagecarry" in text


@pytest.mark.slow
def test_training_output_is_quiet_and_plain_when_piped(tmp_path):
    env = dict(os.environ, HUMANOID_GYM_LOGS=str(tmp_path / "logs"))
    out = subprocess.run([sys.executable, os.path.join(SCRIPTS, "train.py"), "--task=h1_walking", "--max_iterations=3",
                          *CPU], capture_output=True, text=True, env=env, cwd="/")
    assert out.returncode == 0, out.stderr[-2000:]
    text = out.stdout + out.stderr
    assert "Module " not in text and "Warp CUDA warning" not in text and "Warp 1." not in text
    assert "\x1b[" not in text  # no escape codes in a redirected log
    assert "MLPModel(" not in text  # no layer listing
    lines = out.stdout.splitlines()
    # a line per stage before the first iteration: the seconds of imports and env builds are not silent
    assert lines[:3] == ["loading torch, warp and mujoco", "building h1_walking: 2 worlds on cpu, MuJoCo Warp",
                         "building the in-training evaluation: 20 worlds on cpu, MuJoCo Warp"]
    assert lines[3].startswith("run folder: " + str(tmp_path / "logs" / "h1_walking"))
    compact = [line for line in lines if line.startswith("it 1/3 ")]
    assert compact and "steps/s" in compact[0] and "ETA" in compact[0]
    # the reward and Error once an episode has ended; before, a plain word instead of a held 0
    assert ("reward" in compact[0]) != ("no episode ended yet" in compact[0])
    assert "no episode ended yet" not in compact[0] or "error" not in compact[0]
    # rsl_rl's numbering for the compact lines and its blocks: the first and the last of three
    # iterations, 0 and 2, the last written as model_2.pt
    blocks = re.findall(r"Learning iteration (\d+/\d+)", out.stdout)
    assert blocks == ["0/3", "2/3"], blocks
    assert "model_2.pt" in os.listdir(lines[3].split("run folder: ")[1].split(" ")[0])


def test_episode_reward_terms_average_over_ended_episodes():
    """A step where no episode ended keeps the last mean instead of logging a zero."""
    from types import SimpleNamespace

    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    env, _ = task_registry.make_env("h1_walking", SimpleNamespace(num_envs=2, device="cpu", seed=0))
    values = torch.tensor([1.0, 3.0])
    assert env._mean_of_ended("k", values, torch.tensor([True, True])) == 2.0
    assert env._mean_of_ended("k", values * 10, torch.tensor([False, False])) == 2.0
    assert env._mean_of_ended("k", values, torch.tensor([False, True])) == 3.0


def test_dependencies_are_bounded_and_installed_within_bounds():
    import re
    from importlib.metadata import version

    from packaging.requirements import Requirement

    setup_py = open(os.path.join(ROOT, "setup.py")).read()
    reqs = {}
    for text in re.findall(r'"([A-Za-z0-9_.-]+\s*[<>=~!][^"]*)"', setup_py):
        req = Requirement(text)
        reqs[req.name] = req
    for name in ("rsl-rl-lib", "mujoco", "mujoco-warp", "warp-lang"):
        spec = reqs[name].specifier
        assert any(s.operator in ("<", "==", "~=") for s in spec), f"{name} has no upper bound in setup.py"
        assert version(name) in spec, f"installed {name} {version(name)} is outside {spec}"


# ------------------------------------------------------------------ checked before the heavy imports
def test_bad_flags_are_refused_before_torch_warp_or_mujoco_load():
    """A one-line error should not wait seconds for imports it does not need."""
    code = (
        "import sys\n"
        "from humanoid_gym.utils.cli import TRAIN_FLAGS, get_args\n"
        "from humanoid_gym.utils.errors import UserError\n"
        "for argv in (['--task=h1_walkng'], ['--num_envs=0'], ['--seed=-2'], ['--device=gpu']):\n"
        "    try:\n"
        "        get_args(argv=argv)\n"
        "    except UserError:\n"
        "        continue\n"
        "    raise SystemExit(f'{argv} was accepted')\n"
        "print(sorted(m for m in ('torch', 'warp', 'mujoco', 'mujoco_warp') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


@pytest.mark.parametrize("argv, expected", [
    (["--load_run=x"], "add --resume"),
    (["--method=foo"], "unknown method 'foo'"),
    (["--task=h1_buttonpress", "--skills=walkng"], "did you mean walking"),
    (["--vision=rgbb"], "unknown group(s) rgbb"),
    (["--task=h1_farreach"], "2 skills are missing"),  # HUMANOID_GYM_SKILLS points at no files
    (["--task=h1_buttonpress", "--skills=reaching"], "skill file missing: "),
])
def test_train_flags_are_refused_before_torch_warp_or_mujoco_load(argv, expected, tmp_path):
    code = (
        "import sys\n"
        "from humanoid_gym.rl import train_flags\n"
        "from humanoid_gym.utils.cli import TRAIN_FLAGS, get_args\n"
        "from humanoid_gym.utils.errors import UserError\n"
        "try:\n"
        f"    get_args(argv={argv!r}, extra=train_flags.EXTRA, flags=TRAIN_FLAGS, check=train_flags.check_command_line)\n"
        "except UserError as e:\n"
        "    print(e)\n"
        "print(sorted(m for m in ('torch', 'warp', 'mujoco', 'mujoco_warp') if m in sys.modules))\n"
    )
    env = dict(os.environ, HUMANOID_GYM_SKILLS=str(tmp_path / "no_skills"))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, env=env)
    assert out.returncode == 0, out.stderr
    message, loaded = out.stdout.strip().splitlines()[0], out.stdout.strip().splitlines()[-1]
    assert expected in message
    assert loaded == "[]"


def test_print_config_names_the_cpu_default_not_the_command_line(monkeypatch, capsys):
    code, out, err = run_script("train", "--task=h1_walking", "--device=cpu", "--print_config",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert "num_envs: 16  # CPU default (no --num_envs)" in out
    code, out, err = run_script("train", "--task=h1_walking", "--device=cpu", "--num_envs=16", "--print_config",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert "num_envs: 16  # command line" in out


def test_the_task_names_read_from_the_catalog_are_the_registry_s():
    from humanoid_gym.envs.catalog import CATALOG
    from humanoid_gym.utils import task_registry
    from humanoid_gym.utils.cli import catalog_task_names

    # the registry also holds what other tests (or a user's --import) registered beside the catalog
    assert catalog_task_names() == sorted(e.name for e in CATALOG)
    assert set(catalog_task_names()) <= set(task_registry.task_names())


# ---------------------------------------------------------------------------------- seeds, devices
@pytest.mark.parametrize("seed", ["-2", str(2**32)])
def test_a_seed_numpy_cannot_take_is_one_line(seed, logs_root, monkeypatch, capsys):
    one_error(run_script("train", f"--seed={seed}", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "--seed must be -1 (draw one) or between 0 and 2**32 - 1", f"(got {seed})")
    assert not logs_root.exists()


def test_cpu_0_is_the_cpu():
    from humanoid_gym.utils.cli import get_args

    assert get_args(argv=["--device=cpu:0"]).device == "cpu"


def test_view_without_the_viewer_extra_says_how_to_install_it(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "viser", None)  # as if viser were not installed
    one_error(run_script("view", "--device=cpu", monkeypatch=monkeypatch, capsys=capsys),
              'pip install -e ".[viewer]"')




def test_abbreviated_flags_are_refused(logs_root, monkeypatch, capsys):
    code, _, err = run_script("train", "--task=h1_walking", "--num_env=4", "--device=cpu",
                              monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2 and len(err) == 1 and "--num_env" in err[0]


@pytest.mark.parametrize("flag", ["--run_name=a/b", "--experiment_name=../../x", "--experiment_name=.."])
def test_run_and_experiment_names_with_a_path_are_refused(flag, logs_root, monkeypatch, capsys):
    code, _, err = run_script("train", "--task=h1_walking", flag, "--device=cpu", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2 and len(err) == 1 and "without '/'" in err[0]
    assert not logs_root.exists() or not any(logs_root.rglob("config.yaml"))


def test_skill_file_with_another_task_is_refused_and_its_own_task_is_accepted(monkeypatch, capsys):
    path = os.path.join(ROOT, "resources", "checkpoints", "h1", "walking.pt")
    if not os.path.isfile(path):
        pytest.skip(f"no shipped H1 walking skill ({path})")
    one_error(run_script("evaluate", f"--skill={path}", "--task=h1_squatting", *CPU, monkeypatch=monkeypatch,
                         capsys=capsys), "h1_walking", "--task=h1_squatting", "drop --task")
    code, out, err = run_script("evaluate", f"--skill={path}", "--task=h1_walking", "--rollouts=1", *CPU,
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    assert "evaluated " + path in out
