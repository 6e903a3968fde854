"""sim/state_bounds.py: which worlds have left physics."""

import torch

from humanoid_gym.sim.state_bounds import MAX_COORDINATE, MAX_SPEED, unphysical


def test_non_finite_far_or_fast_worlds_are_unphysical_and_the_others_not():
    qpos, qvel = torch.zeros(5, 3), torch.zeros(5, 2)
    qpos[1, 0] = float("nan")
    qvel[2, 1] = float("inf")
    qpos[3, 2] = 1.01 * MAX_COORDINATE  # finite, but beyond any scene: a world blown up in place
    qvel[4, 0] = -1.01 * MAX_SPEED
    qpos[0] = MAX_COORDINATE  # at the bounds is still inside
    qvel[0] = MAX_SPEED
    assert unphysical(qpos, qvel).tolist() == [False, True, True, True, True]
