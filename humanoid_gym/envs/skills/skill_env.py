"""SkillEnv: what every primitive skill's env is beside a LeggedRobot: it names its entry of the skill
contract (skills/contract.py), and once built its goal must have the size the contract says, so a
skill trained here is one a blended task can feed."""

from __future__ import annotations

from humanoid_gym.envs.base.legged_robot import LeggedRobot
from humanoid_gym.envs.skills.contract import goal_obs_dims


class SkillEnv(LeggedRobot):
    skill: str  # its SKILL_GOALS key

    def __init__(self, cfg, device: str = "cpu") -> None:
        super().__init__(cfg, device)
        if self.goal_dim not in goal_obs_dims(self.skill):
            raise ValueError(f"{type(self).__name__}: goal of {self.goal_dim}, "
                             f"the {self.skill} contract says {' or '.join(map(str, goal_obs_dims(self.skill)))}")
