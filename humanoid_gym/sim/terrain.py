"""Rough terrain as the reference's walking grid: tiles of plane, obstacles, uniform noise, slopes
(and stairs, an extra), harder row by row, added to the MjSpec as heightfields or as boxes.

`generate(cfg)` draws the height map (numpy only, seeded) and the tile centres the envs spawn on;
`add_terrain(spec, grid, ...)` puts it into the scene. Both colliders see the same heights: the
boxes are the height map at `boxes_cell` resolution, so the two can be timed against each other.

The heightfield is many MuJoCo heightfields, pieces of at most HEIGHTFIELD_PIECE on a side cut
along tile edges, not one for the whole grid: MuJoCo Warp collides in float32 in a heightfield's
own frame, centred on it, and its contacts come out metres deep 50-100 m from that centre (docs/notes/heightfield_blowup.md;
lab/heightfield_contact_repro.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from humanoid_gym.utils.errors import UserError

MESH_TYPES = ("plane", "heightfield", "boxes")
GROUND = "ground"  # the ground geom, or the prefix of the heightfield pieces' names
# [m] the longest side of one heightfield piece. Within 10 m of a piece's centre MuJoCo Warp's
# contacts are no deeper than at the centre (its float32 error grows with the cube of the distance:
# 6 cm at 12 m, 1.2 m at 39 m); every piece is one more broadphase candidate of every robot geom:
# 16 m pieces cost the 20 x 20 grid 25-40 % of CPU physics throughput, 8 m ones 60 %
HEIGHTFIELD_PIECE = 16.0
# the reference's order of `proportions`
TILE_TYPES = ("plane", "obstacles", "uniform", "slope_up", "slope_down", "stairs_up", "stairs_down")


@dataclass
class TerrainGrid:
    heights: np.ndarray  # (nx, ny) [m], x rows; sample (0, 0) at (-length_x / 2, -length_y / 2)
    horizontal_scale: float
    tile_size: float
    border_size: float
    tile_types: np.ndarray  # (rows, cols) index into TILE_TYPES
    difficulty: np.ndarray  # (rows, cols) in [0, 1)
    origins: np.ndarray  # (rows, cols, 3) tile centres, z = the highest ground within 1 m of it

    @property
    def length(self) -> tuple[float, float]:
        return self.heights.shape[0] * self.horizontal_scale, self.heights.shape[1] * self.horizontal_scale


def _tile_heights(kind: str, difficulty: float, cfg, rng: np.random.Generator) -> np.ndarray:
    """One tile's heights [m] on its (n, n) grid; the centre (where an env spawns) stays walkable."""
    hs = cfg.horizontal_scale
    n = int(round(cfg.tile_size / hs))
    h = np.zeros((n, n))
    centre = (np.arange(n) + 0.5) * hs - cfg.tile_size / 2
    cx, cy = np.meshgrid(centre, centre, indexing="ij")
    ring = np.maximum(np.abs(cx), np.abs(cy))  # distance from the centre in the max norm
    if kind == "obstacles":
        height = difficulty * cfg.max_obstacle_height
        lo, hi = (int(round(s / hs)) for s in cfg.obstacle_size)
        for _ in range(cfg.num_obstacles):
            w, d = rng.integers(lo, hi + 1, size=2)
            x, y = rng.integers(0, n - w + 1), rng.integers(0, n - d + 1)
            h[x:x + w, y:y + d] = rng.choice([-height, -height / 2, height / 2, height])
        h[ring < cfg.obstacle_platform / 2] = 0.0
    elif kind == "uniform":
        # drawn on a coarser grid and interpolated, as the reference's random_uniform_terrain
        amplitude = difficulty * cfg.max_noise
        step = int(round(cfg.noise_cell / hs))
        coarse_n = n // step + 1
        levels = np.arange(-amplitude, amplitude + 1e-9, max(cfg.vertical_scale, 1e-9))
        coarse = rng.choice(levels, size=(coarse_n, coarse_n)) if amplitude > 0 else np.zeros((coarse_n, coarse_n))
        at = np.arange(n) / step
        rows = np.array([np.interp(at, np.arange(coarse_n), coarse[:, j]) for j in range(coarse_n)]).T
        h = np.array([np.interp(at, np.arange(coarse_n), rows[i]) for i in range(n)])
    elif kind in ("slope_up", "slope_down"):
        # a pyramid: the centre platform is its top (up) or its bottom (down), the rim at 0
        sign = 1.0 if kind == "slope_up" else -1.0
        rise = difficulty * cfg.max_slope * (cfg.tile_size / 2 - ring)
        h = sign * np.minimum(rise, difficulty * cfg.max_slope * (cfg.tile_size / 2 - cfg.slope_platform / 2))
    elif kind in ("stairs_up", "stairs_down"):
        sign = 1.0 if kind == "stairs_up" else -1.0
        steps = np.floor((cfg.tile_size / 2 - np.maximum(ring, cfg.slope_platform / 2)) / cfg.stair_width)
        h = sign * steps * (cfg.min_stair_height + difficulty * (cfg.max_stair_height - cfg.min_stair_height))
    elif kind != "plane":
        raise ValueError(f"unknown tile type {kind!r}")
    return h


