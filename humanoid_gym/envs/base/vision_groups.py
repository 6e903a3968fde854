"""The head camera's observation groups by name, without torch: a --vision flag is checked before
the seconds that torch, warp and mujoco take to load (envs/base/vision.py renders them)."""

from __future__ import annotations

from humanoid_gym.utils.errors import UserError

VISION_GROUPS = ("rgb", "depth", "segmentation", "points")
IMAGE_GROUPS = ("rgb", "depth", "segmentation")


def parse_groups(flag: str | None) -> list[str] | None:
    """A --vision flag (comma-separated groups, or none) -> the groups; None when not given."""
    if flag is None:
        return None
    groups = [g.strip() for g in flag.split(",") if g.strip() and g.strip() != "none"]
    unknown = [g for g in groups if g not in VISION_GROUPS]
    if unknown:
        raise UserError(f"--vision: unknown group(s) {', '.join(unknown)}; known: {', '.join(VISION_GROUPS)}, none")
    return groups
