"""Left-right mirror images of observations and actions, for rsl_rl's symmetry augmentation
(rl/symmetry.py; the PPO config's `symmetry` class). LeggedRobot's part.

The mirror is the reflection y -> -y of the robot's sagittal plane. A joint maps to its partner
("left_" <-> "right_", a joint without one to itself) with the sign a reflection gives a rotation
about its axis a: +1 for a pitch axis (y), -1 for roll (x) and yaw (z), checked against the
partner's axis. A body-frame angular velocity maps (x, y, z) -> (-x, y, -z), a vector (x, y, z) ->
(x, -y, z). The skill's goal and the critic's extras are the subclasses' (`_mirror_goal`,
`_mirror_critic_extras`); an env that defines none cannot be mirrored, and says so.
"""

from __future__ import annotations

import numpy as np
import torch

REFLECTION = np.diag([1.0, -1.0, 1.0])
VECTOR = torch.tensor([1.0, -1.0, 1.0])  # a vector's components under the reflection
AXIAL = torch.tensor([-1.0, 1.0, -1.0])  # an angular velocity's (an axial vector)


def partner(name: str) -> str:
    for a, b in (("left_", "right_"), ("right_", "left_")):
        if a in name:
            return name.replace(a, b)
    return name


def joint_mirror(names: list[str], axes: np.ndarray, default_pos: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(index, sign): joint i's mirror image is sign[i] * x[index[i]]. Refuses a model whose left
    and right joints are not mirror images (axes, default pose)."""
    index, sign = [], []
    for i, name in enumerate(names):
        other = partner(name)
        if other not in names:
            raise ValueError(f"joint {name} has no mirror partner {other}")
        j = names.index(other)
        s = float(np.dot(-REFLECTION @ axes[j], axes[i]))
        if abs(abs(s) - 1.0) > 1e-6:
            raise ValueError(f"joints {name} and {other} are not mirror images (axes {axes[i]}, {axes[j]})")
        index.append(j)
        sign.append(round(s))
    index_t = torch.tensor(index)
    sign_t = torch.tensor(sign, dtype=torch.float32, device=default_pos.device)
    if not torch.allclose(default_pos, sign_t * default_pos[index_t.to(default_pos.device)], atol=1e-6):
        raise ValueError("the default pose is not left-right symmetric: its mirror is another pose")
    return index_t, sign_t


class MirrorSymmetry:
    """Mixed into LeggedRobot: `mirror_observations(group, x)` and `mirror_actions(a)`."""

    def _mirror_tables(self) -> tuple[torch.Tensor, torch.Tensor]:
        # built on first use, not with the other indices: only a run with symmetry on needs it, and a
        # model it refuses (an asymmetric default pose) must still build and train without it
        if getattr(self, "_joint_mirror", None) is None:
            index, sign = joint_mirror(self.dof_names, self.sim.joint_axes(self.dof_names), self.default_dof_pos)
            self._joint_mirror = (index.to(self.device), sign.to(self.device))
        return self._joint_mirror

    def mirror_actions(self, actions: torch.Tensor) -> torch.Tensor:
        """(n, d) joint targets (or any per-joint quantity) mirrored."""
        index, sign = self._mirror_tables()
        return actions[..., index] * sign

    def _mirror_proprio(self, p: torch.Tensor) -> torch.Tensor:
        d = self.num_dofs
        joints = [self.mirror_actions(p[..., k * d:(k + 1) * d]) for k in range(3)]
        ang_vel = p[..., 3 * d:3 * d + 3] * AXIAL.to(p.device)
        gravity = p[..., 3 * d + 3:3 * d + 6] * VECTOR.to(p.device)
        return torch.cat((*joints, ang_vel, gravity), dim=-1)

    def _mirror_goal(self, goal: torch.Tensor) -> torch.Tensor:
        raise NotImplementedError(f"{type(self).__name__} has no mirror of its goal (_mirror_goal)")

    def _mirror_critic_extras(self, extras: torch.Tensor) -> torch.Tensor:
        if extras.shape[-1] == 0:
            return extras
        raise NotImplementedError(f"{type(self).__name__} has no mirror of its critic extras (_mirror_critic_extras)")

    def _mirror_critic_frame(self, f: torch.Tensor) -> torch.Tensor:
        """One privileged frame: [goal | proprio | base lin vel (3) | foot contact (2) | friction (1) |
        added mass (1) | push velocity (lin xy, ang xyz) | extras] (observation_groups.py)."""
        g, p = self.goal_dim, 3 * self.num_dofs + 6
        parts = [self._mirror_goal(f[..., :g]), self._mirror_proprio(f[..., g:g + p])]
        i = g + p
        parts.append(f[..., i:i + 3] * VECTOR.to(f.device))
        parts.append(f[..., i + 3:i + 5].flip(-1))  # the feet, left and right
        parts.append(f[..., i + 5:i + 7])
        push = f[..., i + 7:i + 12]
        parts.append(torch.cat((push[..., :2] * VECTOR[:2].to(f.device), push[..., 2:] * AXIAL.to(f.device)), dim=-1))
        parts.append(self._mirror_critic_extras(f[..., i + 12:]))
        return torch.cat(parts, dim=-1)

    def mirror_observations(self, group: str, x: torch.Tensor) -> torch.Tensor:
        """(n, width) of observation group `group` mirrored: policy or critic. Any other group is
        refused (rl/symmetry.py mirrors the gait clock itself; images have no mirror here)."""
        if group == "policy":
            g = self.goal_dim
            return torch.cat((self._mirror_goal(x[..., :g]), self._mirror_proprio(x[..., g:])), dim=-1)
        if group == "critic":
            k = int(self.cfg.env.critic_frame_stack)
            frames = x.reshape(*x.shape[:-1], k, x.shape[-1] // k)
            return self._mirror_critic_frame(frames).reshape(x.shape)
        raise NotImplementedError(f"no mirror of observation group '{group}'")
