"""The policy observation as pure functions of named state, which LeggedRobot and the skills call:
the observation's definition in one place, apart from any simulator (sim2sim runs the same env on
plain MuJoCo, sim/plain.py).

Torch only, no simulator: inputs are batched tensors (n, ...) in MuJoCo's conventions (quaternions
w, x, y, z; the free joint's angular velocity in the body frame), outputs (n, k).

    policy observation = [goal | proprio]
    proprio = [(q − q_default)·s_q, q̇·s_q̇, last action, ω_body·s_ω, projected gravity·s_g]   (3d + 6)
"""

from __future__ import annotations

import torch

from humanoid_gym.utils.math import quat_rotate_inverse, world_to_heading

GRAVITY_DIRECTION = (0.0, 0.0, -1.0)


def default_dof_pos(dof_names: list[str], default_joint_angles: dict, device=None) -> torch.Tensor:
    """(d,) q_default from a config's `init_state.default_joint_angles` (name substring -> angle;
    later keys win), in `dof_names` order."""
    q = torch.zeros(len(dof_names), device=device)
    for key, angle in default_joint_angles.items():
        for i, name in enumerate(dof_names):
            if key in name:
                q[i] = angle
    return q


def gravity_direction(num_envs: int, device=None) -> torch.Tensor:
    """(n, 3) world down, made once: a tensor built inside a captured CUDA step would be a host copy."""
    return torch.tensor(GRAVITY_DIRECTION, device=device).expand(num_envs, 3)


def projected_gravity(root_quat: torch.Tensor, down: torch.Tensor) -> torch.Tensor:
    """(n, 3) world down (`down`, from gravity_direction()) in the base frame: tilt without yaw."""
    return quat_rotate_inverse(root_quat, down)


def base_angular_velocity(root_qvel: torch.Tensor) -> torch.Tensor:
    """(n, 3) from the free joint's qvel (n, 6): MuJoCo stores its angular part in the body frame."""
    return root_qvel[:, 3:6]


def proprioception(dof_pos, dof_vel, default_dof_pos, last_action, base_ang_vel, gravity, scales) -> torch.Tensor:
    """(n, 3d + 6); `scales` is a config's `normalization.obs_scales` (dof_pos, dof_vel, ang_vel, gravity)."""
    return torch.cat(
        (
            (dof_pos - default_dof_pos) * scales.dof_pos,
            dof_vel * scales.dof_vel,
            last_action,
            base_ang_vel * scales.ang_vel,
            gravity * scales.gravity,
        ),
        dim=-1,
    )


def policy_observation(goal: torch.Tensor, proprio: torch.Tensor) -> torch.Tensor:
    """[goal | proprio]: the goal first, so a blender can swap it for a skill's subgoal."""
    return torch.cat((goal, proprio), dim=-1)


# ---------------------------------------------------------------------------------------- goals
def command_scale(scales, device=None) -> torch.Tensor:
    """(3,) walking's command units: (v_x, v_y) by the linear-velocity scale, yaw rate by the angular one."""
    return torch.tensor([scales.lin_vel, scales.lin_vel, scales.ang_vel], device=device)


def walking_goal(command: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    """(n, 3) the scaled command (v_x, v_y, yaw rate); `scale` from command_scale()."""
    return command[:, :3] * scale


def relative_goal(current: torch.Tensor, target: torch.Tensor, heading: torch.Tensor) -> torch.Tensor:
    """(n, k, 3) current − target (world points (n, k, 3)) in each robot's heading frame (yaw (n,)),
    so that no policy depends on absolute yaw."""
    return world_to_heading(heading[:, None], current - target)


def wrist_goal(wrist_pos: torch.Tensor, wrist_targets: torch.Tensor, heading: torch.Tensor) -> torch.Tensor:
    """(n, 6) reaching: [left wrist − target, right wrist − target], heading frame."""
    return relative_goal(wrist_pos, wrist_targets, heading).reshape(wrist_pos.shape[0], 6)


def height_goal(root_height: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """(n, 1) squatting: root z − target z (no rotation changes a height)."""
    return (root_height - target)[:, None]


def foot_goal(foot_pos: torch.Tensor, foot_targets: torch.Tensor, heading: torch.Tensor) -> torch.Tensor:
    """(n, 4) stepping: [left foot xy − target, right foot xy − target], heading frame."""
    return relative_goal(foot_pos, foot_targets, heading)[..., :2].reshape(foot_pos.shape[0], 4)
