"""Run train.py / evaluate.py / play.py on a robot variant, registered as `<task>_<variant>`:

    python tools/variant.py train --task=h1_reaching --variant=reference --max_iterations=1500
    python tools/variant.py evaluate --task=h1_reaching --variant=reference --load_run=-1

The variant's config values (envs/robots/robot.py DYNAMICS) are written into the task's config
classes, so the run folder `logs/<task>_<variant>/` holds the resolved config and rebuilds as trained.
"""

from __future__ import annotations

import sys

SCRIPTS = ("train", "evaluate", "play")


def main(argv: list[str]) -> None:
    from humanoid_gym.envs.base.base_config import derive
    from humanoid_gym.envs.robots.robot import DYNAMICS
    from humanoid_gym.utils import task_registry
    from humanoid_gym.utils.errors import UserError

    if not argv or argv[0] not in SCRIPTS:
        raise UserError(f"the first argument is one of {', '.join(SCRIPTS)}")
    script, rest = argv[0], argv[1:]
    variant = next((a.split("=", 1)[1] for a in rest if a.startswith("--variant=")), "reference")
    if variant not in DYNAMICS:
        raise UserError(f"--variant is one of {', '.join(DYNAMICS)}, not {variant!r}")
    task = next((a.split("=", 1)[1] for a in rest if a.startswith("--task=")), None)
    if task is None:
        raise UserError("--task=<name> is needed")
    env_cfg, train_cfg = task_registry.get_cfgs(task)
    name = f"{task}_{variant}"
    variant_cfg = derive(type(env_cfg), type(env_cfg).__name__ + variant.title(), DYNAMICS[variant])
    task_registry.register(name, task_registry.get_task_class(task), variant_cfg(), type(train_cfg)())
    sys.argv = [f"{script}.py", *(f"--task={name}" if a.startswith("--task=") else a for a in rest
                                  if not a.startswith("--variant="))]
    module = __import__(f"humanoid_gym.scripts.{script}", fromlist=["main"])
    module.main()


if __name__ == "__main__":
    from humanoid_gym.utils.cli import run_main

    run_main(lambda: main(sys.argv[1:]))
