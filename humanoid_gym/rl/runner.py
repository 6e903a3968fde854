"""rsl_rl 5 glue: our PPO config classes as rsl_rl's dict, and a runner that resumes cleanly and
stops by its evaluations (evaluation/evaluator.py)."""

from __future__ import annotations

import contextlib
import io
import os
import signal

import torch
from rsl_rl.algorithms import PPO as RslPPO
from rsl_rl.runners import OnPolicyRunner
from rsl_rl.utils.utils import resolve_callable

from humanoid_gym.envs.base.base_config import to_dict
from humanoid_gym.envs.base.vision_groups import IMAGE_GROUPS
from humanoid_gym.envs.skills.contract import CLOCK_GROUP, clock_dim
from humanoid_gym.evaluation.evaluator import EvaluatedLearner, PeriodicEvaluation
from humanoid_gym.rl.logger import CompactLogger, StopTraining
from humanoid_gym.rl.skills import resolve_skills
from humanoid_gym.rl.slim import LEARNING_RATE, restore_frozen_skills
from humanoid_gym.rl.symmetry import symmetry_cfg
from humanoid_gym.sim.memory import check_fits
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError
from humanoid_gym.utils.hardware import HardwareLedger


def rsl_rl_config(train_cfg, env=None, skills: dict | None = None) -> dict:
    """LeggedRobotCfgPPO -> the dict OnPolicyRunner takes.

    A blended task (`policy.skills`) takes `skills`, its skills as `resolve_skills` gave them when the
    run was resolved (run.py); without them they are resolved against `env` here. Either way every
    source is checked, and each skill's architecture is written back into `policy.skills` so the
    run's saved config rebuilds the actor without the skill files (their weights live in the task
    checkpoint).
    """
    r, p = train_cfg.runner, train_cfg.policy
    actor = {
        "class_name": p.actor_class_name,
        "hidden_dims": list(p.actor_hidden_dims),
        "activation": p.activation,
        "obs_normalization": p.actor_obs_normalization,
        "distribution_cfg": {"class_name": "GaussianDistribution", "init_std": p.init_noise_std, "std_type": "scalar"},
    }
    if getattr(p, "skills", None):
        if env is None:
            raise UserError("a blended task's PPO config needs its env to resolve policy.skills")
        if skills is None:
            skills = resolve_skills(p.skills, env.cfg.asset.name, env.num_actions)
        elif any(int(e["arch"]["num_actions"]) != env.num_actions for e in skills.values()):
            raise UserError(f"the skills were resolved for another robot than this env's {env.num_actions} joint targets")
        actor["skills"] = skills
        actor["robot"] = env.cfg.asset.name
    options = to_dict(train_cfg.method.options) if hasattr(train_cfg, "method") else {}
    if options:  # a baseline's own numbers (rl/methods.py), for its pipeline (rl/baselines.py)
        actor["pipeline_options"] = options
    critic = {
        "class_name": "MLPModel",
        "hidden_dims": list(p.critic_hidden_dims),
        "activation": p.activation,
        "obs_normalization": p.critic_obs_normalization,
    }
    vision = list(env.cfg.vision.groups) if env is not None else []
    # a skill trained with the gait clock in its goal (walking) takes it from the clock group
    clocked = any(clock_dim(name, e["arch"]["goal_dim"]) for name, e in actor.get("skills", {}).items())
    actor_groups = ["policy", *([CLOCK_GROUP] if clocked else []), *vision]
    obs_groups = {"actor": actor_groups, "critic": ["critic", *(vision if p.critic_vision else [])]}
    for name, model in (("actor", actor), ("critic", critic)):
        _take_images(name, model, [g for g in obs_groups[name] if g in IMAGE_GROUPS], p.cnn)
    return {
        "num_steps_per_env": r.num_steps_per_env,
        "save_interval": r.save_interval,
        "run_name": r.run_name,
        "logger": r.logger,
        "obs_groups": obs_groups,
        "algorithm": {**to_dict(train_cfg.algorithm), "symmetry_cfg": symmetry_cfg(train_cfg.symmetry)},
        "actor": actor,
        "critic": critic,
    }


