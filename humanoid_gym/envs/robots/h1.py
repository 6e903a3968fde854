"""Unitree H1 (19 DoF). Skills and tasks are written at H1's scale, so it overrides little."""

from humanoid_gym.envs.robots.robot import Robot

H1 = Robot(
    name="h1",
    # standing pelvis height at the default pose is 0.981 m; spawn 1 cm above it, not the
    # reference's 1.0 m drop
    root_height=0.99,
    joint_groups={"waist": ["torso"], "arms": ["shoulder", "elbow"], "hip_yaw_roll": ["hip_yaw", "hip_roll"]},
    default_joint_angles={"hip_pitch": -0.4, "knee": 0.8, "ankle": -0.4},
    overrides={
        # the reference's foot collider (its training mesh is a 0.30 x 0.03 m keel, sole at -0.070)
        "*": {"asset": {"reference_foot_box": [0.15, 0.015, 0.01, 0.05, 0.0, -0.06]}},
        "walking": {"rewards": {"base_height_target": 0.89, "min_feet_dist": 0.2, "max_feet_dist": 0.5, "max_knee_dist": 0.5}},
        # the squat's upper clip: standing pelvis height 0.981 m - 1 cm
        "squatting": {"goals": {"height_mean": 0.89, "height_range": [0.2, 0.971]}},
    },
)
