"""The methods a task can be trained with (`train.py --method=<name>`): SkillBlender, the paper's
baselines and its ablations, each a config class, on the same env, reward and evaluation.

A method config becomes the `method` group of a run's PPO config (so config.yaml records it and
play.py / evaluate.py rebuild the same actor), and sets `policy.actor_class_name` and
`policy.skills` (the frozen skills the actor loads). Change one number by subclassing, as every
config here:

    class MyMCPCfg(MCPCfg):
        class options(MCPCfg.options):
            skill_std = 0.2
    register_method(MyMCPCfg)          # now --method=mcp trains with it

or give a task's PPO config its own `class method(MCPCfg): ...`, used when --method names it.
"""

from __future__ import annotations

import copy
import importlib.util
import os

from humanoid_gym import logs_dir
from humanoid_gym.envs.base.base_config import BaseConfig, config_keys, did_you_mean
from humanoid_gym.envs.skills.contract import SKILL_GOALS
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError


class SkillBlenderCfg(BaseConfig):
    """SkillBlender: per-joint softmax weights over the task's skills (rl/blend.py)."""

    name = "skillblender"
    actor_class_name = "humanoid_gym.rl.blend:BlendActorCritic"
    runner_class_name = "humanoid_gym.rl.runner:Runner"  # rsl_rl's PPO
    composes_skills = True  # blends the task's `policy.skills`; --skills picks a subset
    from_scratch = False  # True: uses no skill, so it trains skills too (a skill task takes only these)
    requires = []  # [a package the method needs, the setup.py extra that installs it]
    without = []  # the task's skills this run leaves out (--skills): the paper's "w/o Walking" ablations

    class options:  # keyword arguments of the actor's pipeline (rl/baselines.py)
        pass

    # A method's own rules, called by apply_method (a subclass overrides them, as HBCfg does)
    def check_task(self, task: str) -> None:
        """A UserError where the method is not defined for `task`."""

    def frozen_skills(self, task: str, task_skills: dict) -> dict:
        """The `policy.skills` the method's actor loads, from the task's (as --skills left them)."""
        return {} if self.from_scratch else task_skills


class PPOCfg(SkillBlenderCfg):
    """PPO from scratch: rsl_rl's MLPModel on the task observation, joint targets out (policy's
    actor_hidden_dims, activation and normalisation); no skills."""

    name = "ppo"
    actor_class_name = "MLPModel"
    composes_skills = False
    from_scratch = True


class HBCfg(SkillBlenderCfg):
    """HumanoidBench-style: a high-level net outputs the 6-D goal (wrists − targets) of one frozen
    two-hand reaching policy. Not defined for FarReach, whose own policy is that low level."""

    name = "hb"
    actor_class_name = "humanoid_gym.rl.baselines:HBActorCritic"
    composes_skills = False
    # The frozen low level, a skill spec (rl/skills.py) with the reaching contract. {} = the paper's:
    # the robot's newest FarReach run trained with --method=ppo (logs/<robot>_farreach/*_ppo), with
    # FarReach's whole goal range as its clamp; where there is none, the robot's shipped standing
    # reaching skill (resources/checkpoints/<robot>/reaching.pt) with the task's reaching clamp, a
    # fallback the run's folder name says (_hb_reaching_fallback). {"run": "h1_farreach/<run>"} or
    # {"file": PATH} choose one; their clamp, if not given, is the task's reaching clamp.
    low_level = {}
    low_level_source = ""  # what frozen_skills chose: "farreach_ppo", "reaching_fallback" or "configured"

    def check_task(self, task: str) -> None:
        if task.endswith("_farreach"):
            raise UserError("hb is not defined for farreach: its frozen low level is the FarReach policy itself")

    def frozen_skills(self, task: str, task_skills: dict) -> dict:
        spec, self.low_level_source = copy.deepcopy(dict(self.low_level or {})), "configured"
        if not spec:
            farreach = newest_farreach_ppo_run(task.rsplit("_", 1)[0])
            if farreach is not None:
                clamp = farreach_goal_clamp(runs.load_config(os.path.join(logs_dir(), farreach)))
                spec, self.low_level_source = {"run": farreach, "clamp": clamp}, "farreach_ppo"
            else:
                self.low_level_source = "reaching_fallback"
        spec.setdefault("clamp", list(task_skills.get("reaching", {}).get("clamp", SKILL_GOALS["reaching"].clamp)))
        return {"reaching": spec}


class SequentialCfg(SkillBlenderCfg):
    """Sequential HRL: the high level picks one skill per step (and gives subgoals); only it acts."""

    name = "sequential"
    actor_class_name = "humanoid_gym.rl.baselines:SequentialActorCritic"

    class options(SkillBlenderCfg.options):
        temperature = 1.0  # of the straight-through Gumbel-softmax's backward pass
        gumbel_noise = True  # explore the pick while training (eval picks the argmax)


