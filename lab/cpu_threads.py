"""What a CPU training run gets with the default threads when it shares the machine (issue 30's
item 1): env-steps/s of one h1_reaching run alone, of two runs side by side, and of one run beside
the test suite, each with train.py's defaults (one thread, `sim.threads`).

    python lab/cpu_threads.py [--seconds=150] [--backend=mujoco] [--tests="tests/test_skills.py"]

Each run is train.py --num_envs=128 --device=cpu for --seconds (SIGINT), started without
OMP_NUM_THREADS in its environment, so the figure is what a user gets; the rate is the median of
its per-iteration lines after the first 20 (start-up excluded). Run it with nothing else busy.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRAIN = os.path.join(ROOT, "humanoid_gym", "scripts", "train.py")


def start_run(args, logs: str, name: str) -> subprocess.Popen:
    env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}
    env.update(HUMANOID_GYM_LOGS=logs, PYTHONUNBUFFERED="1")
    cmd = ["timeout", "--signal=INT", str(args.seconds), sys.executable, TRAIN, "--task=h1_reaching",
           "--num_envs=128", "--device=cpu", f"--backend={args.backend}", f"--run_name={name}"]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)


def rate(proc: subprocess.Popen) -> float:
    out = proc.communicate()[0]
    rates = [float(m.group(1).replace(",", "")) for m in re.finditer(r"^it \d+/\d+\s+([\d,]+) steps/s", out, re.M)]
    if len(rates) < 25:
        raise SystemExit(f"too few iterations to measure ({len(rates)}):\n{out[-1500:]}")
    return statistics.median(rates[20:])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=int, default=150)
    parser.add_argument("--backend", default="mujoco", choices=("warp", "mujoco"))
    parser.add_argument("--tests", default="tests/test_skills.py tests/test_tasks.py",
                        help="what pytest runs beside the third measurement")
    args = parser.parse_args()
    logs = tempfile.mkdtemp(prefix="cpu_threads_")
    alone = rate(start_run(args, logs, "alone"))
    pair = [start_run(args, logs, "pair_a"), start_run(args, logs, "pair_b")]
    both = [rate(p) for p in pair]
    run = start_run(args, logs, "beside_tests")
    suite = subprocess.Popen([sys.executable, "-m", "pytest", "-q", "-x", *args.tests.split()], cwd=ROOT,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    beside_tests = rate(run)
    suite.kill()
    print(f"\nh1_reaching, 128 worlds, {args.backend}, train.py's default threads; median env-steps/s per run")
    print("| situation | env-steps/s per run | all runs |\n|---|---:|---:|")
    print(f"| one run alone | {alone:,.0f} | {alone:,.0f} |")
    print(f"| two runs side by side | {both[0]:,.0f} / {both[1]:,.0f} | {sum(both):,.0f} |")
    print(f"| one run beside the test suite | {beside_tests:,.0f} | {beside_tests:,.0f} |")


if __name__ == "__main__":
    main()
