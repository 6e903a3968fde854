"""SkillBlender's high-level actor for rsl_rl 5: blend K frozen skills per joint.

    out          = MLP_H(normalise(task_obs))
    subgoals_i   = clamp(out[goal slice of skill i], range_i)
    W            = softmax over skills of out[weight logits].reshape(K, d)     (per joint)
    action_mean  = sum_i W_i * pi_i([subgoals_i | clock_i | proprio])          proprio = task_obs[-(3d+6):]

clock_i is the gait clock (the CLOCK_GROUP observation) for a skill trained with it in its goal
(walking's env.gait_clock, envs/skills/contract.py), and nothing for the others.

With image groups (env vision rgb / depth / segmentation), one rsl_rl CNN a group (`policy.cnn`)
encodes them and MLP_H sees [normalise(1-D groups) | image features]; the skills' proprio is the tail of
the first 1-D group (the task observation), so images and points reach the high level only.

PPO's Gaussian (learned std) is over the blended joint action. Skills are frozen child modules, so
they are saved inside the task checkpoint and exported with it; only MLP_H (and the std) learn.
Only MLP_H's input is normalised: each skill sees the raw proprioception it was trained on (its own
normaliser is part of the frozen skill).

The baselines (rl/baselines.py) are the same pipeline with another `mix`: how the high level's
weight outputs turn the K skill actions into the action distribution's input.
"""

from __future__ import annotations

import copy
from typing import List, Optional, Tuple

import torch
from rsl_rl.models import MLPModel
from rsl_rl.modules import CNN, MLP, EmpiricalNormalization
from tensordict import TensorDict
from torch import nn

from humanoid_gym.envs.skills.contract import CLOCK_DIM, CLOCK_GROUP, SKILL_GOALS, clock_dim
from humanoid_gym.rl.skills import SOURCE_KEYS, FrozenSkill, load_skill, proprio_dim, resolve_skills
from humanoid_gym.rl.slim import frozen_state_from_files
from humanoid_gym.utils.errors import UserError


