"""The skill contract, the one place both sides read: a skill's policy observation is
[goal | proprio (3d + 6)], and a blended task feeds it a subgoal clamped to a range.

A skill's goal is its subgoal (`dim` numbers, what the high level outputs), followed for a skill
with a `clock` by the gait clock [sin 2 pi phase, cos 2 pi phase] (phase = episode time / cycle
time) when its env puts it there (walking's `env.gait_clock`): the blender then takes the clock from
the task's CLOCK_GROUP observation, not from the high level. A skill file says which by its goal size.

Env side: each skill env names its skill (`SkillEnv.skill`, skills/skill_env.py) and is checked
against `dim` when built. Blender side (rl/skills.py, rl/blend.py): a frozen skill must have this goal size, and
`skill_set` gives a task's `policy.skills` the default clamps (a robot's data may narrow them).
"""

from __future__ import annotations

from typing import NamedTuple

from humanoid_gym.envs.base.clock import CLOCK_DIM, CLOCK_GROUP  # noqa: F401 (the contract's names too)


class SkillGoal(NamedTuple):
    dim: int
    clamp: tuple[float, float]
    meaning: str
    clock: bool = False  # may its goal end with the gait clock



# Default clamps (§9.3), the reference's in every task. Walking's subgoal is in scaled command units
# (lin × 2, yaw × 1): ±2 = ±1 m/s. Reaching's is wrist − target in metres: ±1 m is four times the
# 0.25 m sphere the skill is trained on, but a task's targets (a package on the ground, a button
# across the room) lie farther than that, and the high level learns which subgoals the skill follows.
SKILL_GOALS = {
    "walking": SkillGoal(3, (-2.0, 2.0), "scaled command (v_x * 2, v_y * 2, yaw rate * 1)", clock=True),
    "reaching": SkillGoal(6, (-1.0, 1.0), "[left wrist - left target, right wrist - right target], heading frame [m]"),
    "squatting": SkillGoal(1, (-1.0, 1.0), "root z - target z [m]"),
    "stepping": SkillGoal(4, (-1.0, 1.0), "[left foot xy - target, right foot xy - target], heading frame [m]"),
}


def proprio_dim(num_actions: int) -> int:
    """LeggedRobot.proprioception(): q, dq, last action (d each), angular velocity, gravity (3 each)."""
    return 3 * num_actions + 6


def goal_obs_dims(skill: str) -> tuple[int, ...]:
    """The goal sizes a skill's observation may have: its subgoal, and with the clock after it."""
    goal = SKILL_GOALS[skill]
    return (goal.dim, goal.dim + CLOCK_DIM) if goal.clock else (goal.dim,)


def clock_dim(skill: str, goal_dim: int) -> int:
    """How many of a skill's goal numbers are the gait clock (0 or CLOCK_DIM)."""
    return goal_dim - SKILL_GOALS[skill].dim


def skill_set(*names: str, variants: dict | None = None, **clamps) -> dict:
    """`policy.skills` for these skills, from the default sources, with optional clamp overrides and
    shipped variants: skill_set("walking", "reaching", walking=[-1.0, 1.0], variants={"reaching": "wide"})."""
    variants = variants or {}
    return {name: {"clamp": list(clamps.get(name, SKILL_GOALS[name].clamp)),
                   **({"variant": variants[name]} if name in variants else {})} for name in names}
