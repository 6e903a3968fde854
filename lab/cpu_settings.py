"""Which env count trains a skill fastest on this machine's CPU: the same wall-clock budget for each,
then evaluate.py's paper protocol on the result, as one table (issue 20's CPU-settings table).

    python lab/cpu_settings.py --task=h1_reaching --num_envs_list=32,64,128,256 --minutes=7

Each run is train.py with the task's defaults and --num_envs, stopped by SIGINT after --minutes (it
saves its last iteration), then evaluate.py (20 rollouts on 4 worlds, as every table in the README).
Run it with nothing else using the CPU: the budget is wall-clock.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "humanoid_gym", "scripts")


def train(task: str, envs: int, minutes: float, logs: str) -> tuple[str, str]:
    """(run folder, last compact training line) of a run stopped after `minutes`."""
    cmd = ["timeout", "--signal=INT", f"{int(minutes * 60)}", sys.executable, os.path.join(SCRIPTS, "train.py"),
           f"--task={task}", f"--num_envs={envs}", "--device=cpu", f"--run_name=cpu{envs}"]
    out = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "HUMANOID_GYM_LOGS": logs}).stdout
    folder = re.search(r"run folder: (\S+)", out)
    if folder is None:
        raise SystemExit(f"train.py at {envs} envs printed no run folder:\n{out[-2000:]}")
    lines = [ln for ln in out.splitlines() if ln.startswith("it ")]
    return folder.group(1), lines[-1] if lines else ""


def evaluate(task: str, run: str, logs: str) -> str:
    """The Error / success / falls cells of evaluate.py's table row."""
    cmd = [sys.executable, os.path.join(SCRIPTS, "evaluate.py"), f"--task={task}", f"--load_run={os.path.basename(run)}",
           "--num_envs=4", "--device=cpu"]
    out = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "HUMANOID_GYM_LOGS": logs}).stdout
    row = [ln for ln in out.splitlines() if ln.startswith("| ") and os.path.basename(run) in ln]
    if not row:
        raise SystemExit(f"evaluate.py printed no row for {run}:\n{out[-2000:]}")
    cells = [c.strip() for c in row[0].strip("|").split("|")]
    return " | ".join(cells[2:5])  # Error, success, falls (after run and protocol)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="h1_reaching")
    parser.add_argument("--num_envs_list", default="32,64,128,256")
    parser.add_argument("--minutes", type=float, default=7.0)
    args = parser.parse_args()
    logs = tempfile.mkdtemp(prefix="cpu_settings_")
    rows = []
    for envs in [int(n) for n in args.num_envs_list.split(",")]:
        run, last = train(args.task, envs, args.minutes, logs)
        m = re.match(r"it (\d+)/\d+\s+([\d,]+) steps/s", last)
        iterations, rate = (m.group(1), m.group(2)) if m else ("?", "?")
        rows.append(f"| {envs} | {iterations} | {rate} | {evaluate(args.task, run, logs)} |")
        print(rows[-1], flush=True)
    print(f"\n{args.task}, {args.minutes:g} min of training each on the CPU, then evaluate.py (paper protocol, "
          f"20 rollouts, 4 worlds); runs in {logs}")
    print("| envs | iterations | env-steps/s (last) | Error [m] | success | falls |\n|---:|---:|---:|---:|---:|---:|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