class SkillBlend(nn.Module):
    """task observation -> blended action mean (the whole deterministic pipeline; scriptable)."""

    def __init__(
        self,
        obs_dim: int,
        num_actions: int,
        skills: dict[str, FrozenSkill],
        clamps: dict[str, tuple],
        hidden_dims,
        activation: str,
        obs_normalization: bool,
        task_obs_dim: int | None = None,
        encoders: list[nn.Module] | None = None,
        clock_start: int = -1,
    ) -> None:
        super().__init__()
        self.skill_names = list(skills)
        self.skills = nn.ModuleList(skills.values())
        # the high level outputs each skill's subgoal; a skill with the clock in its goal gets it from obs
        self.goal_dims = [SKILL_GOALS[name].dim for name in self.skill_names]
        self.clock_dims = [clock_dim(name, int(s.arch["goal_dim"])) for name, s in skills.items()]
        # where CLOCK_GROUP lies in obs (clock_start -1: not among the actor's groups)
        self.clock_slice = [max(int(clock_start), 0), max(int(clock_start), 0) + CLOCK_DIM]
        if any(self.clock_dims) and clock_start < 0:
            raise UserError(f"skills {[n for n, c in zip(self.skill_names, self.clock_dims) if c]} take the gait clock: "
                            f"the actor's observation groups need '{CLOCK_GROUP}'")
        self.num_skills = len(skills)
        self.num_actions = num_actions
        self.num_subgoals = sum(self.goal_dims)
        self.proprio_dim = proprio_dim(num_actions)
        # extra 1-D groups (points) follow the task observation, so the proprio is not obs's tail
        self.proprio_end = int(task_obs_dim if task_obs_dim is not None else obs_dim)
        if self.proprio_end <= self.proprio_dim or self.proprio_end > obs_dim:
            raise UserError(f"task observation ({self.proprio_end}) must be [goal | proprio ({self.proprio_dim})]")
        self.normalizer = EmpiricalNormalization(obs_dim) if obs_normalization else nn.Identity()
        self.encoders = nn.ModuleList(encoders or [])
        features = sum(int(e.output_dim) for e in self.encoders)
        self.high_level = MLP(obs_dim + features, self.num_subgoals + self.weight_outputs(), list(hidden_dims), activation)
        low, high = [], []
        for name, dim in zip(self.skill_names, self.goal_dims):
            lo, hi = _clamp_vectors(clamps[name], dim, name)
            low.append(lo)
            high.append(hi)
        self.register_buffer("subgoal_low", torch.cat(low))
        self.register_buffer("subgoal_high", torch.cat(high))

    def weight_outputs(self) -> int:
        """How many numbers the high level outputs after the subgoals: K x d weight logits."""
        return self.num_skills * self.num_actions

    def mix(self, weight_out: torch.Tensor, skill_actions: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        """(distribution input, blend weights (n, K, d)) from the weight outputs and skill actions (n, K, d)."""
        blend_weights = torch.softmax(weight_out.reshape(-1, self.num_skills, self.num_actions), dim=1)
        return (blend_weights * skill_actions).sum(dim=1), blend_weights

    def blend(self, obs: torch.Tensor, images: Optional[List[torch.Tensor]] = None
              ) -> Tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(action_mean (n, d), blend_weights (n, K, d), subgoals (n, sum goal_i)); `images` one
        (n, c, h, w) tensor per encoder, in the order of the actor's image groups."""
        high_in = self.normalizer(obs)
        if images is not None and len(self.encoders) > 0:
            features = [high_in]
            for i, encoder in enumerate(self.encoders):
                features.append(encoder(images[i]))
            high_in = torch.cat(features, dim=1)
        out = self.high_level(high_in)
        subgoals = torch.minimum(torch.maximum(out[:, : self.num_subgoals], self.subgoal_low), self.subgoal_high)
        proprio = obs[:, self.proprio_end - self.proprio_dim : self.proprio_end]
        clock = obs[:, self.clock_slice[0] : self.clock_slice[1]]
        actions = []
        start = 0
        for i, skill in enumerate(self.skills):
            goal_dim = self.goal_dims[i]
            subgoal = subgoals[:, start : start + goal_dim]
            if self.clock_dims[i] > 0:
                subgoal = torch.cat((subgoal, clock), dim=1)
            actions.append(skill(torch.cat((subgoal, proprio), dim=1)))
            start += goal_dim
        action, blend_weights = self.mix(out[:, self.num_subgoals :], torch.stack(actions, dim=1))
        return action, blend_weights, subgoals

    def forward(self, obs: torch.Tensor, images: Optional[List[torch.Tensor]] = None) -> torch.Tensor:
        return self.blend(obs, images)[0]


def _clamp_vectors(clamp, dim: int, name: str) -> tuple[torch.Tensor, torch.Tensor]:
    """(lo, hi) scalars or (lo[dim], hi[dim]) lists -> two vectors of the subgoal size."""
    lo, hi = clamp
    lo = torch.as_tensor(lo, dtype=torch.float32).expand(dim).clone()
    hi = torch.as_tensor(hi, dtype=torch.float32).expand(dim).clone()
    if lo.numel() != dim or bool((lo > hi).any()):
        raise UserError(f"skill '{name}': bad subgoal clamp {clamp} for a {dim}-D subgoal")
    return lo, hi


class BlendActorCritic(MLPModel):
    """rsl_rl 5 actor: `actor.class_name = "humanoid_gym.rl.blend:BlendActorCritic"`.

    `skills` maps a skill name to a spec (see rl/skills.py: clamp + file/run, or the `arch` and
    `weights` that rl/runner.py resolved). `self.mlp` is the SkillBlend, so the checkpoint holds
    `mlp.high_level.*`, `mlp.normalizer.*`, an image group's encoder as `mlp.encoders.<i>.*` and every
    frozen skill as `mlp.skills.<i>.*`.
    After each forward, `blend_weights` (n, K, d) and `subgoals` hold the last values (for plots).
    A baseline subclasses it with another `pipeline` (a SkillBlend with its own `mix`) and passes its
    own numbers to it as `pipeline_options`.
    """

    pipeline = SkillBlend
    takes_images = True  # rl/runner.py hands it `cnn_cfg` when the actor's groups hold images

    def __init__(
        self,
        obs: TensorDict,
        obs_groups: dict[str, list[str]],
        obs_set: str,
        output_dim: int,
        skills: dict | None = None,
        robot: str = "",
        hidden_dims=(512, 256, 128),
        activation: str = "elu",
        obs_normalization: bool = False,
        distribution_cfg: dict | None = None,
        pipeline_options: dict | None = None,
        cnn_cfg: dict | None = None,
    ) -> None:
        if distribution_cfg is None:
            raise UserError("BlendActorCritic is an actor: it needs a distribution_cfg")
        # the parent's normaliser stays an identity: only the high-level branch is normalised
        super().__init__(obs, obs_groups, obs_set, output_dim, hidden_dims, activation, False,
                         distribution_cfg=distribution_cfg)  # by name: rsl_rl 6 put network_cfg before it
        entries = copy.deepcopy(skills or {})
        if not entries or any("arch" not in e for e in entries.values()):
            entries = resolve_skills(entries, robot, output_dim)
        frozen = {name: load_skill(name, e, robot, output_dim) for name, e in entries.items()}
        # where each skill's file is, for a committed chunk that left the frozen weights out (rl/slim.py)
        self.skill_specs = {name: {k: e[k] for k in SOURCE_KEYS if k in e} for name, e in entries.items()}
        self.robot = robot
        self.blend_obs_normalization = obs_normalization
        encoders = self._image_encoders(cnn_cfg)
        self.mlp = self.pipeline(
            self.obs_dim,
            output_dim,
            frozen,
            {name: e["clamp"] for name, e in entries.items()},
            hidden_dims,
            activation,
            obs_normalization,
            task_obs_dim=self.task_obs_dim,
            encoders=encoders,
            clock_start=self.clock_start,
            **self.pipeline_kwargs(entries, dict(pipeline_options or {})),
        )
        self.skill_names = self.mlp.skill_names
        self.blend_weights: torch.Tensor | None = None
        self.subgoals: torch.Tensor | None = None

    def frozen_skills_from_files(self) -> dict:
        """The frozen skills' weights as this actor's state dict names them (`mlp.skills.<i>.*`), read
        from the files their specs name (the shipped ones by default)."""
        specs = {name: {**self.skill_specs[name], "arch": skill.arch} for name, skill in zip(self.skill_names, self.mlp.skills)}
        return frozen_state_from_files(specs, self.robot)

    def pipeline_kwargs(self, entries: dict, options: dict) -> dict:
        """The pipeline's own keyword arguments (a baseline's numbers), from the resolved skill entries."""
        return options

    def _get_obs_dim(self, obs: TensorDict, obs_groups: dict[str, list[str]], obs_set: str) -> tuple[list[str], int]:
        """1-D groups (the task observation first) for the normaliser; (n, c, h, w) ones for the encoders."""
        flat, self.image_groups, self.image_shapes = [], [], []
        for group in obs_groups[obs_set]:
            shape = tuple(obs[group].shape[1:])
            if len(shape) == 3:
                self.image_groups.append(group)
                self.image_shapes.append(shape)
            elif len(shape) == 1:
                flat.append(group)
            else:
                raise UserError(f"observation group '{group}' of shape {shape}: the blending actor takes "
                                "flat groups and (channels, height, width) images")
        if not flat:
            raise UserError("the blending actor needs the task observation [goal | proprio] among its groups")
        self.task_obs_dim = int(obs[flat[0]].shape[-1])
        widths = [int(obs[g].shape[-1]) for g in flat]
        self.clock_start = sum(widths[: flat.index(CLOCK_GROUP)]) if CLOCK_GROUP in flat[1:] else -1
        return flat, sum(widths)

    def _image_encoders(self, cnn_cfg: dict | None) -> list[nn.Module]:
        if not self.image_groups:
            return []
        if not cnn_cfg:
            raise UserError(f"the blending actor gets image groups {self.image_groups} but no cnn_cfg (policy.cnn)")
        if not cnn_cfg.get("flatten", True):
            raise UserError(f"policy.cnn must flatten its output for the high-level net (got {cnn_cfg})")
        encoders = []
        for group, (channels, height, width) in zip(self.image_groups, self.image_shapes):
            encoder = CNN(input_dim=(height, width), input_channels=channels, **cnn_cfg)
            try:  # a layer that gets less than its kernel fails only here, not at construction
                with torch.no_grad():  # eval: a batch norm's statistics must not see the probe
                    encoder.eval()(torch.zeros(1, channels, height, width))
                fits = int(encoder.output_dim) > 0
            except RuntimeError:
                fits = False
            encoder.train()
            if not fits:
                raise UserError(f"policy.cnn shrinks the {width} x {height} '{group}' image to nothing: "
                                "fewer or smaller-stride layers, or a larger vision.width / height")
            encoders.append(encoder)
        return encoders

    def forward(self, obs: TensorDict, masks=None, hidden_state=None, stochastic_output: bool = False) -> torch.Tensor:
        latent = self.get_latent(obs, masks, hidden_state)  # raw: the parent's normaliser is an identity
        images = [obs[g] for g in self.image_groups]
        action_mean, weights, subgoals = self.mlp.blend(latent, images)
        self.blend_weights, self.subgoals = weights.detach(), subgoals.detach()
        if stochastic_output:
            self.distribution.update(action_mean)
            return self.distribution.sample()
        return self.distribution.deterministic_output(action_mean)

    def update_normalization(self, obs: TensorDict) -> None:
        if self.blend_obs_normalization:
            self.mlp.normalizer.update(torch.cat([obs[g] for g in self.obs_groups], dim=-1))

    def as_jit(self) -> nn.Module:
        return _ExportedBlend(self)

    def as_onnx(self) -> nn.Module:  # rsl_rl >= 5.5.2's signature
        return _OnnxExportedBlend(self)


class _ExportedBlend(nn.Module):
    """The whole blended policy (normaliser, high-level net, frozen skills): obs -> actions."""

    def __init__(self, model: BlendActorCritic) -> None:
        super().__init__()
        # eval mode: a pipeline that samples while training (sequential's Gumbel pick) exports its mode
        self.blend = copy.deepcopy(model.mlp).eval()
        self.deterministic_output = model.distribution.as_deterministic_output_module()
        self.input_size = model.obs_dim
        self.image_groups = list(model.image_groups)
        self.image_shapes = list(model.image_shapes)

    # images as rsl_rl's CNNModel export takes them: one tensor a group, in the actor's group order
    def forward(self, x: torch.Tensor, images: Optional[List[torch.Tensor]] = None) -> torch.Tensor:
        return self.deterministic_output(self.blend.blend(x, images)[0])

    @torch.jit.export
    def blend_weights(self, x: torch.Tensor, images: Optional[List[torch.Tensor]] = None) -> torch.Tensor:
        return self.blend.blend(x, images)[1]

    @torch.jit.export
    def reset(self) -> None:
        pass


class _OnnxExportedBlend(_ExportedBlend):
    is_recurrent: bool = False

    def forward(self, x: torch.Tensor, *images: torch.Tensor) -> torch.Tensor:  # one ONNX input a group
        return self.deterministic_output(self.blend.blend(x, list(images))[0])

    def get_dummy_inputs(self) -> tuple[torch.Tensor, ...]:
        return (torch.zeros(1, self.input_size), *(torch.zeros(1, *shape) for shape in self.image_shapes))

    @property
    def input_names(self) -> list[str]:
        return ["obs", *self.image_groups]

    @property
    def output_names(self) -> list[str]:
        return ["actions"]
