"""The paper's evaluation protocol and metrics, for one run or several in one table.

    python humanoid_gym/scripts/evaluate.py --task=h1_reaching --load_run=-1
    python humanoid_gym/scripts/evaluate.py --runs=h1_reaching:-1,h1_squatting:-1,h1_walking:<run>

Each run is rebuilt from its saved config with observation noise, pushes and friction randomisation
off, plus the task's `evaluation.overrides` and those of the protocol (`evaluation.paper` /
`evaluation.strict`). --num_envs worlds run in parallel until --rollouts rollouts have ended across
all of them (a rollout is one goal for reaching / squatting / stepping, one episode for walking and
the tasks).

--protocol=paper (default) measures what the reference's evaluate.py measured: task episodes of
2.5 s (FarReach: one long episode, a goal every 5 s, targets ahead-left as the reference drew them),
Error over every rollout with falls included, FootballShoot's Error the mean |ball − goal| over
xyz, walking at 1 m/s holding heading 0, the reference's skipped rollouts skipped.
--protocol=strict: the episodes the policy was trained on, falls excluded from the Error (and
failed), FootballShoot's ||ball − goal||, FarReach targets all around, walking with yaw rate 0.
--terrain=flat evaluates on a plane, --terrain=rough on the reference's 5 x 5 evaluation tiles
(walking's default under both protocols; the tasks are flat); the run label in the table says which.
Per run, markdown / CSV / LaTeX tables and the per-rollout CSV go to <run_dir>/evaluation/, named
after the checkpoint and the protocol; the protocol is a column of every table.
Several runs also print the paper's Table 1 (methods as rows, tasks as columns; --out gets
comparison.{md,csv,tex}).
"""

from __future__ import annotations

import copy
import os

from humanoid_gym.evaluation.protocol import PROTOCOLS, TERRAINS, apply_evaluation_overrides, parse_command, terrain_label
from humanoid_gym.rl.methods import method_label
from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import RUN_FLAGS, check_task, get_args, run_main
from humanoid_gym.utils.errors import UserError

EXTRA = [
    {"name": "--rollouts", "type": int, "default": 20, "min": 1, "help": "rollouts per run (default: 20, as the paper)"},
    {"name": "--runs", "type": str, "default": None,
     "help": "several runs in one table: task:run[:checkpoint],... (run -1 = the latest), or run folders' "
             "paths[:checkpoint] (runs/<task>/<run>: the task is the run's own)"},
    {"name": "--skill", "type": str, "default": None,
     "help": "a skill file (export_skill.py's, e.g. resources/checkpoints/h1/squatting.pt) instead of a run: "
             "evaluated in its skill's env as the task's config classes build it today"},
    {"name": "--out", "type": str, "default": None,
     "help": "folder for the tables: the combined one, and each run's in <task>_<run>/ (default: each run's "
             "evaluation/ folder; a committed chunk's, or a read-only run's, under logs/<task>/<run>/)"},
    {"name": "--protocol", "type": str, "default": "paper", "choices": PROTOCOLS,
     "help": "paper: the reference's evaluation, for tables next to the paper's; strict: this project's (default: paper)"},
    {"name": "--terrain", "type": str, "default": None, "choices": TERRAINS,
     "help": "rough: the reference's 5 x 5 evaluation tiles; flat: a plane (default: the env's, walking rough, tasks flat)"},
    {"name": "--command", "type": str, "default": None,
     "help": "walking: a fixed command v_x,v_y,yaw_rate (m/s, m/s, rad/s) instead of the protocol's 1,0,0 ahead"},
]
DEFAULT_NUM_ENVS = 4
EXAMPLE = ("python humanoid_gym/scripts/evaluate.py --task=h1_reaching --load_run=-1\n"
           "  python humanoid_gym/scripts/evaluate.py --runs=h1_reaching:-1,h1_walking:-1 --out=tables")


