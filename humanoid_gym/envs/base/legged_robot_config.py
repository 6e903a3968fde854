"""Default configuration of every humanoid env (LeggedRobotCfg) and of its PPO run (LeggedRobotCfgPPO).

Numbers follow the SkillBlender reference implementation unless a comment says why not.
"""

from humanoid_gym.envs.base.base_config import BaseConfig


class LeggedRobotCfg(BaseConfig):
    class env:
        num_envs = 4096
        episode_length_s = 24.0
        critic_frame_stack = 3  # privileged frames stacked for the critic, oldest first
        # each step's extras["final_observations"]: the policy group before the resets, so an ended
        # world's last observation is known (DreamerV3's replay needs it; PPO bootstraps without it)
        final_observations = False

    class terrain:
        # "plane": flat ground (the tasks); "heightfield" or "boxes": the reference's rough tile grid
        # (sim/terrain.py) as one MuJoCo heightfield or as boxes; the heightfield collides faster
        # (docs/benchmark.md), boxes are for comparison on small grids
        mesh_type = "plane"
        friction = 1.0  # robot geoms' friction is randomised; feet have contact priority over the ground
        num_rows = 20  # difficulty levels: row i has difficulty i / num_rows
        num_cols = 20  # tile types, laid out by `proportions` over the columns
        tile_size = 8.0  # [m], square
        border_size = 25.0  # [m] of flat ground around the grid
        horizontal_scale = 0.1  # [m] height-map resolution
        vertical_scale = 0.005  # [m] heights are multiples of it
        # plane, obstacles, uniform noise, slope up, slope down, stairs up, stairs down (an extra)
        proportions = [0.2, 0.2, 0.4, 0.1, 0.1, 0.0, 0.0]
        # at difficulty 1 (the last row reaches (rows - 1) / rows of these)
        max_obstacle_height = 0.04  # [m] obstacles are +-h and +-h/2 high
        max_noise = 0.07  # [m] uniform noise in +-this
        max_slope = 0.15  # rise per metre
        max_stair_height = 0.15  # [m]
        min_stair_height = 0.05  # [m] at difficulty 0
        stair_width = 0.3  # [m]
        num_obstacles = 20  # rectangles per obstacle tile
        obstacle_size = [0.5, 2.0]  # [m] side lengths
        obstacle_platform = 3.0  # [m] flat square at an obstacle tile's centre
        slope_platform = 1.0  # [m] flat square at a slope's or stairs' top or bottom
        noise_cell = 0.2  # [m] uniform noise is drawn on this grid and interpolated
        boxes_cell = 0.2  # [m] box resolution of mesh_type "boxes"
        seed = 0  # the terrain is the same in every run with the same seed
        # move up a row after walking more than half a tile in an episode, down after less than
        # half the commanded distance; past the last row, a random row. Off: every tile draws its
        # type by proportions and its difficulty by random_difficulty, envs start on any row, and a
        # reset spawns as `respawn` says
        curriculum = True
        max_init_terrain_level = 10  # envs start on rows 0..this (with the curriculum; without, any row)
        # without the curriculum: "uniform" U(0, 1), as the reference's walking terrain (its
        # XBotTerrain); "levels": one of 0.5 / 0.75 / 0.9 (legged_gym's base Terrain)
        random_difficulty = "uniform"
        # without the curriculum: "same_tile" keeps each env on its tile (the reference: without
        # the curriculum nothing moves an env); "random_tile" a random tile at every reset
        respawn = "random_tile"
        spawn_xy_noise = 1.0  # [m] spawn U(-this, this) from the tile centre in x and y

    class init_state:
        pos = [0.0, 0.0, 1.0]  # root position at reset; robots set it to the standing height
        rot = [1.0, 0.0, 0.0, 0.0]  # w, x, y, z
        default_joint_angles = {}  # joint-name substring -> angle [rad]; later keys win
        joint_pos_noise = 0.1  # q = q_default + U(-noise, noise) at reset
        random_yaw = False

    class control:
        action_scale = 0.25  # PD target = q_default + action_scale * action
        decimation = 2  # physics steps per policy step: 2 x 5 ms = 100 Hz policy

    class asset:
        file = ""
        name = ""
        # "project": the robot's MJCF as written (armature, 8 cm H1 soles, pelvis collider);
        # "reference": the reference implementation's dynamics (armature 0, no pelvis collider,
        # `reference_foot_box` as the foot); it needs a shorter physics step, see REFERENCE_DYNAMICS
        # in envs/robots/robot.py
        variant = "project"
        reference_foot_box = None  # [half x, y, z, centre x, y, z] in the foot body; None: the MJCF's foot
        head_camera = {}  # {body, pos, quat, fovy}: the robot's ego camera (envs/robots/robot.py); {}: none
        foot_sites = ["left_foot", "right_foot"]
        wrist_sites = ["left_wrist", "right_wrist"]
        torso_site = "torso"
        knee_body_substring = "knee"
        # joint groups by joint-name substring, resolved once into indices; a robot names its own
        joint_groups = {"waist": ["torso", "waist"], "arms": ["shoulder", "elbow"], "hip_yaw_roll": ["hip_yaw", "hip_roll"]}
        # body-name substrings, in the names skills and tasks use (a robot's body_aliases map them):
        # contact here ends the episode (a fall), or is penalised by `collision`
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow"]
        penalize_contacts_on = ["hip", "knee"]

    class domain_rand:
        randomize_friction = True
        friction_range = [0.1, 2.0]  # the robot's own coefficient, drawn once per world
        # the robot's contact friction is the mean of its coefficient and this, as PhysX's default
        # (average) combine gave the reference against its 0.6 ground: U(0.35, 1.3) in training,
        # 0.8 in evaluation; None: the robot's coefficient alone (feet have contact priority)
        combine_with_ground = 0.6
        randomize_base_mass = True
        added_mass_range = [-5.0, 5.0]
        push_robots = True
        push_interval_s = 4.0
        max_push_vel_xy = 0.2
        max_push_ang_vel = 0.4
        action_delay = True  # a <- (1-d) a + d a_prev, d ~ U(0, 1) per env and step
        action_noise = 0.02  # a <- a + action_noise * N(0, 1) * a

    class rewards:
        only_positive_rewards = True
        tracking_sigma = 5.0
        max_contact_force = 700.0
        base_height_target = 0.89
        min_feet_dist = 0.2
        max_feet_dist = 0.5
        cycle_time = 0.64
        target_joint_pos_scale = 0.17
        target_feet_height = 0.06
        upper_body_joint_groups = ["waist", "arms"]  # what `upper_body_pos` holds near default

        class scales:
            pass

    class vision:
        # extra observation groups from the head camera (envs/base/vision.py): any of "rgb",
        # "depth", "segmentation", "points"; [] renders nothing
        groups = []
        width = 64  # pixels, as the paper
        height = 48
        max_depth = 6.0  # [m]: depth and points saturate here (a D435 reads to about 6 m indoors)
        num_points = 256  # size of the points group's cloud (pixels on a fixed grid)
        textures = True  # the floor's checker shows motion; False draws plain colours

    class normalization:
        class obs_scales:
            lin_vel = 2.0
            ang_vel = 1.0
            dof_pos = 1.0
            dof_vel = 0.05
            gravity = 1.0

        clip_observations = 18.0
        clip_actions = 18.0

    class noise:
        add_noise = True
        noise_level = 0.6  # Gaussian, std = noise_level * scale (in observation units before scaling)

        class noise_scales:
            dof_pos = 0.05
            dof_vel = 0.5
            ang_vel = 0.1
            gravity = 0.03

    class viewer:
        # play.py's video (legged_gym's viewer group): the world it shows, and with follow = False a
        # camera fixed at `pos` looking at `lookat` (world coordinates [m]) instead of the framing
        # camera that keeps the robot and its objects in view
        ref_env = 0
        follow = True
        pos = [2.5, -2.5, 1.8]
        lookat = [0.0, 0.0, 0.8]

    class evaluation:
        success_threshold = None  # a rollout succeeds when its Error is below this (the env's units)
        overrides = {}  # nested config values evaluate.py sets on top of the run's, under either protocol
        # the reference's evaluation terrain (walking's under both protocols, any env's with
        # evaluate.py --terrain=rough): 5 x 5 tiles drawn at random (difficulty U(0, 1)), no
        # curriculum, each world on one tile for the whole evaluation
        rough_terrain = {"mesh_type": "heightfield", "num_rows": 5, "num_cols": 5, "curriculum": False,
                         "random_difficulty": "uniform", "respawn": "same_tile"}

        # evaluate.py --protocol: `paper` measures what the reference's evaluate.py measured, so our
        # numbers sit next to the paper's; `strict` is this project's stricter reading. Each sets
        # its `overrides` on top of the ones above.
        class paper:
            overrides = {}
            falls_in_error = True  # the reference's Error is the last value before any reset, a fall's too
            skip_first_rollouts = 0  # per world: the reference dropped some first rollouts ("reset errors")
            skip_first_steps = 0  # rollouts that end within the first n steps are dropped

        class strict:
            overrides = {}
            falls_in_error = False  # a fall is a failure, and its Error says nothing about the goal
            skip_first_rollouts = 0
            skip_first_steps = 0

    class sim:
        # "warp": MuJoCo Warp, every world at once (GPU training); "mujoco": MuJoCo's C engine on the
        # CPU, every world in one batched call on sim.threads threads (sim/plain.py): CPU training's
        # faster physics and the second simulator sim2sim.py checks a policy in
        backend = "warp"
        # CPU threads of this process: torch's intra-op pool and the C engine's (backend "mujoco").
        # One by default: torch's default (every core) collapses 3-7x as soon as a second run or
        # the test suite shares the machine (docs/cpu_training.md); train.py --threads sets it
        threads = 1
        dt = 0.005
        integrator = "implicitfast"
        cone = "pyramidal"
        # frictional-to-normal impedance ratio (MuJoCo's impratio). 10 held a squeezed package too,
        # but every shipped skill was trained at 1 and walking slowed to 0.65 m/s at a 1 m/s command
        # under it; held objects get hard contacts of their own instead (task box.contact_*)
        impratio = 1.0
        iterations = 10
        ls_iterations = 20
        nconmax = 32  # expected contacts per world (pooled over worlds)
        njmax = 192  # hard per-world constraint rows: 4 per pyramidal contact + joint limits
        use_graphs = True
        # On CUDA, record the whole policy step (torch + physics) as one CUDA graph, replayed from
        # the fourth step: 3-5x the eager env step on an H200 (docs/gpu.md), the same physics as
        # eager within the GPU's own run-to-run drift (lab/check_step_graph.py). False: eager
        # (benchmark.py --eager). Off the GPU only the physics is a captured graph.
        capture_env_step = True


