"""rsl_rl's Logger with this project's console: one line per iteration, rsl_rl's full block every
`full_log_interval` iterations (every iteration when verbose), no escape codes when stdout is not a
terminal, and rsl_rl's other prints kept for --verbose."""

from __future__ import annotations

import contextlib
import datetime
import io
import os
import re
import statistics
import sys

from rsl_rl.utils.logger import Logger

_ESCAPES = re.compile(r"\x1b\[[0-9;]*m")


def iteration_line(it: int, total_it: int, fps: float, rewards, lengths, error: float | None, eta_s: float,
                   progress: str = "") -> str:
    """The compact console line of iteration `it`, numbered as rsl_rl numbers it, from 0 ("it 4/5" is the
    fifth of five, as rsl_rl's "Learning iteration 4/5"; its checkpoint is model_4.pt, its TensorBoard
    step 4): `rewards` and `lengths` of
    the episodes ended lately (empty: none yet), the logged Error (None: nothing measured yet), and
    `progress`, the learner's own words after the rate."""
    line = f"it {it}/{total_it}  {fps:,.0f} steps/s" + (f"  {progress}" if progress else "")
    if rewards:
        line += f"  reward {statistics.mean(rewards):.2f}  ep len {statistics.mean(lengths):.0f}"
    else:  # a held Error would read 0 here: nothing has been measured yet
        line += "  no episode ended yet"
    if error is not None:
        line += f"  error {error:.3f}"
    return f"{line}  ETA {datetime.timedelta(seconds=int(eta_s))}"


class StopTraining(Exception):
    """Raised by an `after_iteration` step: the way out of rsl_rl's learning loop (it has no other)."""


class CompactLogger(Logger):
    """Takes rsl_rl's Logger arguments plus `full_log_interval` and `verbose`. After each `log`,
    `error` is the iteration's mean logged Task/error, or None while it means nothing yet."""

    def __init__(self, *args, full_log_interval: int = 50, verbose: bool = False, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.full_log_interval = max(int(full_log_interval), 1)
        self.verbose = verbose
        self.error: float | None = None
        # the runner's per-iteration step (evaluation, stop rule), called after each log: rsl_rl's
        # loop calls nothing else between its iterations
        self.after_iteration = None

    def _quiet(self):
        return contextlib.nullcontext() if self.verbose else contextlib.redirect_stdout(io.StringIO())

    def init_logging_writer(self) -> None:
        with self._quiet():  # rsl_rl reports every repository it cannot find a git state for
            super().init_logging_writer()
        git_dir = os.path.join(self.log_dir or "", "git")
        if os.path.isdir(git_dir) and not os.listdir(git_dir):  # an installed copy outside a repository
            os.rmdir(git_dir)

    def log(self, it: int, start_it: int, total_it: int, collect_time: float, learn_time: float,
            *args, **kwargs) -> None:
        # read before rsl_rl's log, which clears the episode extras
        errors = [float(e["Task/error"]) for e in self.ep_extras if "Task/error" in e]
        # the logged Error is held between rollout ends and starts at 0: it means something only
        # once an episode has ended
        self.error = statistics.mean(errors) if errors and self.rewbuffer else None
        block = io.StringIO()
        with contextlib.redirect_stdout(block):  # rsl_rl also writes TensorBoard scalars here
            super().log(it, start_it, total_it, collect_time, learn_time, *args, **kwargs)
        self.print_iteration(it, start_it, total_it, collect_time, learn_time, block.getvalue())
        if self.after_iteration is not None:
            self.after_iteration(it)

    def abort_logging_writer(self) -> None:
        # rsl_rl aborts the writer on any exception out of its loop; the stop rule's is a finished run
        if not isinstance(sys.exc_info()[1], StopTraining):
            super().abort_logging_writer()

    def print_iteration(self, it, start_it, total_it, collect_time, learn_time, block) -> None:
        if self.writer is None:
            return
        done = it + 1 - start_it
        if self.verbose or done == 1 or (it + 1) % self.full_log_interval == 0 or it + 1 == total_it:
            print(block if sys.stdout.isatty() else _ESCAPES.sub("", block), end="", flush=True)
            return
        steps = self.cfg["num_steps_per_env"] * self.num_envs * self.gpu_world_size
        fps = steps / max(collect_time + learn_time, 1e-9)
        eta = self.tot_time / done * (total_it - it - 1)
        print(iteration_line(it, total_it, fps, self.rewbuffer, self.lenbuffer, self.error, eta), flush=True)
