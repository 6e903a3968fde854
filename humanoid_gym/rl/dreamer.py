"""DreamerV3 (`train.py --method=dreamerv3`): sheeprl's implementation on this project's batched env.

Everything that learns is sheeprl's (`sheeprl.algos.dreamer_v3`: the world model, actor, critic and
their losses, `train` for one gradient step, `Moments` for the return normalisation, `Ratio` for
the replay ratio, the replay buffer of sequences), configured by sheeprl's own presets
(`sheeprl/configs/exp/dreamer_v3.yaml` and `algo/dreamer_v3_<size>.yaml`, the published
hyperparameters) with the few values rl/methods.DreamerV3Cfg names. What is here is the adapter:

- the interaction loop: sheeprl's `main` steps a gymnasium vector env on the host; this env is a
  batch of torch tensors on the model's device, so the loop is written for it (actions stay on the
  device; one host copy a step goes to the replay buffer), with sheeprl's row layout: a row is an
  observation, the action taken from it, the reward and end flags of the step that led to it, and
  `is_first`; an episode's end adds a row with its final observation (the env's
  `final_observations`);
- images: the head camera's 64x48 (w x h) rgb is padded to the 64x64 square DreamerV3's encoder
  takes (rows of zeros above and below) and stored as uint8;
- the runner's face that train.py, evaluate.py, play.py and sim2sim.py use (learn, save, load,
  get_inference_policy, export), so the other scripts need nothing of their own for this method;
- a deterministic policy step (`DreamerPolicyStep`: posterior mode, mean action) that evaluation
  runs in torch and export writes to TorchScript and ONNX, its recurrent state as inputs and outputs.
"""

from __future__ import annotations

import collections
import copy
import os
import statistics
import time
import warnings

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from humanoid_gym.envs.base.vision_groups import IMAGE_GROUPS
from humanoid_gym.evaluation.evaluator import EvaluatedLearner, PeriodicEvaluation
from humanoid_gym.rl.logger import iteration_line
from humanoid_gym.rl.runner import shape_mismatches
from humanoid_gym.utils import runs
from humanoid_gym.utils.errors import UserError
from humanoid_gym.utils.progress import Progress
from humanoid_gym.utils.runs import store_code_state

SCREEN = 64  # DreamerV3's image encoder: a power of two, square, 4 x 4 after its last stage


def sheeprl_config(options, num_envs: int, mlp_keys: list[str], cnn_keys: list[str], device: torch.device):
    """sheeprl's DreamerV3 config (its exp/dreamer_v3 preset with algo/dreamer_v3_<size>) with the
    method's options written in, as the attribute dict its functions read."""
    from hydra import compose, initialize_config_module
    from hydra.core.global_hydra import GlobalHydra
    from omegaconf import OmegaConf
    from sheeprl.utils.utils import dotdict

    o = options
    overrides = [
        "exp=dreamer_v3", f"algo=dreamer_v3_{o.size}", "env=dummy", f"env.num_envs={num_envs}",
        f"env.screen_size={SCREEN}", f"algo.mlp_keys.encoder=[{','.join(mlp_keys)}]",
        f"algo.mlp_keys.decoder=[{','.join(mlp_keys)}]", f"algo.cnn_keys.encoder=[{','.join(cnn_keys)}]",
        f"algo.cnn_keys.decoder=[{','.join(cnn_keys)}]", f"algo.replay_ratio={o.replay_ratio}",
        f"algo.per_rank_batch_size={o.batch_size}", f"algo.per_rank_sequence_length={o.sequence_length}",
        f"algo.learning_starts={o.learning_starts}", f"algo.horizon={o.horizon}", f"buffer.size={o.buffer_size}",
        "buffer.memmap=False", "buffer.checkpoint=False", f"fabric.precision={o.precision}",
        f"fabric.accelerator={'cuda' if device.type == 'cuda' else 'cpu'}", "algo.compile.enabled=False",
        *o.sheeprl_overrides,
    ]
    GlobalHydra.instance().clear()
    try:
        with initialize_config_module("sheeprl.configs", version_base="1.3"):
            cfg = compose("config", overrides=overrides)
    except Exception as e:  # a bad entry of method.options.sheeprl_overrides
        raise UserError(f"sheeprl's DreamerV3 config refused {list(o.sheeprl_overrides) or overrides}: "
                        f"{str(e).splitlines()[0]}") from None
    finally:
        GlobalHydra.instance().clear()
    return dotdict(OmegaConf.to_container(cfg, resolve=True))


