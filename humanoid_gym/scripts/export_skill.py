"""Write a trained skill run as the skill file tasks load by default:

    python humanoid_gym/scripts/export_skill.py --task=h1_walking --load_run=-1 [--checkpoint=-1] [--out=PATH]

writes resources/checkpoints/<robot>/<skill>.pt (normaliser + actor + the numbers needed to rebuild
and check it), which every task that names the skill picks up.

    python humanoid_gym/scripts/export_skill.py --stand_in=h1 --out=/tmp/stand_in   # then HUMANOID_GYM_SKILLS=/tmp/stand_in

writes untrained stand-ins of the four skills instead (the shipped architecture, small random
weights), so a blended task can be benchmarked or smoke-tested before its skills are trained.
"""

from __future__ import annotations

import os

from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import get_args, run_main

FLAGS = ("task", "load_run", "checkpoint", "experiment_name", "verbose")
EXAMPLE = "python humanoid_gym/scripts/export_skill.py --task=h1_walking --load_run=-1"

EXTRA = [{"name": "--out", "type": str, "default": None,
          "help": "file to write (default: the shipped location); with --stand_in the folder (required)"},
         {"name": "--replace", "action": "store_true", "help": "overwrite an existing skill file (it says which it replaced)"},
         {"name": "--stand_in", "type": str, "default": None, "choices": ("h1", "g1", "h1_2"),
          "help": "write untrained stand-ins of the robot's four skills under --out/<robot>/ instead"}]


def export_skill(args) -> str:
    if getattr(args, "stand_in", None):
        return write_stand_ins(args.stand_in, args.out, args.replace)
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


def write_stand_ins(robot: str, out: str | None, replace: bool = False) -> str:
    """Untrained skill files of every skill for `robot` under `out`/<robot>/ (its folder returned):
    each skill task's actor architecture and the robot's joint targets, weights scaled down so that
    the robot stays near its default pose."""
    from humanoid_gym.rl.skills import SKILL_GOAL_DIMS, FrozenSkill, proprio_dim, save_skill
    from humanoid_gym.sim.scene import actuator_count
    from humanoid_gym.utils import task_registry
    from humanoid_gym.utils.errors import UserError

    if not out:
        raise UserError("--stand_in writes a folder of skill files: give it with --out=DIR")
    folder = os.path.join(out, robot)
    targets = {skill: os.path.join(folder, f"{skill}.pt") for skill in SKILL_GOAL_DIMS}
    there = [p for p in targets.values() if os.path.exists(p)]
    if there and not replace:
        raise UserError(f"{there[0]} exists: add --replace to overwrite the stand-ins in {folder}")
    for skill, goal_dim in SKILL_GOAL_DIMS.items():
        env_cfg, train_cfg = task_registry.get_cfgs(f"{robot}_{skill}")
        num_actions = actuator_count(env_cfg.asset.file)
        arch = {"skill": skill, "robot": robot, "num_actions": num_actions, "goal_dim": goal_dim,
                "obs_dim": goal_dim + proprio_dim(num_actions), "hidden_dims": list(train_cfg.policy.actor_hidden_dims),
                "activation": train_cfg.policy.activation, "obs_normalization": bool(train_cfg.policy.actor_obs_normalization)}
        net = FrozenSkill(arch)
        for p in net.mlp.parameters():
            p.data.mul_(0.3)
        save_skill(net, targets[skill], source="stand-in (untrained)")
    print(f"wrote untrained stand-ins of {', '.join(targets)} for {robot} in {folder}")
    return folder


def main() -> None:
    export_skill(get_args("Write a trained skill run as the skill file the blended tasks load.", EXTRA,
                          flags=FLAGS, example=EXAMPLE, defaults={"load_run": -1}))


if __name__ == "__main__":
    run_main(main)
