"""What a legged_gym user's habits expect: `from humanoid_gym.envs import *`, `ppo_runner.log_dir`, a
task registered in their own module (`--import`), and a play script written the legged_gym way
(tests/legged_gym_style/play_states.py) running unchanged."""

import os
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")
STYLE = os.path.join(ROOT, "tests", "legged_gym_style")


def test_star_import_of_envs_gives_the_task_classes_and_loads_nothing_before():
    code = ("import sys\n"
            "import humanoid_gym.envs.base.vision_groups\n"
            "print('torch' in sys.modules)\n"
            "from humanoid_gym.envs import *\n"
            "from humanoid_gym.utils import task_registry\n"
            "print(H1WalkingCfg.__name__, WalkingEnv.__name__, LeggedRobot.__name__, LeggedRobotCfgPPO.__name__)\n"
            "print('h1_buttonpress' in task_registry.task_names())\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split("\n")[:3] == ["False", "H1WalkingCfg WalkingEnv LeggedRobot LeggedRobotCfgPPO", "True"]


def test_the_runner_has_legged_gym_s_log_dir_and_actor_critic(tmp_path):
    from types import SimpleNamespace

    from humanoid_gym.utils import export_policy_as_jit, task_registry

    env, _ = task_registry.make_env("h1_reaching", SimpleNamespace(num_envs=2, device="cpu", seed=0))
    runner, _ = task_registry.make_alg_runner(env, "h1_reaching", log_root=None, log_dir=str(tmp_path / "run"))
    assert runner.log_dir == str(tmp_path / "run")
    import torch

    path = export_policy_as_jit(runner.alg.actor_critic, str(tmp_path / "policies"))
    scripted = torch.jit.load(path)
    obs = env.get_observations()["policy"][:1]
    assert torch.allclose(scripted(obs), runner.get_inference_policy()(env.get_observations())[:1], atol=1e-5)
    assert env.feet_indices.tolist() == env.foot_bodies.tolist() and len(env.feet_indices) == 2


@pytest.mark.slow
def test_a_user_s_task_trains_plays_evaluates_and_runs_a_legged_gym_play_script(tmp_path):
    work = tmp_path / "work"
    shutil.copytree(STYLE, work)
    env = dict(os.environ, HUMANOID_GYM_LOGS=str(tmp_path / "logs"))
    env.pop("PYTHONPATH", None)
    common = ["--import=user_tasks", "--task=h1_walking_short", "--device=cpu"]

    def run(script, *argv):
        done = subprocess.run([sys.executable, script, *common, *argv], cwd=work, env=env, capture_output=True,
                              text=True, timeout=900)
        assert done.returncode == 0, (script, done.stdout[-3000:], done.stderr[-3000:])
        return done.stdout

    exported = os.path.join(ROOT, "logs", "h1_walking_short")  # the play script's legged_gym-style path
    try:
        run(os.path.join(SCRIPTS, "train.py"), "--num_envs=2")
        assert "played 5 steps" in run(os.path.join(SCRIPTS, "play.py"), "--no_video", "--steps=5")
        assert "2 rollouts" in run(os.path.join(SCRIPTS, "evaluate.py"), "--rollouts=2", "--num_envs=2")
        out = run("play_states.py")
        assert os.path.isfile(os.path.join(exported, "exported", "policies", "policy_1.pt"))
        assert os.path.isfile(tmp_path / "logs" / "play_states.png")  # Logger.plot_states, after 100 steps
        assert "Total number of episodes:" in out and "Episode_Reward/tracking_lin_vel" in out
    finally:
        shutil.rmtree(exported, ignore_errors=True)


def test_an_unknown_import_is_one_line(tmp_path, monkeypatch, capsys):
    from tests.helpers import run_script

    monkeypatch.chdir(tmp_path)
    code, _, err = run_script("play", "--import=no_such_tasks", "--task=h1_walking", monkeypatch=monkeypatch,
                              capsys=capsys)
    assert code == 2 and err == [f"error: --import: no module 'no_such_tasks' here ({tmp_path}) or on the Python path"]


def test_viewer_pos_and_lookat_make_a_camera_there():
    from humanoid_gym.sim.render import fixed_camera
    from humanoid_gym.utils.errors import UserError

    cam = fixed_camera([2.0, 0.0, 1.0], [0.0, 0.0, 1.0])  # 2 m in front of the origin, looking back at it
    assert (cam.distance, cam.azimuth, cam.elevation) == pytest.approx((2.0, 180.0, 0.0))
    assert list(cam.lookat) == [0.0, 0.0, 1.0]
    down = fixed_camera([0.0, -1.0, 2.0], [0.0, 0.0, 1.0])
    assert down.azimuth == pytest.approx(90.0) and down.elevation == pytest.approx(-45.0)
    with pytest.raises(UserError, match="two different points"):
        fixed_camera([1.0, 1.0, 1.0], [1.0, 1.0, 1.0])
