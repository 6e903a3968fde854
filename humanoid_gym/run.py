"""A run, resolved once: `resolve(args)` reads the command line once (never writing it back) and
returns a frozen `Run` that holds everything the env and the runner are built from; `Run.make_env()`,
`Run.make_runner(env, log_dir)` and `Run.folder()` build them and locate nothing.

    run = resolve(args)                      # train.py: a new run, or --resume of a saved one
    run = resolve(args, "evaluation protocol")   # play.py, evaluate.py: a trained run rebuilt
    env = run.make_env(); runner = run.make_runner(env, log_dir)

Every value-setting step is inside `resolve`, in this order: the dynamics variant (--variant: the
task `<task>_<variant>`), the task's config classes, the method and its skills, a saved run's
config.yaml, the run flags, the vision groups, a script's own edits, the worlds (--num_envs or the
CPU's default), --threads and --backend, the PPO profile, torchrun's device and seed; for a rebuild
the training randomisation off and the protocol's edit before the worlds. `--print_config` shows
the layers (envs/base/config_layers.py). legged_gym's `task_registry.make_env` / `make_alg_runner`
are adapters over this module (legged_gym_api.py).
"""

from __future__ import annotations

import copy
import dataclasses
import os
import random
from typing import Any

import numpy as np
import torch
from rsl_rl.utils.utils import resolve_callable

from humanoid_gym.envs.base.base_config import derive, to_dict
from humanoid_gym.envs.base.config_layers import ConfigLayers
from humanoid_gym.envs.base.legged_robot import LeggedRobot
from humanoid_gym.envs.robots.robot import DYNAMICS
from humanoid_gym.evaluation.evaluator import STOP_RULES, Evaluator, StopRule
from humanoid_gym.evaluation.protocol import evaluation_config, training_randomisation_off
from humanoid_gym.registry import config_layers, task_registry
from humanoid_gym.rl.distributed import local_device_and_seed
from humanoid_gym.rl.methods import run_tag
from humanoid_gym.rl.profiles import resolve_ppo_profile
from humanoid_gym.rl.runner import Runner, rsl_rl_config
from humanoid_gym.rl.skill_files import check_skill_sources
from humanoid_gym.rl.skills import SKILL_FORMAT, load_skill, resolve_skills
from humanoid_gym.sim.scene import actuator_count
from humanoid_gym.utils import runs
from humanoid_gym.utils.cli import CPU_NUM_ENVS, check_seed, check_task, default_device, is_verbose
from humanoid_gym.utils.config_check import check_values
from humanoid_gym.utils.errors import UserError


@dataclasses.dataclass(frozen=True)
class Run:
    """What a run is built from; made by `resolve`, never by hand."""

    task: str
    env_cfg: Any
    train_cfg: Any
    device: str
    seed: int
    where: str  # where the values came from: the task's config, or a saved run's config.yaml
    run_dir: str | None = None  # the saved run resumed or rebuilt (None: a new training run)
    checkpoint: str | None = None  # its checkpoint that training continues from or that is rebuilt
    profile: str | None = None  # the PPO profile applied (None: a saved run's values stand)
    is_main_rank: bool = True  # False on a distributed run's other ranks, which write no run folder
    protocol: str | None = None  # None: training; else the protocol a trained run is rebuilt under
    layers: ConfigLayers | None = None  # each layer's values, for --print_config
    skills: dict | None = None  # a blended task's skills, resolved (rl/skills.resolve_skills: arch and file)

    def make_env(self):
        """The env, seeded with the run's seed, on its device."""
        set_seed(self.seed)
        use_threads(self.env_cfg.sim.threads)
        print(building_line(self.task, self.env_cfg, self.device), flush=True)
        return task_registry.get_task_class(self.task)(cfg=self.env_cfg, device=self.device)

    def make_runner(self, env, log_dir: str | None = None):
        """The method's runner for `env`, with the run's checkpoint loaded: training continues from it
        (with the in-training evaluation and stop rule); a rebuild only plays it."""
        if self.protocol is not None:
            runner = build_runner(env, self.train_cfg, skills=self.skills)
            runner.load(str(self.checkpoint), for_training=False)
            return runner
        runner = build_runner(env, self.train_cfg, log_dir, *make_evaluator(env, self.train_cfg), skills=self.skills)
        if self.checkpoint is not None:
            runner.load(self.checkpoint)
            print(f"resuming from {self.checkpoint} at iteration {runner.current_learning_iteration}", flush=True)
        return runner

    def folder(self) -> runs.RunFolder | runs.NoRunFolder:
        """The run's folder, made now (a `with` removes it again if the run gets no checkpoint)."""
        if not self.is_main_rank:
            return runs.NoRunFolder()
        return runs.RunFolder(self.train_cfg.runner.experiment_name, run_folder_name(self.env_cfg, self.train_cfg))

    def folder_line(self, folder) -> str:
        ppo = self.profile is not None and self.train_cfg.method.name != "dreamerv3"
        return f"run folder: {folder.path}" + (f" (PPO profile: {self.profile})" if ppo else "")


