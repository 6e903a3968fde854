"""The paper's baselines and ablations as rsl_rl 5 actors, on SkillBlender's env, reward and evaluation.

All but `ppo` are the SkillBlender pipeline (rl/blend.py: high-level MLP on the normalised task
observation -> subgoals clamped to each skill's range -> K frozen skills, a_i = pi_i([subgoal_i | proprio]))
with another `mix` of the K skill actions:

    no_softmax  a = sum_i W~_i * a_i                     W~ (n, K, d): the raw weight outputs, as they come
    sequential  a = a_k                                  k: one skill per env and step, picked from K logits
    mcp         N(mu, sigma^2) = prod_i N(a_i, s_i^2)^w_i   w = sigmoid(K logits) >= 0; per joint, closed form
                1 / sigma^2 = sum_i w_i / s_i^2,  mu = sigma^2 * sum_i w_i a_i / s_i^2
    hb          a = pi_reach([goal | proprio])           K = 1: one frozen two-hand reaching policy; the high
                                                         level outputs only its 6-D goal

`ppo` is rsl_rl's own MLPModel on the task observation (no class here). Every actor here leaves the
per-joint share of each skill in the action mean in `blend_weights` (n, K, d) after a forward, so
play.py and evaluate.py draw the same plot for every method.

Sequential's pick is a straight-through Gumbel-softmax: while training, Gumbel noise is added to the
logits (the pick explores), the forward pass uses the one-hot argmax (only the picked skill acts) and
the backward pass the gradient of softmax(logits / temperature). In eval mode (play, evaluate,
export) the pick is the argmax of the logits, without noise. The pick is stored with the transition:
the rollout's forward writes it into the observation TensorDict as the group `PICK_GROUP`, which
rsl_rl's storage keeps (the runner adds the slot, `transition_groups`), and PPO's update forward
uses the stored one-hot instead of drawing new noise, so the ratio compares the Gaussians around the
same skill's action (the gradient still reaches the logits through softmax(logits / temperature)).
`gumbel_noise = False` picks by argmax in training too.
"""

from __future__ import annotations

from typing import Tuple

import torch
from tensordict import TensorDict

from humanoid_gym.rl.blend import BlendActorCritic, SkillBlend
from humanoid_gym.rl.skills import read_action_std
from humanoid_gym.utils.errors import UserError


