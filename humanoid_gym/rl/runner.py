"""rsl_rl 5 glue: our PPO config classes as rsl_rl's dict, and a runner that resumes cleanly."""

from __future__ import annotations

import os

import torch
from rsl_rl.runners import OnPolicyRunner

from humanoid_gym.envs.base.base_config import to_dict
from humanoid_gym.utils.errors import UserError


def rsl_rl_config(train_cfg, env=None) -> dict:
    """LeggedRobotCfgPPO -> the dict OnPolicyRunner takes.

    A blended task (`policy.skills`) gets its skills resolved against `env` here: every source is
    checked, and each skill's architecture is written back into `policy.skills` so the run's saved
    config rebuilds the actor without the skill files (their weights live in the task checkpoint).
    """
    r, p = train_cfg.runner, train_cfg.policy
    actor = {
        "class_name": p.actor_class_name,
        "hidden_dims": list(p.actor_hidden_dims),
        "activation": p.activation,
        "obs_normalization": p.actor_obs_normalization,
        "distribution_cfg": {"class_name": "GaussianDistribution", "init_std": p.init_noise_std, "std_type": "scalar"},
    }
    if getattr(p, "skills", None):
        from humanoid_gym.rl.skills import resolve_skills

        if env is None:
            raise UserError("a blended task's PPO config needs its env to resolve policy.skills")
        actor["skills"] = resolve_skills(p.skills, env.cfg.asset.name, env.num_actions)
        actor["robot"] = env.cfg.asset.name
    return {
        "num_steps_per_env": r.num_steps_per_env,
        "save_interval": r.save_interval,
        "run_name": r.run_name,
        "logger": r.logger,
        "obs_groups": {"actor": ["policy"], "critic": ["critic"]},
        "algorithm": to_dict(train_cfg.algorithm),
        "actor": actor,
        "critic": {
            "class_name": "MLPModel",
            "hidden_dims": list(p.critic_hidden_dims),
            "activation": p.activation,
            "obs_normalization": p.critic_obs_normalization,
        },
    }


def _shape_mismatches(expected: dict, found: dict) -> list[str]:
    out = []
    for key, value in expected.items():
        if key in found and tuple(found[key].shape) != tuple(value.shape):
            out.append(f"{key}: checkpoint {tuple(found[key].shape)} vs this env {tuple(value.shape)}")
    missing = sorted(set(expected) ^ set(found))
    if missing:
        out.append(f"parameters present in only one of them: {missing[:6]}")
    return out


class Runner(OnPolicyRunner):
    """OnPolicyRunner whose `load` checks shapes first and continues the iteration count."""

    def load(self, path: str, load_cfg: dict | None = None, strict: bool = True, map_location=None) -> dict:
        if not os.path.isfile(path):
            raise UserError(f"checkpoint not found: {path}")
        loaded = torch.load(path, weights_only=False, map_location=map_location or self.device)
        for part, model in (("actor", self.alg.actor), ("critic", self.alg.critic)):
            diffs = _shape_mismatches(model.state_dict(), loaded.get(f"{part}_state_dict", {}))
            if diffs:
                raise UserError(f"checkpoint {path} does not fit this env ({part}): " + "; ".join(diffs))
        self.alg.load(loaded, load_cfg, strict)
        # model_<it>.pt is written after iteration it: the next one is it + 1
        self.current_learning_iteration = int(loaded["iter"]) + 1
        return loaded.get("infos")
