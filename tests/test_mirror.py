"""envs/base/mirror.py promises the left-right mirror of a robot's joints: each joint maps to its
left/right partner (itself if it has none) with the sign the reflection y -> -y gives a rotation about
its axis, so that on each real robot model the mirrored joint vector is the mirror-image pose, and
mirroring twice gives the vector back; a model whose partners' axes are not mirror images is refused,
an env built with an asymmetric default pose still builds (the tables are made on first use), and
an observation the env has no mirror for is refused by name. (A mirrored world's observations and
the PPO augmentation: test_symmetry.py.)"""

from types import SimpleNamespace

import mujoco
import numpy as np
import pytest
import torch
from helpers import ROBOTS

from humanoid_gym.envs.base.mirror import joint_mirror, partner


@pytest.fixture(scope="module", params=ROBOTS)
def walking_env(request, skill_env):
    return skill_env(f"{request.param}_walking")


def _body_positions(env, q: torch.Tensor) -> np.ndarray:
    """World positions of every body with the root at the origin, upright, and the joints at q."""
    m = env.sim.mj_model
    d = mujoco.MjData(m)
    d.qpos[3] = 1.0  # identity root quaternion
    d.qpos[env.dof_qpos_idx.cpu().numpy()] = q.cpu().numpy()
    mujoco.mj_kinematics(m, d)
    return d.xpos.copy()


def test_the_mirrored_joint_vector_is_the_mirror_image_pose_of_the_real_model(walking_env):
    env = walking_env
    m = env.sim.mj_model
    q = 0.4 * torch.randn(env.num_dofs, generator=torch.Generator().manual_seed(0))
    original, mirrored = _body_positions(env, q), _body_positions(env, env.mirror_actions(q))
    names = [m.body(i).name for i in range(m.nbody)]
    for i, name in enumerate(names):
        # each body of the mirrored pose sits where its partner's reflection (y -> -y) was
        np.testing.assert_allclose(mirrored[i], original[names.index(partner(name))] * [1, -1, 1], atol=1e-4,
                                   err_msg=name)
    assert not np.allclose(mirrored, original, atol=1e-2)  # the pose was not symmetric to begin with


def test_joints_swap_sides_and_roll_and_yaw_change_sign(walking_env):
    env = walking_env
    index, sign = env._mirror_tables()
    names = env.dof_names
    for i, name in enumerate(names):
        assert names[index[i]] == partner(name)
        assert (name.startswith("left_") or name.startswith("right_")) == (index[i] != i), name
        if "roll" in name or "yaw" in name:  # about x or z: a reflection reverses the rotation
            assert sign[i] == -1, name
        elif "pitch" in name:  # about y, the mirror plane's normal: unchanged
            assert sign[i] == 1, name


def test_mirroring_twice_gives_the_joints_back_and_the_default_pose_is_its_own_mirror(walking_env):
    env = walking_env
    a = torch.randn(3, env.num_actions, generator=torch.Generator().manual_seed(1))
    torch.testing.assert_close(env.mirror_actions(env.mirror_actions(a)), a)
    torch.testing.assert_close(env.mirror_actions(env.default_dof_pos), env.default_dof_pos)


def test_partners_whose_axes_are_not_mirror_images_are_refused():
    axes = np.array([[1.0, 0.0, 0.0], [0.6, 0.8, 0.0]])  # the right joint's axis is turned
    with pytest.raises(ValueError, match="left_hip_roll and right_hip_roll are not mirror images"):
        joint_mirror(["left_hip_roll", "right_hip_roll"], axes, torch.zeros(2))
    # the same joints with reflected axes are accepted: sign -1 for a roll axis
    index, sign = joint_mirror(["left_hip_roll", "right_hip_roll"], np.eye(3)[[0, 0]], torch.zeros(2))
    assert index.tolist() == [1, 0] and sign.tolist() == [-1.0, -1.0]


def test_an_env_with_an_asymmetric_default_pose_builds_and_refuses_only_its_mirror():
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    cfg, _ = task_registry.get_cfgs("h1_walking")
    cfg.init_state.default_joint_angles["left_hip_roll"] = 0.1  # later keys win: only the left hip
    cfg.terrain.mesh_type = "plane"
    env, _ = task_registry.make_env("h1_walking", SimpleNamespace(num_envs=2, device="cpu", seed=0), cfg)
    env.step(torch.zeros(env.num_envs, env.num_actions))  # builds and runs without the mirror
    with pytest.raises(ValueError, match="default pose is not left-right symmetric"):
        env.mirror_actions(torch.zeros(env.num_actions))


def test_an_observation_without_a_mirror_is_refused_by_name(skill_env):
    env = skill_env("h1_walking")  # walking defines no mirror of its velocity command
    obs = env.get_observations()
    with pytest.raises(NotImplementedError, match="WalkingEnv has no mirror of its goal"):
        env.mirror_observations("policy", obs["policy"])
    with pytest.raises(NotImplementedError, match="no mirror of observation group 'images'"):
        env.mirror_observations("images", obs["policy"])