class MCPCfg(SkillBlenderCfg):
    """Multiplicative compositional policies: one non-negative scalar weight per skill, the action
    distribution the weighted product of the skills' Gaussians."""

    name = "mcp"
    actor_class_name = "humanoid_gym.rl.baselines:MCPActorCritic"

    class options(SkillBlenderCfg.options):
        # a skill's Gaussian has its learned std when its file stores one (skill files written by
        # export_skill.py do; runs' checkpoints do), else this: half of PPO's initial std
        skill_std = 0.5
        max_std = 1.0  # widest product (all weights near 0): PPO's initial exploration, no wider


class NoSoftmaxCfg(SkillBlenderCfg):
    """SkillBlender w/o Softmax: the raw weights as they come, a = Σ W̃ ⊙ π."""

    name = "no_softmax"
    actor_class_name = "humanoid_gym.rl.baselines:NoSoftmaxActorCritic"


PAPER_DREAMER_WORLDS = 16  # the paper's parallel envs for DreamerV3 (PPO: 4096)


class DreamerV3Cfg(SkillBlenderCfg):
    """DreamerV3 from scratch (model-based): sheeprl's implementation (rl/dreamer.py) on the same env,
    reward, episodes and evaluation; states, or images with --vision=rgb. Its defaults are the
    published ones as sheeprl's presets give them (exp/dreamer_v3 + algo/dreamer_v3_S: the model size
    of the paper's proprioceptive and visual DMC runs, imagination horizon 15, percentile return
    normalisation, replay ratio 0.5 gradient steps per env step = the paper's train ratio 512 at
    16 x 64 replayed steps a batch)."""

    name = "dreamerv3"
    actor_class_name = ""  # no rsl_rl actor: the runner builds sheeprl's models
    runner_class_name = "humanoid_gym.rl.dreamer:DreamerV3Runner"
    composes_skills = False
    from_scratch = True
    requires = ["sheeprl", "dreamer"]

    class env:  # written into the run's env config (a resumed or rebuilt run keeps its own)
        # the paper's 16 worlds: a world model learns from every step it replays, so thousands of
        # worlds would only fill the replay buffer faster than its gradient steps can use it
        num_envs = PAPER_DREAMER_WORLDS
        final_observations = True  # the last row of an episode in the replay buffer

    class options:
        size = "S"  # sheeprl's algo/dreamer_v3_<size>: XS, S, M, L, XL
        replay_ratio = 0.5  # gradient steps per env step (all worlds)
        batch_size = 16  # sequences a gradient step
        sequence_length = 64
        learning_starts = 1024  # env steps of uniform random actions before training starts
        horizon = 15  # imagination
        buffer_size = 1_000_000  # env steps, all worlds together
        # the actor's [-1, 1] (tanh) -> env actions: 4 x action_scale 0.25 = +-1 rad of PD target
        # about the default pose
        action_bound = 4.0
        precision = "32-true"  # Lightning Fabric's; "bf16-mixed" on a GPU trains faster
        sheeprl_overrides = []  # more sheeprl settings, hydra style: ["algo.dense_units=256", ...]


METHODS: dict[str, type] = {}


def register_method(cfg: type) -> type:
    METHODS[cfg.name] = cfg
    return cfg


for _cfg in (SkillBlenderCfg, PPOCfg, HBCfg, SequentialCfg, MCPCfg, NoSoftmaxCfg, DreamerV3Cfg):
    register_method(_cfg)


def method_cfg(name: str) -> type:
    if name not in METHODS:
        raise UserError(f"unknown method '{name}'; known methods: {', '.join(METHODS)}")
    return METHODS[name]


def check_options(cfg) -> None:
    """UserError for an option that the class naming the method (the one that sets `name`) does not
    declare: a subclass changes the values of its options, and a misspelt one would reach an actor
    that reads options by name and ignores the rest."""
    declared = next(c for c in type(cfg).__mro__ if "name" in c.__dict__).options
    for key in config_keys(cfg.options):
        if key not in config_keys(declared):
            raise UserError(f"method '{cfg.name}' ({type(cfg).__name__}): unknown option 'method.options.{key}'"
                            f"{did_you_mean(key, config_keys(declared))}")


def parse_skills(text: str | None) -> list[str] | None:
    """'walking,reaching' -> ['walking', 'reaching']; None stays None."""
    if text is None:
        return None
    names = [s.strip() for s in text.split(",") if s.strip()]
    if not names:
        raise UserError("--skills needs at least one skill name, e.g. --skills=walking,reaching")
    for name in names:  # which of them the task has is checked once its config is loaded
        if name not in SKILL_GOALS:
            raise UserError(f"--skills: unknown skill '{name}'{did_you_mean(name, SKILL_GOALS)}")
    return names


