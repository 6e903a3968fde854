"""humanoid_gym: SkillBlender and SkillBench for humanoids on MuJoCo Warp."""

import os

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
# Paths in configs and saved runs are relative to this folder: the project checkout, or site-packages
# for a wheel install.
ROOT_DIR = os.path.dirname(PACKAGE_DIR)
# A checkout (or `pip install -e .`) keeps the robot models and shipped skills in <checkout>/resources/;
# a wheel carries the same files as package data in humanoid_gym/resources/ (setup.py).
IS_CHECKOUT = os.path.isdir(os.path.join(ROOT_DIR, "resources", "robots"))
RESOURCES_DIR = os.path.join(ROOT_DIR if IS_CHECKOUT else PACKAGE_DIR, "resources")
HUMANOID_GYM_ROOT_DIR = ROOT_DIR  # legged_gym's name (its scripts build paths from it)


# Run output goes here; HUMANOID_GYM_LOGS moves it (read at call time so tests can redirect it). A wheel
# install writes to ./logs of the working folder, never into site-packages.
def logs_dir() -> str:
    default = os.path.join(ROOT_DIR, "logs") if IS_CHECKOUT else os.path.join(os.getcwd(), "logs")
    return os.environ.get("HUMANOID_GYM_LOGS") or default  # set but empty: the default, not ./<task>/


def project_path(path: str) -> str:
    """A path a config or a saved run names, made absolute. Run folders store project files relative to
    the project root; a path under resources/ that is not there (a run made in a checkout, read by a
    wheel install, or an absolute path from where the project used to be) is found in RESOURCES_DIR."""
    if not path:
        return path
    full = path if os.path.isabs(path) else os.path.join(ROOT_DIR, path)
    marker = f"resources{os.sep}"
    if not os.path.exists(full) and marker in path:
        moved = os.path.join(RESOURCES_DIR, path.rsplit(marker, 1)[1])
        if os.path.exists(moved):
            return moved
    return full