RANDOM_DIFFICULTIES = ("uniform", "levels")
DIFFICULTY_LEVELS = (0.5, 0.75, 0.9)  # legged_gym's base Terrain without a curriculum


def _choice_index(choice: float, proportions) -> int:
    cumulative = np.cumsum(proportions)
    return int(min(np.searchsorted(cumulative, choice, side="right"), len(proportions) - 1))


def generate(cfg) -> TerrainGrid:
    """The tile grid of config group `cfg` (an env's `terrain`). With `curriculum`, column j's type is
    the one whose share of `proportions` holds j / cols and row i has difficulty i / rows (the
    reference's curriculum grid); without, every tile draws its type by the proportions and its
    difficulty by `random_difficulty` (U(0, 1), or one of DIFFICULTY_LEVELS)."""
    if cfg.random_difficulty not in RANDOM_DIFFICULTIES:
        raise UserError(f"terrain.random_difficulty is one of {', '.join(RANDOM_DIFFICULTIES)}, not {cfg.random_difficulty!r}")
    rng = np.random.default_rng(cfg.seed)
    rows, cols, hs = int(cfg.num_rows), int(cfg.num_cols), cfg.horizontal_scale
    n = int(round(cfg.tile_size / hs))
    border = int(round(cfg.border_size / hs))
    heights = np.zeros((2 * border + rows * n, 2 * border + cols * n))
    types = np.zeros((rows, cols), dtype=int)
    difficulty = np.zeros((rows, cols))
    props = np.asarray(cfg.proportions, dtype=float)
    props = props / props.sum()
    for i in range(rows):
        for j in range(cols):
            if cfg.curriculum:
                types[i, j] = _choice_index(j / cols + 1e-3, props)
                difficulty[i, j] = i / rows
            else:
                types[i, j] = rng.choice(len(props), p=props)
                difficulty[i, j] = (rng.uniform(0.0, 1.0) if cfg.random_difficulty == "uniform"
                                    else rng.choice(DIFFICULTY_LEVELS))
            tile = _tile_heights(TILE_TYPES[types[i, j]], difficulty[i, j], cfg, rng)
            heights[border + i * n:border + (i + 1) * n, border + j * n:border + (j + 1) * n] = tile
    heights = np.round(heights / cfg.vertical_scale) * cfg.vertical_scale

    length_x, length_y = heights.shape[0] * hs, heights.shape[1] * hs
    origins = np.zeros((rows, cols, 3))
    half = int(round(1.0 / hs))
    for i in range(rows):
        for j in range(cols):
            cx, cy = border + i * n + n // 2, border + j * n + n // 2
            origins[i, j] = (cx * hs - length_x / 2, cy * hs - length_y / 2,
                             heights[cx - half:cx + half, cy - half:cy + half].max())
    return TerrainGrid(heights, hs, cfg.tile_size, cfg.border_size, types, difficulty, origins)


