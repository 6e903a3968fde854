"""torchrun support: each rank simulates on its own GPU with its own seed; rank 0 logs."""

from __future__ import annotations

import os


def local_device_and_seed(device: str, seed: int) -> tuple[str, int, bool]:
    """(device, seed, is_main_rank) for this process; unchanged outside torchrun."""
    world_size = int(os.getenv("WORLD_SIZE", "1"))
    if world_size <= 1:
        return device, seed, True
    local_rank = int(os.getenv("LOCAL_RANK", "0"))
    rank = int(os.getenv("RANK", "0"))
    return f"cuda:{local_rank}", seed + rank, rank == 0
