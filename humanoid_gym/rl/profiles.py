"""Named PPO settings for where a run trains (`runner.profile`, train.py --profile).

The config classes hold the reference's settings, made for thousands of GPU worlds: 5 epochs x 4
mini-batches of each 24-step rollout. On a CPU core with ~128 worlds a mini-batch is 768 samples,
the adaptive learning rate falls to its 1e-5 floor within the first update and stays there (80-90 %
of iterations in the committed CPU runs), and the update takes 70 % of an iteration. In the
docs/cpu_training.md's table (lab/cpu_profiles.py) the profiles tried learn alike per minute of wall-clock; "cpu"
is chosen for its 1.75x env-steps per minute, with its learning rate never at the floor.

A new run resolves "auto" (the default) to "cpu" on a CPU device and "reference" elsewhere; the
resolved name and values are saved in config.yaml, so a resumed run keeps them unless --profile
is given again; then the profile asked for is applied over the config classes' values, not the
saved run's.
"""

from __future__ import annotations

from humanoid_gym.utils.errors import UserError

PPO_PROFILES: dict[str, dict[str, dict]] = {
    "reference": {},  # the config classes as written
    "cpu": {"algorithm": {"num_learning_epochs": 2, "num_mini_batches": 1}},
    # measured against "cpu" and "reference" (docs/cpu_training.md); not chosen
    "cpu_5x2": {"algorithm": {"num_learning_epochs": 5, "num_mini_batches": 2, "desired_kl": 0.02}},
}


def resolve_ppo_profile(train_cfg, device: str, requested: str | None = None, new_run: bool = False) -> str | None:
    """Apply `requested` (or, when the config says "auto", the device's profile; on a `new_run` the
    profile its config classes name) to `train_cfg` and record its name in runner.profile; None
    when nothing was applied (a resolved saved run)."""
    name = requested or train_cfg.runner.profile
    if name == "auto":
        name = "cpu" if str(device).startswith("cpu") else "reference"
    elif requested is None and not new_run:
        return None  # resolved when the run started: its saved values stand
    if name not in PPO_PROFILES:
        raise UserError(f"unknown PPO profile '{name}'; known: auto, {', '.join(PPO_PROFILES)}")
    # every value a profile sets goes back to its config class's first, so a profile asked for on a
    # resumed run replaces the saved run's (the reference's {} would otherwise keep a cpu run's 2 x 1)
    for group, key in sorted({(g, k) for p in PPO_PROFILES.values() for g, values in p.items() for k in values}):
        section = getattr(train_cfg, group)
        setattr(section, key, getattr(type(section), key))
    for group, values in PPO_PROFILES[name].items():
        for key, value in values.items():
            setattr(getattr(train_cfg, group), key, value)
    train_cfg.runner.profile = name
    return name
