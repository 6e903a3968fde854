"""The gait clock's observation group by name: every env hands it out (envs/base/observation_groups.py)
and the skill contract puts it after walking's goal (envs/skills/contract.py), so it lives below both."""

CLOCK_GROUP = "gait_clock"  # the observation group every env hands out: (n, CLOCK_DIM)
CLOCK_DIM = 2  # [sin, cos] of the gait phase
