"""A non-editable install (`pip install .`, a wheel) carries the robot models and the shipped skills
and trains from any working folder."""

import os
import subprocess
import sys
import zipfile

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", ROOT, "--no-deps", "--no-build-isolation", "-q",
                    "-w", str(out)], check=True, cwd=ROOT)
    (path,) = out.glob("humanoid_gym-*.whl")
    return path


def test_wheel_holds_the_robot_models_and_shipped_skills(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    robots = os.listdir(os.path.join(ROOT, "resources", "robots"))
    assert robots
    for robot in robots:
        assert f"humanoid_gym/resources/robots/{robot}/{robot}.xml" in names
    shipped = {f for f in os.listdir(os.path.join(ROOT, "resources", "checkpoints", "h1")) if f.endswith(".pt")}
    assert shipped and {f"humanoid_gym/resources/checkpoints/h1/{f}" for f in shipped} <= names
    entry_points = zipfile.ZipFile(wheel).read(
        next(n for n in names if n.endswith("entry_points.txt"))).decode()
    assert "humanoid-train = humanoid_gym.scripts.train:main" in entry_points


def test_installed_wheel_trains_outside_the_checkout(wheel, tmp_path):
    site = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(site), str(wheel)],
                   check=True)
    work = tmp_path / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("HUMANOID_GYM_LOGS", "PYTHONPATH")}
    env["PYTHONPATH"] = str(site)  # the installed copy only: the checkout is not importable from here
    done = subprocess.run(
        [sys.executable, "-m", "humanoid_gym.scripts.train", "--task=h1_reaching", "--num_envs=2",
         "--max_iterations=1", "--device=cpu", "--headless"],
        cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert "--headless is accepted for legged_gym's scripts and changes nothing" in done.stdout  # said, once
    (run,) = (work / "logs" / "h1_reaching").iterdir()  # the working folder's logs/, not site-packages
    assert (run / "model_0.pt").is_file()
    config = (run / "config.yaml").read_text()
    assert "humanoid_gym/resources/robots/h1/h1.xml" in config
    assert not (site / "logs").exists()
