"""train.py's own flags and what they alone can tell (no torch, warp or mujoco: a bad flag is refused
in a tenth of a second)."""

from __future__ import annotations

from humanoid_gym.envs.base.vision_groups import parse_groups
from humanoid_gym.rl.methods import method_cfg, parse_skills
from humanoid_gym.rl.skill_files import check_catalog_task_skills
from humanoid_gym.utils.errors import UserError

EXAMPLE = ("python humanoid_gym/scripts/train.py --task=h1_walking --num_envs=4096\n"
           "  python humanoid_gym/scripts/train.py --task=h1_walking --resume --load_run=-1 --max_iterations=500\n"
           "  python humanoid_gym/scripts/train.py --task=h1_buttonpress --method=mcp\n"
           "  python humanoid_gym/scripts/train.py --task=h1_boxpush --method=dreamerv3 --vision=rgb   # 16 worlds\n"
           "  python humanoid_gym/scripts/train.py --task=h1_buttonpress --skills=reaching   # w/o Walking\n"
           "  python humanoid_gym/scripts/train.py --task=h1_walking --vision=rgb,depth   # head camera images\n"
           "  python humanoid_gym/scripts/train.py --task=g1_buttonpress --method=mcp --print_config   # by layer")
EXTRA = [
    {"name": "--method", "type": str, "default": None,
     "help": "skillblender (a task's default), ppo, hb, sequential, mcp, no_softmax, dreamerv3 (see rl/methods.py)"},
    {"name": "--skills", "type": str, "default": None,
     "help": "a subset of the task's skills, e.g. walking,reaching (default: all of them)"},
    {"name": "--profile", "type": str, "default": None,
     "help": "PPO settings: auto (cpu on a CPU device, else reference), cpu, reference (rl/profiles.py; "
             "default: the config's, auto; a resumed run keeps its own)"},
    {"name": "--vision", "type": str, "default": None,
     "help": "head camera groups to observe: rgb, depth, segmentation, points, comma-separated, or none "
             "(default: the task's config; a resumed run keeps its own)"},
]


def check_flags(args) -> tuple[str | None, list[str] | None, list[str] | None]:
    """(method, skills, vision groups) as parsed from the flags, each checked."""
    if not args.resume and (args.load_run is not None or args.checkpoint is not None):
        raise UserError("--load_run and --checkpoint choose what to continue: add --resume "
                        "(a new run always starts from scratch)")
    method, skills = getattr(args, "method", None), parse_skills(getattr(args, "skills", None))
    if method is not None:
        method_cfg(method)
    return method, skills, parse_groups(getattr(args, "vision", None))


def check_command_line(args) -> None:
    """check_flags, and a new run's skill files as the catalog's config classes name them (a resumed
    run's skills are inside its checkpoint; the resolution checks the config it builds again)."""
    method, skills, _ = check_flags(args)
    if not args.resume and not getattr(args, "print_config", False) and args.task is not None:
        check_catalog_task_skills(args.task, method, skills)
