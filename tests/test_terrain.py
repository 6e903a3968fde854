"""Rough terrain (the reference's walking tiles), its curriculum, the command curriculum and the
evaluation terrain switch."""

import copy

import mujoco
import numpy as np
import pytest
import torch

import humanoid_gym.envs  # noqa: F401
from humanoid_gym.envs.base.terrain import TerrainLevels
from humanoid_gym.envs.skills.walking import WalkingCfg
from humanoid_gym.evaluation.protocol import apply_evaluation_overrides, terrain_label
from humanoid_gym.sim import terrain as T
from humanoid_gym.utils import task_registry
from humanoid_gym.utils.errors import UserError
from tests.helpers import ROBOTS

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default


def small_grid(cfg, rows=2, cols=7, proportions=(1, 1, 1, 1, 1, 1, 1)):
    cfg.terrain.num_rows, cfg.terrain.num_cols, cfg.terrain.border_size = rows, cols, 2.0
    cfg.terrain.proportions = list(proportions)
    return cfg


def test_reference_grid_layout_and_difficulty_scaling():
    cfg = WalkingCfg()
    t = cfg.terrain
    assert (t.num_rows, t.num_cols, t.tile_size, t.horizontal_scale, t.vertical_scale) == (20, 20, 8.0, 0.1, 0.005)
    grid = T.generate(t)
    names = [T.TILE_TYPES[k] for k in grid.tile_types[0]]
    # plane 0.2, obstacles 0.2, uniform 0.4, slopes up / down 0.1 each, over 20 columns
    assert names == ["plane"] * 4 + ["obstacles"] * 4 + ["uniform"] * 8 + ["slope_up"] * 2 + ["slope_down"] * 2
    assert np.allclose(grid.difficulty[:, 0], np.arange(20) / 20)
    n, b = 80, 250  # cells per tile, border cells

    def tile(i, j):
        return grid.heights[b + i * n:b + (i + 1) * n, b + j * n:b + (j + 1) * n]

    d = 19 / 20
    assert np.abs(tile(19, 0)).max() == 0
    assert np.abs(tile(19, 4)).max() == pytest.approx(0.04 * d, abs=0.005)
    assert 0.8 * 0.07 * d < np.abs(tile(19, 8)).max() <= 0.07 * d + 1e-9
    assert tile(19, 16).max() == pytest.approx(0.15 * d * 3.5, abs=0.01)  # rise to the 1 m platform
    assert tile(19, 18).min() == pytest.approx(-0.15 * d * 3.5, abs=0.01)
    assert np.abs(tile(0, 8)).max() == 0  # difficulty 0: every tile flat
    assert np.allclose(np.round(grid.heights / 0.005), grid.heights / 0.005)
    # tile centres: slope-up tiles spawn on their top, slope-down ones in their pit (the highest
    # ground within 1 m, as the reference)
    assert grid.origins[19, 16, 2] > 0.45 and grid.origins[19, 18, 2] < -0.4


@pytest.mark.parametrize("mesh_type", ["heightfield", "boxes"])
def test_robot_stands_on_every_tile_type(mesh_type):
    cfg, _ = task_registry.get_cfgs("h1_walking")
    small_grid(cfg)
    cfg.terrain.mesh_type = mesh_type
    cfg.env.num_envs = 7  # one env per column: plane, obstacles, uniform, slopes, stairs
    cfg.domain_rand.push_robots = False
    env, _ = task_registry.make_env("h1_walking", None, cfg)
    assert env.terrain.types.tolist() == list(range(7))
    env.terrain.levels[:] = 1  # the harder row (difficulty 0.5)
    env.terrain.env_origins[:] = env.terrain.origins[1]
    env.reset_envs(torch.ones(7, dtype=torch.bool))
    origin = env.terrain.env_origins.clone()
    assert (env.root_pos[:, :2] - origin[:, :2]).abs().max() <= cfg.terrain.spawn_xy_noise + 1e-5
    bad, falls = 0, 0
    for _ in range(30):
        _, _, dones, extras = env.step(torch.zeros(7, env.num_actions))
        bad += int(extras["log"]["Sim/bad_world_resets"])
        falls += int(dones.sum())
    assert bad == 0 and falls == 0
    height = env.root_pos[:, 2] - origin[:, 2]
    assert (height > 0.75).all() and (height < 1.1).all(), height


