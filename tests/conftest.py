import os

import pytest

# mujoco picks its GL backend when first imported, and test modules import it directly: without
# this, a module collected before any humanoid_gym.sim import would leave tests/test_render.py on GLFW
os.environ.setdefault("MUJOCO_GL", "egl")
# one torch thread, as a training run takes: the suite often runs beside training runs, where torch's
# default (every core) makes both several times slower
os.environ.setdefault("OMP_NUM_THREADS", "1")



@pytest.fixture(scope="session")
def h1_walking_env():
    """One small CPU env shared by the tests that only read it or reset it."""
    from types import SimpleNamespace

    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    cfg, _ = task_registry.get_cfgs("h1_walking")
    cfg.terrain.mesh_type = "plane"  # its tests read positions and frames against a flat floor at 0
    env, _ = task_registry.make_env("h1_walking", SimpleNamespace(num_envs=4, device="cpu", seed=0), cfg)
    return env


@pytest.fixture()
def logs_root(tmp_path, monkeypatch):
    root = tmp_path / "logs"
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(root))
    return root


@pytest.fixture(scope="session")
def skill_env():
    """`skill_env(task)`: a 4-world CPU env of any task, built once per session and shared; tests
    that change its state reset it."""
    from types import SimpleNamespace

    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.utils import task_registry

    cache = {}

    def get(task):
        if task not in cache:
            cache[task], _ = task_registry.make_env(task, SimpleNamespace(num_envs=4, device="cpu", seed=0))
        return cache[task]

    return get
