"""Unitree H1 (19 DoF). Skills and tasks are written at H1's scale, so it overrides little."""

from humanoid_gym.envs.robots.robot import Robot
from humanoid_gym.envs.skills.contract import skill_set

# the package tasks squeeze a 0.1 m package between the wrists: they blend the grasping reach
# (h1_reaching_wide, docs/departures.md), whose targets come 0.15 m inward, not the reference's 0.10
GRIP = {"reaching": "wide"}

H1 = Robot(
    name="h1",
    # H1's head camera frame is not published (its URDF has no camera link): assumed a D435 like
    # G1's, at the front of the 7.3 cm head sphere (centre (0.045, 0, 0.68)), pitched as G1's 47.6 deg
    # down so that hands and tables ahead are in view; 58 deg vertical field of view (D435 depth)
    head_camera={"body": "torso_link", "pos": [0.125, 0.0, 0.68],
                 "quat": [0.91496, 0.0, 0.403545, 0.0], "fovy": 58.0},
    # standing pelvis height at the default pose is 0.981 m; spawn 1 cm above it, not the
    # reference's 1.0 m drop
    root_height=0.99,
    joint_groups={"waist": ["torso"]},  # arms and hips: the default groups fit its joint names
    default_joint_angles={"hip_pitch": -0.4, "knee": 0.8, "ankle": -0.4},
    overrides={
        # the reference's foot collider (its training mesh is a 0.30 x 0.03 m keel, sole at -0.070)
        "*": {"asset": {"reference_foot_box": [0.15, 0.015, 0.01, 0.05, 0.0, -0.06]}},
        # walking's and squatting's numbers are H1's already (the skills' own config classes)
    },
    ppo_overrides={
        "packagelift": {"policy": {"skills": skill_set("reaching", "squatting", variants=GRIP)}},
        "packagecarry": {"policy": {"skills": skill_set("walking", "reaching", "squatting", variants=GRIP)}},
    },
)
