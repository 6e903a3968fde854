"""rsl_rl 5 glue: our PPO config classes as rsl_rl's dict, and a runner that resumes cleanly."""

from __future__ import annotations

import contextlib
import datetime
import io
import os
import re
import statistics
import sys

import torch
from rsl_rl.runners import OnPolicyRunner
from rsl_rl.utils.utils import resolve_callable

from humanoid_gym.envs.base.base_config import to_dict
from humanoid_gym.envs.base.vision import IMAGE_GROUPS
from humanoid_gym.sim.memory import check_fits
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError


def rsl_rl_config(train_cfg, env=None) -> dict:
    """LeggedRobotCfgPPO -> the dict OnPolicyRunner takes.

    A blended task (`policy.skills`) gets its skills resolved against `env` here: every source is
    checked, and each skill's architecture is written back into `policy.skills` so the run's saved
    config rebuilds the actor without the skill files (their weights live in the task checkpoint).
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
        from humanoid_gym.rl.skills import resolve_skills

        if env is None:
            raise UserError("a blended task's PPO config needs its env to resolve policy.skills")
        actor["skills"] = resolve_skills(p.skills, env.cfg.asset.name, env.num_actions)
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
    obs_groups = {"actor": ["policy", *vision], "critic": ["critic", *(vision if p.critic_vision else [])]}
    for name, model in (("actor", actor), ("critic", critic)):
        _take_images(name, model, [g for g in obs_groups[name] if g in IMAGE_GROUPS], p.cnn)
    return {
        "num_steps_per_env": r.num_steps_per_env,
        "save_interval": r.save_interval,
        "run_name": r.run_name,
        "logger": r.logger,
        "obs_groups": obs_groups,
        "algorithm": to_dict(train_cfg.algorithm),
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


def _shape_mismatches(expected: dict, found: dict) -> list[str]:
    out = []
    for key, value in expected.items():
        if key in found and tuple(found[key].shape) != tuple(value.shape):
            out.append(f"{key}: checkpoint {tuple(found[key].shape)} vs this env {tuple(value.shape)}")
    missing = sorted(set(expected) ^ set(found))
    if missing:
        out.append(f"parameters present in only one of them: {missing[:6]}")
    return out


_ESCAPES = re.compile(r"\x1b\[[0-9;]*m")
# rsl_rl's block counts iterations from 0 ("Learning iteration 4/5" is the fifth of five): the compact
# lines count from 1, so the block is given the same base
_BLOCK_ITERATION = re.compile(r"Learning iteration (\d+)/(\d+)")


def rollout_bytes(env, num_steps: int) -> int:
    """What rsl_rl's RolloutStorage allocates: every observation group, the actions with the
    policy's mean and std, and six scalars (reward, done, value, log prob, return, advantage), for
    each step of each world."""
    obs = env.get_observations()
    per_world = sum(v[0].numel() * v.element_size() for v in obs.values(include_nested=True, leaves_only=True))
    return num_steps * env.num_envs * (per_world + 4 * (3 * env.num_actions + 6))


class ThresholdReached(Exception):
    """Raised out of rsl_rl's learning loop once the logged Error has stayed below the stop level."""


