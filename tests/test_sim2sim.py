"""sim2sim: the env on plain MuJoCo (sim.backend "mujoco") draws the same goals, builds the same
observation, ends the same episodes and scores the same Error as on MuJoCo Warp for the same state;
physics agrees at the training settings; the script runs."""

import os
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from humanoid_gym.utils.cli import get_args


def _env_pair(task, seed=3):
    """(Warp env, plain-MuJoCo env) of `task` from one config, two worlds each, seeded alike."""
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    def make(backend):
        cfg, _ = task_registry.get_cfgs(task)
        cfg.sim.backend = backend
        cfg.noise.add_noise = False  # the policy observation itself, not a noisy copy of it
        cfg.init_state.random_yaw = True  # so the heading frame is not the world frame
        cfg.terrain.mesh_type = "plane"
        if hasattr(cfg, "commands"):  # a yaw-rate command from the heading would follow the state
            cfg.commands.heading_command = False
        return task_registry.make_env(task, SimpleNamespace(num_envs=2, device="cpu", seed=seed), cfg)[0]

    return make("warp"), make("mujoco")


def _copy_state(src, dst):
    """Warp's state into the plain env, derived quantities recomputed there."""
    dst.sim.qpos[:] = src.sim.qpos
    dst.sim.qvel[:] = src.sim.qvel
    dst.sim.ctrl[:] = src.sim.ctrl
    dst.sim.forward()
    src.sim.forward()  # contact forces of the state as written, on both sides
    for env in (src, dst):
        env.read_state()
        env.compute_observations()


@pytest.mark.parametrize("task", ["h1_walking", "h1_reaching", "h1_squatting", "h1_stepping", "h1_boxpush"])
def test_plain_mujoco_env_equals_the_warp_env(task):
    warp, plain = _env_pair(task)
    # the same code drew the same goals from the same seed
    np.testing.assert_allclose(plain.get_observations()["policy"].numpy(), warp.get_observations()["policy"].numpy(),
                               atol=2e-5, rtol=1e-5)
    actions = [0.3 * torch.randn(2, warp.num_actions) for _ in range(6)]
    rng = torch.get_rng_state()  # action delay and noise draw the same numbers in both envs
    with torch.no_grad():
        for a in actions:
            warp.step(a)
        torch.set_rng_state(rng)
        for a in actions:
            plain.step(a)
    # the two engines at the training physics: same motion to within a few millimetres
    np.testing.assert_allclose(plain.root_pos.numpy(), warp.root_pos.numpy(), atol=5e-3)

    _copy_state(warp, plain)
    np.testing.assert_allclose(plain.policy_obs.numpy(), warp.policy_obs.numpy(), atol=2e-5, rtol=1e-5)
    frame = warp.critic_obs.shape[1] // warp.cfg.env.critic_frame_stack  # older frames: each engine's own past
    np.testing.assert_allclose(plain.critic_obs[:, -frame:].numpy(), warp.critic_obs[:, -frame:].numpy(),
                               atol=2e-5, rtol=1e-5)
    np.testing.assert_allclose(plain.evaluation_error().numpy(), warp.evaluation_error().numpy(), atol=2e-5)

    # termination: world 1 lies on its side (torso and shoulder on the floor), world 0 stands
    lying = warp.sim.qpos.clone()
    lying[1, 2] = 0.15
    lying[1, 3:7] = torch.tensor([0.7071068, 0.7071068, 0.0, 0.0])
    warp.sim.qpos[:] = lying
    warp.sim.qvel.zero_()
    _copy_state(warp, plain)
    for env in (warp, plain):
        env._check_termination()
    assert plain.reset_buf.tolist() == warp.reset_buf.tolist() == [False, True]


def test_bad_input_is_one_clear_error():
    from humanoid_gym import sim2sim as s2s
    from humanoid_gym.registry import task_registry
    from humanoid_gym.sim import make_simulator
    from humanoid_gym.utils.errors import UserError

    cfg, _ = task_registry.get_cfgs("h1_squatting")
    with pytest.raises(UserError, match="must divide the policy step"):
        check = s2s.Sim2SimCfg()
        check.sim.dt = 0.003
        s2s.plain_mujoco_cfg(cfg, check)
    cfg.vision.groups = ["rgb"]
    with pytest.raises(UserError, match="state-based"):
        s2s.plain_mujoco_cfg(cfg, s2s.Sim2SimCfg())
    with pytest.raises(UserError, match="sim.backend is one of warp, mujoco, not 'bullet'"):
        make_simulator("bullet", None, 1, "cpu")
    plain = s2s.plain_mujoco_cfg(task_registry.get_cfgs("h1_squatting")[0], s2s.Sim2SimCfg())
    assert plain.sim.backend == "mujoco" and plain.control.decimation * plain.sim.dt == pytest.approx(cfg.sim.dt * cfg.control.decimation)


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
