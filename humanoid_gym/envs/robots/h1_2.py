"""Unitree H1-2 (21 DoF: elbow roll, wrists and hands locked). H1's size: the tasks' numbers fit it."""

from humanoid_gym.envs.robots.robot import Robot

UPPER_BODY_FALL = ["pelvis", "torso", "shoulder", "elbow"]

H1_2 = Robot(
    name="h1_2",
    # not published either: H1's assumed mount (the same 7.3 cm head sphere at (0.045, 0, 0.68))
    head_camera={"body": "torso_link", "pos": [0.125, 0.0, 0.68],
                 "quat": [0.91496, 0.0, 0.403545, 0.0], "fovy": 58.0},
    root_height=0.975,  # standing pelvis height at the default pose is 0.965 m
    joint_groups={"waist": ["torso"]},  # arms and hips: the default groups fit its joint names
    default_joint_angles={"hip_pitch": -0.4, "knee": 0.8, "ankle_pitch": -0.4},
    overrides={
        "*": {"asset": {"penalize_contacts_on": ["hip", "knee", "pelvis", "torso", "shoulder", "elbow"]}},
        "walking": {"rewards": {"base_height_target": 1.0}},
        # the reference ends H1-2's squatting and stepping as its reaching: legs may touch
        "squatting": {
            "asset": {"terminate_after_contacts_on": UPPER_BODY_FALL},
            # the lowest level-pelvis squat with the centre of mass over the feet (0.619 m) and the
            # standing pelvis height 0.965 m - 1 cm (the reference clipped at 0.2 and 1.1)
            "goals": {"height_mean": 1.0, "height_range": [0.62, 0.955]},
        },
        "stepping": {"asset": {"terminate_after_contacts_on": UPPER_BODY_FALL}},
        "packagelift": {"rewards": {"scales": {"wrist_box_distance": 10.0}}},
        # the reference's evaluation skipped G1's and H1-2's first 1000 steps here
        "cabinetclose": {"evaluation": {"paper": {"skip_first_steps": 1000}}},
    },
    ppo_overrides={"boxtransfer": {"runner": {"max_iterations": 70001}}},
)