def _take_images(name: str, model: dict, images: list[str], cnn: dict) -> None:
    """An MLP that is given image groups becomes rsl_rl's CNNModel (an encoder for each)."""
    if not images:
        return
    if model["class_name"] not in ("MLPModel", "CNNModel"):
        if getattr(resolve_callable(model["class_name"]), "takes_images", False):  # encodes them itself
            model["cnn_cfg"] = dict(cnn)
            return
        raise UserError(f"the {name} {model['class_name']} takes no images (vision groups {images}); "
                        "train this task with --method=ppo, or without image groups")
    model["class_name"] = "CNNModel"
    model["cnn_cfg"] = dict(cnn)


def shape_mismatches(expected: dict, found: dict) -> list[str]:
    out = []
    for key, value in expected.items():
        if key in found and tuple(found[key].shape) != tuple(value.shape):
            out.append(f"{key}: checkpoint {tuple(found[key].shape)} vs this env {tuple(value.shape)}")
    missing = sorted(set(expected) ^ set(found))
    if missing:
        out.append(f"parameters present in only one of them: {missing[:6]}")
    return out


def rollout_bytes(env, num_steps: int) -> int:
    """What rsl_rl's RolloutStorage allocates: every observation group, the actions with the
    policy's mean and std, and six scalars (reward, done, value, log prob, return, advantage), for
    each step of each world."""
    obs = env.get_observations()
    per_world = sum(v[0].numel() * v.element_size() for v in obs.values(include_nested=True, leaves_only=True))
    return num_steps * env.num_envs * (per_world + 4 * (3 * env.num_actions + 6))


class PPO(RslPPO):
    """rsl_rl's PPO; `actor_critic` is legged_gym's name for what holds the actor (rsl_rl 5 split it into
    `actor` and `critic` on the algorithm): `export_policy_as_jit(runner.alg.actor_critic, path)` runs."""

    @property
    def actor_critic(self) -> RslPPO:
        return self


