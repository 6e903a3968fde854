"""The paper's evaluation protocol as pieces that evaluate.py, sim2sim.py and view.py share: the
config overrides of a protocol and terrain (envs/base/protocol.py, which training's periodic
evaluation uses too), the walking command, the rollout loop (utils/metrics.py), and the tables.

Scripts import this module before their flags are parsed, so torch (through utils/metrics.py) is
imported only by the functions that step an env or write a table: a bad flag fails at once.
"""

from __future__ import annotations

import math
import os

from humanoid_gym.envs.base.protocol import PROTOCOLS, TERRAINS, apply_evaluation_overrides  # noqa: F401 (re-exported)
from humanoid_gym.utils.errors import UserError


def run_rollouts(env, policy, rollouts: int, **options):
    """utils/metrics.run_rollouts (imported here, when an env steps: see the module's docstring)."""
    from humanoid_gym.utils.metrics import run_rollouts as collect

    return collect(env, policy, rollouts, **options)


def parse_command(flag: str | None) -> list[float] | None:
    """--command=v_x,v_y,yaw_rate -> three finite floats."""
    if flag is None:
        return None
    try:
        values = [float(v) for v in flag.split(",")]
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise UserError(f"--command={flag}: give three numbers v_x,v_y,yaw_rate, e.g. --command=0,0.5,0")
    return values


def terrain_label(env_cfg) -> str:
    t = env_cfg.terrain
    return "flat" if t.mesh_type == "plane" else f"rough {t.num_rows}x{t.num_cols}"


def write_tables(out_dir: str, name: str, rows) -> None:
    """`rows` of (label, metrics.summarize(...)) as <name>.md, .csv and .tex in `out_dir`."""
    from humanoid_gym.utils import metrics  # torch only once a table is written: see the module's docstring

    os.makedirs(out_dir, exist_ok=True)
    for ext, text in (("md", metrics.markdown_table(rows)), ("csv", metrics.csv_table(rows)),
                      ("tex", metrics.latex_table(rows))):
        with open(os.path.join(out_dir, f"{name}.{ext}"), "w") as f:
            f.write(text)
