"""The left-right mirror (envs/base/mirror.py, rl/symmetry.py): a world set up as the mirror image of
another must observe exactly the mirror of what the other observes."""

import pytest
import torch

from humanoid_gym.envs.base.mirror import AXIAL, VECTOR, joint_mirror
from humanoid_gym.rl.symmetry import mirror_batch, symmetry_cfg


def _mirror_world(env, src: int, dst: int) -> None:
    """World `dst` becomes the mirror image of world `src` (y -> -y): root, joints, velocities,
    foot targets, last actions, pushes."""
    s = env.sim
    index, sign = env._mirror_tables()
    root = s.qpos[src, 0:3] * VECTOR
    w, x, y, z = s.qpos[src, 3:7]
    s.qpos[dst, 0:3] = root
    s.qpos[dst, 3:7] = torch.stack((w, -x, y, -z))
    s.qpos[dst, env.dof_qpos_idx] = s.qpos[src, env.dof_qpos_idx][index] * sign
    s.qvel[dst, 0:3] = s.qvel[src, 0:3] * VECTOR
    s.qvel[dst, 3:6] = s.qvel[src, 3:6] * AXIAL
    s.qvel[dst, env.dof_qvel_idx] = s.qvel[src, env.dof_qvel_idx][index] * sign
    env.foot_targets[dst] = env.foot_targets[src].flip(0) * VECTOR
    env.actions[dst] = env.mirror_actions(env.actions[src])
    env.push_vel[dst] = torch.cat((env.push_vel[src, :2] * VECTOR[:2], env.push_vel[src, 2:] * AXIAL))
    env.friction_coeffs[dst], env.added_mass[dst] = env.friction_coeffs[src], env.added_mass[src]
    env.episode_length_buf[dst] = env.episode_length_buf[src]


def test_a_mirrored_world_observes_the_mirror_of_the_original(skill_env):
    env = skill_env("h1_stepping")
    torch.manual_seed(3)
    env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
    s = env.sim
    # an asymmetric state: the left leg forward and out, the body rolled and turning, a push
    s.qpos[0, env.dof_qpos_idx] += 0.15 * torch.randn(env.num_dofs)
    s.qpos[0, 1] += 0.3
    s.qpos[0, 3:7] = torch.nn.functional.normalize(torch.tensor([1.0, 0.05, -0.03, 0.2]), dim=0)
    s.qvel[0] = 0.3 * torch.randn(s.qvel.shape[1])
    env.actions[0] = torch.randn(env.num_actions)
    env.push_vel[0] = torch.tensor([0.2, -0.4, 0.1, 0.05, -0.3])
    env.foot_targets[0] += torch.tensor([[0.1, 0.2, 0.0], [-0.05, -0.1, 0.0]])
    _mirror_world(env, 0, 1)
    s.forward()
    env.read_state()
    noise = env.cfg.noise.add_noise
    env.cfg.noise.add_noise = False
    try:
        env.critic_history = None  # every stacked frame this state's
        env.compute_observations()
        obs = env.get_observations()
        for group in ("policy", "critic"):
            mirrored = env.mirror_observations(group, obs[group][0:1])
            torch.testing.assert_close(mirrored[0], obs[group][1], atol=2e-4, rtol=1e-4)
            # and the mirror of the mirror is the original
            torch.testing.assert_close(env.mirror_observations(group, mirrored), obs[group][0:1])
        assert not torch.allclose(obs["policy"][0], obs["policy"][1], atol=1e-2)  # the state was asymmetric
    finally:
        env.cfg.noise.add_noise = noise
        env.reset_idx(torch.ones(env.num_envs, dtype=torch.bool))
        env.compute_observations()


def test_the_augmentation_doubles_the_batch_with_mirror_images(skill_env):
    env = skill_env("h1_stepping")
    obs = env.get_observations()[:3]
    actions = torch.randn(3, env.num_actions)
    doubled, doubled_actions = mirror_batch(env, obs, actions)
    assert doubled.batch_size[0] == 6 and doubled_actions.shape == (6, env.num_actions)
    torch.testing.assert_close(doubled["policy"][3:], env.mirror_observations("policy", obs["policy"]))
    torch.testing.assert_close(doubled["gait_clock"][3:], -obs["gait_clock"])  # half a gait cycle on
    torch.testing.assert_close(doubled_actions[3:], env.mirror_actions(actions))
    names = env.dof_names
    a = torch.zeros(env.num_actions)
    a[names.index("left_hip_roll_joint")], a[names.index("left_knee_joint")] = 0.2, 0.5
    m = env.mirror_actions(a)
    assert m[names.index("right_hip_roll_joint")] == -0.2 and m[names.index("right_knee_joint")] == 0.5
    assert mirror_batch(env, None, actions)[0] is None


def test_symmetry_is_off_unless_a_config_asks_for_it_and_asymmetric_models_are_refused():
    from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfgPPO

    assert symmetry_cfg(LeggedRobotCfgPPO.symmetry) is None

    class On(LeggedRobotCfgPPO.symmetry):
        use_data_augmentation = True

    assert symmetry_cfg(On)["data_augmentation_func"] == "humanoid_gym.rl.symmetry:mirror_batch"
    axes = torch.eye(3)[[0, 0]].numpy()
    with pytest.raises(ValueError, match="default pose is not left-right symmetric"):
        joint_mirror(["left_hip_roll", "right_hip_roll"], axes, torch.tensor([0.1, 0.1]))
    with pytest.raises(ValueError, match="no mirror partner"):
        joint_mirror(["left_hip_roll"], axes[:1], torch.tensor([0.0]))
