"""humanoid_gym: SkillBlender and SkillBench for humanoids on MuJoCo Warp."""

import os

ROOT_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESOURCES_DIR = os.path.join(ROOT_DIR, "resources")


# Run output goes here; HUMANOID_GYM_LOGS moves it (read at call time so tests can redirect it).
def logs_dir() -> str:
    return os.environ.get("HUMANOID_GYM_LOGS", os.path.join(ROOT_DIR, "logs"))


def project_path(path: str) -> str:
    """A path a config or a saved run names, made absolute. Run folders store project files relative to
    the project root; an absolute path from where the project used to be is found under resources/ here."""
    if not path:
        return path
    if not os.path.isabs(path):
        return os.path.join(ROOT_DIR, path)
    if not os.path.exists(path) and f"{os.sep}resources{os.sep}" in path:
        moved = os.path.join(RESOURCES_DIR, path.rsplit(f"{os.sep}resources{os.sep}", 1)[1])
        if os.path.exists(moved):
            return moved
    return path