def apply_method(train_cfg, task: str, method: str | None = None, skills: list[str] | None = None,
                 without: list[str] | None = None) -> None:
    """Make `train_cfg` (a fresh copy) train `task` with `method` on `skills` (a subset of the
    task's, in the task's order; or the task's skills minus `without`). method None: the config's
    own `method` group if it has one, else skillblender for a blended task and ppo for a skill."""
    policy = train_cfg.policy
    task_skills = dict(getattr(policy, "skills", None) or {})
    own = getattr(train_cfg, "method", None)
    if method is None:
        method = own.name if own is not None else ("skillblender" if task_skills else "ppo")
    cfg = own if own is not None and own.name == method else method_cfg(method)()
    check_options(cfg)
    package, extra = (list(cfg.requires) + ["", ""])[:2]
    if package and importlib.util.find_spec(package) is None:
        raise UserError(f"--method={method} needs {package}: pip install -e \".[{extra}]\"")
    if not task_skills and not cfg.from_scratch:
        scratch = [n for n, c in METHODS.items() if c.from_scratch]
        raise UserError(f"task '{task}' is a skill, trained from scratch: it takes --method={' or '.join(scratch)} "
                        f"('{method}' composes the skills of a SkillBench task)")
    cfg.check_task(task)
    if skills is not None or without:
        if not cfg.composes_skills:
            composers = [n for n, c in METHODS.items() if c.composes_skills]
            raise UserError(f"--skills applies to the methods that compose skills ({', '.join(composers)}), not '{method}'")
        unknown = [s for s in (skills or []) + list(without or []) if s not in task_skills]
        if unknown:
            raise UserError(f"task '{task}' has no skill {', '.join(map(repr, unknown))}; its skills: {', '.join(task_skills)}")
        kept = [s for s in task_skills if (skills is None or s in skills) and s not in (without or [])]
        if not kept:
            raise UserError(f"--skills leaves no skill for '{task}'; its skills: {', '.join(task_skills)}")
        cfg.without = [s for s in task_skills if s not in kept]
        policy.skills = {s: task_skills[s] for s in kept}
    if hasattr(policy, "skills"):
        policy.skills = cfg.frozen_skills(task, dict(policy.skills))
    if cfg.actor_class_name:
        policy.actor_class_name = cfg.actor_class_name
    train_cfg.method = cfg


def newest_farreach_ppo_run(robot: str) -> str | None:
    """"<robot>_farreach/<run>" of the newest ended FarReach run trained with --method=ppo, or None."""
    experiment = f"{robot}_farreach"
    root = runs.experiment_dir(experiment)
    found = [os.path.join(root, d) for d in (os.listdir(root) if os.path.isdir(root) else []) if d.endswith("_ppo")]
    found = [r for r in found if runs.checkpoints(r) and runs.ended_how(r) is not None]
    return f"{experiment}/{os.path.basename(max(found, key=runs.started_at))}" if found else None


def farreach_goal_clamp(saved_run: dict) -> list[float]:
    """± the farthest a goal (wrist − target, per axis) of that FarReach run gets, from its saved
    config: the centre's distance, the reaching sphere and the hands' boxes."""
    g = saved_run["env"]["goals"]
    boxes = (g["left_wrist_box"], g["right_wrist_box"])
    reach = g["max_center_distance"] + g["wrist_max_radius"] + max(abs(v) for box in boxes for axis in box for v in axis)
    return [-reach, reach]


def saved_method(saved: dict) -> tuple[str | None, list[str]]:
    """(method name, skills left out) a run's config.yaml records; (None, []) for runs made before
    methods were recorded (they are the task's default)."""
    record = saved.get("train", {}).get("method") or {}
    return record.get("name"), list(record.get("without") or [])


def method_label(train_cfg) -> str:
    """'skillblender', 'mcp', 'skillblender w/o walking': a row of the comparison table."""
    cfg = train_cfg.method
    return cfg.name + (" w/o " + ", ".join(cfg.without) if cfg.without else "")


def run_tag(train_cfg) -> str:
    """The run folder's name part for the method: '' for a skill trained with its default (ppo),
    else the method and its left-out skills ('skillblender_wo_walking', 'dreamerv3')."""
    if not hasattr(train_cfg.policy, "skills"):
        return "" if train_cfg.method.name == "ppo" else train_cfg.method.name
    fallback = "_reaching_fallback" if getattr(train_cfg.method, "low_level_source", "") == "reaching_fallback" else ""
    return train_cfg.method.name + fallback + "".join(f"_wo_{s}" for s in train_cfg.method.without)