def evaluate_run(args) -> tuple[str, dict]:
    """Evaluate --task/--load_run/--checkpoint; writes its tables, returns (label, summary)."""
    # torch, warp and mujoco (and numpy) load here, after the flags are parsed: a bad flag answers at once
    from humanoid_gym.evaluation.evaluator import idle_error
    from humanoid_gym.evaluation.rollouts import run_protocol
    from humanoid_gym.evaluation.tables import env_steps_text, rollouts_csv, write_tables
    from humanoid_gym.run import load_run, print_run_config
    from humanoid_gym.utils.plots import BlendWeightRecorder

    protocol = getattr(args, "protocol", None) or "paper"
    terrain = getattr(args, "terrain", None)
    command = parse_command(getattr(args, "command", None))

    def protocol_overrides(cfg):
        apply_evaluation_overrides(cfg, protocol, terrain, command)

    if getattr(args, "print_config", False):  # the config load_run would build, by layer; nothing is built
        print_run_config(args, DEFAULT_NUM_ENVS, protocol_overrides, f"evaluation protocol: {protocol}")
        return "", {}
    run, env, runner = load_run(args, default_num_envs=DEFAULT_NUM_ENVS, edit_env_cfg=protocol_overrides)
    env_cfg, train_cfg, run_dir, checkpoint = run.env_cfg, run.train_cfg, run.run_dir, run.checkpoint
    # checked before any rollout: the run's evaluation/ (a committed chunk's goes under logs/), or --out
    out_dir = runs.output_dir(run_dir, "evaluation", os.path.join(args.out, f"{run.task}_{os.path.basename(run_dir)}")
                              if getattr(args, "out", None) else None)
    policy = runner.get_inference_policy(device=str(env.device))
    if BlendWeightRecorder.applies(policy):  # a blended task: keep env 0's per-joint skill weights
        policy = BlendWeightRecorder(policy)
    try:
        rollouts, summary = run_protocol(env, policy, args.rollouts, protocol)
    except NotImplementedError as e:
        raise UserError(f"task '{run.task}' cannot be evaluated: {e}") from None
    if len(rollouts) < args.rollouts:
        print(f"warning: only {len(rollouts)} of {args.rollouts} rollouts ended within the step limit")
    summary.update(task=run.task, method=method_label(train_cfg), run=os.path.basename(run_dir),
                   terrain=terrain_label(env_cfg), env_steps=runner.env_steps_before or None,
                   idle_error=idle_error(env, args.rollouts))
    tag = os.path.splitext(os.path.basename(checkpoint))[0]
    label = f"{run.task} {os.path.basename(run_dir)} {tag}"
    if summary["env_steps"]:  # what the policy trained on (checkpoints from before this was saved: unknown)
        label += f" ({env_steps_text(summary['env_steps'])} env-steps)"
    if terrain or summary["terrain"] != "flat":  # flat is every task's ground: named only when asked for
        label += f" ({summary['terrain']})"
    tag += f"_{protocol}"  # file names: both protocols' tables can sit side by side
    if terrain:
        tag += f"_{terrain}"
    if command is not None:
        label += " (command " + ",".join(f"{v:g}" for v in command) + ")"
        tag += "_command_" + "_".join(f"{v:g}" for v in command)
    write_tables(out_dir, tag, [(label, summary)])
    with open(os.path.join(out_dir, f"{tag}_rollouts.csv"), "w") as f:
        f.write(rollouts_csv(rollouts))
    if isinstance(policy, BlendWeightRecorder):  # the weights over env 0's first rollout
        first = next((r.end_step + 1 for r in rollouts if r.env == 0), None)
        policy.save(env.dof_names, env.dt, os.path.join(out_dir, f"{tag}_blend_weights.png"), first)
    print(f"evaluated {checkpoint} ({protocol} protocol): {summary['rollouts']} rollouts on {env.num_envs} envs -> {out_dir}")
    return label, summary