def resolve(args, protocol: str | None = None, *, method: str | None = None, skills: list[str] | None = None,
            vision: list[str] | None = None, default_num_envs: int = 1, edit_env_cfg=None,
            layers: ConfigLayers | None = None) -> Run:
    """The one resolution of a run from the flags (--task, --resume/--load_run/--checkpoint, ...), a
    saved run's config.yaml, the method and the protocol, each layer applied once; `layers` records
    them for --print_config. Nothing is built and `args` is not written.

    `protocol` None: what train.py trains (method, skills and vision groups as parsed from its
    flags). A protocol's name ("evaluation protocol", "evaluation protocol: strict"): the trained run
    --load_run names, rebuilt as play.py and evaluate.py use it, `default_num_envs` worlds unless
    --num_envs says otherwise, the training randomisation off and `edit_env_cfg(env_cfg)` applied
    (for training `edit_env_cfg` is a script's own settings, applied after the vision groups)."""
    check_task(args.task, task_registry.task_names())
    task = variant_task(args.task, getattr(args, "variant", None))
    if protocol is None:
        return _for_training(args, task, method, skills, vision, edit_env_cfg, layers)
    return _rebuilt(args, task, protocol, default_num_envs, edit_env_cfg, layers)


def variant_task(task: str, variant: str | None) -> str:
    """`task`, or with a dynamics variant other than the project's the task `<task>_<variant>`
    (registered now: the task's config classes with envs/robots/robot.py's DYNAMICS values written
    in, its own experiment folder), so its run folder rebuilds as trained."""
    if variant in (None, "project"):
        return task
    if variant not in DYNAMICS:
        raise UserError(f"--variant is one of {', '.join(DYNAMICS)}, not {variant!r}")
    name = f"{task}_{variant}"
    if name not in task_registry.task_classes:
        env_cfg, train_cfg = task_registry.env_cfgs[task], task_registry.train_cfgs[task]
        variant_cfg = derive(type(env_cfg), type(env_cfg).__name__ + variant.title(), DYNAMICS[variant])
        train = copy.deepcopy(train_cfg)
        train.runner.experiment_name = name
        task_registry.register(name, task_registry.get_task_class(task), variant_cfg(), train)
    return name


