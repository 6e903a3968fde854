"""Command-line flags (legged_gym's names), checked up front, and the wrapper that turns bad input
into one error line.

Each script names the common flags it takes (`flags=`) plus its own (`extra=`), so its `--help` lists
only what it uses, with true defaults, the known tasks and an example.
"""

from __future__ import annotations

import argparse
import difflib
import os
import re
import secrets
import signal
import sys

from humanoid_gym.utils.errors import UserError

# the worlds a run gets on the CPU without --num_envs when its config asks for more than
# 4 x this (the thousands a GPU runs); run.apply_env_flags applies it
CPU_NUM_ENVS = 16

# name -> argparse keywords; a script picks the ones it uses
COMMON_FLAGS: dict[str, dict] = {
    "task": dict(type=str, default="h1_walking", help="registered task name (default: %(default)s)"),
    "num_envs": dict(type=int, default=None,
                     help=f"parallel worlds (default: the task's config on cuda, {CPU_NUM_ENVS} on cpu)"),
    "resume": dict(action="store_true", help="continue training a run (the latest, or --load_run)"),
    "load_run": dict(type=str, default=None, help="run folder name in logs/<task>/, a run folder's path (runs/<task>/<run>), "
                                                    "or -1 for the newest run (default: -1)"),
    "checkpoint": dict(type=int, default=None, help="iteration of model_<it>.pt to load (default: -1, the last)"),
    "experiment_name": dict(type=str, default=None, help="log folder under logs/ (default: the task name)"),
    "run_name": dict(type=str, default=None, help="suffix of the run folder name"),
    "max_iterations": dict(type=int, default=None, help="PPO iterations to run (default: the task's config)"),
    "seed": dict(type=int, default=None, help="random seed; -1 draws one (default: the task's config)"),
    "device": dict(type=str, default=None, help="cpu, cuda or cuda:N (default: cuda:0 if CUDA is present, else cpu)"),
    "backend": dict(type=str, default=None, choices=("warp", "mujoco"),
                    help="simulator: warp (MuJoCo Warp) or mujoco (MuJoCo's C engine, CPU, batched) "
                         "(default: the config's sim.backend; a saved run's own)"),
    "threads": dict(type=int, default=None,
                    help="CPU threads of this process: torch's and the C engine's (default: the config's sim.threads, 1)"),
    "verbose": dict(action="store_true", help="show kernel loading, warnings and rsl_rl's full block every iteration"),
    "import": dict(type=str, default=None, dest="import_modules", metavar="MODULES",
                   help="modules to import first, comma-separated (from this folder or the Python path): tasks "
                        "of your own that they register with task_registry.register can then be trained, "
                        "played and evaluated by name"),
    "variant": dict(type=str, default=None, choices=("project", "reference"),
                    help="the robot's dynamics: project (the default) or reference (the seed implementation's "
                         "foot boxes, armature and 2 ms physics step, envs/robots/robot.py); a run of a variant is "
                         "the task <task>_<variant>, in logs/<task>_<variant>/, and is played and evaluated with "
                         "the same --variant"),
    "print_config": dict(action="store_true",
                         help="print the resolved config as YAML, each value that differs from LeggedRobotCfg / "
                              "LeggedRobotCfgPPO marked with the layer that set it, and exit (nothing is built)"),
}
# legged_gym's flags: what get_args() gives a script that names none (a user's own train.py)
ALL_FLAGS = tuple(name for name in COMMON_FLAGS if name not in ("print_config", "variant"))
TRAIN_FLAGS = (*ALL_FLAGS, "variant", "print_config")
RUN_FLAGS = ("task", "num_envs", "load_run", "checkpoint", "experiment_name", "seed", "device", "backend", "threads",
             "verbose", "import", "variant")
# the legged_gym flag that scripts here accept and ignore (rendering is always offscreen)
_IGNORED = ("--headless",)


def default_device() -> str:
    import torch

    return "cuda:0" if torch.cuda.is_available() else "cpu"


def catalog_task_names() -> list[str]:
    """The names envs/catalog.py registers: its config modules load without torch, warp and mujoco,
    so the task list is known before the seconds those take."""
    from humanoid_gym.envs.catalog import CATALOG

    return sorted(e.name for e in CATALOG)


