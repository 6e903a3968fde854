"""The memory a run will take, known before it is allocated, against what the device has free: a
world count that cannot fit is one error line instead of a process the kernel kills minutes later
with no message."""

from __future__ import annotations

import dataclasses

import mujoco
import mujoco_warp as mjw
import torch
import warp as wp

from humanoid_gym.utils.errors import UserError

# cgroup (v2, v1) limit and usage: in a container MemAvailable is the host's, the limit is ours
_CGROUP_FILES = (("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"),
                 ("/sys/fs/cgroup/memory/memory.limit_in_bytes", "/sys/fs/cgroup/memory/memory.usage_in_bytes"))


def _nbytes(obj) -> int:
    if isinstance(obj, wp.array):
        return obj.capacity or 0
    if dataclasses.is_dataclass(obj):
        return sum(_nbytes(getattr(obj, f.name)) for f in dataclasses.fields(obj))
    return 0


def world_bytes(mj_model: mujoco.MjModel, nconmax: int, njmax: int, batched_fields: tuple[str, ...] = ()) -> int:
    """Bytes each world adds on the device: MuJoCo Warp sizes every Data array from the model and
    these limits, so one world's Data, made on the CPU in milliseconds, weighs what each world does;
    plus its copy of the model fields batched per world (float32 on the device)."""
    with wp.ScopedDevice("cpu"):
        data = mjw.make_data(mj_model, nworld=1, nconmax=nconmax, njmax=njmax)
    return _nbytes(data) + sum(getattr(mj_model, name).size * 4 for name in batched_fields)


def _read_int(path: str) -> int | None:
    try:
        with open(path) as f:
            return int(f.read().split()[0])
    except (OSError, ValueError, IndexError):  # absent, or "max" (no limit)
        return None


def free_bytes(device: torch.device) -> int | None:
    """Memory free for this process on `device`; None where it cannot be told (not Linux)."""
    if device.type == "cuda":
        return torch.cuda.mem_get_info(device)[0]
    free = None
    try:
        with open("/proc/meminfo") as f:
            free = next(int(line.split()[1]) * 1024 for line in f if line.startswith("MemAvailable:"))
    except (OSError, StopIteration, ValueError):
        pass
    for limit_file, usage_file in _CGROUP_FILES:
        limit, usage = _read_int(limit_file), _read_int(usage_file)
        if limit is not None and usage is not None and limit < 2**60:  # v1 writes "no limit" as ~2**63
            free = min(free, limit - usage) if free is not None else limit - usage
    return free


def size_text(n: float) -> str:
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if n >= scale:
            return f"{n / scale:.1f} {unit}"
    return f"{n / 1e3:.0f} kB"


def check_fits(needed: int, device: torch.device, what: str, fix: str) -> None:
    """UserError, with the estimate and what is free, when `needed` bytes cannot fit on `device`."""
    free = free_bytes(device)
    if free is not None and needed > free:
        raise UserError(f"{what} needs about {size_text(needed)} of {device} memory, but {size_text(free)} "
                        f"is free: {fix}")