def _for_training(args, task, method, skills, vision, edit_env_cfg, layers) -> Run:
    """Training's layers in this order: the task's config classes, the method and its skills,
    (--resume) the run's saved config.yaml, the command line, the vision groups, the CPU default of
    worlds, the PPO profile. Checks everything that needs no env: the run to continue and its
    checkpoint, the values, the seed, the skills' sources. Under torchrun each rank gets its own GPU
    and seed."""
    registered = task_registry.train_cfgs[task].runner
    saved, where, run, resume_path = None, f"the config of {task}", None, None
    load_run = registered.load_run if args.load_run is None else args.load_run
    if args.resume or registered.resume:
        # the run's config.yaml wins over the task's config classes, hand edits included, as when
        # play.py and evaluate.py rebuild it; the flags given still override it
        run, resume_path, saved, where = saved_run(
            task, load_run, registered.checkpoint if args.checkpoint is None else args.checkpoint,
            args.experiment_name)
        runs.load_checkpoint(resume_path)  # a broken checkpoint fails before the env is built
    env_cfg, train_cfg = task_registry.get_cfgs(task, saved=saved, method=method, skills=skills, where=where,
                                                layers=layers)
    apply_run_flags(train_cfg, args)
    num_envs = args.num_envs
    if run is not None:
        if num_envs is None:  # the CPU's small default is for new runs: a resumed run keeps its worlds
            num_envs = int(env_cfg.env.num_envs)
            # a GPU chunk's thousands of worlds on a CPU: ~1 min an iteration at 4,096 (CPU runs here use 128-512)
            on_cpu = str(args.device or default_device()).startswith("cpu")
            cpu_hint = ("; on the CPU that is about a minute an iteration: --num_envs=128 --profile=cpu"
                        if on_cpu and num_envs > 512 else "")
            print(f"resuming with the run's own {num_envs} envs (--num_envs changes it){cpu_hint}", flush=True)
        # recorded in the run's config.yaml: which run and checkpoint it continued
        train_cfg.runner.load_run = run if runs.is_path(str(load_run)) else os.path.basename(run)
        train_cfg.runner.checkpoint = next(it for it, path in runs.checkpoints(run) if path == resume_path)
    if vision is not None:
        env_cfg.vision.groups = list(vision)
    if edit_env_cfg is not None:  # a script's own settings (benchmark.py: terrain, step graph)
        edit_env_cfg(env_cfg)
    if layers is not None and num_envs is None and cpu_default_num_envs(env_cfg, args.device) is not None:
        env_cfg.env.num_envs = CPU_NUM_ENVS  # its own layer: no flag set it
        layers.record("CPU default (no --num_envs)", env_cfg, None)
    apply_env_flags(env_cfg, args, num_envs, args.device)
    if layers is not None:
        layers.record("command line", env_cfg, train_cfg)
    profile = resolve_ppo_profile(train_cfg, args.device, getattr(args, "profile", None), new_run=run is None)
    if layers is not None:
        if profile is not None:
            layers.record(f"PPO profile: {profile}", None, train_cfg)
        return Run(task, env_cfg, train_cfg, args.device or default_device(), train_cfg.seed, where, run,
                   resume_path, profile, layers=layers)
    if train_cfg.runner.max_iterations < 1:
        raise UserError(f"max_iterations must be at least 1 ({where} says {train_cfg.runner.max_iterations})")
    check_values(*config_dicts(env_cfg, train_cfg), where)
    train_cfg.seed = check_seed(train_cfg.seed, "seed")  # a config's -1 draws one, as --seed=-1 does
    device, seed, is_main_rank = local_device_and_seed(args.device, train_cfg.seed)
    return Run(task, env_cfg, train_cfg, device or default_device(), seed, where, run, resume_path, profile,
               is_main_rank, skills=resolved_skills(env_cfg, train_cfg))


def _rebuilt(args, task, protocol: str, default_num_envs: int, edit_env_cfg, layers) -> Run:
    """A trained run's layers: the task's config classes, its saved config.yaml, the worlds, then
    (recorded as `protocol`) the training randomisation off and `edit_env_cfg`, then the command
    line's --num_envs, --threads and --backend."""
    run_dir, checkpoint, saved, where = saved_run(task, args.load_run, args.checkpoint, args.experiment_name)
    env_cfg, train_cfg = task_registry.get_cfgs(task, saved=saved, where=where, layers=layers)
    env_cfg.env.num_envs = default_num_envs
    if layers is not None:
        layers.record("command line", env_cfg)
    training_randomisation_off(env_cfg)
    if edit_env_cfg is not None:
        edit_env_cfg(env_cfg)
    if layers is not None:
        layers.record(protocol, env_cfg)
    apply_env_flags(env_cfg, args, args.num_envs, args.device)
    if layers is not None:
        layers.record("command line", env_cfg)
    return Run(task, env_cfg, train_cfg, args.device or default_device(), flag_seed(task, args), where, run_dir,
               checkpoint, protocol=protocol, layers=layers,
               skills=resolved_skills(env_cfg, train_cfg) if layers is None else None)


