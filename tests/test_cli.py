"""The command line a new user meets: one error line (exit 2) for bad input, nothing left behind,
per-script help, quiet output, runs that can be moved, and -1 as the newest run."""

import os
import re
import shutil
import subprocess
import sys

import pytest
import torch
import yaml
from helpers import interrupt_after, run_script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")
CPU = ["--device=cpu", "--num_envs=2"]


def one_error(result, *expected):
    code, _, err = result
    assert code == 2, err
    assert len(err) == 1 and err[0].startswith("error: "), err
    for text in expected:
        assert text in err[0], err[0]
    return err[0]


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A logs folder holding one 1-iteration h1_walking run; tests copy it before breaking it."""
    from humanoid_gym.scripts.train import train
    from humanoid_gym.utils.cli import get_args

    logs = tmp_path_factory.mktemp("trained") / "logs"
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("HUMANOID_GYM_LOGS", str(logs))
        run = train(get_args(argv=["--task=h1_walking", "--max_iterations=1", *CPU]))
    return logs, run


@pytest.fixture()
def run_copy(trained, tmp_path, monkeypatch):
    """A private copy of the trained logs folder, as HUMANOID_GYM_LOGS; returns the run folder."""
    logs, run = trained
    shutil.copytree(logs, tmp_path / "logs")
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(tmp_path / "logs"))
    return str(tmp_path / "logs" / "h1_walking" / os.path.basename(run))


# ---------------------------------------------------------------------------------- bad flags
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


def test_load_run_naming_a_checkpoint_file_says_how_to_name_it(run_copy, monkeypatch, capsys):
    checkpoint = sorted(f for f in os.listdir(run_copy) if f.startswith("model_"))[-1]
    one_error(run_script("play", "--task=h1_walking", f"--load_run={os.path.join(run_copy, checkpoint)}", *CPU,
                         monkeypatch=monkeypatch, capsys=capsys),
              "names a run folder, not a checkpoint", f"--load_run={run_copy}", "--checkpoint=")


def test_an_unwritable_log_folder_is_one_line_and_leaves_nothing(monkeypatch, capsys):
    # root may write anywhere on a normal disk; /proc takes no new folders, like a read-only mount
    monkeypatch.setenv("HUMANOID_GYM_LOGS", "/proc/humanoid_gym_logs")
    one_error(run_script("train", "--max_iterations=1", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "cannot write the run folder", "HUMANOID_GYM_LOGS")


# --------------------------------------------------------------------------- broken run files
def _truncate(path):
    with open(path, "rb") as f:
        data = f.read()
    with open(path, "wb") as f:
        f.write(data[: len(data) // 3])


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
@pytest.mark.parametrize("group, key, value, expected", [
    ("rewards", "tracking_sigma", float("nan"), "'env.rewards.tracking_sigma' is nan"),
    ("rewards.scales", "base_height", float("inf"), "'env.rewards.scales.base_height' is inf"),
    ("sim", "dt", float("nan"), "'env.sim.dt' is nan"),
    ("sim", "dt", 0.0, "'env.sim.dt' must be positive"),
    ("control", "decimation", 0, "'env.control.decimation' must be positive"),
    ("env", "num_envs", -4, "'env.env.num_envs' must be positive"),
])
def test_a_bad_number_in_the_config_classes_is_one_line(group, key, value, expected, logs_root, monkeypatch,
                                                       capsys):
    from humanoid_gym.utils import task_registry

    cfg = task_registry.env_cfgs["h1_walking"]
    for name in group.split("."):
        cfg = getattr(cfg, name)
    monkeypatch.setattr(cfg, key, value)
    one_error(run_script("train", "--max_iterations=1", "--device=cpu", monkeypatch=monkeypatch, capsys=capsys),
              "the config of h1_walking", expected)
    assert not logs_root.exists()


def test_a_bad_number_in_the_ppo_config_is_one_line(logs_root, monkeypatch, capsys):
    from humanoid_gym.utils import task_registry

    monkeypatch.setattr(task_registry.train_cfgs["h1_walking"].algorithm, "learning_rate", float("nan"))
    one_error(run_script("train", "--max_iterations=1", *CPU, monkeypatch=monkeypatch, capsys=capsys),
              "'train.algorithm.learning_rate' is nan")
    assert not logs_root.exists()


def _edit_saved(run, path, value):
    config = os.path.join(run, "config.yaml")
    saved = yaml.safe_load(open(config))
    group = saved
    for key in path.split(".")[:-1]:
        group = group[key]
    group[path.split(".")[-1]] = value
    yaml.safe_dump(saved, open(config, "w"), sort_keys=False)


@pytest.mark.parametrize("script, argv, key, value, expected", [
    ("play", ["--no_video", "--no_export", "--steps=1"], "env.rewards.tracking_sigma", float("nan"), "is nan"),
    ("play", ["--no_video", "--no_export", "--steps=1"], "env.sim.dt", float("nan"), "is nan"),
    ("evaluate", ["--rollouts=1"], "env.control.decimation", 0, "must be positive"),
    ("train", ["--resume", "--max_iterations=1"], "env.rewards.scales.base_height", float("nan"), "is nan"),
])
def test_a_bad_number_in_a_saved_config_names_the_file_and_key(script, argv, key, value, expected, run_copy,
                                                               monkeypatch, capsys):
    _edit_saved(run_copy, key, value)
    before = sorted(os.listdir(os.path.dirname(run_copy)))
    one_error(run_script(script, "--task=h1_walking", *CPU, *argv, monkeypatch=monkeypatch, capsys=capsys),
              os.path.join(run_copy, "config.yaml"), f"'{key}' {expected}")
    assert sorted(os.listdir(os.path.dirname(run_copy))) == before


def test_a_resumed_run_continues_with_its_saved_config_edits_included(run_copy, monkeypatch, capsys):
    """As play.py and evaluate.py rebuild a run: its config.yaml wins over the task's config
    classes, and the flags given win over both."""
    _edit_saved(run_copy, "env.rewards.tracking_sigma", 3.5)  # the task's config says 5.0
    _edit_saved(run_copy, "train.runner.max_iterations", 7)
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
def test_a_world_count_that_cannot_fit_is_one_line_before_anything_is_allocated(logs_root, monkeypatch, capsys):
    line = one_error(run_script("train", "--num_envs=100000000", "--max_iterations=1", "--device=cpu",
                                monkeypatch=monkeypatch, capsys=capsys),
                     "the simulation of 100,000,000 worlds", "of cpu memory, but", "is free", "--num_envs")
    assert " TB " in line  # ~66 kB a world
    assert not (logs_root / "h1_walking").exists()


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


def test_abbreviated_flags_are_refused(logs_root, monkeypatch, capsys):
    code, _, err = run_script("train", "--task=h1_walking", "--num_env=4", "--device=cpu",
                              monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2 and len(err) == 1 and "--num_env" in err[0]


@pytest.mark.parametrize("flag", ["--run_name=a/b", "--experiment_name=../../x", "--experiment_name=.."])
def test_run_and_experiment_names_with_a_path_are_refused(flag, logs_root, monkeypatch, capsys):
    code, _, err = run_script("train", "--task=h1_walking", flag, "--device=cpu", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2 and len(err) == 1 and "without '/'" in err[0]
    assert not logs_root.exists() or not any(logs_root.rglob("config.yaml"))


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
