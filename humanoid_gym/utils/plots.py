"""Figures of a rollout: the per-joint blend weights of a SkillBlender policy (the paper's weight
decomposition), and a stepping skill's foot trace (does the moving foot lift?)."""

from __future__ import annotations

import os

import numpy as np

from humanoid_gym.utils.errors import UserError


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        raise UserError("the plots need matplotlib (pip install -e '.[dev]')") from e
    return plt


def plot_blend_weights(weights, skill_names: list[str], joint_names: list[str], dt: float, path: str) -> str:
    """weights (T, K, d) of one env -> PNG: one heat map per skill, joints × time, colour = weight."""
    plt = _pyplot()
    w = np.asarray(weights, dtype=np.float32)
    steps, k, d = w.shape
    labels = [n.replace("_joint", "") for n in joint_names]
    fig, axes = plt.subplots(k, 1, figsize=(10, 0.22 * d * k + 1.2), sharex=True, squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        image = ax.imshow(w[:, i].T, aspect="auto", origin="upper", vmin=0.0, vmax=1.0, cmap="viridis",
                          extent=(0.0, steps * dt, d - 0.5, -0.5), interpolation="nearest")
        ax.set_yticks(range(d))
        ax.set_yticklabels(labels, fontsize=6)
        ax.set_title(f"weight of {skill_names[i]}", fontsize=9)
    axes[-1, 0].set_xlabel("time [s]")
    fig.colorbar(image, ax=axes[:, 0].tolist(), fraction=0.03, pad=0.01)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


FEET = ("left", "right")


def foot_lifts(heights) -> np.ndarray:
    """heights (T, 2) of the foot sites -> (T, 2) above each foot's lowest point in the rollout (its
    sole on the ground)."""
    h = np.asarray(heights, dtype=np.float64)
    return h - h.min(axis=0)


def foot_lift_summary(heights) -> str:
    """Per foot: the highest lift and the share of steps it is more than 2 cm up."""
    lift = foot_lifts(heights)
    return ", ".join(f"{name} foot max {100 * lift[:, k].max():.1f} cm, up > 2 cm {np.mean(lift[:, k] > 0.02):.0%} of steps"
                     for k, name in enumerate(FEET))


def plot_foot_trace(heights, distances, dt: float, title: str, path: str) -> str:
    """heights and distances to their goals (T, 2) of both feet of one env -> PNG: lift and distance
    over time, one line per foot."""
    plt = _pyplot()
    lift, dist = foot_lifts(heights), np.asarray(distances, dtype=np.float64)
    t = np.arange(len(lift)) * dt
    fig, ax = plt.subplots(2, 1, figsize=(9, 4.5), sharex=True)
    for k, name in enumerate(FEET):
        ax[0].plot(t, 100 * lift[:, k], label=f"{name} foot")
        ax[1].plot(t, 100 * dist[:, k], label=f"{name} foot")
    ax[0].set_ylabel("height [cm]")
    ax[1].set_ylabel("|foot − goal| [cm]")
    ax[1].set_xlabel("time [s]")
    for axis in ax:
        axis.legend(fontsize=8)
        axis.grid(alpha=0.3)
    ax[0].set_title(title, fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


class BlendWeightRecorder:
    """Wraps a blended policy (BlendActorCritic) and keeps one env's weights of every call."""

    def __init__(self, policy, env: int = 0) -> None:
        self.policy, self.env, self.weights = policy, env, []

    @staticmethod
    def applies(policy) -> bool:
        return hasattr(policy, "skill_names") and hasattr(policy, "blend_weights")

    def __call__(self, obs):
        actions = self.policy(obs)
        self.weights.append(self.policy.blend_weights[self.env].detach().cpu())
        return actions

    def reset(self, dones=None) -> None:
        self.policy.reset(dones)

    def save(self, joint_names: list[str], dt: float, path: str, steps: int | None = None) -> str:
        import torch

        return plot_blend_weights(torch.stack(self.weights[:steps]), self.policy.skill_names, joint_names, dt, path)
