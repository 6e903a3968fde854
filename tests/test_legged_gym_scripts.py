"""A legged_gym user's own train and play scripts run with only the package name changed; play and
evaluate's --print_config mark the saved run and the protocol."""

import os
import subprocess
import sys

import pytest
import yaml
from helpers import run_script

from humanoid_gym import ROOT_DIR

CPU = ["--device=cpu", "--num_envs=2"]


# ------------------------------------------------------------------- a legged_gym user's scripts
LEGGED_GYM_TRAIN = '''
from humanoid_gym.envs import *
from humanoid_gym.utils import get_args, task_registry


def train(args):
    env, env_cfg = task_registry.make_env(name=args.task, args=args)
    ppo_runner, train_cfg = task_registry.make_alg_runner(env=env, name=args.task, args=args)
    ppo_runner.learn(num_learning_iterations=train_cfg.runner.max_iterations, init_at_random_ep_len=True)


if __name__ == "__main__":
    args = get_args()
    train(args)
'''

# legged_gym's play.py, but for rsl_rl 5's step, which returns (obs, rewards, dones, extras)
LEGGED_GYM_PLAY = '''
import torch

from humanoid_gym.envs import *
from humanoid_gym.utils import get_args, task_registry


def play(args):
    env_cfg, train_cfg = task_registry.get_cfgs(name=args.task)
    env_cfg.env.num_envs = min(env_cfg.env.num_envs, 50)
    env_cfg.terrain.num_rows = 5
    env_cfg.terrain.num_cols = 5
    env_cfg.terrain.curriculum = False
    env_cfg.noise.add_noise = False
    env_cfg.domain_rand.randomize_friction = False
    env_cfg.domain_rand.push_robots = False
    env, _ = task_registry.make_env(name=args.task, args=args, env_cfg=env_cfg)
    obs = env.get_observations()
    train_cfg.runner.resume = True
    ppo_runner, train_cfg = task_registry.make_alg_runner(env=env, name=args.task, args=args, train_cfg=train_cfg)
    policy = ppo_runner.get_inference_policy(device=env.device)
    total = torch.zeros(env.num_envs)
    for i in range(10):
        actions = policy(obs.detach())
        obs, rews, dones, infos = env.step(actions.detach())
        total += rews.cpu()
    print(f"played 10 steps on {env.num_envs} envs: return {total.mean().item():.3f}")


if __name__ == "__main__":
    args = get_args()
    play(args)
'''


@pytest.fixture(scope="module")
def legged_gym_run(tmp_path_factory):
    """A legged_gym-style train.py run (2 iterations), then its play.py with --load_run: (logs, run, play's stdout)."""
    tmp = tmp_path_factory.mktemp("legged_gym_user")
    (tmp / "train.py").write_text(LEGGED_GYM_TRAIN)
    (tmp / "play.py").write_text(LEGGED_GYM_PLAY)
    env = dict(os.environ, HUMANOID_GYM_LOGS=str(tmp / "logs"), PYTHONPATH=ROOT_DIR)
    flags = ["--task=h1_walking", *CPU]

    def run(script, *argv):
        done = subprocess.run([sys.executable, script, *flags, *argv], capture_output=True, text=True, env=env,
                              cwd=tmp, timeout=900)
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-4000:]
        return done.stdout

    run("train.py", "--max_iterations=2")
    (run_name,) = os.listdir(tmp / "logs" / "h1_walking")
    played = run("play.py", f"--load_run={run_name}")
    return tmp / "logs", tmp / "logs" / "h1_walking" / run_name, played


@pytest.mark.slow
def test_a_legged_gym_user_s_train_and_play_scripts_run(legged_gym_run):
    from humanoid_gym.utils import runs

    logs, run, played = legged_gym_run
    assert {"config.yaml", "model_0.pt", "model_1.pt"} <= set(os.listdir(run))
    saved = runs.load_config(str(run))
    assert saved["task"] == "h1_walking" and saved["env"]["env"]["num_envs"] == 2
    assert saved["train"]["runner"]["max_iterations"] == 2
    assert runs.ended_how(str(run)) == "process exited"  # so -1 takes it
    assert f"resuming from {run / 'model_1.pt'} at iteration 2" in played
    assert "played 10 steps on 2 envs: return " in played
    assert os.listdir(logs / "h1_walking") == [run.name]  # play's runner made no run that stays


def test_play_and_evaluate_print_config_marks_the_saved_run_and_the_protocol(legged_gym_run, monkeypatch, capsys):
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.run import resolve
    from humanoid_gym.utils.cli import get_args

    logs, run, _ = legged_gym_run
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(logs))
    code, out, err = run_script("play", "--task=h1_walking", "--device=cpu", "--print_config",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    rebuilt = resolve(get_args(argv=["--task=h1_walking", "--device=cpu"]), "evaluation protocol")
    env_cfg, train_cfg = rebuilt.env_cfg, rebuilt.train_cfg
    assert yaml.safe_load(out) == {"env": to_dict(env_cfg), "train": to_dict(train_cfg)}
    lines = out.splitlines()
    assert "    max_iterations: 2  # saved run" in lines  # train.py's --max_iterations=2
    assert "    num_envs: 1  # command line" in lines  # play's default
    assert "    add_noise: false  # evaluation protocol" in lines
    assert not os.path.exists(run / "exported")  # nothing was built or written

    code, out, err = run_script("evaluate", "--task=h1_walking", "--device=cpu", "--print_config",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    lines = out.splitlines()
    assert "    fixed: [1.0, 0.0, 0.0, 0.0]  # evaluation protocol: paper" in lines  # walking at 1 m/s
    assert "    num_envs: 4  # command line" in lines
    assert not os.path.exists(run / "evaluation")
