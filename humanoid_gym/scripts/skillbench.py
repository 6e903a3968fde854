"""The SkillBench table of a robot from what the tree holds, by one command:

    python humanoid_gym/scripts/skillbench.py --robot=h1

Every run folder under runs/<robot>_<task>/ is a row: a finished run's saved evaluation
(evaluation/model_<it>_paper.csv) is read; a run that is still training has its newest checkpoint
evaluated now (paper protocol, 20 rollouts on 4 worlds of its own simulator, on the CPU; --saved_only
skips these). Each row: Error ± std, success, falls, Tilt, h, τ, P, env-steps and their share of the
reference's budget, the wall-clock of training, the cards it trained on, and where the row came from.
The table goes to stdout and, as skillbench_<robot>.md / .csv, to --out (default logs/skillbench/).

    python humanoid_gym/scripts/skillbench.py --robot=h1 --idle

prints instead each task's idle level (the Error of doing nothing, paper protocol, on the CPU): what
a run's evaluations must leave before it has learned anything.
"""

from __future__ import annotations

import csv
import io
import os

from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import get_args, run_main
from humanoid_gym.utils.errors import UserError

ROBOTS = ("h1", "g1", "h1_2")


EXTRA = [
    {"name": "--robot", "type": str, "default": "h1", "choices": ROBOTS, "help": "the robot's tasks (default: h1)"},
    {"name": "--runs_root", "type": str, "default": None,
     "help": "the folder of <task>/<run>/ folders (default: the project's runs/)"},
    {"name": "--saved_only", "action": "store_true", "help": "rows of saved evaluations only: no run is evaluated now"},
    {"name": "--rollouts", "type": int, "default": 20, "min": 1, "help": "rollouts of each run evaluated now (default: 20)"},
    {"name": "--out", "type": str, "default": None, "help": "folder for skillbench_<robot>.md/.csv (default: logs/skillbench)"},
    {"name": "--idle", "action": "store_true",
     "help": "print each task's idle level (zero actions, paper protocol, --rollouts) instead of the table"},
]


def check(args) -> None:
    if args.runs_root is not None and not os.path.isdir(args.runs_root):
        raise UserError(f"--runs_root={args.runs_root}: no such folder")


def evaluate_now(record, iteration: int, rollouts: int, out: str) -> dict:
    """evaluate.py's paper-protocol evaluation of the record's checkpoint `iteration` (tables under `out`)."""
    from humanoid_gym.scripts import evaluate
    from humanoid_gym.utils.cli import RUN_FLAGS

    args = get_args(extra=evaluate.EXTRA, flags=RUN_FLAGS, argv=[
        f"--task={record.task}", f"--load_run={record.folder}", f"--checkpoint={iteration}",
        f"--rollouts={rollouts}", "--device=cpu", "--num_envs=4", f"--out={out}"])
    _, summary = evaluate.evaluate_run(args)
    return summary


def idle_levels(robot: str, rollouts: int = 20, num_envs: int = 4, backend: str = "mujoco") -> str:
    """The idle level of each of the robot's tasks (the Error of doing nothing: the default pose held,
    every object untouched; evaluator.idle_error) under the paper protocol, on the CPU, as a markdown
    table: what the stop rule and evaluate.py's `idle` column measure a run against."""
    from types import SimpleNamespace

    from humanoid_gym.evaluation.evaluator import idle_error
    from humanoid_gym.evaluation.protocol import evaluation_config
    from humanoid_gym.evaluation.skillbench import skillbench_tasks
    from humanoid_gym.registry import task_registry
    from humanoid_gym.run import run_for_config

    lines = ["| task | idle Error | success threshold |", "|---|---:|---:|"]
    for task in skillbench_tasks(robot):
        cfg, _ = task_registry.get_cfgs(task)
        evaluation_config(cfg, "paper")
        cfg.sim.backend = backend
        env = run_for_config(task, cfg, SimpleNamespace(num_envs=num_envs, device="cpu", seed=1)).make_env()
        lines.append(f"| {task} | {idle_error(env, rollouts):.3f} | {cfg.evaluation.success_threshold:g} |")
        print(lines[-1], flush=True)
    return "\n".join(lines) + "\n"


def skillbench(args) -> str:
    from humanoid_gym.evaluation.skillbench import HEADER, checkpoint_iteration, find_records, markdown, read_saved, row

    if getattr(args, "idle", False):
        return idle_levels(args.robot, args.rollouts)

    records = find_records(args.robot, args.runs_root)
    if not records:
        raise UserError(f"no run folders of {args.robot}'s SkillBench tasks under {args.runs_root or 'runs/'}")
    out = runs.writable_folder(args.out or os.path.join(runs.logs_dir(), "skillbench"))  # before any rollout
    rows = []
    for record in records:
        if record.needs_evaluation() and not args.saved_only:
            iteration = checkpoint_iteration(record.checkpoint)
            rows.append(row(record, iteration, evaluate_now(record, iteration, args.rollouts, out), "evaluated now"))
        elif record.saved:
            newest = max(record.saved)
            rows.append(row(record, newest, read_saved(record.saved[newest]),
                            os.path.relpath(record.saved[newest], runs.ROOT_DIR)))
        else:
            print(f"note: {record.folder} has no saved evaluation (evaluated without --saved_only)")

    table = markdown(rows)
    text = io.StringIO()
    csv.writer(text, lineterminator="\n").writerows([HEADER, *rows])
    for ext, content in (("md", table), ("csv", text.getvalue())):
        with open(os.path.join(out, f"skillbench_{args.robot}.{ext}"), "w") as f:
            f.write(content)
    print(table, end="")
    print(f"-> {os.path.join(out, f'skillbench_{args.robot}.md')}")
    return table


def main() -> None:
    skillbench(get_args(__doc__.split("\n\n")[0], EXTRA, flags=(), check=check,
                        example="python humanoid_gym/scripts/skillbench.py --robot=h1 --saved_only"))


if __name__ == "__main__":
    run_main(main)
