"""humanoid_gym: SkillBlender and SkillBench for humanoids on MuJoCo Warp."""

import os

ROOT_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESOURCES_DIR = os.path.join(ROOT_DIR, "resources")


# Run output goes here; HUMANOID_GYM_LOGS moves it (read at call time so tests can redirect it).
def logs_dir() -> str:
    return os.environ.get("HUMANOID_GYM_LOGS", os.path.join(ROOT_DIR, "logs"))
