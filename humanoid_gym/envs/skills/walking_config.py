"""Config classes of Walking (the env is in walking.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

import math

from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg, LeggedRobotCfgPPO


class WalkingCfg(LeggedRobotCfg):
    class env(LeggedRobotCfg.env):
        episode_length_s = 24.0
        # the gait clock in the actor's goal (humanoid-gym's actor has it; the reference's walking
        # actor has not, and trained 3.7e9 transitions): joint_pos, feet_contact_number, feet_clearance
        # and base_height pay for following a 0.64 s clock, which an actor without it cannot see
        gait_clock = True

    class terrain(LeggedRobotCfg.terrain):
        # the paper's walking ground: the reference's rough tiles with their curriculum
        mesh_type = "heightfield"

    class sim(LeggedRobotCfg.sim):
        # rough ground (lab/contact_budget.py, random full-clip actions, 32 worlds, 3 s): contacts
        # per world p99 8 (H1) / 20 (G1) / 9 (H1-2), max 60, pooled over worlds; constraint rows p99
        # 33, max 59, so njmax stays 192 (the one world past it, at 256 too, was blowing up: a bad world)
        nconmax = 48

    class commands:
        resampling_time = 8.0  # [s]
        heading_command = True  # yaw rate from a heading error
        min_norm_xy = 0.2  # smaller xy commands become 0 (standing still is a command too)
        # the evaluation protocol's constant command: [v_x, v_y, yaw rate] or [v_x, v_y, yaw rate,
        # heading]; with heading_command the heading controller overwrites the yaw rate
        fixed = None
        # clip of the heading controller's yaw rate [lo, hi]; None: ranges.ang_vel_yaw (the
        # reference clipped at +-1 on every robot, also where its yaw range was narrower)
        heading_yaw_clip = None

        # the reference's command curriculum: every episode length (of global steps), if the ended
        # episodes tracked v_xy at more than `curriculum_threshold` of tracking_lin_vel's maximum on
        # average, v_x's range grows by `curriculum_step` at both ends, up to +-max_curriculum. A
        # start range already past the limit stays (the reference clipped it, shrinking H1's 2 m/s
        # to 1, its defect 3); `curriculum_clips = True` clips as it did
        curriculum = True
        curriculum_threshold = 0.8
        curriculum_step = 0.5  # [m/s]
        max_curriculum = 1.0  # [m/s]
        curriculum_clips = False

        class ranges:
            lin_vel_x = [-1.0, 2.0]
            lin_vel_y = [-1.0, 1.0]
            ang_vel_yaw = [-1.0, 1.0]
            heading = [-math.pi, math.pi]

    class rewards(LeggedRobotCfg.rewards):
        # the reference halves the knee band's upper bound, which makes that term dead (its defect 15)
        max_knee_dist = 0.5

        class scales:
            joint_pos = 1.6
            feet_clearance = 2.0
            feet_contact_number = 2.4
            feet_air_time = 1.0
            foot_slip = -0.05
            feet_distance = 0.2
            knee_distance = 0.2
            feet_contact_forces = -0.01
            tracking_lin_vel = 2.4
            tracking_ang_vel = 2.2
            vel_mismatch_exp = 0.5
            low_speed = 0.2
            track_vel_hard = 1.0
            default_joint_pos = 0.5
            upper_body_pos = 0.5
            orientation = 1.0
            base_height = 0.2
            base_acc = 0.2
            action_smoothness = -0.002
            torques = -1e-5
            dof_vel = -5e-4
            dof_acc = -1e-7
            collision = -1.0

    class evaluation(LeggedRobotCfg.evaluation):
        # [m/s] mean |v_xy - command| over the episode: this project's skill threshold (the paper
        # sets none for skills; 0.2 m/s is a fifth of the 1 m/s evaluation command)
        success_threshold = 0.2
        # on the reference's rough evaluation tiles, as the paper (evaluate.py --terrain=flat: a plane)
        overrides = {"terrain": dict(LeggedRobotCfg.evaluation.rough_terrain)}

        # both protocols: a constant 1 m/s forward command, as the reference's FIX_COMMAND
        class paper(LeggedRobotCfg.evaluation.paper):
            # heading 0 held by the heading controller, as the reference's (1, 0, 0, heading 0)
            overrides = {"commands": {"fixed": [1.0, 0.0, 0.0, 0.0], "heading_command": True}}

        class strict(LeggedRobotCfg.evaluation.strict):
            overrides = {"commands": {"fixed": [1.0, 0.0, 0.0], "heading_command": False}}  # yaw rate 0


class WalkingCfgPPO(LeggedRobotCfgPPO):
    class runner(LeggedRobotCfgPPO.runner):
        # walking on rough tiles: the reference trains 3.7e9 transitions; 20M is ~5 h on one CPU core
        min_env_steps = 20_000_000
        # its 20 rollouts (one 24 s episode each, one command: no easier first goal to over-weight)
        # side by side: on an H200 the default 4 worlds x 5 rounds took ~130 s an evaluation, 2/3 of
        # the wall-clock of 4,096-world training
        eval_worlds = 20
