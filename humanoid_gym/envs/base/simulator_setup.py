"""The scene and the batched simulator an env steps, built from its config (LeggedRobot's part):
robot model, terrain grid, task objects, then MuJoCo Warp or the C engine (sim/).
"""

from __future__ import annotations

import os

from humanoid_gym import project_path
from humanoid_gym.sim import build_scene, make_simulator
from humanoid_gym.sim import terrain as terrain_grid
from humanoid_gym.utils.errors import UserError


def build_simulator(cfg, device: str, add_objects, vision: bool = False):
    """(simulator of cfg.env.num_envs worlds, terrain grid or None); `add_objects(spec)` adds a
    task's objects to the MjSpec; `vision`: the env renders camera groups (MuJoCo Warp only)."""
    robot_file = project_path(cfg.asset.file)
    if not os.path.isfile(robot_file):
        raise UserError(f"robot model not found: {cfg.asset.file} (asset.file of the config)")
    if cfg.asset.variant not in ("project", "reference"):
        raise UserError(f"asset.variant is 'project' or 'reference', not {cfg.asset.variant!r}")
    grid = terrain_grid_of(cfg.terrain)
    mj_model = build_scene(
        robot_file,
        timestep=cfg.sim.dt,
        integrator=cfg.sim.integrator,
        cone=cfg.sim.cone,
        impratio=cfg.sim.impratio,
        iterations=cfg.sim.iterations,
        ls_iterations=cfg.sim.ls_iterations,
        ground_friction=cfg.terrain.friction,
        root_height=cfg.init_state.pos[2],
        add_objects=add_objects,
        variant=cfg.asset.variant,
        reference_foot_box=cfg.asset.reference_foot_box,
        head_camera=cfg.asset.head_camera,
        terrain=None if grid is None else (grid, cfg.terrain.mesh_type, cfg.terrain.boxes_cell),
        contact_force_sensor=cfg.sim.backend == "mujoco",
    )
    if vision and cfg.sim.backend != "warp":
        raise UserError("vision observations render with MuJoCo Warp: they need sim.backend 'warp'")
    sim = make_simulator(
        cfg.sim.backend,
        mj_model,
        int(cfg.env.num_envs),
        device,
        decimation=cfg.control.decimation,
        nconmax=cfg.sim.nconmax,
        njmax=cfg.sim.njmax,
        batched_fields=("geom_friction", "body_mass", "body_inertia"),
        use_graphs=cfg.sim.use_graphs,
        threads=cfg.sim.threads,
    )
    return sim, grid


def terrain_grid_of(t):
    """The tile grid cfg.terrain asks for (None: a plane), its numbers checked."""
    if t.mesh_type not in terrain_grid.MESH_TYPES:
        raise UserError(f"terrain.mesh_type is one of {', '.join(terrain_grid.MESH_TYPES)}, not {t.mesh_type!r}")
    if t.mesh_type == "plane":
        return None
    if len(t.proportions) != len(terrain_grid.TILE_TYPES) or min(t.proportions) < 0 or sum(t.proportions) <= 0:
        raise UserError(f"terrain.proportions needs {len(terrain_grid.TILE_TYPES)} non-negative shares "
                        f"({', '.join(terrain_grid.TILE_TYPES)}), got {t.proportions}")
    if int(t.num_rows) < 1 or int(t.num_cols) < 1:
        raise UserError(f"terrain.num_rows and num_cols must be at least 1 (got {t.num_rows} x {t.num_cols})")
    return terrain_grid.generate(t)
