"""Reward and Error of a training run against GPU wall-clock, as one PNG (issue 12's curves).

    python tools/plot_training.py logs/h1_walking/<run> [more run folders, resumed chunks in order] --out docs/h1_walking.png

Reads the TensorBoard events of each folder (Train/mean_reward, Task/error, Perf/collection_time +
Perf/learning_time for the clock); chunks of a resumed run are laid end to end on one time axis.
"""

from __future__ import annotations

import argparse
import glob
import os


def scalars(run_dir: str) -> dict[str, list[tuple[int, float]]]:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    out: dict[str, list[tuple[int, float]]] = {}
    for path in sorted(glob.glob(os.path.join(run_dir, "events.out.tfevents.*"))):
        acc = EventAccumulator(path, size_guidance={"scalars": 0})
        acc.Reload()
        for tag in acc.Tags().get("scalars", []):
            out.setdefault(tag, []).extend((e.step, e.value) for e in acc.Scalars(tag))
    return {tag: sorted(values) for tag, values in out.items()}


def curves(run_dirs: list[str]):
    """(seconds, reward, error) lists over all chunks, the clock summed from rsl_rl's per-iteration times."""
    t, reward, error, clock = [], [], [], 0.0
    for run in run_dirs:
        s = scalars(run)
        times = {step: v for step, v in s.get("Perf/collection_time", [])}
        learn = {step: v for step, v in s.get("Perf/learning_time", [])}
        rew = dict(s.get("Train/mean_reward", []))
        err = dict(s.get("Task/error", []))
        for step in sorted(times):
            clock += times[step] + learn.get(step, 0.0)
            t.append(clock)
            reward.append(rew.get(step, float("nan")))
            error.append(err.get(step, float("nan")))
    return t, reward, error


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run folders, in training order")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--threshold", type=float, default=None, help="success threshold line on the Error axis")
    parser.add_argument("--title", default=None)
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, reward, error = curves(args.runs)
    if not t:
        raise SystemExit(f"error: no TensorBoard scalars in {', '.join(args.runs)}")
    fig, ax = plt.subplots(figsize=(7, 4))
    minutes = [x / 60 for x in t]
    ax.plot(minutes, reward, color="tab:blue", label="mean reward")
    ax.set_xlabel("training wall-clock [min]")
    ax.set_ylabel("mean episode reward", color="tab:blue")
    ax2 = ax.twinx()
    ax2.plot(minutes, error, color="tab:red", label="Error")
    if args.threshold is not None:
        ax2.axhline(args.threshold, color="tab:red", linestyle="--", linewidth=0.8, label="threshold")
    ax2.set_ylabel("Error (task units)", color="tab:red")
    ax.set_title(args.title or os.path.basename(os.path.normpath(args.runs[0])))
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}: {len(t)} iterations, {t[-1] / 60:.1f} min")


if __name__ == "__main__":
    main()
