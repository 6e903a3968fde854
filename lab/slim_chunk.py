"""Drop the optimiser state from a committed chunk's checkpoint (two thirds of a PPO checkpoint): the
networks, iteration and env-steps stay, and a resume starts Adam afresh (rl/runner.Runner.load says so).
lab/collect_chunks.sh runs it on every chunk it commits, so runs/ stays small enough for a lent-GPU call.

    python lab/slim_chunk.py runs/<task>/<run>/model_<it>.pt [...]
"""

from __future__ import annotations

import os
import sys

import torch


def slim(path: str) -> tuple[int, int]:
    before = os.path.getsize(path)
    saved = torch.load(path, map_location="cpu", weights_only=False)
    if "optimizer_state_dict" in saved and "actor_state_dict" in saved:  # a PPO checkpoint (not DreamerV3's)
        del saved["optimizer_state_dict"]
        torch.save(saved, path + ".tmp")
        os.replace(path + ".tmp", path)
    return before, os.path.getsize(path)


if __name__ == "__main__":
    for p in sys.argv[1:]:
        before, after = slim(p)
        print(f"{p}: {before / 1e6:.1f} -> {after / 1e6:.1f} MB")
