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


@pytest.fixture(scope="session")
def trained(tmp_path_factory):
    """A logs folder holding one 1-iteration h1_walking run (2 CPU worlds); tests copy it (run_copy)
    before breaking it."""
    from humanoid_gym.scripts.train import train
    from humanoid_gym.utils.cli import get_args

    logs = tmp_path_factory.mktemp("trained") / "logs"
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("HUMANOID_GYM_LOGS", str(logs))
        run = train(get_args(argv=["--task=h1_walking", "--max_iterations=1", "--device=cpu", "--num_envs=2"]))
    return logs, run


@pytest.fixture()
def run_copy(trained, tmp_path, monkeypatch):
    """A private copy of the trained logs folder, as HUMANOID_GYM_LOGS; returns the run folder."""
    import shutil

    logs, run = trained
    shutil.copytree(logs, tmp_path / "logs")
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(tmp_path / "logs"))
    return str(tmp_path / "logs" / "h1_walking" / os.path.basename(run))
