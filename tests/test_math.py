"""utils/math.py: quaternions in MuJoCo's (w, x, y, z) order, checked against rotations worked out by hand."""

import math

import torch

from humanoid_gym.utils.math import heading_yaw, quat_rotate_inverse, quat_to_euler_xyz, world_to_heading, wrap_to_pi, yaw_quat

T = torch.tensor


def test_a_yaw_quaternion_turns_the_world_x_axis_into_its_heading():
    q = yaw_quat(T([math.pi / 2, 0.0]))
    # a body turned 90 degrees left sees the world's x axis on its right (-y)
    torch.testing.assert_close(quat_rotate_inverse(q, T([[1.0, 0.0, 0.0]] * 2)), T([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0]]),
                               atol=1e-6, rtol=0)
    torch.testing.assert_close(heading_yaw(q), T([math.pi / 2, 0.0]))
    torch.testing.assert_close(quat_to_euler_xyz(q), T([[0.0, 0.0, math.pi / 2], [0.0, 0.0, 0.0]]), atol=1e-6, rtol=0)


def test_roll_and_pitch_come_out_of_the_euler_angles_and_leave_the_heading():
    half = 0.3 / 2
    roll = T([[math.cos(half), math.sin(half), 0.0, 0.0]])  # 0.3 rad about x
    pitch = T([[math.cos(half), 0.0, math.sin(half), 0.0]])  # 0.3 rad about y
    torch.testing.assert_close(quat_to_euler_xyz(roll), T([[0.3, 0.0, 0.0]]))
    torch.testing.assert_close(quat_to_euler_xyz(pitch), T([[0.0, 0.3, 0.0]]))
    torch.testing.assert_close(heading_yaw(roll), T([0.0]))
    # gravity seen from a body pitched nose-down by 0.3 rad leans towards its nose (+x)
    g = quat_rotate_inverse(pitch, T([[0.0, 0.0, -1.0]]))
    torch.testing.assert_close(g, T([[math.sin(0.3), 0.0, -math.cos(0.3)]]))


def test_the_heading_frame_and_angle_wrapping():
    v = world_to_heading(T([math.pi / 2]), T([[0.0, 1.0, 0.5]]))  # facing +y: +y is straight ahead
    torch.testing.assert_close(v, T([[1.0, 0.0, 0.5]]), atol=1e-6, rtol=0)
    torch.testing.assert_close(wrap_to_pi(T([3 * math.pi / 2, -3 * math.pi / 2, 0.1])), T([-math.pi / 2, math.pi / 2, 0.1]))
