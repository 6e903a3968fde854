"""Which PPO settings learn fastest per minute of CPU wall-clock (issue 30's item 3): runs of the
same task side by side, one core each, for the same minutes, then a table of the paper-protocol
Error of training's own evaluations (Eval/error: 20 rollouts on 4 worlds, training randomisation
off, as evaluate.py) against wall-clock and env-steps.

    python lab/cpu_profiles.py --task=h1_reaching --profiles=reference,cpu --minutes=15

Each run is train.py --profile=<name> --num_envs=128 --device=cpu (one thread, niced), stopped by
SIGINT after --minutes; the profiles are rl/profiles.py's. Two runs at a time (the machine's two
cores), so each pair shares the machine equally; run it with nothing else busy.
"""

from __future__ import annotations

import argparse
import glob
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRAIN = os.path.join(ROOT, "humanoid_gym", "scripts", "train.py")


def start(task: str, profile: str, args, logs: str) -> subprocess.Popen:
    cmd = ["nice", "-n", "5", "timeout", "--signal=INT", str(int(args.minutes * 60)), sys.executable, TRAIN,
           f"--task={task}", f"--profile={profile}", f"--num_envs={args.num_envs}", "--device=cpu",
           f"--backend={args.backend}", f"--run_name=profile_{profile}", "--threads=1"]
    env = {**os.environ, "HUMANOID_GYM_LOGS": logs, "OMP_NUM_THREADS": "1", "PYTHONUNBUFFERED": "1"}
    log = open(os.path.join(logs, f"{profile}.log"), "w")
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)


def curve(run: str) -> list[tuple[float, int, float, int]]:
    """(minutes since the first event, env-steps, Eval/error, Eval/falls) of a run's evaluations."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    acc = EventAccumulator(run, size_guidance={"scalars": 0})
    acc.Reload()
    tags = acc.Tags()["scalars"]
    if "Eval/error" not in tags:
        return []
    t0 = min(e.wall_time for tag in tags for e in acc.Scalars(tag))
    falls = {e.step: e.value for e in acc.Scalars("Eval/falls")}
    rows = []
    for e in acc.Scalars("Eval/error"):
        rows.append(((e.wall_time - t0) / 60, e.step, e.value, int(falls.get(e.step, -1))))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="h1_reaching")
    parser.add_argument("--profiles", default="reference,cpu")
    parser.add_argument("--minutes", type=float, default=15.0)
    parser.add_argument("--num_envs", type=int, default=128)
    parser.add_argument("--backend", default="mujoco", choices=("warp", "mujoco"))
    parser.add_argument("--logs", default=None, help="log root (default: a new temporary folder)")
    args = parser.parse_args()
    logs = args.logs or tempfile.mkdtemp(prefix="cpu_profiles_")
    os.makedirs(logs, exist_ok=True)
    profiles = args.profiles.split(",")
    for i in range(0, len(profiles), 2):
        procs = [start(args.task, p, args, logs) for p in profiles[i:i + 2]]
        for p in procs:
            p.wait()
    per_it = args.num_envs * 24
    print(f"\n{args.task}, {args.num_envs} worlds, {args.backend}, {args.minutes:g} min each, two runs side by side; "
          f"Eval/error = paper protocol, 20 rollouts on 4 worlds; runs in {logs}")
    print("| profile | minutes | iteration | env-steps | Eval/error | falls |\n|---|---:|---:|---:|---:|---:|")
    rates = []
    for p in profiles:
        runs = sorted(glob.glob(os.path.join(logs, args.task, f"*_profile_{p}")))
        for minutes, it, error, falls in (curve(runs[-1]) if runs else []):
            print(f"| {p} | {minutes:.1f} | {it + 1} | {(it + 1) * per_it:,} | {error:.3f} | {falls}/20 |")
        if runs:
            rates.append((p, *learning_rates(runs[-1])))
    print("\n| profile | median learning rate | iterations at the 1e-5 floor |\n|---|---:|---:|")
    for p, median, floor in rates:
        print(f"| {p} | {median:.2g} | {floor:.0%} |")


def learning_rates(run: str) -> tuple[float, float]:
    """(median, fraction at rsl_rl's 1e-5 floor) of the adaptive learning rate over a run's iterations."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    acc = EventAccumulator(run, size_guidance={"scalars": 0})
    acc.Reload()
    values = sorted(e.value for e in acc.Scalars("Loss/learning_rate"))
    if not values:
        return float("nan"), float("nan")
    return values[len(values) // 2], sum(v <= 1.0001e-5 for v in values) / len(values)


if __name__ == "__main__":
    main()