class LeggedRobotCfgPPO(BaseConfig):
    seed = 5

    class runner:
        num_steps_per_env = 24
        # a cap (see stop_rule): the reference's budget of a skill in env-steps,
        # 15,001 iterations x 60 steps = 37,503 x 24 steps per env (3.69e9 transitions at 4096 envs)
        max_iterations = 37503
        save_interval = 100
        experiment_name = ""  # "": the registered task name
        run_name = ""
        resume = False
        load_run = -1
        checkpoint = -1
        logger = "tensorboard"
        # 0 keeps every model_<it>.pt (save_interval apart: walking's are 8 MB every 100 iterations,
        # ~3 GB over its 37,503-iteration cap); N > 0 keeps the newest N
        keep_checkpoints = 0
        full_log_interval = 50  # rsl_rl's full block every N iterations; one line per iteration between
        # PPO settings by where the run trains (rl/profiles.py): "auto" is "cpu" on a CPU device
        # (fewer, larger mini-batches for ~128 worlds), "reference" (these classes' values) elsewhere
        profile = "auto"
        # max_iterations is a cap. stop_rule "evaluation": every eval_interval iterations the
        # policy (deterministic) runs the paper protocol on eval_worlds worlds of its own for
        # eval_rollouts rollouts (TensorBoard Eval/*), and the run stops once that Error has
        # stopped improving (plateau_*) or, where threshold_evaluations is set (tasks), has been
        # under the paper's success threshold that many evaluations in a row (evaluation/evaluator.py).
        # "none": the fixed budget max_iterations, the reference's way.
        stop_rule = "evaluation"
        eval_interval = 100  # [iterations]
        # 4 worlds, as evaluate.py's default: how many rollouts each world gives changes the
        # figure (the first goal after a reset is the easy one: squatting at iteration 2,380 gives
        # 0.108 m on 4 worlds, 0.046 m on 20), so the stop is judged on the tables' numbers
        eval_worlds = 4
        eval_rollouts = 20
        # [env-steps] without an improvement: 50M is the 5 evaluations x 100 iterations it was at
        # 4,096 worlds, now the same at 128 worlds (where it was 1.5M) and at 16,384
        plateau_patience_env_steps = 50_000_000
        plateau_significance = 2.0  # an improvement: Error below the best by more than this many standard errors
        # [env-steps] until this, evaluations still at the idle level (or mostly falling) hold the
        # patience's clock: a run that has not started is not stopped as plateaued
        idle_floor_env_steps = 100_000_000
        threshold_evaluations = None  # [evaluations]; None: no threshold stop (skills)
        # [env-steps] the plateau never ends a run before this (a skill's README budget): early
        # evaluations of a skill that has not started to learn look like a plateau
        min_env_steps = 0

    class algorithm:
        class_name = "humanoid_gym.rl.runner:PPO"  # rsl_rl's PPO, with legged_gym's `actor_critic` name
        learning_rate = 1e-3
        schedule = "adaptive"
        desired_kl = 0.01
        num_learning_epochs = 5
        num_mini_batches = 4
        clip_param = 0.2
        gamma = 0.994
        lam = 0.9
        value_loss_coef = 1.0
        entropy_coef = 0.001
        max_grad_norm = 1.0
        use_clipped_value_loss = True
        optimizer = "adam"

    class symmetry:
        # rsl_rl's symmetry augmentation with the env's left-right mirror (envs/base/mirror.py,
        # rl/symmetry.py): each mini-batch also holds every sample's mirror image, and/or a loss on
        # the policy's disagreement with its mirror. Off: the reference trains without it
        use_data_augmentation = False
        use_mirror_loss = False
        mirror_loss_coeff = 0.0

    class policy:
        actor_class_name = "MLPModel"
        actor_hidden_dims = [512, 256, 128]
        critic_hidden_dims = [768, 256, 128]
        activation = "elu"
        init_noise_std = 1.0
        actor_obs_normalization = True
        critic_obs_normalization = True
        # with image groups on (env vision.groups rgb, depth, segmentation), an MLPModel actor or
        # critic becomes rsl_rl's CNNModel: one encoder a group (these rsl_rl CNN arguments), its
        # flattened latent beside the 1-D groups (points among them) into the MLP
        cnn = {"output_channels": [16, 32, 32], "kernel_size": [5, 3, 3], "stride": [2, 2, 2],
               "padding": "zeros", "activation": "elu", "flatten": True}
        critic_vision = True  # the critic sees the vision groups too
