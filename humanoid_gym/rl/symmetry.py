"""rsl_rl's symmetry augmentation for these envs (PPO's `symmetry_cfg`, switched on by a PPO config's
`symmetry` class): every sample beside its left-right mirror image (envs/base/mirror.py), so what
the policy learns for one leg it learns for the other."""

from __future__ import annotations

import torch

from humanoid_gym.envs.skills.contract import CLOCK_GROUP


def mirror_batch(env, obs=None, actions: torch.Tensor | None = None):
    """rsl_rl's data_augmentation_func: (obs, actions) each followed by its mirror image along the
    batch dimension (None stays None). The gait clock's mirror is the clock half a cycle on: the legs'
    roles swap."""
    doubled = None
    if obs is not None:
        mirrored = obs.clone()
        for key in obs.keys():
            mirrored[key] = -obs[key] if key == CLOCK_GROUP else env.mirror_observations(key, obs[key])
        doubled = torch.cat([obs, mirrored], dim=0)
    return doubled, None if actions is None else torch.cat([actions, env.mirror_actions(actions)], dim=0)


def symmetry_cfg(symmetry) -> dict | None:
    """A PPO config's `symmetry` class as rsl_rl's symmetry_cfg (None: off)."""
    if not (symmetry.use_data_augmentation or symmetry.use_mirror_loss):
        return None
    return {"data_augmentation_func": f"{__name__}:mirror_batch",
            "use_data_augmentation": bool(symmetry.use_data_augmentation),
            "use_mirror_loss": bool(symmetry.use_mirror_loss),
            "mirror_loss_coeff": float(symmetry.mirror_loss_coeff)}