def observation_keys(env) -> tuple[list[str], list[str]]:
    """(vector groups, image groups) DreamerV3 encodes and decodes: the policy observation and the
    vision groups the run turned on (the critic's privileged group is PPO's, not Dreamer's)."""
    groups = list(env.cfg.vision.groups)
    if "segmentation" in groups:  # class ids, not intensities: the uint8 replay of [0, 1] images would clip them
        raise UserError("DreamerV3 here observes rgb and depth images (and points), not segmentation")
    return ["policy", *[g for g in groups if g not in IMAGE_GROUPS]], [g for g in groups if g in IMAGE_GROUPS]


def square_image(image: torch.Tensor) -> torch.Tensor:
    """(n, c, h, w) in [0, 1] -> (n, c, 64, 64) uint8, centred, zero rows or columns around it."""
    h, w = image.shape[-2:]
    if h > SCREEN or w > SCREEN:
        raise UserError(f"DreamerV3 takes images up to {SCREEN}x{SCREEN} pixels; vision.width x height is {w}x{h}")
    top, left = (SCREEN - h) // 2, (SCREEN - w) // 2
    image = F.pad(image, (left, SCREEN - w - left, top, SCREEN - h - top))
    return (image.clamp(0, 1) * 255).round().to(torch.uint8)


def _unwrapped_rssm(rssm):
    """The RSSM with its Fabric-wrapped parts replaced by the modules inside (same weights): a
    traceable model for the policy step. A shallow copy, so the training RSSM keeps its wrappers."""
    plain = copy.copy(rssm)
    plain._modules = dict(rssm._modules)
    for name, child in plain._modules.items():
        plain._modules[name] = getattr(child, "module", child)
    return plain


