"""CabinetClose (easy): close both doors of a wall cabinet in front. Skills: walking + reaching.

The cabinet is written here (the reference loaded a GAPartNet mesh): a fixed carcass of five boxes
open at the front (−x, towards the robot) and two doors hinged at its outer front edges, passive
(damping 5, no actuation), range [0, π/2], 0 = closed, opening outwards; every reset opens both to
1.0 rad. Doors collide with the robot but not with the carcass or each other.

Goal (8, heading frame): door angles − 0 (2, rad); wrists − wrist targets (6). The reference aimed
both wrists at the cabinet's root origin (inside the carcass); here each wrist aims at a point
`hand_clearance` in front of its closed door's centre, which a hand can only reach by shutting it.
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.base.reward_terms import kernel
from humanoid_gym.envs.tasks.cabinet_close_config import CabinetCloseCfg, CabinetCloseCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.envs.tasks.task_env import TaskEnv
from humanoid_gym.sim.objects import add_box, add_hinge

CARCASS = dict(contype=4, conaffinity=1)  # touches the robot (contype 1) but not the doors
DOOR = dict(contype=2, conaffinity=1)  # touches the robot but not the carcass or the other door


def wrist_arti_obj_distance(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|wrist - wrist_target|) (kernel), world frame: each wrist to its door."""
    return kernel(s.wrist_error())


def arti_obj_dof(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|door angle|) (kernel): both doors closed (angle 0)."""
    return kernel(s.door_angles)


class CabinetCloseEnv(TaskEnv):
    cfg: CabinetCloseCfg
    # its reward terms (envs/base/rewards.py: a scale finds its term here or in a base class's table)
    reward_terms = {"wrist_arti_obj_distance": wrist_arti_obj_distance, "arti_obj_dof": arti_obj_dof}

    def _add_scene_objects(self, spec) -> None:
        c = self.cfg.cabinet
        dx, dy, dz = (0.5 * s for s in c.size)
        t = c.wall
        colour = [0.6, 0.45, 0.3, 1.0]
        carcass = spec.worldbody.add_body(name="cabinet", pos=list(c.centre))
        panels = {  # name: (half sizes, centre relative to the carcass centre)
            "back": ([0.5 * t, dy, dz], [dx - 0.5 * t, 0, 0]),
            "left": ([dx, 0.5 * t, dz], [0, dy - 0.5 * t, 0]),
            "right": ([dx, 0.5 * t, dz], [0, -dy + 0.5 * t, 0]),
            "top": ([dx, dy, 0.5 * t], [0, 0, dz - 0.5 * t]),
            "bottom": ([dx, dy, 0.5 * t], [0, 0, -dz + 0.5 * t]),
        }
        for name, (half, pos) in panels.items():
            add_box(carcass, f"cabinet_{name}", half, pos, colour, **CARCASS)
        # doors: in front of the face, hinged at the outer edges; each axis is chosen so that a
        # positive angle swings the free edge towards the robot (−x)
        door_width = dy - 0.002  # a 4 mm gap between the closed doors
        for side, sign in (("left", 1.0), ("right", -1.0)):
            door = carcass.add_body(name=f"cabinet_{side}_door", pos=[-dx - 0.001, sign * dy, 0])
            add_hinge(door, f"cabinet_{side}_door_hinge", axis=[0, 0, -sign], limits=c.door_range,
                      damping=c.door_damping)
            add_box(door, f"cabinet_{side}_door_panel", [0.5 * t, 0.5 * door_width, dz - 0.005],
                    [-0.5 * t, -sign * 0.5 * door_width, 0], [0.7, 0.55, 0.35, 1.0], mass=c.door_mass, **DOOR)

    def _find_indices(self) -> None:
        super()._find_indices()
        hinges = [self._hinge(f"cabinet_{side}_door_hinge") for side in ("left", "right")]
        self.door_qadr = torch.as_tensor([q for q, _ in hinges], device=self.device)
        self.door_dadr = torch.as_tensor([d for _, d in hinges], device=self.device)
        c = self.cfg.cabinet
        face_x = c.centre[0] - 0.5 * c.size[0] - c.wall - c.hand_clearance
        quarter = 0.25 * c.size[1]
        self.wrist_targets = torch.tensor(
            [[face_x, c.centre[1] + quarter, c.centre[2]], [face_x, c.centre[1] - quarter, c.centre[2]]], device=self.device
        )  # (2, 3): left wrist -> left door, right wrist -> right door

    @property
    def door_angles(self) -> torch.Tensor:
        return self.sim.qpos[:, self.door_qadr]

    def _reset_objects(self, mask: torch.Tensor) -> None:
        s, m = self.sim, mask[:, None]
        opened = torch.full((self.num_envs, 2), self.cfg.cabinet.door_open_angle, device=self.device)
        s.qpos[:, self.door_qadr] = torch.where(m, opened, s.qpos[:, self.door_qadr])
        s.qvel[:, self.door_dadr] = torch.where(m, 0.0, s.qvel[:, self.door_dadr])

    def wrist_error(self) -> torch.Tensor:
        return self.wrist_pos - self.wrist_targets  # (n, 2, 3), world

    def _goal_obs(self) -> torch.Tensor:
        wrists = self.to_heading(self.wrist_error()).reshape(self.num_envs, 6)
        return torch.cat((self.door_angles, wrists), dim=1)

    def goal_markers(self) -> torch.Tensor:
        return self.wrist_targets.expand(self.num_envs, 2, 3)

    def _critic_extras(self) -> torch.Tensor:
        wrists = self.to_heading(self.wrist_targets - self.root_pos[:, None]).reshape(self.num_envs, 6)
        return torch.cat((self.sim.qvel[:, self.door_dadr] * 0.05, wrists), dim=1)

    def evaluation_error(self) -> torch.Tensor:
        """Mean |door angle| over both doors [rad]."""
        return self.door_angles.abs().mean(dim=1)
