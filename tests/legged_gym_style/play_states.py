"""A play script written the way legged_gym's scripts/play.py is (8fa29ac): the same calls on the same
objects in the same order, with this package's name and rsl_rl 5's four-value `step`. It is not
legged_gym's file; tests/test_legged_gym_habits.py runs it to check that surface."""

import os

import numpy as np
import torch

from humanoid_gym import HUMANOID_GYM_ROOT_DIR
from humanoid_gym.envs import *  # noqa: F401,F403  (legged_gym's habit: every task and config class)
from humanoid_gym.utils import Logger, export_policy_as_jit, get_args, task_registry


def play(args):
    env_cfg, train_cfg = task_registry.get_cfgs(name=args.task)
    # fewer worlds, a small terrain, no noise or pushes: a look, not training
    env_cfg.env.num_envs = min(env_cfg.env.num_envs, 50)
    env_cfg.terrain.num_rows, env_cfg.terrain.num_cols, env_cfg.terrain.curriculum = 5, 5, False
    env_cfg.noise.add_noise = False
    env_cfg.domain_rand.randomize_friction = False
    env_cfg.domain_rand.push_robots = False

    env, _ = task_registry.make_env(name=args.task, args=args, env_cfg=env_cfg)
    obs = env.get_observations()
    train_cfg.runner.resume = True
    ppo_runner, train_cfg = task_registry.make_alg_runner(env=env, name=args.task, args=args, train_cfg=train_cfg)
    policy = ppo_runner.get_inference_policy(device=env.device)

    export_dir = os.path.join(HUMANOID_GYM_ROOT_DIR, "logs", train_cfg.runner.experiment_name, "exported", "policies")
    export_policy_as_jit(ppo_runner.alg.actor_critic, export_dir)
    print("exported:", export_dir)

    logger = Logger(env.dt)
    robot, joint = 0, 1
    state_steps = 100
    reward_steps = env.max_episode_length + 1
    camera = np.array(env_cfg.viewer.pos, dtype=np.float64)
    looking = np.array(env_cfg.viewer.lookat) - np.array(env_cfg.viewer.pos)
    assert camera.shape == looking.shape == (3,)

    for i in range(10 * int(env.max_episode_length)):
        actions = policy(obs.detach())
        obs, rews, dones, infos = env.step(actions.detach())
        if i < state_steps:
            logger.log_states({
                "dof_pos_target": actions[robot, joint].item() * env.cfg.control.action_scale,
                "dof_pos": env.dof_pos[robot, joint].item(),
                "dof_vel": env.dof_vel[robot, joint].item(),
                "dof_torque": env.torques[robot, joint].item(),
                "command_x": env.commands[robot, 0].item(),
                "command_y": env.commands[robot, 1].item(),
                "command_yaw": env.commands[robot, 2].item(),
                "base_vel_x": env.base_lin_vel[robot, 0].item(),
                "base_vel_y": env.base_lin_vel[robot, 1].item(),
                "base_vel_z": env.base_lin_vel[robot, 2].item(),
                "base_vel_yaw": env.base_ang_vel[robot, 2].item(),
                "contact_forces_z": env.contact_forces[robot, env.feet_indices, 2].cpu().numpy(),
            })
        elif i == state_steps:
            logger.plot_states()
        if 0 < i < reward_steps:
            if infos["episode"]:
                ended = torch.sum(env.reset_buf).item()
                if ended > 0:
                    logger.log_rewards(infos["episode"], ended)
        elif i == reward_steps:
            logger.print_rewards()
    print("run folder of the loaded policy's runner:", ppo_runner.log_dir)


if __name__ == "__main__":
    play(get_args())
