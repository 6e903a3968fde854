"""Slim a committed chunk's checkpoint in place (humanoid_gym/rl/slim.py): the optimiser state goes, and
a blend's frozen skills where they equal the skill files its config.yaml names; the networks it
trains, iteration and env-steps stay. A resume starts Adam afresh (rl/runner.Runner.load says so) and
reads the skills from those files. A checkpoint slimmed before the learning rate was kept gets the
run's last logged `Loss/learning_rate` (at or before its iteration) from the events beside it.
lab/collect_chunks.sh runs it on every chunk it commits, so runs/ stays small enough for a lent-GPU call.

    python lab/slim_chunk.py runs/<task>/<run>/model_<it>.pt [...]
"""

from __future__ import annotations

import os
import sys

import torch

from humanoid_gym.evaluation.curves import chunks
from humanoid_gym.rl.slim import LEARNING_RATE, run_skill_files, slim_checkpoint
from humanoid_gym.utils.errors import UserError


def logged_learning_rate(run_dir: str, iteration: int) -> float | None:
    """The run's learning rate as its events last logged it at or before `iteration`."""
    logged = {}
    for chunk in chunks(run_dir):
        logged.update(chunk.values("Loss/learning_rate"))
    steps = [step for step in logged if step <= iteration]
    return float(logged[max(steps)]) if steps else None


def slim(path: str) -> tuple[int, int]:
    before = os.path.getsize(path)
    saved = torch.load(path, map_location="cpu", weights_only=False)
    try:
        skill_files = run_skill_files(path)
    except UserError:  # no readable config.yaml beside it: its skills (if any) stay in it
        skill_files = None
    slimmed = slim_checkpoint(saved, skill_files)
    if LEARNING_RATE not in slimmed and "iter" in slimmed:
        logged = logged_learning_rate(os.path.dirname(os.path.abspath(path)), int(slimmed["iter"]))
        if logged is not None:
            slimmed = {**slimmed, LEARNING_RATE: logged}
    if slimmed is not saved:
        torch.save(slimmed, path + ".tmp")
        os.replace(path + ".tmp", path)
    return before, os.path.getsize(path)


if __name__ == "__main__":
    for p in sys.argv[1:]:
        before, after = slim(p)
        print(f"{p}: {before / 1e6:.1f} -> {after / 1e6:.1f} MB")