# ================================================================================ no_softmax
class RawWeightBlend(SkillBlend):
    """SkillBlender without the softmax: the K x d weight outputs multiply the skill actions directly."""

    def mix(self, weight_out: torch.Tensor, skill_actions: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        raw_weights = weight_out.reshape(-1, self.num_skills, self.num_actions)
        return (raw_weights * skill_actions).sum(dim=1), raw_weights


class NoSoftmaxActorCritic(BlendActorCritic):
    """`actor.class_name = "humanoid_gym.rl.baselines:NoSoftmaxActorCritic"` (the w/o Softmax ablation)."""

    pipeline = RawWeightBlend


# ================================================================================ sequential
PICK_GROUP = "sequential_pick"  # the rollout's one-hot pick, stored with the transition


class SequentialBlend(SkillBlend):
    """One skill per env and step: straight-through Gumbel-softmax over K selection logits; while
    `use_stored_pick` (PPO's update), the one-hot `stored_pick` (n, K) is used instead of a new pick."""

    def __init__(self, *args, temperature: float = 1.0, gumbel_noise: bool = True, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        # a buffer and a flag, not an Optional attribute, so the exported (scripted) copy compiles;
        # not persistent: it is no part of a checkpoint
        self.register_buffer("stored_pick", torch.zeros(0, self.num_skills), persistent=False)
        self.use_stored_pick = False
        if temperature <= 0:
            raise UserError(f"sequential: temperature must be positive (got {temperature})")
        self.temperature = float(temperature)
        self.gumbel_noise = bool(gumbel_noise)

    def weight_outputs(self) -> int:
        return self.num_skills

    def mix(self, weight_out: torch.Tensor, skill_actions: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        logits = weight_out
        if self.training and self.use_stored_pick:  # PPO's update: the rollout's pick
            soft = torch.softmax(logits / self.temperature, dim=1)
            hard = self.stored_pick
        else:
            if self.training and self.gumbel_noise:
                # Gumbel(0, 1) = -log(-log U); U kept off 0 and 1, where the logs are infinite
                u = torch.rand_like(logits).clamp(1e-10, 1.0 - 1e-7)
                logits = logits - torch.log(-torch.log(u))
            soft = torch.softmax(logits / self.temperature, dim=1)
            hard = torch.zeros_like(soft).scatter(1, soft.argmax(dim=1, keepdim=True), 1.0)
        pick = hard + (soft - soft.detach())  # forward: exactly the one-hot; backward: the softmax's gradient
        weights = pick.unsqueeze(2).expand(-1, -1, self.num_actions)
        return (weights * skill_actions).sum(dim=1), weights


class SequentialActorCritic(BlendActorCritic):
    """`actor.class_name = "humanoid_gym.rl.baselines:SequentialActorCritic"`; `pipeline_options`:
    temperature, gumbel_noise. A training forward on observations without `PICK_GROUP` (the rollout)
    draws a pick and writes it there; one with it (PPO's update, from storage) reuses it."""

    pipeline = SequentialBlend

    @property
    def transition_groups(self) -> dict[str, int]:
        """Observation groups the rollout storage must hold for this actor: name -> width."""
        return {PICK_GROUP: self.mlp.num_skills}

    def forward(self, obs: TensorDict, masks=None, hidden_state=None, stochastic_output: bool = False) -> torch.Tensor:
        stored = obs.get(PICK_GROUP, None) if self.training else None
        if stored is not None:
            self.mlp.stored_pick, self.mlp.use_stored_pick = stored, True
        try:
            out = super().forward(obs, masks, hidden_state, stochastic_output)
        finally:
            self.mlp.stored_pick, self.mlp.use_stored_pick = self.mlp.stored_pick[:0], False
        if self.training and stored is None:
            obs[PICK_GROUP] = self.blend_weights[:, :, 0].clone()  # the one-hot pick of each env
        return out


# ======================================================================================= mcp
class ProductOfGaussiansBlend(SkillBlend):
    """MCP: the weighted product of the K skills' Gaussians, as (mean, std) for rsl_rl's
    HeteroscedasticGaussianDistribution (output (n, 2, d))."""

    def __init__(self, *args, skill_std: torch.Tensor, max_std: float = 1.0, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        if skill_std.shape != (self.num_skills, self.num_actions) or bool((skill_std <= 0).any()):
            raise UserError(f"mcp: skill std must be positive, one per skill and joint "
                            f"({self.num_skills} x {self.num_actions}), got {tuple(skill_std.shape)}")
        self.register_buffer("skill_std", skill_std.clone().float())
        # all weights near 0 would make the product infinitely wide: its precision has a floor
        self.min_precision = 1.0 / float(max_std) ** 2

    def weight_outputs(self) -> int:
        return self.num_skills

    def mix(self, weight_out: torch.Tensor, skill_actions: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        weights = torch.sigmoid(weight_out)  # non-negative, as MCP's gating
        weighted_precision = weights.unsqueeze(2) / self.skill_std.pow(2)  # (n, K, d): w_i / s_i^2
        precision = weighted_precision.sum(dim=1).clamp(min=self.min_precision)
        mean = (weighted_precision * skill_actions).sum(dim=1) / precision
        std = torch.rsqrt(precision)
        return torch.stack((mean, std), dim=1), weighted_precision / precision.unsqueeze(1)


class MCPActorCritic(BlendActorCritic):
    """`actor.class_name = "humanoid_gym.rl.baselines:MCPActorCritic"`; `pipeline_options`:
    skill_std (used for a skill whose file stores no learned std), max_std. The action distribution
    is the product itself, so PPO's log-probability, entropy and KL are the product's."""

    def __init__(self, obs: TensorDict, obs_groups: dict, obs_set: str, output_dim: int, **kwargs) -> None:
        # the product fixes the std: no learned std parameter, the pipeline outputs (mean, std)
        kwargs["distribution_cfg"] = {"class_name": "HeteroscedasticGaussianDistribution", "std_type": "scalar"}
        super().__init__(obs, obs_groups, obs_set, output_dim, **kwargs)

    pipeline = ProductOfGaussiansBlend

    def pipeline_kwargs(self, entries: dict, options: dict) -> dict:
        """Each skill's std: the learned one its file stores, else `skill_std`. A saved run rebuilds
        with `skill_std` and then loads the stds it trained with from its checkpoint."""
        fallback, num_actions = options.get("skill_std", 0.5), self.distribution.output_dim
        stds = []
        for name, entry in entries.items():
            std = read_action_std(entry["weights"]) if entry.get("weights") else None
            if std is None:
                std = torch.as_tensor(fallback, dtype=torch.float32).expand(num_actions).clone()
            if std.shape != (num_actions,):
                raise UserError(f"mcp: skill '{name}' has a std of shape {tuple(std.shape)}, not ({num_actions},)")
            stds.append(std)
        return {"skill_std": torch.stack(stds), "max_std": float(options.get("max_std", 1.0))}


# ======================================================================================== hb
class SingleSkillBlend(SkillBlend):
    """HB: the high level outputs the goal of one frozen policy, which alone acts."""

    def weight_outputs(self) -> int:
        return 0

    def mix(self, weight_out: torch.Tensor, skill_actions: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        return skill_actions[:, 0], torch.ones_like(skill_actions)


class HBActorCritic(BlendActorCritic):
    """`actor.class_name = "humanoid_gym.rl.baselines:HBActorCritic"`: `skills` holds exactly one
    entry, the frozen two-hand reaching policy (rl/methods.py HBCfg.low_level says which)."""

    pipeline = SingleSkillBlend

    def pipeline_kwargs(self, entries: dict, options: dict) -> dict:
        if list(entries) != ["reaching"]:
            raise UserError(f"hb: the low level is one two-hand reaching policy, got skills {list(entries)}")
        return options
