"""A run's curves as one PNG (matplotlib: the `plots` extra):

    python humanoid_gym/scripts/plot.py eval LABEL=logs/<task>/<run> [LABEL=...] --out docs/<task>_eval.png [--threshold=0.05]
    python humanoid_gym/scripts/plot.py training logs/<task>/<run> [more folders, resumed chunks in order] --out run.png

`eval`: the in-training evaluations (Eval/error, paper protocol) of several runs against env-steps and
against wall-clock, side by side, each run's idle level dotted in its colour (LABEL=run@128,128,4096
gives each chunk's worlds where its events have no Eval/env_steps). `training`: mean reward and
Task/error against rsl_rl's per-iteration clock. evaluation/curves.py reads the events.
"""

from __future__ import annotations

import argparse
import os

from humanoid_gym.utils.cli import run_main
from humanoid_gym.utils.errors import UserError


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise UserError("plot.py draws with matplotlib: pip install -e '.[plots]'") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, out: str) -> None:
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=90)


def plot_eval(specs: list[str], out: str, threshold: float | None, title: str) -> None:
    from humanoid_gym.evaluation.curves import chunks, eval_curve, idle_level

    plt = _pyplot()
    fig, (by_steps, by_time) = plt.subplots(1, 2, figsize=(11, 3.8), sharey=True)
    top, drawn = 0.0, 0
    for spec in specs:
        label, _, run = spec.partition("=") if "=" in spec else (os.path.basename(spec.rstrip("/")), "", spec)
        run, _, envs = run.partition("@")
        try:
            chunk_envs = [int(n) for n in envs.split(",")] if envs else None
        except ValueError:
            raise UserError(f"'{spec}': the worlds after @ are whole numbers, one per chunk (e.g. @128,4096)") from None
        found = chunks(run)  # read once: the curve and the idle level come from the same events
        steps, minutes, errors = eval_curve(run, chunk_envs, found)
        drawn += len(errors)
        # an evaluation whose Error is off any scale (a world that blew up) is named, not drawn to scale
        for s, e in zip(steps, errors):
            if not e < 10.0:
                print(f"{label}: evaluation at {s / 1e6:.1f}M env-steps has Error {e:.3g}: above the plot")
        top = max([top] + [e for e in errors if e < 10.0])
        line, = by_steps.plot([s / 1e6 for s in steps], errors, marker=".", label=label)
        by_time.plot(minutes, errors, marker=".", label=label)
        idle = idle_level(run, found)
        if idle is not None:  # the level the curve must leave, in the run's colour
            for ax in (by_steps, by_time):
                ax.axhline(idle, color=line.get_color(), linestyle=":", linewidth=1, label=f"{label}: idle")
            top = max(top, idle)
    if not drawn:
        raise UserError(f"no in-training evaluation (Eval/error) in {', '.join(specs)}")
    for ax, xlabel in ((by_steps, "env-steps [M]"), (by_time, "wall-clock of training [min]")):
        if threshold is not None:
            ax.axhline(threshold, color="grey", linestyle="--", linewidth=1, label="threshold")
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    by_steps.set_ylabel("Eval/error (paper protocol)")
    by_steps.set_ylim(0.0, 1.1 * top if top > 0 else None)
    by_time.legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    _save(fig, out)
    print(f"wrote {out}: {drawn} evaluations of {len(specs)} run(s)")


def plot_training(runs: list[str], out: str, threshold: float | None, title: str) -> None:
    from humanoid_gym.evaluation.curves import training_curve

    t, reward, error = training_curve(runs)
    if not t:
        raise UserError(f"no TensorBoard scalars in {', '.join(runs)}")
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    minutes = [x / 60 for x in t]
    ax.plot(minutes, reward, color="tab:blue", label="mean reward")
    ax.set_xlabel("training wall-clock [min]")
    ax.set_ylabel("mean episode reward", color="tab:blue")
    ax2 = ax.twinx()
    ax2.plot(minutes, error, color="tab:red", label="Error")
    if threshold is not None:
        ax2.axhline(threshold, color="tab:red", linestyle="--", linewidth=0.8, label="threshold")
    ax2.set_ylabel("Error (task units)", color="tab:red")
    ax.set_title(title or os.path.basename(os.path.normpath(runs[0])))
    fig.tight_layout()
    _save(fig, out)
    print(f"wrote {out}: {len(t)} iterations, {t[-1] / 60:.1f} min")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, as every script's bad input
        raise UserError(f"{message} (see plot.py --help)")


def main(argv: list[str] | None = None) -> None:
    parser = _Parser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("kind", choices=("eval", "training"), help="the in-training evaluations, or reward and Error")
    parser.add_argument("runs", nargs="+", help="run folders (eval: LABEL=folder[@worlds of each chunk])")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--threshold", type=float, default=None, help="the task's success threshold, drawn as a line")
    parser.add_argument("--title", default="")
    args = parser.parse_args(argv)
    if not args.out.endswith(".png"):
        raise UserError(f"--out is a .png file (got {args.out})")
    draw = plot_eval if args.kind == "eval" else plot_training
    draw(args.runs, args.out, args.threshold, args.title)


if __name__ == "__main__":
    run_main(main)
