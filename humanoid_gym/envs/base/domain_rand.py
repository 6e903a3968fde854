"""Domain randomisation of LeggedRobot: per-world friction and base mass drawn once at creation,
and the reference's pushes (cfg.domain_rand).
"""

from __future__ import annotations

import torch


class DomainRandomisation:
    """Mixed into LeggedRobot."""

    def _randomize_model(self) -> None:
        """Per-world friction and base mass, drawn once at creation (as the reference)."""
        dr, n, dev = self.cfg.domain_rand, self.num_envs, self.device
        changed = False
        if dr.randomize_friction:
            lo, hi = dr.friction_range
            self.friction_coeffs = lo + (hi - lo) * torch.rand(n, 1, device=dev)
        if dr.randomize_friction or dr.combine_with_ground is not None:
            # the feet have contact priority, so MuJoCo's foot-ground contact takes their friction
            # alone; PhysX (the reference) averaged the shape's with its ground's: written as that mean
            ground = dr.combine_with_ground
            contact = self.friction_coeffs if ground is None else (self.friction_coeffs + ground) / 2
            self.sim.geom_friction[:, self.robot_geoms, 0] = contact
        if dr.randomize_base_mass:
            lo, hi = dr.added_mass_range
            self.added_mass = lo + (hi - lo) * torch.rand(n, 1, device=dev)
            self.sim.body_mass[:, self.root_body] += self.added_mass[:, 0]
            changed = True
        if changed:
            self.sim.set_const()

    def _push_robots(self, mask: torch.Tensor) -> None:
        """Set the base velocity of the masked envs to a random one (the reference's push)."""
        dr, n = self.cfg.domain_rand, self.num_envs
        lin = dr.max_push_vel_xy * (2 * torch.rand(n, 2, device=self.device) - 1)
        ang = dr.max_push_ang_vel * (2 * torch.rand(n, 3, device=self.device) - 1)
        m = mask[:, None]
        qvel = self.sim.qvel
        qvel[:, 0:2] = torch.where(m, lin, qvel[:, 0:2])
        qvel[:, 3:6] = torch.where(m, ang, qvel[:, 3:6])
        self.push_vel[:] = torch.where(m, torch.cat((lin, ang), dim=1), self.push_vel)
