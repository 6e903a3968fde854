"""Unitree G1 (21 DoF: waist roll/pitch and wrists locked). Goals and objects are scaled down as
in the reference: lower tables, button, cabinet and package, shorter reaches."""

from humanoid_gym.envs.robots.robot import Robot

# offsets of the wrist goals: a 0.15 m sphere (H1 0.25 m) inside smaller per-hand boxes
WRIST_GOALS = {
    "wrist_max_radius": 0.15,
    "left_wrist_box": [[-0.05, 0.15], [-0.05, 0.15], [-0.15, 0.15]],
    "right_wrist_box": [[-0.05, 0.15], [-0.15, 0.05], [-0.15, 0.15]],
}
NARROW_FEET = {"min_feet_dist": 0.05, "max_feet_dist": 0.25}
PACKAGE = {"size": [0.5, 0.1, 0.7], "spawn_z": 0.35}  # 0.7 m tall (H1 1.0 m), standing on the ground

G1 = Robot(
    name="g1",
    # the published d435_link frame (URDF: rpy (0, 0.8308, 0) from the torso, 47.6 deg down); 58 deg is
    # the D435's vertical depth field of view (Intel datasheet: 87 x 58 deg)
    head_camera={"body": "waist_yaw_link", "pos": [0.05366, 0.01753, 0.47387],
                 "quat": [0.91496, 0.0, 0.403545, 0.0], "fovy": 58.0},
    root_height=0.75,  # standing pelvis height at the default pose is 0.742 m
    joint_groups={"waist": ["waist"]},  # arms and hips: the default groups fit its joint names
    default_joint_angles={"hip_pitch": -0.4, "knee": 0.8, "ankle_pitch": -0.4},
    # the merged torso body is waist_yaw_link
    body_aliases={"torso": ["torso", "waist"]},
    overrides={
        "walking": {
            "asset": {"terminate_after_contacts_on": ["pelvis", "torso", "shoulder", "elbow", "wrist"]},
            # the reference's heading controller clips G1's yaw rate at +-1, not at its +-0.5 range
            "commands": {"ranges": {"lin_vel_x": [-0.5, 1.0], "lin_vel_y": [-0.5, 0.5], "ang_vel_yaw": [-0.5, 0.5]},
                         "heading_yaw_clip": [-1.0, 1.0]},
            "rewards": {"base_height_target": 0.728, **NARROW_FEET, "max_knee_dist": 0.25, "scales": {"upper_body_pos": 2.0}},
        },
        "reaching": {
            "asset": {"terminate_after_contacts_on": ["pelvis", "torso", "shoulder", "elbow", "wrist"]},
            "goals": WRIST_GOALS,
            "rewards": {**NARROW_FEET, "scales": {"wrist_pos": 10.0, "default_joint_pos": 2.0}},
        },
        "squatting": {
            # standing pelvis height 0.742 m - 1 cm (the reference clipped at 0.8)
            "goals": {"height_mean": 0.728, "height_range": [0.2, 0.732]},
            "rewards": NARROW_FEET,
        },
        "stepping": {
            "goals": {"feet_max_radius": 0.15},
            "rewards": {"scales": {"upper_body_pos": 1.0, "dof_vel": -5e-5}},
        },
        "farreach": {
            "asset": {"terminate_after_contacts_on": ["pelvis", "torso", "shoulder", "elbow", "hip", "knee"]},
            "goals": {"max_center_distance": 1.25, "center_height": [0.0, 0.25], **WRIST_GOALS},
        },
        "buttonpress": {"goal": {"z": [0.4, 1.0]}},  # 0.7 + U(−0.3, 0.3)
        "cabinetclose": {
            "cabinet": {"centre": [1.5, 0.0, 0.7]},
            # the reference's evaluation skipped G1's and H1-2's first 1000 steps here
            "evaluation": {"paper": {"skip_first_steps": 1000}},
        },
        "boxpush": {
            # as the reference's G1 BoxPush: hip and knee contacts end it too (not H1's)
            "asset": {"terminate_after_contacts_on": ["pelvis", "torso", "shoulder", "hip", "knee"]},
            "tables": {"centres": [[1.0, 0.0, 0.7]]},
            "box": {"spawn_z": 0.775},
        },
        "packagelift": {"box": PACKAGE, "goal": {"dz": [0.2, 0.4]}, "rewards": {"scales": {"wrist_box_distance": 10.0}}},
        "boxtransfer": {
            "tables": {"centres": [[1.0, 0.0, 0.7], [-1.0, 0.0, 0.7]]},
            "box": {"spawn_z": 0.775},
            "goal": {"z": 0.775},
            "rewards": {"scales": {"wrist_box_distance": 5.0}},
        },
        "packagecarry": {"box": PACKAGE, "goal": {"dz": [0.2, 0.4]}, "rewards": {"scales": {"wrist_box_distance": 10.0}}},
    },
    ppo_overrides={
        "cabinetclose": {"runner": {"max_iterations": 60001}},
        "boxpush": {"runner": {"max_iterations": 90001}},
        "packagecarry": {"runner": {"max_iterations": 60001}},
    },
    # walking ±1 (±0.5 m/s), reaching ±0.3 m (twice its 0.15 m sphere)
    subgoal_clamps={"walking": [-1.0, 1.0], "reaching": [-0.3, 0.3]},
)