def evaluate_skill_file(args) -> tuple[str, dict]:
    """Evaluate a skill file in the task its run trained (recorded in the file; older files:
    `<robot>_<skill>`), built from the config classes (no run folder)."""
    from types import SimpleNamespace

    from humanoid_gym.evaluation.evaluator import idle_error
    from humanoid_gym.evaluation.rollouts import run_protocol
    from humanoid_gym.run import skill_file_in_its_env

    if not os.path.isfile(args.skill):
        raise UserError(f"--skill={args.skill}: no such file")
    if "variant" in getattr(args, "flags_given", ()):
        raise UserError("--variant rebuilds a run of that variant; a skill file is evaluated in the task it records: "
                        "drop --variant")
    protocol = getattr(args, "protocol", None) or "paper"
    world = SimpleNamespace(num_envs=args.num_envs or DEFAULT_NUM_ENVS, device=args.device, seed=args.seed,
                            threads=args.threads, backend=args.backend)
    task, env, env_cfg, skill = skill_file_in_its_env(args.skill, world, protocol, getattr(args, "terrain", None),
                                                      parse_command(args.command), task=given_task(args))
    _, summary = run_protocol(env, lambda obs: skill(obs["policy"]), args.rollouts, protocol)
    summary.update(task=task, method="skill file", run=os.path.basename(args.skill), terrain=terrain_label(env_cfg),
                   env_steps=None, idle_error=idle_error(env, args.rollouts))
    label = f"{task} {args.skill}" + (f" ({summary['terrain']})" if summary["terrain"] != "flat" else "")
    print(f"evaluated {args.skill} ({protocol} protocol): {summary['rollouts']} rollouts on {env.num_envs} envs")
    return label, summary


def given_task(args) -> str | None:
    """--task as the user gave it with --skill (None when not named): a skill file is evaluated in
    the task its run trained, so another task is refused, not silently ignored."""
    return args.task if "task" in getattr(args, "flags_given", ()) else None


def run_specs(args) -> list[tuple[str, str, int | None]]:
    """(task, load_run, checkpoint) from --runs, or from --task with a comma list in --load_run."""
    if args.runs:
        specs = []
        for item in filter(None, (s.strip() for s in args.runs.split(","))):
            parts = item.split(":")
            if runs.is_path(parts[0]):  # a run folder's path (runs/<task>/<run>[:checkpoint]): its own task
                folder = parts[0].rstrip("/")
                if not os.path.isdir(folder):
                    raise UserError(f"--runs entry '{item}': no run folder {folder}")
                parts = [str(runs.load_config(folder).get("task")), folder, *parts[1:]]
            check_task(parts[0])
            run = parts[1] if len(parts) > 1 and parts[1] else "-1"
            if len(parts) > 2 and parts[2] and not parts[2].lstrip("-").isdigit():
                raise UserError(f"--runs entry '{item}': the checkpoint must be an iteration number")
            specs.append((parts[0], run, int(parts[2]) if len(parts) > 2 and parts[2] else args.checkpoint))
        return specs
    return [(args.task, run.strip(), args.checkpoint) for run in (args.load_run or "-1").split(",")]


def evaluate(args) -> list[tuple[str, dict]]:
    # torch loads here, after the flags are parsed
    from humanoid_gym.evaluation import comparison
    from humanoid_gym.evaluation.tables import markdown_table, write_tables

    rows = []
    if getattr(args, "out", None) and not getattr(args, "print_config", False):
        runs.writable_folder(args.out)  # before any rollout: a bad --out is one line, not a lost evaluation
    if getattr(args, "skill", None):
        rows.append(evaluate_skill_file(args))
    for task, run, checkpoint in ([] if getattr(args, "skill", None) else run_specs(args)):
        one = copy.copy(args)
        one.task, one.load_run, one.checkpoint = task, run, checkpoint
        rows.append(evaluate_run(one))
    if getattr(args, "print_config", False):
        return []
    print(markdown_table(rows), end="")
    if args.out:
        write_tables(args.out, f"evaluation_{getattr(args, 'protocol', None) or 'paper'}", rows)
    if len(rows) > 1:  # the paper's Table 1: methods x tasks
        print("\n" + comparison.markdown(rows), end="")
        if args.out:
            for ext, text in (("md", comparison.markdown(rows)), ("csv", comparison.csv_text(rows)),
                              ("tex", comparison.latex(rows))):
                with open(os.path.join(args.out, f"comparison.{ext}"), "w") as f:
                    f.write(text)
    return rows


def main() -> None:
    evaluate(get_args("Evaluate trained runs with the paper's metrics (Error, success, Tilt, h, tau, P).", EXTRA,
                      flags=(*RUN_FLAGS, "print_config"), example=EXAMPLE,
                      defaults={"num_envs": DEFAULT_NUM_ENVS, "load_run": -1}))


if __name__ == "__main__":
    run_main(main)
