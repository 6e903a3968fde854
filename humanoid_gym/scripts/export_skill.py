"""Write a trained skill run as the skill file tasks load by default:

    python humanoid_gym/scripts/export_skill.py --task=h1_walking --load_run=-1 [--checkpoint=-1] [--out=PATH]

writes resources/checkpoints/<robot>/<skill>.pt (normaliser + actor + the numbers needed to rebuild
and check it), which every task that names the skill picks up.
"""

from __future__ import annotations

import os

from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import get_args, run_main

FLAGS = ("task", "load_run", "checkpoint", "experiment_name", "verbose")
EXAMPLE = "python humanoid_gym/scripts/export_skill.py --task=h1_walking --load_run=-1"

EXTRA = [{"name": "--out", "type": str, "default": None, "help": "file to write (default: the shipped location)"},
         {"name": "--replace", "action": "store_true", "help": "overwrite an existing skill file (it says which it replaced)"}]


def export_skill(args) -> str:
    # torch, warp and mujoco load here, after the flags are parsed: a bad flag answers at once
    from humanoid_gym.rl.skills import skill_file_source, skill_file_target, write_skill_file
    from humanoid_gym.utils import task_registry

    _, train_cfg = task_registry.get_cfgs(args.task)
    run_dir = runs.find_run(args.experiment_name or train_cfg.runner.experiment_name,
                            args.load_run if args.load_run is not None else -1)
    target, _, _ = skill_file_target(run_dir, args.out)
    replaced = skill_file_source(target) if args.replace and os.path.exists(target) else None
    path = write_skill_file(run_dir, args.checkpoint if args.checkpoint is not None else -1, target, replace=args.replace)
    print(f"wrote {path} from {run_dir}" + (f" (replaced the skill trained from {replaced})" if replaced else ""))
    return path


def main() -> None:
    export_skill(get_args("Write a trained skill run as the skill file the blended tasks load.", EXTRA,
                          flags=FLAGS, example=EXAMPLE, defaults={"load_run": -1}))


if __name__ == "__main__":
    run_main(main)
