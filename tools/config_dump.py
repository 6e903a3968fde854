"""Every resolved config (every registered task x every method it takes), and what the run resolution
hands the env and the runner for the command lines of train.py, play.py and evaluate.py (new runs,
flags, each committed chunk in runs/ resumed and rebuilt), as one JSON document, with project paths
made relative: what a refactor that changes no behaviour must leave identical.

    python tools/config_dump.py > /tmp/after.json      # and the same in a checkout of the commit before
    python tools/config_dump.py --compare /tmp/before.json
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import sys

# the checkout this file is in, also where another checkout is pip-installed in editable mode
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f).lower()]
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import humanoid_gym  # noqa: E402
from humanoid_gym.envs.base.base_config import to_dict  # noqa: E402
from humanoid_gym.rl.methods import METHODS  # noqa: E402
from humanoid_gym.utils import task_registry  # noqa: E402
from humanoid_gym.utils.errors import UserError  # noqa: E402


def dump() -> dict:
    out = {}
    for name in task_registry.task_names():
        for method in METHODS:
            try:
                env_cfg, train_cfg = task_registry.get_cfgs(name, method=method)
            except UserError:  # a method the task does not take (a skill and a composing method, hb on farreach)
                continue
            out[f"{name} {method}"] = [to_dict(env_cfg), to_dict(train_cfg)]
    for scenario, argv, protocol in scenarios():
        try:
            out[scenario] = resolved(argv, protocol)
        except UserError as e:  # refused (a skill file not trained yet): the refusal must stay too
            out[scenario] = {"error": str(e)}
    return json.loads(json.dumps(out, sort_keys=True, default=str).replace(humanoid_gym.ROOT_DIR, "<root>"))


# (scenario, argv, protocol): protocol None is train.py's resolution, else play/evaluate's rebuild
NEW_RUN_FLAGS = ["--num_envs=64", "--backend=mujoco", "--threads=1", "--profile=cpu", "--max_iterations=7",
                 "--seed=3", "--run_name=x"]


def scenarios() -> list[tuple[str, list[str], str | None]]:
    out = []
    for name in task_registry.task_names():
        out.append((f"train {name}", [f"--task={name}", "--device=cpu"], None))
    for name in ("h1_walking", "h1_buttonpress", "g1_reaching"):
        out.append((f"train {name} with flags", [f"--task={name}", "--device=cpu", *NEW_RUN_FLAGS], None))
        out.append((f"train {name} method ppo", [f"--task={name}", "--device=cpu", "--method=ppo"], None))
    root = os.path.join(humanoid_gym.ROOT_DIR, "runs")
    for task in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        for run in sorted(os.listdir(os.path.join(root, task))):
            path = os.path.join(root, task, run)
            if not any(f.startswith("model_") for f in os.listdir(path)):
                continue
            base = [f"--task={task}", f"--load_run={path}", "--device=cpu"]
            out.append((f"resume {task}/{run}", [*base, "--resume"], None))
            out.append((f"resume {task}/{run} with flags", [*base, "--resume", "--num_envs=128", "--profile=cpu"], None))
            out.append((f"rebuild {task}/{run}", base, "evaluation protocol"))
            out.append((f"rebuild {task}/{run} 8 worlds", [*base, "--num_envs=8"], "evaluation protocol"))
    return out


def resolved(argv: list[str], protocol: str | None) -> dict:
    """What the env and the runner are built from for this command line: configs, device, seed, the
    run and checkpoint resumed or rebuilt."""
    from humanoid_gym import run as run_module
    from humanoid_gym.rl.train_flags import EXTRA, check_command_line, check_flags
    from humanoid_gym.utils.cli import TRAIN_FLAGS, get_args

    args = get_args(argv=argv, extra=EXTRA, flags=TRAIN_FLAGS, check=check_command_line) if protocol is None \
        else get_args(argv=argv)
    with contextlib.redirect_stdout(io.StringIO()):
        if protocol is None:
            method, skills, vision = check_flags(args)
            run = run_module.resolve(args, method=method, skills=skills, vision=vision)
        else:
            run = run_module.resolve(args, protocol, default_num_envs=1)
    return {"env": to_dict(run.env_cfg), "train": to_dict(run.train_cfg), "device": run.device, "seed": run.seed,
            "where": run.where, "run_dir": run.run_dir, "checkpoint": run.checkpoint, "profile": run.profile}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--compare", help="a dump to compare with: the pairs that differ are listed")
    args = parser.parse_args()
    now = dump()
    if not args.compare:
        print(json.dumps(now, sort_keys=True, indent=1))
        return
    with open(args.compare) as f:
        before = json.load(f)
    differ = sorted(k for k in set(now) | set(before) if now.get(k) != before.get(k))
    print(f"{len(now)} configs, {len(differ)} differ" + (": " + ", ".join(differ) if differ else ""))
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