def test_terrain_curriculum_moves_up_on_walking_far_and_down_on_falling_short():
    class Cfg:
        curriculum, max_init_terrain_level, tile_size, respawn = True, 1, 8.0, "random_tile"

    origins = torch.arange(5 * 3 * 3, dtype=torch.float).reshape(5, 3, 3)
    levels = TerrainLevels(origins, Cfg, num_envs=6, device=torch.device("cpu"))
    assert levels.types.tolist() == [0, 0, 1, 1, 2, 2] and levels.levels.max() <= 1
    levels.levels[:] = torch.tensor([2, 2, 2, 2, 0, 4])
    walked = torch.tensor([4.5, 1.0, 1.0, 3.0, 0.0, 5.0])
    expected = torch.tensor([6.0, 2.0, 0.5, 2.0, 2.0, 0.0])  # half the commanded distance
    mask = torch.tensor([True, True, True, False, True, True])
    levels.update(mask, walked, expected)
    assert levels.levels[:5].tolist() == [3, 1, 2, 2, 0]  # up (far beats short), down, stay, not reset, floor
    assert 0 <= levels.levels[5] < 5  # past the last row: a random row
    assert torch.equal(levels.env_origins[mask], origins[levels.levels, levels.types][mask])


def test_command_curriculum_widens_forward_range_and_g1_yaw_clip():
    g1, _ = task_registry.get_cfgs("g1_walking")
    assert g1.commands.ranges.lin_vel_x == [-0.5, 1.0] and g1.commands.heading_yaw_clip == [-1.0, 1.0]
    cfg, _ = task_registry.get_cfgs("h1_walking")
    cfg.terrain.mesh_type = "plane"
    cfg.env.num_envs = 4
    env, _ = task_registry.make_env("h1_walking", None, cfg)
    all_envs = torch.ones(4, dtype=torch.bool)

    def episode_end(tracking: float, rng: list[float]):
        env.lin_vel_x_range[:] = torch.tensor(rng)
        env.episode_sums["tracking_lin_vel"][:] = tracking * env.max_episode_length * env.reward_scales["tracking_lin_vel"]
        env.global_steps.fill_(3 * env.max_episode_length)
        env.extras["log"] = {}
        env._update_curricula(all_envs)
        return env.lin_vel_x_range.tolist()

    assert episode_end(0.9, [-0.5, 0.5]) == [-1.0, 1.0]  # tracked well: +-0.5 m/s, up to +-1
    assert episode_end(0.5, [-0.5, 0.5]) == [-0.5, 0.5]  # tracked badly: unchanged
    assert episode_end(0.9, [-1.0, 2.0]) == [-1.0, 2.0]  # H1's 2 m/s start is not cut
    env.cfg.commands.curriculum_clips = True
    assert episode_end(0.9, [-1.0, 2.0]) == [-1.0, 1.0]  # ... unless clipped as the reference
    commands = [env.commands[:, 0].clone()]
    env._resample_commands(all_envs)
    assert (env.commands[:, 0].abs() <= 1.0).all() and not torch.equal(commands[0], env.commands[:, 0])


def test_walking_trains_on_rough_terrain_tasks_stay_flat():
    for robot in ROBOTS:
        walking, _ = task_registry.get_cfgs(f"{robot}_walking")
        assert walking.terrain.mesh_type == "heightfield" and walking.terrain.curriculum
        for other in ("reaching", "squatting", "stepping", "farreach", "boxpush"):
            assert task_registry.get_cfgs(f"{robot}_{other}")[0].terrain.mesh_type == "plane"


@pytest.mark.parametrize("protocol", ["paper", "strict"])
def test_evaluation_terrain_switch(protocol):
    walking, _ = task_registry.get_cfgs("h1_walking")
    rough = copy.deepcopy(walking)
    apply_evaluation_overrides(rough, protocol)
    assert (rough.terrain.mesh_type, rough.terrain.num_rows, rough.terrain.num_cols) == ("heightfield", 5, 5)
    assert not rough.terrain.curriculum and terrain_label(rough) == "rough 5x5"
    # as the reference: difficulty U(0, 1) (its XBotTerrain), each world on one tile throughout
    assert (rough.terrain.random_difficulty, rough.terrain.respawn) == ("uniform", "same_tile")
    flat = copy.deepcopy(walking)
    apply_evaluation_overrides(flat, protocol, terrain="flat")
    assert flat.terrain.mesh_type == "plane" and terrain_label(flat) == "flat"
    task, _ = task_registry.get_cfgs("h1_boxpush")
    apply_evaluation_overrides(task, protocol)
    assert terrain_label(task) == "flat"


def test_random_difficulty_is_uniform_or_the_three_levels():
    cfg = small_grid(WalkingCfg(), rows=6, cols=6)
    cfg.terrain.curriculum = False
    uniform = T.generate(cfg.terrain).difficulty
    assert len(np.unique(uniform)) == 36 and 0 <= uniform.min() and uniform.max() < 1
    cfg.terrain.random_difficulty = "levels"
    assert set(np.unique(T.generate(cfg.terrain).difficulty)) <= {0.5, 0.75, 0.9}
    cfg.terrain.random_difficulty = "gaussian"
    with pytest.raises(UserError, match="terrain.random_difficulty is one of uniform, levels"):
        T.generate(cfg.terrain)


