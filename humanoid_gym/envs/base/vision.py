"""Ego-centric vision groups of a LeggedRobot (`cfg.vision`): what the head camera sees, as extra
observation groups beside "policy" and "critic".

    rgb            (n, 3, h, w)   colours in [0, 1]
    depth          (n, 1, h, w)   planar depth / max_depth, clipped to [0, 1]; 1 = nothing nearer
    segmentation   (n, 1, h, w)   object class per pixel (sim/cameras.segment_classes), as float
    points         (n, 3 k)       k = num_points pixels on a fixed grid, back-projected from depth, in
                                  the robot's heading frame with the root as origin: x, y, z per point

Images are (channels, height, width), the layout rsl_rl's CNNModel takes; points are flat so an MLP
takes them. Everything is computed inside the env step, after resets, so a captured step graph
renders too, and a step's images show the state its other observations describe.
"""

from __future__ import annotations

import numpy as np
import torch

from humanoid_gym.envs.base.vision_groups import VISION_GROUPS
from humanoid_gym.sim.cameras import BatchCameras, segment_classes
from humanoid_gym.sim.scene import HEAD_CAMERA
from humanoid_gym.utils.errors import UserError


def check_vision_cfg(cfg) -> list[str]:
    """The groups `cfg.vision` switches on, or a UserError naming what is wrong."""
    v = cfg.vision
    groups = list(v.groups)
    unknown = [g for g in groups if g not in VISION_GROUPS]
    if unknown:
        raise UserError(f"vision.groups: unknown {', '.join(map(repr, unknown))}; known: {', '.join(VISION_GROUPS)}")
    if len(set(groups)) != len(groups):
        raise UserError(f"vision.groups names a group twice: {groups}")
    if groups and not cfg.asset.head_camera:
        raise UserError(f"vision.groups {groups}, but robot '{cfg.asset.name}' has no asset.head_camera")
    if groups and (int(v.width) < 1 or int(v.height) < 1):
        raise UserError(f"vision.width and vision.height must be at least 1 (got {v.width} x {v.height})")
    if "points" in groups and not 1 <= int(v.num_points) <= int(v.width) * int(v.height):
        raise UserError(f"vision.num_points must be 1 .. width x height = {int(v.width) * int(v.height)} (got {v.num_points})")
    if groups and not float(v.max_depth) > 0:
        raise UserError(f"vision.max_depth must be positive (got {v.max_depth})")
    return groups


class VisionObservations:
    """The head camera's groups for `env`; `update()` in the step, `groups()` for get_observations."""

    def __init__(self, env, groups: list[str]) -> None:
        v, sim, dev = env.cfg.vision, env.sim, env.device
        self.env, self.group_names = env, groups
        self.max_depth = float(v.max_depth)
        self.cameras = BatchCameras(
            sim,
            HEAD_CAMERA,
            v.width,
            v.height,
            rgb="rgb" in groups,
            depth="depth" in groups or "points" in groups,
            segmentation="segmentation" in groups,
            use_textures=v.textures,
        )
        n, h, w = env.num_envs, self.cameras.height, self.cameras.width
        classes, self.class_names = segment_classes(sim.mj_model, env.root_body)
        self.geom_class = torch.as_tensor(classes, dtype=torch.float, device=dev)
        self.buffers: dict[str, torch.Tensor] = {}
        for group, channels in (("rgb", 3), ("depth", 1), ("segmentation", 1)):
            if group in groups:
                self.buffers[group] = torch.zeros(n, channels, h, w, device=dev)
        if "points" in groups:
            k = int(v.num_points)
            # a fixed, evenly spread subset of the pixels: the cloud has the same size every step
            self.point_pixels = torch.linspace(0, h * w - 1, k, device=dev).round().long()
            rays = self.cameras.rays.reshape(-1, 3)[self.point_pixels].to(dev)
            self.point_rays = rays / -rays[:, 2:3]  # scaled to unit depth along the optical axis
            self.buffers["points"] = torch.zeros(n, 3 * k, device=dev)

    def update(self) -> None:
        cams = self.cameras
        cams.render()
        b = self.buffers
        if "rgb" in b:
            b["rgb"].copy_(cams.rgb.permute(0, 3, 1, 2))
        if "depth" in b or "points" in b:
            # a ray that hits nothing, or hits beyond range, reads as max_depth
            depth = torch.where(cams.depth > 0, cams.depth, self.max_depth).clamp(max=self.max_depth)
            if "depth" in b:
                b["depth"].copy_((depth / self.max_depth)[:, None])
            if "points" in b:
                b["points"].copy_(self._points(depth).flatten(1))
        if "segmentation" in b:
            seen = cams.geom.long()
            classes = torch.where(seen >= 0, self.geom_class[seen.clamp(min=0)], 0.0)
            b["segmentation"].copy_(classes[:, None])

    def _points(self, depth: torch.Tensor) -> torch.Tensor:
        """(n, k, 3) the sampled pixels' points, root-relative, in the heading frame."""
        env = self.env
        z = depth.flatten(1)[:, self.point_pixels]  # planar depth of each sampled pixel
        pos, rot = self.cameras.pose()
        in_camera = self.point_rays[None] * z[..., None]
        in_world = pos[:, None] + torch.einsum("nij,nkj->nki", rot, in_camera)
        return env.to_heading(in_world - env.root_pos[:, None])

    def groups(self) -> dict[str, torch.Tensor]:
        """Copies: a replayed step graph overwrites the buffers."""
        return {name: buf.clone() for name, buf in self.buffers.items()}

    def view(self, world: int = 0) -> np.ndarray | None:
        """World `world`'s camera image for a video, (h, w, 3) uint8: rgb, else depth as grey
        (near = dark); None when neither group is on."""
        if "rgb" in self.buffers:
            image = self.buffers["rgb"][world]
        elif "depth" in self.buffers:
            image = self.buffers["depth"][world].expand(3, -1, -1)
        else:
            return None
        return (image.permute(1, 2, 0).clamp(0, 1) * 255).round().to(torch.uint8).cpu().numpy()
