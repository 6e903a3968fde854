"""Shrink a committed chunk's TensorBoard events to the curves the README and the stop rule use
(Eval/*, mean reward and episode length, learning rate, Task/error), wall-clock kept, so runs/
stays small enough for a lent-GPU call:  python lab/slim_events.py runs/<task>/<run>"""

from __future__ import annotations

import glob
import os
import sys

KEEP = ("Eval/", "Train/mean_reward", "Train/mean_episode_length", "Loss/learning_rate", "Task/error", "Curriculum/")


def slim(path: str) -> None:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
    from torch.utils.tensorboard import SummaryWriter

    acc = EventAccumulator(path, size_guidance={"scalars": 0})
    acc.Reload()
    folder = os.path.dirname(path)
    out = os.path.join(folder, "slim")
    writer = SummaryWriter(out, filename_suffix="." + os.path.basename(path).split(".", 3)[-1])
    for tag in acc.Tags()["scalars"]:
        if tag.startswith(KEEP):
            for e in acc.Scalars(tag):
                writer.add_scalar(tag, e.value, e.step, walltime=e.wall_time)
    writer.close()
    [new] = glob.glob(os.path.join(out, "events.out.tfevents.*"))
    os.replace(new, path)
    os.rmdir(out)


if __name__ == "__main__":
    for run in sys.argv[1:]:
        for path in sorted(glob.glob(os.path.join(run, "events.out.tfevents.*"))):
            slim(path)