def test_without_the_curriculum_a_world_keeps_its_tile_or_draws_a_new_one():
    t = WalkingCfg().terrain
    t.curriculum = False
    origins = torch.arange(5 * 5 * 3, dtype=torch.float).reshape(5, 5, 3)
    walked, expected, everyone = torch.zeros(64), torch.zeros(64), torch.ones(64, dtype=torch.bool)
    t.respawn = "same_tile"
    same = TerrainLevels(origins, t, 64, torch.device("cpu"))
    assert same.levels.max() == 4  # any row to start with, as the reference without a curriculum
    before = same.env_origins.clone()
    for _ in range(5):
        same.update(everyone, walked, expected)
    torch.testing.assert_close(same.env_origins, before)
    t.respawn = "random_tile"
    moving = TerrainLevels(origins, t, 64, torch.device("cpu"))
    before = moving.env_origins.clone()
    moving.update(everyone, walked, expected)
    assert (moving.env_origins != before).any(dim=1).sum() > 32
    t.respawn = "teleport"
    with pytest.raises(UserError, match="terrain.respawn is one of random_tile, same_tile"):
        TerrainLevels(origins, t, 4, torch.device("cpu"))


def test_bad_terrain_config_is_one_user_error():
    cfg, _ = task_registry.get_cfgs("h1_walking")
    cfg.terrain.mesh_type = "trimesh"
    with pytest.raises(UserError, match="terrain.mesh_type is one of plane, heightfield, boxes"):
        task_registry.make_env("h1_walking", None, cfg)
    cfg.terrain.mesh_type, cfg.terrain.proportions = "heightfield", [1.0, 0.0]
    with pytest.raises(UserError, match="terrain.proportions"):
        task_registry.make_env("h1_walking", None, cfg)


@pytest.mark.parametrize("task", ["g1_walking", "h1_2_walking"])
def test_random_actions_on_the_rough_grid_make_no_bogus_contacts(task):
    """The heightfield blow-up (docs/architecture.md): 32 worlds x 2 s of random targets over the whole action
    clip on the task's 20 x 20 grid. With the grid as one heightfield G1 and H1-2 lost 4 and 15
    worlds per 1,000 world-seconds, each after a contact metres deep, and such contacts came in most
    worlds within 2 s: this test failed for both (-21 m, -31 m). 128 world-seconds cannot show a
    rate under 1 per 1,000 by counting failures, so it asserts that their precursor never comes (no
    contact deeper than 0.5 m, twice a foot's length), and that no world goes bad."""
    cfg, _ = task_registry.get_cfgs(task)
    cfg.env.num_envs = 32
    env, _ = task_registry.make_env(task, None, cfg)  # seeded with the task's PPO seed
    torch.manual_seed(0)
    clip = cfg.normalization.clip_actions
    deepest, bad = np.inf, 0
    for _ in range(200):
        env.step(clip * (2 * torch.rand(env.num_envs, env.num_actions) - 1))
        deepest = min(deepest, float(env.sim.deepest_contact().min()))
        bad += int(env.bad_world_count)
    assert deepest > -0.5 and bad == 0, f"deepest contact {deepest:.2f} m, {bad} bad worlds"


def test_heightfield_pieces_hold_the_height_map_edge_to_edge():
    """Pieces of at most 16 m along tile edges (docs/architecture.md, the heightfield blow-up): together they hold
    every sample at its height and place, neighbours sharing their edge samples."""
    cfg = small_grid(WalkingCfg(), rows=3, cols=5)
    grid = T.generate(cfg.terrain)
    spec = mujoco.MjSpec()
    T.add_terrain(spec, grid, "heightfield", [1.0, 0.005, 0.0001])
    m = spec.compile()
    h, hs = grid.heights, grid.horizontal_scale
    lx, ly = grid.length
    seen = np.zeros(h.shape, dtype=int)
    for g in range(m.ngeom):
        k = m.geom_dataid[g]
        ncol, nrow = m.hfield_ncol[k], m.hfield_nrow[k]
        sx, sy, sz = m.hfield_size[k][:3]
        assert 2 * max(sx, sy) <= T.HEIGHTFIELD_PIECE + 1e-9
        x0 = round((m.geom_pos[g][0] - sx + lx / 2) / hs)
        y0 = round((m.geom_pos[g][1] - sy + ly / 2) / hs)
        assert np.isclose(2 * sx, (ncol - 1) * hs) and np.isclose(2 * sy, (nrow - 1) * hs)
        data = m.hfield_data[m.hfield_adr[k]:m.hfield_adr[k] + nrow * ncol].reshape(nrow, ncol).T
        assert np.allclose(m.geom_pos[g][2] + data * sz, h[x0:x0 + ncol, y0:y0 + nrow], atol=1e-6)
        seen[x0:x0 + ncol, y0:y0 + nrow] += 1
    assert seen.min() >= 1 and seen.max() <= 4  # edge samples in two pieces, corners in four