def piece_edges(samples: int, first: int, last: int, step: int) -> list[int]:
    """Sample indices where neighbouring heightfield pieces meet (each piece holds both of its edge
    samples, so neighbours share them): every `step` from `first` to `last` (tile edges), then
    `last`, and the border before `first` and after `last` cut into equal pieces of at most `step`."""
    inner = range(first, last + 1, step)
    before = np.linspace(0, first, -(-first // step) + 1)
    after = np.linspace(last, samples - 1, -(-(samples - 1 - last) // step) + 1)
    return sorted({int(round(e)) for e in (*before, *inner, *after)})


def add_terrain(spec: mujoco.MjSpec, grid: TerrainGrid, mesh_type: str, friction: list[float],
                boxes_cell: float = 0.2, piece_size: float = HEIGHTFIELD_PIECE) -> None:
    """The grid as heightfield geoms "ground_<i>_<j>", pieces of whole tiles at most `piece_size`
    on a side and of the border (`heightfield`), or as a plane "ground" at its lowest point under
    one box per run of equal height (`boxes`)."""
    h, hs = grid.heights, grid.horizontal_scale
    lx, ly = grid.length
    low = float(h.min())
    common = {"friction": friction, "condim": 3, "rgba": [0.35, 0.4, 0.45, 1]}
    if mesh_type == "heightfield":
        tile = int(round(grid.tile_size / hs))
        step = tile * max(int(piece_size // grid.tile_size), 1)
        border = int(round(grid.border_size / hs))
        rows, cols = grid.tile_types.shape
        xs = piece_edges(h.shape[0], border, border + rows * tile, step)
        ys = piece_edges(h.shape[1], border, border + cols * tile, step)
        for a, (x0, x1) in enumerate(zip(xs[:-1], xs[1:])):
            for b, (y0, y1) in enumerate(zip(ys[:-1], ys[1:])):
                piece = h[x0:x1 + 1, y0:y1 + 1]
                # MuJoCo rescales heightfield data to [0, 1]: each piece keeps its heights by its own range
                base, span = float(piece.min()), max(float(piece.max() - piece.min()), 1e-3)
                spec.add_hfield(name=f"terrain_{a}_{b}", size=[(x1 - x0) * hs / 2, (y1 - y0) * hs / 2, span, 0.5],
                                nrow=y1 - y0 + 1, ncol=x1 - x0 + 1,
                                userdata=((piece - base) / span).T.ravel().tolist())  # MuJoCo's rows run along y
                spec.worldbody.add_geom(name=f"{GROUND}_{a}_{b}", type=mujoco.mjtGeom.mjGEOM_HFIELD,
                                        hfieldname=f"terrain_{a}_{b}",
                                        pos=[(x0 + x1) / 2 * hs - lx / 2, (y0 + y1) / 2 * hs - ly / 2, base], **common)
        return
    if mesh_type != "boxes":
        raise ValueError(f"terrain mesh_type is one of {', '.join(MESH_TYPES)}, not {mesh_type!r}")
    floor = low - 0.05  # every box is at least 5 cm thick: thinner ones let feet tunnel through
    spec.worldbody.add_geom(name=GROUND, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05],
                            pos=[0, 0, floor], **common)
    step = max(int(round(boxes_cell / hs)), 1)
    nx, ny = h.shape[0] // step, h.shape[1] // step
    coarse = h[:nx * step, :ny * step].reshape(nx, step, ny, step).max(axis=(1, 3))
    cell = step * hs
    # greedy rectangles of equal height: a flat tile or border is a handful of boxes, not a row each
    used = np.zeros_like(coarse, dtype=bool)
    for i in range(nx):
        for j in range(ny):
            if used[i, j]:
                continue
            top = coarse[i, j]
            k = j
            while k + 1 < ny and not used[i, k + 1] and coarse[i, k + 1] == top:
                k += 1
            m = i
            while m + 1 < nx and not used[m + 1, j:k + 1].any() and (coarse[m + 1, j:k + 1] == top).all():
                m += 1
            used[i:m + 1, j:k + 1] = True
            half_z = (float(top) - floor) / 2
            spec.worldbody.add_geom(
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[(m - i + 1) * cell / 2, (k - j + 1) * cell / 2, half_z],
                pos=[(i + m + 1) * cell / 2 - lx / 2, (j + k + 1) * cell / 2 - ly / 2, floor + half_z],
                **common,
            )
