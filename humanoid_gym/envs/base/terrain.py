"""Which tile of the rough-terrain grid each env spawns on, and the terrain curriculum that moves it.

Tensors only, so that the update runs inside a captured env step. The grid itself (heights, tile
types, centres) comes from sim/terrain.py.
"""

from __future__ import annotations

import torch

from humanoid_gym.utils.errors import UserError

RESPAWNS = ("random_tile", "same_tile")


class TerrainLevels:
    """Per env: a row (difficulty level) and a column (tile type) of the grid, and its spawn origin."""

    def __init__(self, origins, cfg, num_envs: int, device: torch.device) -> None:
        self.cfg = cfg
        self.origins = torch.as_tensor(origins, dtype=torch.float, device=device)  # (rows, cols, 3)
        self.num_rows, self.num_cols = self.origins.shape[:2]
        n = num_envs
        if cfg.respawn not in RESPAWNS:
            raise UserError(f"terrain.respawn is one of {', '.join(RESPAWNS)}, not {cfg.respawn!r}")
        # columns spread evenly over the envs; rows start up to max_init_terrain_level with the
        # curriculum, on any row without (the reference's rule)
        self.types = torch.div(torch.arange(n, device=device) * self.num_cols, n, rounding_mode="floor")
        top = min(int(cfg.max_init_terrain_level), self.num_rows - 1) if cfg.curriculum else self.num_rows - 1
        self.levels = torch.randint(0, top + 1, (n,), device=device)
        self.env_origins = self.origins[self.levels, self.types].clone()

    def update(self, mask: torch.Tensor, walked: torch.Tensor, expected: torch.Tensor) -> None:
        """Move the masked envs (their episode just ended) to their next tile: with the curriculum,
        a row up after walking more than half a tile, a row down after walking less than half the
        distance commanded (`expected`, already halved by the caller's rule); past the last row a
        random row, so solved envs keep the whole grid in play. Without, a random tile, or the same
        one (`respawn`)."""
        if self.cfg.curriculum:
            up = walked > self.cfg.tile_size / 2
            down = (walked < expected) & ~up
            level = self.levels + up.long() - down.long()
            level = torch.where(level >= self.num_rows, torch.randint_like(level, self.num_rows), level.clamp(min=0))
            self.levels[:] = torch.where(mask, level, self.levels)
        elif self.cfg.respawn == "random_tile":
            self.levels[:] = torch.where(mask, torch.randint_like(self.levels, self.num_rows), self.levels)
            self.types[:] = torch.where(mask, torch.randint_like(self.types, self.num_cols), self.types)
        self.env_origins[:] = torch.where(mask[:, None], self.origins[self.levels, self.types], self.env_origins)

    def mean_level(self) -> torch.Tensor:
        return self.levels.float().mean()
