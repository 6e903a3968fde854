"""Where a run trained: one entry per training process (the card, its env-steps, its wall-clock),
kept in every checkpoint's infos and carried on by each resume, so a table says which card trained
a run and for how long from the checkpoint alone, across machines and sessions."""

from __future__ import annotations

import os
import time


def card_name(device) -> str:
    """The accelerator's name as CUDA reports it ("NVIDIA H100 80GB HBM3"), or the CPU's thread count."""
    import torch

    dev = torch.device(device)
    if dev.type == "cuda":
        return torch.cuda.get_device_name(dev)
    return f"CPU, {torch.get_num_threads()} of {os.cpu_count()} threads"


class HardwareLedger:
    """The entries of the chunks a run resumed from, plus this process's, written at each save."""

    def __init__(self, device) -> None:
        self.card = card_name(device)
        self.before: list[dict] = []
        self.env_steps_at_start = 0
        self.started: float | None = None

    def start(self) -> None:
        self.started = time.monotonic()

    def resume_from(self, infos: dict, env_steps_before: int) -> None:
        self.before = [dict(e) for e in infos.get("hardware") or []]
        self.env_steps_at_start = int(env_steps_before)

    def entries(self, env_steps: int) -> list[dict]:
        seconds = 0.0 if self.started is None else time.monotonic() - self.started
        return [*self.before, {"card": self.card, "env_steps": int(env_steps) - self.env_steps_at_start,
                               "seconds": round(seconds, 1)}]


def env_steps_per_card(entries: list[dict]) -> dict[str, int]:
    """A ledger's env-steps added up per card, in the order the cards first trained."""
    per_card: dict[str, int] = {}
    for e in entries:
        per_card[e["card"]] = per_card.get(e["card"], 0) + int(e["env_steps"])
    return per_card
