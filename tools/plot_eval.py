"""The in-training evaluations (Eval/error, paper protocol) of several runs against env-steps and against
wall-clock, one PNG with two panels: the Results' curves of a task's methods side by side.

    python tools/plot_eval.py LABEL=logs/<task>/<run> [LABEL=...] --out docs/<task>_eval.png [--threshold=0.05]

Env-steps are iterations x runner.num_steps_per_env x env.num_envs of each run's config.yaml (the
counts a resumed chunk carries on); wall-clock is each evaluation's time since its chunk's first event,
plus the chunks before (the gaps between chunks do not count; evaluations do).
"""

from __future__ import annotations

import argparse
import glob
import os

import yaml


def eval_curve(run_dir: str) -> tuple[list[float], list[float], list[float]]:
    """(env-steps, minutes, Eval/error) at each evaluation of the run and of the chunks in its events."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    with open(os.path.join(run_dir, "config.yaml")) as f:
        saved = yaml.safe_load(f)
    per_iteration = int(saved["train"]["runner"]["num_steps_per_env"]) * int(saved["env"]["env"]["num_envs"])
    chunks = []  # (first and last wall time of an events file, its evaluations)
    for path in glob.glob(os.path.join(run_dir, "events.out.tfevents.*")):
        acc = EventAccumulator(path, size_guidance={"scalars": 0})
        acc.Reload()
        times = [e.wall_time for tag in acc.Tags().get("scalars", []) for e in acc.Scalars(tag)]
        evals = acc.Scalars("Eval/error") if "Eval/error" in acc.Tags().get("scalars", []) else []
        if times:
            chunks.append((min(times), max(times), evals))
    steps, minutes, errors, before = [], [], [], 0.0
    for start, end, evals in sorted(chunks, key=lambda c: c[0]):
        for e in evals:
            steps.append((e.step + 1) * per_iteration)
            minutes.append((before + e.wall_time - start) / 60.0)
            errors.append(e.value)
        before += end - start  # the gaps between chunks (other sessions) do not count
    return steps, minutes, errors


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="LABEL=run folder")
    parser.add_argument("--out", required=True)
    parser.add_argument("--threshold", type=float, default=None, help="the task's success threshold, drawn as a line")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (by_steps, by_time) = plt.subplots(1, 2, figsize=(11, 3.8), sharey=True)
    for spec in args.runs:
        label, _, run = spec.partition("=")
        steps, minutes, errors = eval_curve(run)
        by_steps.plot([s / 1e6 for s in steps], errors, marker=".", label=label)
        by_time.plot(minutes, errors, marker=".", label=label)
    for ax, xlabel in ((by_steps, "env-steps [M]"), (by_time, "wall-clock of training [min]")):
        if args.threshold is not None:
            ax.axhline(args.threshold, color="grey", linestyle="--", linewidth=1, label="threshold")
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    by_steps.set_ylabel("Eval/error (paper protocol)")
    by_time.legend(fontsize=8)
    fig.suptitle(args.title, fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=90)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