class DreamerPolicyStep(nn.Module):
    """One deterministic step of a trained DreamerV3 policy: (observation groups, is_first,
    recurrent state, stochastic state, previous action) -> (action, recurrent state, stochastic state).

    `is_first` (1 at an episode's first step) swaps the states for the learned initial ones and the
    previous action for zeros, as the world model does. The posterior is its mode and the action the
    mean of sheeprl's continuous actor (tanh of its mean), scaled to the env's actions. Images come
    as `square_image` makes them (64 x 64, values 0-255)."""

    def __init__(self, encoder, rssm, actor, action_bound: float, obs_shapes: dict[str, tuple],
                 cnn_keys: list[str]) -> None:
        super().__init__()
        self.encoder, self.rssm, self.actor = encoder, rssm, actor
        self.action_bound = float(action_bound)
        self.obs_shapes = dict(obs_shapes)  # group -> shape of one world's entry, as the step takes it
        self.cnn_keys = list(cnn_keys)
        self.discrete = int(rssm.discrete)
        self.recurrent_size = int(rssm.initial_recurrent_state.shape[-1])
        self.stochastic_size = int(rssm.transition_model.model[-1].out_features)
        self.num_actions = int(actor.mlp_heads[0].out_features // 2)

    @property
    def input_names(self) -> list[str]:
        return [*self.obs_shapes, "is_first", "recurrent_state", "stochastic_state", "prev_action"]

    @property
    def output_names(self) -> list[str]:
        return ["actions", "recurrent_state_out", "stochastic_state_out"]

    def forward(self, *inputs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        k = len(self.obs_shapes)
        obs = {key: (v / 255.0 - 0.5 if key in self.cnn_keys else v)[None] for key, v in zip(self.obs_shapes, inputs[:k])}
        is_first, recurrent, stochastic, action = inputs[k:]
        first = is_first.reshape(1, -1, 1)
        init_recurrent, init_stochastic = self.rssm.get_initial_states((1, first.shape[1]))
        recurrent = (1 - first) * recurrent[None] + first * init_recurrent
        stochastic = (1 - first) * stochastic[None] + first * init_stochastic.reshape(1, first.shape[1], -1)
        action = (1 - first) * action[None] / self.action_bound
        recurrent = self.rssm.recurrent_model(torch.cat((stochastic, action), -1), recurrent)
        logits = self.rssm.representation_model(torch.cat((recurrent, self.encoder(obs)), -1))
        logits = self.rssm._uniform_mix(logits).reshape(1, first.shape[1], -1, self.discrete)
        stochastic = F.one_hot(logits.argmax(-1), self.discrete).to(logits.dtype).flatten(-2)
        mean = self.actor.mlp_heads[0](self.actor.model(torch.cat((stochastic, recurrent), -1))).chunk(2, -1)[0]
        return torch.tanh(mean)[0] * self.action_bound, recurrent[0], stochastic[0]

    def zero_state(self, n: int, device=None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """States and previous action of `n` worlds before their first step (is_first replaces them)."""
        return (torch.zeros(n, self.recurrent_size, device=device), torch.zeros(n, self.stochastic_size, device=device),
                torch.zeros(n, self.num_actions, device=device))

    def get_dummy_inputs(self, n: int = 1, device=None) -> tuple[torch.Tensor, ...]:
        """Inputs of `n` worlds at their first step (export traces the step with them)."""
        obs = [torch.zeros(n, *shape, device=device) for shape in self.obs_shapes.values()]
        return (*obs, torch.ones(n, device=device), *self.zero_state(n, device))


class DreamerPolicy:
    """The evaluation policy: env observations (TensorDict) -> actions, keeping each world's
    recurrent state between calls; `reset(dones)` starts those worlds' next episode (the rollout
    loops call it after every step, as for rsl_rl's recurrent models)."""

    def __init__(self, step: DreamerPolicyStep) -> None:
        self.step = step.eval()
        self.state = None
        self.is_first = None

    def __call__(self, obs) -> torch.Tensor:
        n, device = obs.batch_size[0], obs.device
        if self.state is None or self.state[0].shape[0] != n:
            self.state, self.is_first = self.step.zero_state(n, device), torch.ones(n, device=device)
        inputs = [square_image(obs[k]).float() if k in self.step.cnn_keys else obs[k] for k in self.step.obs_shapes]
        with torch.no_grad():
            actions, recurrent, stochastic = self.step(*inputs, self.is_first, *self.state)
        self.state, self.is_first = (recurrent, stochastic, actions), torch.zeros_like(self.is_first)
        return actions

    def reset(self, dones: torch.Tensor | None = None) -> None:
        if self.is_first is None:
            return
        if dones is None:
            self.is_first.fill_(1.0)
        else:
            self.is_first = torch.maximum(self.is_first, dones.to(self.is_first.device).float().reshape(-1))


class DreamerV3Runner(EvaluatedLearner):
    """Trains DreamerV3 on `env` with the face of rl/runner.Runner: `learn` (iterations of
    `runner.num_steps_per_env` env steps of every world, each followed by the replay ratio's
    gradient steps), `save` / `load` (model_<it>.pt: the networks, optimisers, return moments and
    counters; the replay buffer is not saved, so a resumed run refills it with its policy for
    `learning_starts` steps before it trains again, as sheeprl does without a buffer checkpoint),
    `get_inference_policy`, `export_policy_to_jit` and `exportable_policy`, and the periodic
    evaluation with its stop rule (evaluation/evaluator.py)."""

    def __init__(self, env, train_cfg, log_dir: str | None = None, device: str = "cpu", evaluator=None,
                 stop_rule=None, eval_interval: int = 100, verbose: bool = False) -> None:
        import hydra
        from lightning.fabric import Fabric
        from sheeprl.data.buffers import EnvIndependentReplayBuffer, SequentialReplayBuffer
        from sheeprl.utils.utils import Ratio

        if not getattr(env.cfg.env, "final_observations", False):
            raise UserError("DreamerV3 needs each episode's final observation: set env.final_observations = True "
                            "(rl/methods.DreamerV3Cfg does)")
        self.env, self.device, self.log_dir = env, torch.device(device), log_dir
        self.options = o = train_cfg.method.options
        self.steps_per_iteration = int(train_cfg.runner.num_steps_per_env)
        self.save_interval = int(train_cfg.runner.save_interval)
        self.periodic = PeriodicEvaluation(evaluator, stop_rule, eval_interval)  # after each iteration
        self.mlp_keys, self.cnn_keys = observation_keys(env)
        self.cfg = sheeprl_config(o, env.num_envs, self.mlp_keys, self.cnn_keys, self.device)
        self.fabric = Fabric(accelerator="cuda" if self.device.type == "cuda" else "cpu", devices=1,
                             precision=o.precision)
        obs = env.get_observations()
        self.obs_shapes = {k: tuple(obs[k].shape[1:]) for k in self.mlp_keys}
        self.obs_shapes.update({k: (obs[k].shape[1], SCREEN, SCREEN) for k in self.cnn_keys})
        self._build()
        self.aggregator = hydra.utils.instantiate(self.cfg.metric.aggregator, _convert_="all").to(self.device)
        self.buffer = EnvIndependentReplayBuffer(
            max(int(o.buffer_size) // env.num_envs, int(o.sequence_length)), n_envs=env.num_envs, memmap=False,
            buffer_cls=SequentialReplayBuffer, seed=int(train_cfg.seed))
        self.ratio = Ratio(float(o.replay_ratio))  # gradient steps owed for the env steps since train_from
        self.buffered_steps = 0  # rows of every world in the replay buffer (each holds at least these)
        self.current_learning_iteration = 0
        self.env_steps_before = 0  # of the runs this one resumed (their checkpoints' infos)
        self.policy_steps = 0  # env steps of all worlds, this process and the runs it resumed
        self.gradient_steps = 0
        self.random_until = int(o.learning_starts)  # uniform random actions before this many steps (a new run)
        self.train_from = int(o.learning_starts)  # gradient steps from this many steps on
        self.writer = None

    def _build(self, states: dict | None = None) -> None:
        """sheeprl's models, optimisers and return moments, from a checkpoint's `states` if given
        (sheeprl loads the weights before Fabric wraps the models, as here)."""
        import gymnasium as gym
        import hydra
        from sheeprl.algos.dreamer_v3.agent import build_agent
        from sheeprl.algos.dreamer_v3.utils import Moments

        states = states or {}
        space = gym.spaces.Dict({k: gym.spaces.Box(-np.inf, np.inf, s, np.float32) for k, s in self.obs_shapes.items()})
        self.world_model, self.actor, self.critic, self.target_critic, self.player = build_agent(
            self.fabric, (self.env.num_actions,), True, self.cfg, space,
            *(states.get(f"{name}_state_dict") for name in ("world_model", "actor", "critic", "target_critic")))
        algo = self.cfg.algo
        optimizers = [hydra.utils.instantiate(group.optimizer, params=model.parameters(), _convert_="all")
                      for group, model in ((algo.world_model, self.world_model), (algo.actor, self.actor),
                                           (algo.critic, self.critic))]
        for name, optimizer in zip(("world_optimizer", "actor_optimizer", "critic_optimizer"), optimizers):
            if f"{name}_state_dict" in states:
                optimizer.load_state_dict(states[f"{name}_state_dict"])
        self.world_optimizer, self.actor_optimizer, self.critic_optimizer = self.fabric.setup_optimizers(*optimizers)
        m = algo.actor.moments
        self.moments = Moments(m.decay, m.max, m.percentile.low, m.percentile.high)
        if "moments_state_dict" in states:
            self.moments.load_state_dict(states["moments_state_dict"])

    # ------------------------------------------------------------------------------ the data
    def _rows(self, obs) -> dict[str, np.ndarray]:
        """The observation part of a replay row of every world, of the groups `obs` has: (1, n, ...)
        host arrays."""
        rows = {k: obs[k].detach().float().cpu().numpy()[None] for k in self.mlp_keys if k in obs.keys()}
        rows.update({k: square_image(obs[k]).cpu().numpy()[None] for k in self.cnn_keys if k in obs.keys()})
        return rows

    @property
    def env_steps(self) -> int:
        return self.policy_steps

    # ------------------------------------------------------------------------------ training
    def learn(self, num_learning_iterations: int, init_at_random_ep_len: bool = False) -> None:
        from sheeprl.algos.dreamer_v3.utils import prepare_obs
        from torch.utils.tensorboard import SummaryWriter

        env, n = self.env, self.env.num_envs
        bound = float(self.options.action_bound)
        self.periodic.start()
        if init_at_random_ep_len:
            env.episode_length_buf = torch.randint_like(env.episode_length_buf, high=int(env.max_episode_length))
        if self.log_dir is not None and self.writer is None:
            self.writer = SummaryWriter(log_dir=self.log_dir, flush_secs=10)
            store_code_state(self.log_dir)
        sequence = int(self.options.sequence_length)
        rows = self._rows(env.get_observations())
        zeros = np.zeros((1, n, 1), dtype=np.float32)
        rows.update(rewards=zeros.copy(), terminated=zeros.copy(), truncated=zeros.copy(), is_first=np.ones_like(zeros))
        self.player.num_envs = n
        self.player.init_states()
        returns, lengths = torch.zeros(n, device=env.device), torch.zeros(n, device=env.device)
        ended_returns, ended_lengths, errors = (collections.deque(maxlen=100) for _ in range(3))
        start_it = self.current_learning_iteration
        total_it = start_it + num_learning_iterations
        began = time.time()
        it = start_it
        for it in range(start_it, total_it):
            t0, grads_before = time.time(), self.gradient_steps
            with torch.inference_mode():
                for _ in range(self.steps_per_iteration):
                    if self.policy_steps < self.random_until:
                        actions = torch.rand(1, n, env.num_actions, device=self.device) * 2 - 1
                    else:
                        obs_keys = {k: rows[k] for k in self.obs_shapes}
                        actions = torch.cat(self.player.get_actions(
                            prepare_obs(self.fabric, obs_keys, cnn_keys=self.cnn_keys, num_envs=n)), -1)
                    rows["actions"] = actions.cpu().numpy()
                    self.buffer.add(rows)
                    self.buffered_steps += 1
                    obs, rewards, dones, extras = env.step(actions[0].to(env.device) * bound)
                    self.policy_steps += n
                    done = dones.bool()
                    time_out = extras["time_outs"].bool() & done
                    previous, rows = rows, self._rows(obs)
                    rows.update(rewards=rewards.float().cpu().numpy().reshape(1, n, 1),
                                terminated=(done & ~time_out).float().cpu().numpy().reshape(1, n, 1),
                                truncated=time_out.float().cpu().numpy().reshape(1, n, 1),
                                is_first=np.zeros((1, n, 1), dtype=np.float32))
                    returns += rewards
                    lengths += 1
                    if not done.any():
                        continue
                    ended = done.nonzero()[:, 0].tolist()
                    ended_returns.extend(returns[ended].tolist())
                    ended_lengths.extend(lengths[ended].tolist())
                    returns[ended], lengths[ended] = 0.0, 0.0
                    if "Task/error" in extras["log"]:
                        errors.append(float(extras["log"]["Task/error"]))
                    # the episode's last row: its final observation (before the reset; the images,
                    # which are not rendered twice, are the step's before), its reward and end flag;
                    # the row already made for these worlds is their next episode's first
                    final = self._rows(extras["final_observations"])
                    last = {k: (final[k] if k in final else previous[k] if k in self.obs_shapes else rows[k])[:, ended]
                            for k in rows}
                    last["actions"] = np.zeros((1, len(ended), env.num_actions), dtype=np.float32)
                    self.buffer.add(last, ended)
                    for key in ("rewards", "terminated", "truncated"):
                        rows[key][:, ended] = 0.0
                    rows["is_first"][:, ended] = 1.0
                    self.player.init_states(ended)
            collect_time = time.time() - t0
            if self.policy_steps >= self.train_from and self.buffered_steps >= sequence:
                self.train_steps(self.ratio(self.policy_steps - self.train_from))
            self.current_learning_iteration = it
            self._log(it, start_it, total_it, collect_time, time.time() - t0 - collect_time,
                      self.gradient_steps - grads_before, began, ended_returns, ended_lengths, errors)
            if self.periodic.after_iteration(it, self.get_inference_policy, self.writer, self.env_steps):
                break
            if self.writer is not None and it % self.save_interval == 0:
                self.save(os.path.join(self.log_dir, f"model_{it}.pt"))
        if self.writer is not None:
            self.save(os.path.join(self.log_dir, f"model_{self.current_learning_iteration}.pt"))
            self.writer.flush()
        if self.gradient_steps == 0:
            print(f"note: no gradient step yet: DreamerV3 trains from {self.train_from:,} env-steps on "
                  f"(algo.learning_starts; this run has {self.policy_steps:,}), so its policy is the untrained "
                  "one", flush=True)
        if self.periodic.stopped_at is not None:
            print(self.periodic.stopped_line(self.env_steps), flush=True)

    def train_steps(self, steps: int) -> None:
        """`steps` gradient steps of sheeprl's DreamerV3 (`train`: world model, then actor and critic
        in imagination) on batches from the replay buffer, the target critic following the critic as
        its config says."""
        from sheeprl.algos.dreamer_v2.utils import sample_batches
        from sheeprl.algos.dreamer_v3.dreamer_v3 import train

        critic_cfg = self.cfg.algo.critic
        # an iteration's gradient steps take minutes on a CPU: past 30 s they report their progress
        progress = Progress(steps, "DreamerV3 gradient steps", unit="steps", every_s=30.0, quiet_s=30.0)
        for done, batch in enumerate(sample_batches(self.fabric, self.cfg, self.buffer, steps) if steps > 0 else ()):
            progress.update(done)
            if self.gradient_steps % critic_cfg.per_rank_target_network_update_freq == 0:
                tau = 1.0 if self.gradient_steps == 0 else critic_cfg.tau
                for p, target in zip(self.critic.module.parameters(), self.target_critic.parameters()):
                    target.data.copy_(tau * p.data + (1 - tau) * target.data)
            train(self.fabric, self.world_model, self.actor, self.critic, self.target_critic, self.world_optimizer,
                  self.actor_optimizer, self.critic_optimizer, batch, self.aggregator, self.cfg, True,
                  (self.env.num_actions,), self.moments)
            self.gradient_steps += 1
        progress.finish(max(steps, 0))

    def world_model_step(self, batch: dict[str, torch.Tensor]) -> float:
        """One update of the world model alone on `batch` (sequence, batch, ...); its loss before
        the update (a test watches it fall on a fixed batch)."""
        from sheeprl.algos.dreamer_v3.dreamer_v3 import world_model_learning

        _, _, metrics = world_model_learning(self.fabric, self.cfg, self.world_model, self.world_optimizer,
                                             {k: v.clone() for k, v in batch.items()})
        self.world_optimizer.zero_grad(set_to_none=True)
        return float(metrics["Loss/world_model_loss"])

    def sample_batch(self) -> dict[str, torch.Tensor]:
        from sheeprl.algos.dreamer_v2.utils import sample_batches

        return next(iter(sample_batches(self.fabric, self.cfg, self.buffer, 1)))

    def _log(self, it, start_it, total_it, collect_time, learn_time, grads, began, ended_returns, ended_lengths,
             errors) -> None:
        steps = self.steps_per_iteration * self.env.num_envs
        fps = steps / max(collect_time + learn_time, 1e-9)
        if self.writer is not None:
            if grads:  # the losses of this iteration's gradient steps
                with warnings.catch_warnings():  # torchmetrics notes each metric the step did not update
                    warnings.filterwarnings("ignore", message=".*compute.*before the ``update``")
                    computed = self.aggregator.compute()
                for name, value in computed.items():
                    self.writer.add_scalar(name, float(value), it)
                self.aggregator.reset()
            scalars = {"Perf/total_fps": fps, "Perf/collection_time": collect_time, "Perf/learning_time": learn_time,
                       "Perf/gradient_steps_per_s": grads / max(learn_time, 1e-9), "Train/env_steps": self.policy_steps,
                       "Train/gradient_steps": self.gradient_steps}
            if ended_returns:
                scalars.update({"Train/mean_reward": statistics.mean(ended_returns),
                                "Train/mean_episode_length": statistics.mean(ended_lengths)})
            if errors:
                scalars["Task/error"] = statistics.mean(errors)
            for name, value in scalars.items():
                self.writer.add_scalar(name, value, it)
        eta = (time.time() - began) / (it + 1 - start_it) * (total_it - it - 1)
        progress = f"{grads} gradient steps"
        if self.policy_steps < self.train_from:
            progress += f"  (filling the replay buffer: {self.policy_steps:,}/{self.train_from:,})"
        print(iteration_line(it, total_it, fps, ended_returns, ended_lengths,
                             statistics.mean(errors) if errors else None, eta, progress), flush=True)

    # ------------------------------------------------------------------------------ checkpoints
    def _models(self) -> dict:
        return {"world_model": self.world_model, "actor": self.actor, "critic": self.critic,
                "target_critic": self.target_critic, "world_optimizer": self.world_optimizer,
                "actor_optimizer": self.actor_optimizer, "critic_optimizer": self.critic_optimizer,
                "moments": self.moments}

    def save(self, path: str, infos: dict | None = None) -> None:
        state = {f"{name}_state_dict": part.state_dict() for name, part in self._models().items()}
        state.update(method="dreamerv3", iter=self.current_learning_iteration,
                     infos={**(infos or {}), **self.periodic.checkpoint_infos(), "env_steps": self.policy_steps,
                            "gradient_steps": self.gradient_steps})
        tmp = path + ".tmp"
        torch.save(state, tmp)
        os.replace(tmp, path)  # a run stopped mid-write leaves no half checkpoint under the real name

    def load(self, path: str, load_cfg: dict | None = None, strict: bool = True, map_location=None,
             for_training: bool = True) -> dict:  # (for_training: Runner.load's; nothing here depends on it)
        loaded = runs.load_checkpoint(path, map_location=map_location or self.device)
        if loaded.get("method") != "dreamerv3" or "iter" not in loaded:
            raise UserError(f"checkpoint {path} is not a DreamerV3 training checkpoint (model_<it>.pt of a "
                            "--method=dreamerv3 run)")
        for name in ("world_model", "actor", "critic", "target_critic"):
            diffs = shape_mismatches(self._models()[name].state_dict(), loaded.get(f"{name}_state_dict", {}))
            if diffs:
                raise UserError(f"checkpoint {path} does not fit this env ({name}): " + "; ".join(diffs))
        self._build(loaded)
        self.current_learning_iteration = int(loaded["iter"]) + 1
        infos = loaded.get("infos") or {}
        self.env_steps_before = self.policy_steps = int(infos.get("env_steps", 0))
        self.gradient_steps = int(infos.get("gradient_steps", 0))
        self.periodic.resume_from(infos)
        # a resumed run plays its policy (no random actions) and trains once its new buffer holds
        # learning_starts steps
        self.random_until = 0
        self.train_from = self.policy_steps + int(self.options.learning_starts)
        return infos

    # ------------------------------------------------------------------------------ the policy
    def policy_step(self) -> DreamerPolicyStep:
        return DreamerPolicyStep(self.world_model.encoder.module, _unwrapped_rssm(self.world_model.rssm),
                                 self.actor.module, self.options.action_bound, self.obs_shapes, self.cnn_keys)

    def get_inference_policy(self, device: str | None = None) -> DreamerPolicy:
        return DreamerPolicy(self.policy_step())

    def actor_groups(self) -> list[str]:
        """The observation groups the exported policy step takes (the Runner's name for them)."""
        return ["policy"]

    def exportable_policy(self) -> DreamerPolicyStep:
        """A CPU copy of the policy step for TorchScript and ONNX (the training models stay put)."""
        return copy.deepcopy(self.policy_step()).to("cpu").eval()

    def export_policy_to_jit(self, path: str, filename: str = "policy.pt") -> None:
        step = self.exportable_policy()
        os.makedirs(path, exist_ok=True)
        with torch.no_grad(), warnings.catch_warnings():
            # sheeprl's GRU cell and categorical checks branch on shapes that are fixed here
            warnings.simplefilter("ignore", torch.jit.TracerWarning)
            traced = torch.jit.trace(step, step.get_dummy_inputs(1), check_trace=False)
        traced.save(os.path.join(path, filename))

