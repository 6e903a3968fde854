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


def idle_level(run_dir: str) -> float | None:
    """The run's logged idle level (Eval/idle_error: an untouched object, a held pose), the newest."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    newest = None
    for path in glob.glob(os.path.join(run_dir, "events.out.tfevents.*")):
        acc = EventAccumulator(path, size_guidance={"scalars": 0})
        acc.Reload()
        if "Eval/idle_error" in acc.Tags().get("scalars", []):
            last = acc.Scalars("Eval/idle_error")[-1]
            newest = last if newest is None or last.wall_time > newest.wall_time else newest
    return None if newest is None else newest.value


def eval_curve(run_dir: str, chunk_envs: list[int] | None = None) -> tuple[list[float], list[float], list[float]]:
    """(env-steps, minutes, Eval/error) at each evaluation of the run and of the chunks in its events.
    Env-steps are Eval/env_steps where the events have them, else counted from the iterations with
    `chunk_envs` (worlds of each chunk, oldest first; default: the run's own config's for all)."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    with open(os.path.join(run_dir, "config.yaml")) as f:
        saved = yaml.safe_load(f)
    steps_per_env = int(saved["train"]["runner"]["num_steps_per_env"])
    chunks = []  # (first and last wall time of an events file, its evaluations, their env-steps if logged)
    for path in glob.glob(os.path.join(run_dir, "events.out.tfevents.*")):
        acc = EventAccumulator(path, size_guidance={"scalars": 0})
        acc.Reload()
        tags = acc.Tags().get("scalars", [])
        times = [e.wall_time for tag in tags for e in acc.Scalars(tag)]
        evals = acc.Scalars("Eval/error") if "Eval/error" in tags else []
        logged = {e.step: e.value for e in acc.Scalars("Eval/env_steps")} if "Eval/env_steps" in tags else {}
        its = [e.step for e in acc.Scalars("Train/mean_reward")] if "Train/mean_reward" in tags else []
        if times:
            chunks.append((min(times), max(times), evals, logged, (min(its), max(its)) if its else None))
    chunks.sort(key=lambda c: c[0])
    envs = chunk_envs or [int(saved["env"]["env"]["num_envs"])] * len(chunks)
    if len(envs) != len(chunks):
        raise SystemExit(f"{run_dir}: {len(chunks)} chunks of events, {len(envs)} world counts given")
    steps, minutes, errors, before, done_steps, done_it = [], [], [], 0.0, 0.0, -1
    for (start, end, evals, logged, its), worlds in zip(chunks, envs):
        first = its[0] if its else done_it + 1  # the chunk's own iterations, at its own worlds
        for e in evals:
            steps.append(logged.get(e.step, done_steps + (e.step - first + 1) * steps_per_env * worlds))
            minutes.append((before + e.wall_time - start) / 60.0)
            errors.append(e.value)
        if its:
            done_steps += (its[1] - first + 1) * steps_per_env * worlds
            done_it = its[1]
        before += end - start  # the gaps between chunks (other sessions) do not count
    return steps, minutes, errors


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="LABEL=run folder[@worlds of each chunk, oldest first]")
    parser.add_argument("--out", required=True)
    parser.add_argument("--threshold", type=float, default=None, help="the task's success threshold, drawn as a line")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (by_steps, by_time) = plt.subplots(1, 2, figsize=(11, 3.8), sharey=True)
    top = 0.0
    for spec in args.runs:
        label, _, run = spec.partition("=")
        run, _, envs = run.partition("@")  # LABEL=run@128,128,4096: each chunk's worlds
        steps, minutes, errors = eval_curve(run, [int(n) for n in envs.split(",")] if envs else None)
        # an evaluation whose Error is off any scale (a world that blew up) is named, not drawn to scale
        for s_, e in zip(steps, errors):
            if not e < 10.0:
                print(f"{label}: evaluation at {s_ / 1e6:.1f}M env-steps has Error {e:.3g}: above the plot")
        top = max([top] + [e for e in errors if e < 10.0])
        line, = by_steps.plot([s / 1e6 for s in steps], errors, marker=".", label=label)
        by_time.plot(minutes, errors, marker=".", label=label)
        idle = idle_level(run)
        if idle is not None:  # the level the curve must leave, in the run's colour
            for ax in (by_steps, by_time):
                ax.axhline(idle, color=line.get_color(), linestyle=":", linewidth=1, label=f"{label}: idle")
            top = max(top, idle)
    for ax, xlabel in ((by_steps, "env-steps [M]"), (by_time, "wall-clock of training [min]")):
        if args.threshold is not None:
            ax.axhline(args.threshold, color="grey", linestyle="--", linewidth=1, label="threshold")
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    by_steps.set_ylabel("Eval/error (paper protocol)")
    by_steps.set_ylim(0.0, 1.1 * top if top > 0 else None)
    by_time.legend(fontsize=8)
    fig.suptitle(args.title, fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=90)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
