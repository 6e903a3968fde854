"""ButtonPress (easy): touch a point on a wall with the left wrist, keeping the right arm at its
default pose. Skills: walking + reaching.

The wall is a fixed box whose face is 1.475 m ahead; the button is a point drawn on that face (the
reference put it at the wall's centre plane, 2.5 cm inside the wall, unreachable).
Goal (3, heading frame): left wrist − button.
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.base.reward_terms import kernel
from humanoid_gym.envs.tasks.button_press_config import ButtonPressCfg, ButtonPressCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import TaskEnv, uniform


def wrist_button_distance(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|left wrist - button|) (kernel), world frame: left hand to the button."""
    return kernel(s.left_wrist_error())


def right_arm_default(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|q_right_arm - q_default|) (kernel): right arm kept at its default pose."""
    return kernel(s.dof_pos[:, s.right_arm_idx] - s.default_dof_pos[s.right_arm_idx])


class ButtonPressEnv(TaskEnv):
    cfg: ButtonPressCfg
    # its reward terms (envs/base/rewards.py: a scale finds its term here or in a base class's table)
    reward_terms = {"wrist_button_distance": wrist_button_distance, "right_arm_default": right_arm_default}

    def _add_scene_objects(self, spec) -> None:
        w = self.cfg.wall
        self.add_fixed_box(spec, "wall", w.size, w.centre, rgba=(0.8, 0.8, 0.75, 1.0))

    def _find_indices(self) -> None:
        super()._find_indices()
        idx = [i for i, n in enumerate(self.dof_names) if n.startswith("right_") and ("shoulder" in n or "elbow" in n)]
        self.right_arm_idx = torch.as_tensor(idx, device=self.device)

    def _init_buffers(self) -> None:
        super()._init_buffers()
        self.button = torch.zeros(self.num_envs, 3, device=self.device)
        w = self.cfg.wall
        self.wall_face_x = w.centre[0] - 0.5 * w.size[0]

    def _reset_goals(self, mask: torch.Tensor) -> None:
        g, n, dev = self.cfg.goal, self.num_envs, self.device
        button = torch.stack((torch.full((n,), self.wall_face_x, device=dev), uniform(g.y, n, dev), uniform(g.z, n, dev)), 1)
        self.button[:] = torch.where(mask[:, None], button, self.button)

    def left_wrist_error(self) -> torch.Tensor:
        return self.wrist_pos[:, 0] - self.button  # world

    def _goal_obs(self) -> torch.Tensor:
        return self.to_heading(self.left_wrist_error())

    def goal_markers(self) -> torch.Tensor:
        return self.button[:, None]

    def _critic_extras(self) -> torch.Tensor:
        return self.to_heading(self.button - self.root_pos)

    def evaluation_error(self) -> torch.Tensor:
        """Mean |(y, z) of left wrist − button| [m] (x, the depth into the wall, is excluded as in §11.2)."""
        return self.left_wrist_error()[:, 1:].abs().mean(dim=1)