def known_tasks() -> list[str]:
    """The registered task names: the registry's once it is loaded (it also knows tasks a user's
    script registered), before that the catalog's, so a misspelt task and --help answer at once."""
    if "humanoid_gym.registry" in sys.modules:
        return sys.modules["humanoid_gym.registry"].task_registry.task_names()
    return catalog_task_names()


def check_task(name: str, known: list[str] | None = None) -> None:
    """UserError (with "did you mean" and the known tasks) for a name not among `known` (default:
    known_tasks())."""
    known = known_tasks() if known is None else known
    if name not in known:
        near = [name.lower()] if name.lower() in known else difflib.get_close_matches(name, known, n=3)
        hint = f"did you mean {', '.join(near)}? " if near else ""
        raise UserError(f"unknown task '{name}'; {hint}known tasks: {', '.join(known)} (a task of your own: "
                        "--import=<the module that registers it>)")


SEED_LIMIT = 2**32  # numpy's seeds are 0 .. 2**32 - 1


def check_seed(seed: int | None, what: str = "--seed") -> int | None:
    """The seed to use: -1 (legged_gym's "any seed") draws one and prints it, so the run can be
    repeated; a seed numpy cannot take is a UserError."""
    if seed is None:
        return None
    if seed == -1:
        # 2**31 leaves room for torchrun's seed + rank
        seed = secrets.randbelow(2**31)
        print(f"seed: {seed} (drawn for {what}=-1)", flush=True)
        return seed
    if not 0 <= seed < SEED_LIMIT:
        raise UserError(f"{what} must be -1 (draw one) or between 0 and 2**32 - 1 (got {seed})")
    return seed


def check_device(device: str | None) -> str:
    """'cpu', 'cuda' or 'cuda:N', present on this machine; returns the normalised name. The form is
    checked before torch is imported (seconds), its presence after."""
    if device is None:
        return default_device()
    if device in ("cpu", "cpu:0"):  # torch's spelling of the one CPU device
        return "cpu"
    m = re.fullmatch(r"cuda(?::(\d+))?", device)
    if m is None:
        raise UserError(f"unknown device '{device}': use cpu, cuda or cuda:N")
    import torch

    if not torch.cuda.is_available():
        raise UserError(f"--device={device}, but CUDA is not available here (torch {torch.__version__}); use --device=cpu")
    index = int(m.group(1) or 0)
    if index >= torch.cuda.device_count():
        raise UserError(f"--device={device}, but this machine has {torch.cuda.device_count()} CUDA device(s)")
    return f"cuda:{index}"


def _check_positive(args, name: str) -> None:
    value = getattr(args, name, None)
    if value is not None and value < 1:
        raise UserError(f"--{name} must be at least 1 (got {value})")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):
        # argparse prints the whole usage block; one line says the same
        raise UserError(f"{message} (see {self.prog} --help)")


