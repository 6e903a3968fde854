"""asset.variant = "reference": the reference implementation's dynamics, stable at its physics step."""

import pytest
import torch

from humanoid_gym.envs.base.base_config import update_from_dict
from humanoid_gym.envs.robots.robot import REFERENCE_DYNAMICS
from humanoid_gym.utils.errors import UserError
from tests.helpers import ROBOTS

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default


def _env(task, variant_values, num_envs=8):
    from types import SimpleNamespace

    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    cfg, _ = task_registry.get_cfgs(task)
    update_from_dict(cfg, variant_values)
    cfg.terrain.mesh_type = "plane"  # the physics step's stability, on the ground the variants were sized on
    env, _ = task_registry.make_env(task, SimpleNamespace(num_envs=num_envs, device="cpu", seed=0), cfg)
    return env


@pytest.mark.parametrize("robot", ROBOTS)
def test_reference_variant_is_stable_under_random_actions_at_its_physics_step(robot):
    env = _env(f"{robot}_walking", REFERENCE_DYNAMICS)
    m = env.sim.mj_model
    assert m.dof_armature.max() == 0.0 and env.dt == pytest.approx(0.01)  # the paper's 100 Hz policy
    pelvis_geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == env.root_body]
    assert all(m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0 for g in pelvis_geoms)
    if robot == "h1":  # the published keel: 0.30 m long, 3 cm wide, sole at -0.070
        feet = [g for g in range(m.ngeom) if m.geom_bodyid[g] in env.foot_bodies.tolist() and m.geom_contype[g]]
        assert [m.geom_size[g].tolist() for g in feet] == [pytest.approx([0.15, 0.015, 0.01])] * 2
    torch.manual_seed(1)
    clip, bad = env.cfg.normalization.clip_actions, 0
    for _ in range(300):  # 3 s of random joint targets across the whole action clip
        env.step(clip * (2 * torch.rand(env.num_envs, env.num_actions) - 1))
        bad += int(env.bad_world_count)
        assert torch.isfinite(env.sim.qpos).all()
    assert bad == 0


def test_an_unknown_variant_is_one_clear_error():
    with pytest.raises(UserError, match="asset.variant is 'project' or 'reference'"):
        _env("h1_walking", {"asset": {"variant": "urdf"}}, num_envs=1)
