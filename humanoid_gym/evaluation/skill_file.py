"""A shipped skill file in its own env: the task its run trained (recorded in the file; older
files: `<robot>_<skill>`), built from today's config classes with an evaluation protocol's
settings. evaluate.py --skill, the shipped-skill tests and the reach probes share it."""

from __future__ import annotations

from humanoid_gym.evaluation.protocol import apply_evaluation_overrides
from humanoid_gym.utils.errors import UserError


def skill_file_in_its_env(path: str, world, protocol: str = "paper", terrain: str | None = None,
                          command=None) -> tuple:
    """(task, env, env_cfg, frozen skill) for the skill file at `path`; `world` carries num_envs,
    device, seed (and optionally threads, backend) as make_env takes them."""
    from humanoid_gym.registry import disable_training_randomisation, task_registry
    from humanoid_gym.rl.skills import load_skill, read_skill, resolve_skills, skill_file_task

    arch, _ = read_skill(path, None)
    task = skill_file_task(path) or f"{arch['robot']}_{arch['skill']}"
    if task not in task_registry.task_classes:
        raise UserError(f"--skill={path}: its run trained task '{task}', which is not registered here "
                        "(--import the module that registers it)")
    env_cfg, _ = task_registry.get_cfgs(task)
    disable_training_randomisation(env_cfg)
    apply_evaluation_overrides(env_cfg, protocol, terrain, command)
    env, env_cfg = task_registry.make_env(task, world, env_cfg)
    entry = resolve_skills({arch["skill"]: {"file": path, "clamp": [-1.0, 1.0]}}, arch["robot"], env.num_actions)
    return task, env, env_cfg, load_skill(arch["skill"], entry[arch["skill"]], arch["robot"], env.num_actions)