def resolved_skills(env_cfg, train_cfg) -> dict | None:
    """A blended task's skills (rl/skills.resolve_skills), checked against the robot's joint targets
    before any env is built; each one's architecture is written into `policy.skills`, so the run's
    config.yaml is whole before anything is built. A new run's skills must exist first (all missing
    ones in one error); a saved run's come with its checkpoint. None for a task without skills."""
    specs = getattr(train_cfg.policy, "skills", None)
    if not specs:
        return None
    check_skill_sources(specs, env_cfg.asset.name)
    return resolve_skills(specs, env_cfg.asset.name, actuator_count(env_cfg.asset.file))


def flag_seed(task: str, flags) -> int:
    """A built-not-trained env's seed, as legged_gym's make_env seeds: --seed, else the task's PPO seed."""
    seed = getattr(flags, "seed", None)
    return seed if seed is not None else task_registry.train_cfgs[task].seed


def run_for_config(task: str, env_cfg, world=None) -> Run:
    """A Run of `task` from a config built elsewhere and a namespace of world flags (num_envs, device,
    seed, threads, backend; any may be missing), seeded with its seed, else the task's PPO seed."""
    apply_env_flags(env_cfg, world, getattr(world, "num_envs", None), getattr(world, "device", None))
    return Run(task, env_cfg, None, getattr(world, "device", None) or default_device(), flag_seed(task, world),
               f"the config of {task}")


def load_run(args, default_num_envs: int = 1, edit_env_cfg=None, protocol: str = "evaluation protocol"):
    """(run, env, runner) for --task/--load_run/--checkpoint: the trained run rebuilt under `protocol`
    (see `resolve`), its env, and a runner with its checkpoint loaded. `edit_env_cfg(env_cfg)`, if
    given, changes the rebuilt config before the env is made."""
    run = resolve(args, protocol, default_num_envs=default_num_envs, edit_env_cfg=edit_env_cfg)
    env = run.make_env()
    return run, env, run.make_runner(env)


def print_run_config(args, default_num_envs: int = 1, edit_env_cfg=None,
                     protocol: str = "evaluation protocol") -> None:
    """--print_config of play.py / evaluate.py: the config load_run would build the env from, each
    value marked with its layer; builds nothing."""
    layers = config_layers()
    run = resolve(args, protocol, default_num_envs=default_num_envs, edit_env_cfg=edit_env_cfg, layers=layers)
    print(layers.yaml(f"{run.task}, run {run.run_dir}, {os.path.basename(run.checkpoint or '')}"), end="")


# ------------------------------------------------------------------------- the command line's values
def apply_env_flags(env_cfg, args, num_envs: int | None, device: str | None) -> None:
    """--threads, --backend and the worlds (`num_envs`; None: the config's, or on the CPU the
    CPU_NUM_ENVS default where the config asks for thousands) into `env_cfg`."""
    if getattr(args, "threads", None) is not None:
        env_cfg.sim.threads = args.threads
    if getattr(args, "backend", None) is not None:
        env_cfg.sim.backend = args.backend
    if num_envs is not None:
        env_cfg.env.num_envs = num_envs
    elif cpu_default_num_envs(env_cfg, device) is not None:
        env_cfg.env.num_envs = CPU_NUM_ENVS


