"""sim2sim: the plain-MuJoCo observation equals the env's for the same state, and the script runs."""

import os
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from humanoid_gym.utils.cli import get_args


def _env(task):
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    env_cfg, _ = task_registry.get_cfgs(task)
    env_cfg.noise.add_noise = False  # the policy observation itself, not a noisy copy of it
    env_cfg.init_state.random_yaw = True  # so the heading frame is not the world frame
    env, _ = task_registry.make_env(task, SimpleNamespace(num_envs=2, device="cpu", seed=1), env_cfg)
    return env


@pytest.mark.parametrize("task", ["h1_walking", "h1_reaching", "h1_squatting", "h1_stepping"])
def test_plain_mujoco_observation_equals_the_env_observation(task):
    from humanoid_gym import sim2sim as s2s

    env = _env(task)
    if task == "h1_walking":
        env.cfg.commands.fixed = [0.6, -0.2, 0.3]
    with torch.no_grad():
        for _ in range(5):  # a state away from the reset pose, with a non-zero last action
            obs, *_ = env.step(0.5 * torch.randn(env.num_envs, env.num_actions))
    robot = s2s.PlainRobot(env.cfg, s2s.Sim2SimCfg())
    skill = s2s.check_supported(task, type(env))
    goals = s2s.make_goals(robot, skill)
    robot.world.set_state(env.sim.qpos[1].double().numpy(), env.sim.qvel[1].double().numpy(), env.sim.ctrl[1].numpy())
    robot.read()
    robot.actions = env.actions[1:2].clone()
    if skill == "walking":
        goals.command = env.commands[1:2, :3].clone()
    else:
        goals.target = {"reaching": lambda: env.wrist_targets, "squatting": lambda: env.height_target,
                        "stepping": lambda: env.foot_targets}[skill]()[1:2].clone()
    expected = obs["policy"][1].numpy()
    got = s2s.observation(robot, goals)[0].numpy()
    assert got.shape == expected.shape
    np.testing.assert_allclose(got, expected, atol=2e-5, rtol=1e-5)
    if skill != "walking":  # walking's Error is a mean over the episode, not a function of the state
        np.testing.assert_allclose(goals.error().numpy(), env.evaluation_error()[1:2].numpy(), atol=2e-5)


def test_unsupported_task_is_one_clear_error():
    from humanoid_gym import sim2sim as s2s
    from humanoid_gym.registry import task_registry
    from humanoid_gym.utils.errors import UserError

    with pytest.raises(UserError, match="primitive skills"):
        s2s.check_supported("h1_farreach", task_registry.get_task_class("h1_farreach"))


def test_sim2sim_script_reports_both_simulators(logs_root):
    from humanoid_gym.scripts import sim2sim as script
    from humanoid_gym.scripts.train import train

    fast = ["--task=h1_squatting", "--num_envs=2", "--device=cpu"]
    run = train(get_args(argv=fast + ["--max_iterations=1"]))
    args = get_args(argv=fast + ["--load_run=-1", "--rollouts=2", "--dt=0.0025", "--video", "--video_steps=5"],
                    extra=script.EXTRA)
    result = script.sim2sim(args)
    assert result["warp"]["rollouts"] == 2 and result["plain"]["rollouts"] == 2
    assert os.path.isfile(os.path.join(run, "exported", "model_0_policy.onnx"))  # exported on demand
    assert os.path.getsize(result["video"]) > 0 and os.path.isfile(result["tables"])