class Runner(EvaluatedLearner, OnPolicyRunner):
    """OnPolicyRunner whose `load` checks shapes first and continues the iteration count, whose
    console is rl/logger.py's CompactLogger, and whose `learn` evaluates the policy every
    `eval_interval` iterations with `evaluator` (logged as Eval/*) and ends early when `stop_rule`
    says so (`stopped_at` says after which iteration, `stop_reason` why)."""

    def __init__(self, env, train_cfg: dict, log_dir: str | None = None, device: str = "cpu",
                 full_log_interval: int = 50, verbose: bool = False, evaluator=None, stop_rule=None,
                 eval_interval: int = 100, keep_checkpoints: int = 0) -> None:
        steps = train_cfg["num_steps_per_env"]
        check_fits(rollout_bytes(env, steps), torch.device(device),
                   f"PPO's rollout storage for {env.num_envs:,} worlds x {steps} steps",
                   "use fewer worlds (--num_envs) or steps (runner.num_steps_per_env)")
        quiet = contextlib.nullcontext() if verbose else contextlib.redirect_stdout(io.StringIO())
        with quiet:  # rsl_rl prints both models' layer lists at construction
            super().__init__(env, train_cfg, log_dir=log_dir, device=device)
        # an actor that keeps something of each transition beside the observations (sequential's
        # pick) gets a slot for it in the rollout storage, which rsl_rl sized from the env's groups
        storage = self.alg.storage
        for group, width in getattr(self.alg.actor, "transition_groups", {}).items():
            storage.observations[group] = torch.zeros(*storage.observations.batch_size, width, device=storage.device)
        # OnPolicyRunner builds its Logger inline (no factory to override): ours replaces it before
        # anything has been logged
        self.logger = CompactLogger(
            log_dir=log_dir, cfg=self.cfg, env_cfg=self.env.cfg, num_envs=self.env.num_envs,
            is_distributed=self.is_distributed, gpu_world_size=self.gpu_world_size,
            gpu_global_rank=self.gpu_global_rank, device=self.device,
            full_log_interval=full_log_interval, verbose=verbose)
        self.env_steps_before = 0  # of the runs this one resumed (their checkpoints' infos)
        self.keep_checkpoints = int(keep_checkpoints)
        # the evaluation and stop rule after each iteration: `stopped_at`, `stop_reason`, `evaluations`
        self.periodic = PeriodicEvaluation(evaluator, stop_rule, eval_interval)
        self.hardware = HardwareLedger(device)  # which card trained how many env-steps, in how long
        self._save_requested = False  # SIGUSR1 during learn(): save after the iteration under way
        # the run records this project's commit and diff (rsl_rl's git/ folder), as legged_gym's do
        self.add_git_repo_to_log(os.path.dirname(os.path.abspath(__file__)))

    def learn(self, num_learning_iterations: int, init_at_random_ep_len: bool = False) -> None:
        """rsl_rl's own OnPolicyRunner.learn, with `after_iteration` run after each iteration's log.

        rsl_rl's loop can be left early only by an exception: the stop rule raises StopTraining
        there, and the last checkpoint is saved and the log writer closed as rsl_rl does at its end.
        """
        self.periodic.start()
        self.hardware.start()
        self.logger.after_iteration = self.after_iteration
        previous = self._save_on_request()
        try:
            super().learn(num_learning_iterations, init_at_random_ep_len)
        except StopTraining:
            if self.logger.writer is not None:
                self.save(os.path.join(self.logger.log_dir, f"model_{self.current_learning_iteration}.pt"))
            self.logger.stop_logging_writer()
            print(self.periodic.stopped_line(self.env_steps), flush=True)
        finally:
            self.logger.after_iteration = None
            if previous is not None:
                signal.signal(signal.SIGUSR1, previous)

    def _save_on_request(self):
        """SIGUSR1 (`kill -USR1 <pid>`) saves model_<it>.pt after the iteration under way and training goes
        on: a checkpoint on demand, for a machine that may be taken back between save_interval's.
        Returns the handler it replaced (None where signals cannot be set: not the main thread)."""
        if not hasattr(signal, "SIGUSR1"):
            return None

        def request(*_) -> None:
            self._save_requested = True

        try:
            return signal.signal(signal.SIGUSR1, request)
        except ValueError:  # not the main thread
            return None

    def after_iteration(self, it: int) -> None:
        """The periodic evaluation and stop rule (PeriodicEvaluation); StopTraining when the rule
        ends the run after iteration `it`."""
        due = self.periodic.due(it)
        stop = self.periodic.after_iteration(it, lambda: self.get_inference_policy(device=str(self.env.device)),
                                             self.logger.writer, self.env_steps,
                                             self._rank_zero_decides if self.is_distributed else None)
        if due:
            self.alg.train_mode()  # get_inference_policy switched the models to evaluation mode
            rule = self.periodic.stop_rule
            if rule is not None and rule.improved and self.logger.writer is not None and not stop:
                # the best evaluation's policy is kept, whatever save_interval would have saved
                self.save(os.path.join(self.logger.log_dir, f"model_{it}.pt"))
        if self._save_requested and self.logger.writer is not None and not stop:
            self._save_requested = False
            self.save(os.path.join(self.logger.log_dir, f"model_{it}.pt"))
            print(f"saved on request: model_{it}.pt", flush=True)
        if stop:
            raise StopTraining

    def _rank_zero_decides(self, stop: bool) -> bool:
        """Rank 0's verdict is every rank's, so all leave the loop at the same iteration."""
        flag = torch.tensor([1.0 if stop else 0.0], device=self.device)
        torch.distributed.broadcast(flag, src=0)
        return flag.item() == 1.0

    def exportable_policy(self):
        """The actor as rsl_rl exports it to ONNX (inputs, outputs and dummy inputs named)."""
        return self.alg.get_policy().as_onnx()

    def actor_groups(self) -> list[str]:
        """The actor's 1-D observation groups, in the order its export concatenates them."""
        return [g for g in self.cfg["obs_groups"]["actor"] if g not in IMAGE_GROUPS]

    @property
    def log_dir(self) -> str | None:
        """The run folder (legged_gym scripts read `ppo_runner.log_dir`; rsl_rl 5 keeps it on its logger)."""
        return self.logger.log_dir

    @property
    def env_steps(self) -> int:
        """Env-steps this policy has trained on: its resumed chunks' and this process's."""
        return int(self.logger.tot_timesteps)

    def save(self, path: str, infos: dict | None = None) -> None:
        """rsl_rl's checkpoint, its infos holding the env-steps so far (tables report them) and the stop
        rule's state; written whole under a temporary name, then renamed, so a full disk or a kill
        never leaves a truncated model_<it>.pt; `keep_checkpoints` > 0 keeps that many of the newest."""
        saved = self.alg.save()
        saved["iter"] = self.current_learning_iteration
        saved["infos"] = {**(infos or {}), **self.periodic.checkpoint_infos(), "env_steps": self.env_steps,
                          "hardware": self.hardware.entries(self.env_steps)}
        runs.save_checkpoint(saved, path)
        self.logger.save_model(path, self.current_learning_iteration)  # rsl_rl's upload (W&B, Neptune)
        if self.keep_checkpoints > 0:
            runs.drop_old_checkpoints(os.path.dirname(path), self.keep_checkpoints)

    def load(self, path: str, load_cfg: dict | None = None, strict: bool = True, map_location=None,
             for_training: bool = True) -> dict:
        """rsl_rl's load, with the shapes checked first; `for_training=False` (play, evaluate) says
        nothing of the optimiser, which they never use."""
        loaded = runs.load_checkpoint(path, map_location=map_location or self.device)
        if "actor_state_dict" not in loaded or "iter" not in loaded:
            raise UserError(f"checkpoint {path} is not a training checkpoint (model_<it>.pt of a run)")
        loaded = restore_frozen_skills(loaded, self.alg.actor, path)
        for part, model in (("actor", self.alg.actor), ("critic", self.alg.critic)):
            diffs = shape_mismatches(model.state_dict(), loaded.get(f"{part}_state_dict", {}))
            if diffs:
                raise UserError(f"checkpoint {path} does not fit this env ({part}): " + "; ".join(diffs))
        fresh_optimiser = load_cfg is None and "optimizer_state_dict" not in loaded
        if fresh_optimiser:
            # a committed chunk (lab/collect_chunks.sh) keeps the networks only: Adam starts afresh
            load_cfg = {"actor": True, "critic": True, "iteration": True, "rnd": True}
        self.alg.load(loaded, load_cfg, strict)
        if fresh_optimiser and for_training:
            # at the run's adapted learning rate, as a full checkpoint resumes, not the config's: fresh
            # moments move every weight by about the learning rate in the first updates
            lr = loaded.get(LEARNING_RATE)
            if lr is not None:
                self.alg.learning_rate = float(lr)
                for group in self.alg.optimizer.param_groups:
                    group["lr"] = float(lr)
            at = f" at the run's learning rate {float(lr):.2e}" if lr is not None else ""
            print(f"note: {os.path.basename(path)} holds no optimiser state; the optimiser starts afresh{at}", flush=True)
        # model_<it>.pt is written after iteration it: the next one is it + 1
        self.current_learning_iteration = int(loaded["iter"]) + 1
        infos = loaded.get("infos") or {}
        # a checkpoint from before they were saved: iterations x steps x this run's envs (exact when
        # the run never changed its env count)
        estimate = self.current_learning_iteration * self.cfg["num_steps_per_env"] * self.env.num_envs
        self.env_steps_before = int(infos.get("env_steps", estimate))
        # rsl_rl's "Total steps" counts on from there, as the checkpoints and config.yaml's `ended` do
        self.logger.tot_timesteps = self.env_steps_before
        self.periodic.resume_from(infos)
        self.hardware.resume_from(infos, self.env_steps_before)
        return loaded.get("infos")