def apply_run_flags(train_cfg, args) -> None:
    """The run flags (--experiment_name, --run_name, --max_iterations, --load_run, --checkpoint,
    --resume) and --seed into `train_cfg`."""
    r = train_cfg.runner
    for flag in ("experiment_name", "run_name", "max_iterations", "load_run", "checkpoint"):
        value = getattr(args, flag, None)
        if value is not None:
            setattr(r, flag, value)
    if getattr(args, "resume", False):
        r.resume = True
    if getattr(args, "seed", None) is not None:
        train_cfg.seed = args.seed


def cpu_default_num_envs(env_cfg, device: str | None) -> int | None:
    """CPU_NUM_ENVS where a run without --num_envs goes to the CPU with a config's thousands of worlds
    (a laptop-sized default; the GPU default stays the config's), else None."""
    if torch.device(device or default_device()).type == "cpu" and env_cfg.env.num_envs > 4 * CPU_NUM_ENVS:
        return CPU_NUM_ENVS
    return None


# ------------------------------------------------------------------------------------ building
def set_seed(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    if torch.cuda.is_available():
        torch.cuda.manual_seed_all(seed)


def use_threads(threads: int) -> None:
    """This process's CPU threads: torch's intra-op pool (its default, every core, is what collapses
    when another process shares the machine); the C engine reads sim.threads itself."""
    threads = int(threads)
    if threads < 1:
        raise UserError(f"sim.threads must be at least 1 (got {threads})")
    torch.set_num_threads(threads)
    os.environ["OMP_NUM_THREADS"] = str(threads)  # for libraries that start their pools later


def building_line(what: str, env_cfg, device: str) -> str:
    """The line printed before an env is built (seconds: the scene, then MuJoCo Warp's kernels)."""
    engine = "MuJoCo's C engine" if env_cfg.sim.backend == "mujoco" else "MuJoCo Warp"
    worlds = int(env_cfg.env.num_envs)
    return f"building {what}: {worlds:,} world{'s' if worlds != 1 else ''} on {device}, {engine}"


def build_runner(env, train_cfg, log_dir: str | None = None, evaluator=None, stop_rule=None, skills=None):
    """The method's runner: rsl_rl's PPO (rl/runner.py), or one of its own with the same face
    (`method.runner_class_name`: DreamerV3's in rl/dreamer.py); `skills` as `resolved_skills` gave them."""
    runner_class = resolve_callable(train_cfg.method.runner_class_name)
    if runner_class is not Runner:
        return runner_class(env, train_cfg, log_dir=log_dir, device=str(env.device), evaluator=evaluator,
                            stop_rule=stop_rule, eval_interval=train_cfg.runner.eval_interval, verbose=is_verbose())
    return Runner(env, rsl_rl_config(train_cfg, env, skills), log_dir=log_dir, device=str(env.device),
                  full_log_interval=train_cfg.runner.full_log_interval, verbose=is_verbose(),
                  evaluator=evaluator, stop_rule=stop_rule, eval_interval=train_cfg.runner.eval_interval,
                  keep_checkpoints=train_cfg.runner.keep_checkpoints)


def make_evaluator(env, train_cfg) -> tuple[Evaluator | None, StopRule | None]:
    """A training run's periodic evaluation (evaluation/evaluator.py): the paper protocol on
    runner.eval_worlds worlds of `env`'s class and config, and the stop rule that reads it; (None,
    None) for the fixed budget (stop_rule "none") or an env without an Error."""
    r = train_cfg.runner
    if r.stop_rule not in STOP_RULES:
        raise UserError(f"runner.stop_rule is one of {', '.join(STOP_RULES)}, not {r.stop_rule!r}")
    if r.stop_rule == "none" or type(env).evaluation_error is LeggedRobot.evaluation_error:
        return None, None
    cfg = copy.deepcopy(env.cfg)
    evaluation_config(cfg, "paper")  # as evaluate.py: the tables' protocol, not training's noise
    cfg.env.num_envs = int(r.eval_worlds)
    # eager: a few worlds gain nothing from a graph, and its replay in beside the training env's
    # graph ended in an illegal memory access on the GPU (docs/gpu.md)
    cfg.sim.capture_env_step = False
    threshold = cfg.evaluation.success_threshold
    print(building_line("the in-training evaluation", cfg, str(env.device)), flush=True)
    evaluator = Evaluator(type(env)(cfg=cfg, device=str(env.device)), int(r.eval_rollouts))
    # the idle level under the protocol's own goals (walking: its fixed evaluation command)
    return evaluator, StopRule(r.plateau_patience_env_steps, r.plateau_significance, threshold, r.threshold_evaluations,
                               evaluator.idle_error(), r.min_env_steps, r.idle_floor_env_steps)


# ------------------------------------------------------------------------------------ run folders
def config_dicts(env_cfg, train_cfg) -> tuple[dict, dict]:
    return to_dict(env_cfg), to_dict(train_cfg)


def run_folder_name(env_cfg, train_cfg) -> str:
    """The part of a run folder's name after the date: method, vision groups, run_name."""
    vision = "-".join(env_cfg.vision.groups)
    return "_".join(filter(None, (run_tag(train_cfg), vision, train_cfg.runner.run_name)))


def locate_run(experiment_name: str, load_run=None, checkpoint=None) -> tuple[str, str]:
    """(run folder, model_<it>.pt) that legged_gym's load_run and checkpoint name (None or -1: the
    newest run that ended, its last checkpoint)."""
    run_dir = runs.find_run(experiment_name, -1 if load_run is None else load_run)
    return run_dir, runs.find_checkpoint(run_dir, -1 if checkpoint is None else checkpoint)


def saved_run(task: str, load_run=None, checkpoint=None, experiment_name: str | None = None
              ) -> tuple[str, str, dict, str]:
    """(run folder, checkpoint, its config.yaml as saved, that file's path) of a run of `task`, as a
    resume and play/evaluate read it; a run of another task is refused."""
    run, path = locate_run(experiment_name or task_registry.train_cfgs[task].runner.experiment_name,
                           load_run, checkpoint)
    saved = runs.load_config(run)
    if saved.get("task") != task:
        raise UserError(f"run {run} was trained on task '{saved.get('task')}', not '{task}'")
    return run, path, saved, os.path.join(run, runs.CONFIG_FILE)


# ------------------------------------------------------------------------------ a shipped skill
def skill_file_in_its_env(path: str, world, protocol: str = "paper", terrain: str | None = None,
                          command=None, task: str | None = None) -> tuple:
    """(task, env, env_cfg, frozen skill) for a shipped skill file in its own env: the task its run
    trained (recorded in the file; older files: `<robot>_<skill>`), built from today's config
    classes with `protocol`'s settings; `world` carries num_envs, device, seed (and optionally
    threads, backend) as legged_gym's make_env takes them; `task`, where the user named one, must be
    the file's. evaluate.py --skill, the shipped-skill tests and lab/squeeze_probe.py share it."""
    record = runs.load_checkpoint(path, map_location="cpu")  # read once: its skill, robot and task
    if record.get("format") != SKILL_FORMAT:
        raise UserError(f"--skill={path} is not a skill file ({SKILL_FORMAT}): write one with export_skill.py")
    skill, robot = str(record["skill"]), str(record["robot"])
    named, task = task, str(record.get("task") or f"{robot}_{skill}")
    if named is not None and named != task:
        raise UserError(f"--skill={path} is evaluated in the task its run trained, {task}, not --task={named}: "
                        "drop --task (or give a skill file of that task)")
    if task not in task_registry.task_classes:
        raise UserError(f"--skill={path}: its run trained task '{task}', which is not registered here "
                        "(--import the module that registers it)")
    env_cfg, _ = task_registry.get_cfgs(task)
    evaluation_config(env_cfg, protocol, terrain, command)
    env = run_for_config(task, env_cfg, world).make_env()
    entry = resolve_skills({skill: {"file": path, "clamp": [-1.0, 1.0]}}, robot, env.num_actions)
    return task, env, env_cfg, load_skill(skill, entry[skill], robot, env.num_actions)
