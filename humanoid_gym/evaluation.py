"""The paper's evaluation protocol as pieces that evaluate.py, sim2sim.py and view.py share: the
config overrides of a protocol, terrain and walking command, the rollout loop, and the tables.

Scripts import this module before their flags are parsed, so torch (through utils/metrics.py) is
imported only by the functions that step an env or write a table: a bad flag fails at once.
"""

from __future__ import annotations

import copy
import math
import os

from humanoid_gym.envs.base.base_config import update_from_dict
from humanoid_gym.utils.errors import UserError

PROTOCOLS = ("paper", "strict")  # the config groups evaluation.paper / evaluation.strict
TERRAINS = ("rough", "flat")


def run_rollouts(env, policy, rollouts: int, max_steps: int | None = None, skip_first_rollouts: int = 0,
                 skip_first_steps: int = 0, on_step=None):
    """Step `env` with `policy` until `rollouts` rollouts have ended (after the skipped ones, see
    metrics.RolloutCollector); returns them (metrics.Rollout). `on_step(step)`, if given, runs after
    each env step (a video's frame)."""
    import torch  # torch only once an env steps: see the module's docstring

    from humanoid_gym.utils.metrics import RolloutCollector, step_quantities

    collector = RolloutCollector(env.num_envs, device=env.device, skip_first_rollouts=skip_first_rollouts,
                                 skip_first_steps=skip_first_steps)
    if max_steps is None:  # every env ends a rollout at least once an episode
        per_env = math.ceil(rollouts / env.num_envs) + skip_first_rollouts + 1
        max_steps = skip_first_steps + per_env * env.max_episode_length
    obs = env.get_observations()
    # no_grad, not inference_mode: buffers the env re-creates here must stay usable outside
    with torch.no_grad():
        while len(collector.rollouts) < rollouts and collector.step < max_steps:
            obs, _, dones, extras = env.step(policy(obs))
            quantities = step_quantities(env.base_euler, env.root_pos[:, 2], env.torques, env.dof_vel)
            collector.record(quantities, env.evaluation_error(), env.rollout_boundary(), dones, extras["time_outs"])
            if on_step is not None:
                on_step(collector.step)
    return collector.rollouts[:rollouts]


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


def apply_evaluation_overrides(env_cfg, protocol: str = "paper", terrain: str | None = None,
                               command: list[float] | None = None) -> None:
    """The task's evaluation overrides, then the protocol's (`evaluation.paper` / `.strict`), then
    --terrain: `flat` a plane, `rough` the evaluation tiles (`evaluation.rough_terrain`), then
    --command: walking's fixed (v_x, v_y, yaw rate), the yaw rate given, not a heading held."""
    update_from_dict(env_cfg, copy.deepcopy(env_cfg.evaluation.overrides or {}))
    update_from_dict(env_cfg, copy.deepcopy(getattr(env_cfg.evaluation, protocol).overrides or {}))
    if terrain == "flat":
        env_cfg.terrain.mesh_type = "plane"
    elif terrain == "rough":
        update_from_dict(env_cfg, {"terrain": copy.deepcopy(env_cfg.evaluation.rough_terrain)})
    if command is not None:
        if not hasattr(getattr(env_cfg, "commands", None), "fixed"):
            raise UserError("--command is for the walking skill, whose goal is a velocity command")
        env_cfg.commands.fixed, env_cfg.commands.heading_command = list(command), False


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
