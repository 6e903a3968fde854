"""The contact model of held objects: a package squeezed between two boxes stays where it is held,
and one standing on the ground does not sink into it (lab/contact_squeeze.py prints the table of
the models tried). The scene takes the config classes' cone, impratio and package friction."""

import math
from types import SimpleNamespace

import pytest
import torch

from humanoid_gym.utils import task_registry
from lab.contact_squeeze import project_model, squeeze, stand


@pytest.mark.parametrize("task", ["h1_packagelift", "h1_packagecarry", "h1_boxtransfer"])
def test_a_held_object_squeezed_at_30_newtons_holds_without_sinking_into_the_hands(task):
    env_cfg, _ = task_registry.get_cfgs(task)
    model = project_model(env_cfg.box)
    depth, creep = squeeze(model, force=30.0)
    assert depth < 0.005, f"the boxes sink {1e3 * depth:.1f} mm into the object"
    assert creep < 0.001, f"the held object creeps down at {1e3 * creep:.2f} mm/s"
    assert stand(model) < 0.005
    # MuJoCo's contact defaults, averaged with the hands' (the reference's model) are what this
    # guards against: the boxes 50 mm inside the package
    assert squeeze((5.0, "pyramidal", 1.0, 0, None))[0] > 0.02


def _package_world(backend: str):
    cfg, _ = task_registry.get_cfgs("h1_packagelift")
    cfg.sim.backend = backend
    cfg.domain_rand.push_robots = False
    cfg.noise.add_noise = False
    env, _ = task_registry.make_env("h1_packagelift", SimpleNamespace(num_envs=4, device="cpu", seed=2), cfg)
    return env


@pytest.mark.parametrize("backend", ["mujoco", pytest.param("warp", marks=pytest.mark.slow)])
def test_a_package_standing_in_front_of_the_robot_neither_sinks_nor_tips(backend):
    env = _package_world(backend)
    env.reset_envs(torch.ones(env.num_envs, dtype=torch.bool))
    half_height = env.cfg.box.size[2] / 2
    zeros = torch.zeros(env.num_envs, env.num_actions)
    for _ in range(int(1.0 / env.dt)):  # the default pose held for 1 s, the package untouched
        env.step(zeros)
    sink = half_height - env.box_pos[:, 2]  # (a wrist that touches it may lift it a little: not sinking)
    assert (sink < 0.005).all(), f"package centres {env.box_pos[:, 2].tolist()} (half height {half_height})"
    w = env.sim.qpos[:, env.box_qadr + 3].abs()  # upright: within 5 degrees of its spawn orientation (yaw 0)
    assert (w > math.cos(math.radians(5) / 2)).all(), f"package quaternion w {w.tolist()}"


def test_a_randomised_package_mass_scales_its_inertia():
    env = _package_world("mujoco")
    body, model = env.box_body, env.sim.mj_model
    per_kg = torch.as_tensor(model.body_inertia[body], dtype=torch.float) / float(model.body_mass[body])
    mass = env.sim.body_mass[:, body]
    assert mass.min() < 0.9 * mass.max()  # the worlds' masses differ (U(0.1, 2.0) kg)
    torch.testing.assert_close(env.sim.body_inertia[:, body], per_kg[None] * mass[:, None])