class Runner(OnPolicyRunner):
    """OnPolicyRunner whose `load` checks shapes first and continues the iteration count, and whose
    console output is one line per iteration, with rsl_rl's full block every `full_log_interval`
    iterations (every iteration when verbose); no escape codes when stdout is not a terminal."""

    def __init__(self, env, train_cfg: dict, log_dir: str | None = None, device: str = "cpu",
                 full_log_interval: int = 50, verbose: bool = False, stop_at_error: float | None = None,
                 stop_patience: int = 50) -> None:
        steps = train_cfg["num_steps_per_env"]
        check_fits(rollout_bytes(env, steps), torch.device(device),
                   f"PPO's rollout storage for {env.num_envs:,} worlds x {steps} steps",
                   "use fewer worlds (--num_envs) or steps (runner.num_steps_per_env)")
        quiet = contextlib.nullcontext() if verbose else contextlib.redirect_stdout(io.StringIO())
        with quiet:  # rsl_rl prints both models' layer lists at construction
            super().__init__(env, train_cfg, log_dir=log_dir, device=device)
        self.full_log_interval = max(int(full_log_interval), 1)
        self.verbose = verbose
        self.stop_at_error = stop_at_error
        self.stop_patience = max(int(stop_patience), 1)
        self.iterations_below = 0  # consecutive iterations whose logged Error was below stop_at_error
        self.stopped_at: int | None = None  # the iteration after which a threshold stop ended learn()
        self._log_block = self.logger.log
        self.logger.log = self._log_iteration
        # the run records this project's commit and diff (rsl_rl's git/ folder), as legged_gym's do
        self.add_git_repo_to_log(os.path.dirname(os.path.abspath(__file__)))
        init_writer = self.logger.init_logging_writer

        def init_writer_quietly():
            # rsl_rl reports every repository it cannot find a git state for
            with contextlib.nullcontext() if verbose else contextlib.redirect_stdout(io.StringIO()):
                init_writer()
            git_dir = os.path.join(self.logger.log_dir or "", "git")
            if os.path.isdir(git_dir) and not os.listdir(git_dir):  # an installed copy outside a repository
                os.rmdir(git_dir)

        self.logger.init_logging_writer = init_writer_quietly

    def _log_iteration(self, it: int, start_it: int, total_it: int, collect_time: float, learn_time: float,
                       *args, **kwargs) -> None:
        logger = self.logger
        errors = [float(e["Task/error"]) for e in logger.ep_extras if "Task/error" in e]
        block = io.StringIO()
        with contextlib.redirect_stdout(block):  # rsl_rl also writes TensorBoard scalars here
            self._log_block(it, start_it, total_it, collect_time, learn_time, *args, **kwargs)
        self._print_iteration(it, start_it, total_it, collect_time, learn_time, errors, block.getvalue())
        self._check_stop(it, errors)

    def _check_stop(self, it: int, errors: list[float]) -> None:
        if self.stop_at_error is None:
            return
        # the logged Error is held between rollout ends and starts at 0: it means something only
        # once an episode has ended
        below = bool(errors) and bool(self.logger.rewbuffer) and statistics.mean(errors) < self.stop_at_error
        if self.is_distributed:  # every rank must leave the loop at the same iteration
            flag = torch.tensor([0.0 if below else 1.0], device=self.device)
            torch.distributed.all_reduce(flag)
            below = flag.item() == 0.0
        self.iterations_below = self.iterations_below + 1 if below else 0
        if self.iterations_below >= self.stop_patience:
            self.stopped_at = it
            raise ThresholdReached(f"Task/error below {self.stop_at_error:g} for {self.stop_patience} iterations")

    def learn(self, num_learning_iterations: int, init_at_random_ep_len: bool = False) -> None:
        """rsl_rl's loop, ended early (with a final checkpoint) once the stop level is reached."""
        self.iterations_below, self.stopped_at = 0, None
        try:
            super().learn(num_learning_iterations, init_at_random_ep_len=init_at_random_ep_len)
        except ThresholdReached as reached:
            if self.logger.writer is not None:
                self.save(os.path.join(self.logger.log_dir, f"model_{self.stopped_at}.pt"))
            print(f"stopped after iteration {self.stopped_at + 1}: {reached}", flush=True)

    def _print_iteration(self, it, start_it, total_it, collect_time, learn_time, errors, text) -> None:
        logger = self.logger
        if logger.writer is None:
            return
        done = it + 1 - start_it
        if self.verbose or done == 1 or (it + 1) % self.full_log_interval == 0 or it + 1 == total_it:
            text = _BLOCK_ITERATION.sub(lambda m: f"Learning iteration {int(m.group(1)) + 1}/{m.group(2)}", text)
            print(text if sys.stdout.isatty() else _ESCAPES.sub("", text), end="", flush=True)
            return
        steps = self.cfg["num_steps_per_env"] * self.env.num_envs * logger.gpu_world_size
        fps = steps / max(collect_time + learn_time, 1e-9)
        eta = datetime.timedelta(seconds=int(logger.tot_time / done * (total_it - it - 1)))
        line = f"it {it + 1}/{total_it}  {fps:,.0f} steps/s"
        if logger.rewbuffer:
            line += f"  reward {statistics.mean(logger.rewbuffer):.2f}  ep len {statistics.mean(logger.lenbuffer):.0f}"
        if errors:
            line += f"  error {statistics.mean(errors):.3f}"
        print(f"{line}  ETA {eta}", flush=True)

    def load(self, path: str, load_cfg: dict | None = None, strict: bool = True, map_location=None) -> dict:
        loaded = runs.load_checkpoint(path, map_location=map_location or self.device)
        if "actor_state_dict" not in loaded or "iter" not in loaded:
            raise UserError(f"checkpoint {path} is not a training checkpoint (model_<it>.pt of a run)")
        for part, model in (("actor", self.alg.actor), ("critic", self.alg.critic)):
            diffs = _shape_mismatches(model.state_dict(), loaded.get(f"{part}_state_dict", {}))
            if diffs:
                raise UserError(f"checkpoint {path} does not fit this env ({part}): " + "; ".join(diffs))
        self.alg.load(loaded, load_cfg, strict)
        # model_<it>.pt is written after iteration it: the next one is it + 1
        self.current_learning_iteration = int(loaded["iter"]) + 1
        return loaded.get("infos")