def build_parser(description: str, flags=ALL_FLAGS, extra: list[dict] | None = None,
                 example: str = "", defaults: dict | None = None, task_list: bool = True) -> argparse.ArgumentParser:
    epilog = []
    if example:
        epilog.append(f"example:\n  {example}")
    if task_list and "task" in flags:
        epilog.append("tasks:\n  " + "\n  ".join(_columns(known_tasks())))
    # no abbreviations: --num_env=4 must be an error, not --num_envs=4
    parser = _Parser(description=description, epilog="\n\n".join(epilog) or None, allow_abbrev=False,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    for name in flags:
        spec = dict(COMMON_FLAGS[name])
        if defaults and name in defaults:
            spec["help"] = spec["help"].split(" (default")[0] + f" (default: {defaults[name]})"
        parser.add_argument(f"--{name}", **spec)
    for spec in extra or []:
        spec = dict(spec)
        spec.pop("min", None)
        parser.add_argument(spec.pop("name"), **spec)
    for flag in _IGNORED:
        parser.add_argument(flag, action="store_true", help=argparse.SUPPRESS)
    return parser


def _columns(names: list[str], width: int = 76) -> list[str]:
    lines, line = [], ""
    for name in names:
        if line and len(line) + len(name) + 2 > width:
            lines.append(line.rstrip(", "))
            line = ""
        line += name + ", "
    return lines + ([line.rstrip(", ")] if line else [])


def get_args(description: str = "", extra: list[dict] | None = None, argv=None, flags=ALL_FLAGS,
             example: str = "", defaults: dict | None = None, check=None) -> argparse.Namespace:
    """Parse and check the flags: a bad value is a UserError (one line, exit 2 under run_main).
    `check(args)`, a script's own checks of its flags, runs before the device check loads torch."""
    want_help = argv is None and any(a in ("-h", "--help") for a in sys.argv[1:])
    parser = build_parser(description, flags, extra, example, defaults, task_list=want_help)
    args = parser.parse_args(argv)
    # which flags the command line named (abbreviations are off, so each is its own token): a flag
    # that a mode does not use is refused only when the user gave it, not for its default
    args.flags_given = frozenset(a[2:].split("=")[0] for a in (sys.argv[1:] if argv is None else argv)
                                 if a.startswith("--"))
    for name, spec in COMMON_FLAGS.items():  # scripts and library code read these whether or not a script takes them
        if not hasattr(args, spec.get("dest", name)):
            setattr(args, spec.get("dest", name), False if spec.get("action") == "store_true" else None)
    if getattr(args, "headless", False):
        print("note: --headless is accepted for legged_gym's scripts and changes nothing: rendering here is "
              "always offscreen", flush=True)
    _check_positive(args, "num_envs")
    _check_positive(args, "max_iterations")
    _check_positive(args, "threads")
    for name in ("run_name", "experiment_name"):  # folder names under logs/, never paths out of it
        value = getattr(args, name, None)
        if value is not None and (os.sep in value or "/" in value or value in (".", "..")):
            raise UserError(f"--{name} is a folder name under logs/, without '/' (got '{value}')")
    for spec in extra or []:
        if "min" in spec:
            name = spec["name"].lstrip("-")
            value = getattr(args, name, None)
            if value is not None and value < spec["min"]:
                raise UserError(f"--{name} must be at least {spec['min']} (got {value})")
    if check is not None:
        check(args)
    import_user_modules(args.import_modules)  # after the flags' own checks: a module may load torch
    if getattr(args, "task", None) is not None:
        check_task(args.task)
    args.seed = check_seed(args.seed)
    args.device = check_device(args.device)
    configure_output(args.verbose)
    return args


def import_user_modules(names: str | None) -> None:
    """--import=a,b: import each module (this folder first, then the Python path), so that the tasks it
    registers are known by name; one error line for a module that is not there (an error inside the
    user's module shows its own traceback: it is their code)."""
    if not names:
        return
    import importlib

    if os.getcwd() not in sys.path:
        sys.path.insert(0, os.getcwd())  # as `python -m` would: a user's module next to their work
    for name in (n.strip().removesuffix(".py") for n in names.split(",") if n.strip()):
        try:
            importlib.import_module(name)
        except ModuleNotFoundError as e:
            if not name.startswith(str(e.name)):  # the module is there; something it imports is not
                raise
            raise UserError(f"--import: no module '{name}' here ({os.getcwd()}) or on the Python path") from None


def configure_output(verbose: bool) -> None:
    """Quiet by default: MuJoCo Warp's kernel-loading lines and the banner only with --verbose."""
    os.environ["HUMANOID_GYM_VERBOSE"] = "1" if verbose else "0"


def is_verbose() -> bool:
    return os.environ.get("HUMANOID_GYM_VERBOSE", "0") == "1"


def run_main(main) -> None:
    """Run a script's main(); a UserError becomes one line on stderr and exit status 2, Ctrl-C exit
    status 130 without a traceback."""
    # a process started in the background by a non-interactive shell (`cmd &`, nohup, setsid) inherits
    # SIGINT ignored: a stop by `kill -INT` or `timeout --signal=INT` would then never reach
    # KeyboardInterrupt, and a run would neither stop nor save
    signal.signal(signal.SIGINT, signal.default_int_handler)
    # a scheduler's kill (SIGTERM) stops a run as Ctrl-C does: it saves and records how it ended
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    try:
        main()
    except UserError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:  # Ctrl-C: what was worth keeping is saved; 128 + SIGINT, as shells expect
        sys.exit(130)
