task: g1_stepping
started: '2026-12-25T00:13:42.755009'
env:
  asset:
    file: resources/robots/g1/g1.xml
    foot_sites:
    - left_foot
    - right_foot
    head_camera:
      body: waist_yaw_link
      pos:
      - 0.05366
      - 0.01753
      - 0.47387
      quat:
      - 0.91496
      - 0.0
      - 0.403545
      - 0.0
      fovy: 58.0
    joint_groups:
      waist:
      - waist
      arms:
      - shoulder
      - elbow
      hip_yaw_roll:
      - hip_yaw
      - hip_roll
    knee_body_substring: knee
    name: g1
    penalize_contacts_on:
    - hip
    - knee
    reference_foot_box: null
    terminate_after_contacts_on:
    - pelvis
    - torso
    - waist
    - shoulder
    - elbow
    - hip
    - knee
    torso_site: torso
    variant: project
    wrist_sites:
    - left_wrist
    - right_wrist
  control:
    action_scale: 0.25
    decimation: 2
  domain_rand:
    action_delay: true
    action_noise: 0.02
    added_mass_range:
    - -5.0
    - 5.0
    combine_with_ground: 0.6
    friction_range:
    - 0.1
    - 2.0
    max_push_ang_vel: 0.4
    max_push_vel_xy: 0.2
    push_interval_s: 4.0
    push_robots: true
    randomize_base_mass: true
    randomize_friction: true
  env:
    critic_frame_stack: 3
    episode_length_s: 24.0
    final_observations: false
    num_envs: 128
  evaluation:
    overrides: {}
    paper:
      falls_in_error: false
      overrides:
        env:
          episode_length_s: 8.0
      skip_first_rollouts: 0
      skip_first_steps: 0
    rough_terrain:
      mesh_type: heightfield
      num_rows: 5
      num_cols: 5
      curriculum: false
      random_difficulty: uniform
      respawn: same_tile
    strict:
      falls_in_error: false
      overrides: {}
      skip_first_rollouts: 0
      skip_first_steps: 0
    success_threshold: 0.05
  goals:
    feet_max_radius: 0.15
    home_joint_noise: 0.1
    resampling_time: 1.0
  init_state:
    default_joint_angles:
      hip_pitch: -0.4
      knee: 0.8
      ankle_pitch: -0.4
    joint_pos_noise: 0.1
    pos:
    - 0.0
    - 0.0
    - 0.75
    random_yaw: false
    rot:
    - 1.0
    - 0.0
    - 0.0
    - 0.0
  noise:
    add_noise: true
    noise_level: 0.6
    noise_scales:
      ang_vel: 0.1
      dof_pos: 0.05
      dof_vel: 0.5
      gravity: 0.03
  normalization:
    clip_actions: 18.0
    clip_observations: 18.0
    obs_scales:
      ang_vel: 1.0
      dof_pos: 1.0
      dof_vel: 0.05
      gravity: 1.0
      lin_vel: 2.0
  rewards:
    base_height_target: 0.89
    cycle_time: 0.64
    max_contact_force: 700.0
    max_feet_dist: 0.5
    min_feet_dist: 0.2
    only_positive_rewards: true
    scales:
      dof_acc: -1.0e-07
      dof_vel: -5.0e-05
      feet_pos: 5.0
      orientation: 1.0
      torques: -1.0e-05
      upper_body_pos: 1.0
    target_feet_height: 0.06
    target_joint_pos_scale: 0.17
    tracking_sigma: 5.0
    upper_body_joint_groups:
    - waist
    - arms
  sim:
    backend: mujoco
    capture_env_step: true
    cone: pyramidal
    dt: 0.005
    impratio: 1.0
    integrator: implicitfast
    iterations: 10
    ls_iterations: 20
    nconmax: 32
    njmax: 192
    threads: 1
    use_graphs: true
  terrain:
    border_size: 25.0
    boxes_cell: 0.2
    curriculum: true
    friction: 1.0
    horizontal_scale: 0.1
    max_init_terrain_level: 10
    max_noise: 0.07
    max_obstacle_height: 0.04
    max_slope: 0.15
    max_stair_height: 0.15
    mesh_type: plane
    min_stair_height: 0.05
    noise_cell: 0.2
    num_cols: 20
    num_obstacles: 20
    num_rows: 20
    obstacle_platform: 3.0
    obstacle_size:
    - 0.5
    - 2.0
    proportions:
    - 0.2
    - 0.2
    - 0.4
    - 0.1
    - 0.1
    - 0.0
    - 0.0
    random_difficulty: uniform
    respawn: random_tile
    seed: 0
    slope_platform: 1.0
    spawn_xy_noise: 1.0
    stair_width: 0.3
    tile_size: 8.0
    vertical_scale: 0.005
  viewer:
    follow: true
    lookat:
    - 0.0
    - 0.0
    - 0.8
    pos:
    - 2.5
    - -2.5
    - 1.8
    ref_env: 0
  vision:
    groups: []
    height: 48
    max_depth: 6.0
    num_points: 256
    textures: true
    width: 64
train:
  algorithm:
    class_name: humanoid_gym.rl.runner:PPO
    clip_param: 0.2
    desired_kl: 0.01
    entropy_coef: 0.001
    gamma: 0.994
    lam: 0.9
    learning_rate: 0.001
    max_grad_norm: 1.0
    num_learning_epochs: 2
    num_mini_batches: 1
    optimizer: adam
    schedule: adaptive
    use_clipped_value_loss: true
    value_loss_coef: 1.0
  method:
    actor_class_name: MLPModel
    composes_skills: false
    from_scratch: true
    name: ppo
    options: {}
    requires: []
    runner_class_name: humanoid_gym.rl.runner:Runner
    without: []
  policy:
    activation: elu
    actor_class_name: MLPModel
    actor_hidden_dims:
    - 512
    - 256
    - 128
    actor_obs_normalization: true
    cnn:
      output_channels:
      - 16
      - 32
      - 32
      kernel_size:
      - 5
      - 3
      - 3
      stride:
      - 2
      - 2
      - 2
      padding: zeros
      activation: elu
      flatten: true
    critic_hidden_dims:
    - 768
    - 256
    - 128
    critic_obs_normalization: true
    critic_vision: true
    init_noise_std: 1.0
  runner:
    checkpoint: 5855
    eval_interval: 100
    eval_rollouts: 20
    eval_worlds: 4
    experiment_name: g1_stepping
    full_log_interval: 50
    idle_floor_env_steps: 100000000
    keep_checkpoints: 0
    load_run: runs/g1_stepping/2026-12-24_23-38-25
    logger: tensorboard
    max_iterations: 30000
    min_env_steps: 15000000
    num_steps_per_env: 24
    plateau_patience_env_steps: 50000000
    plateau_significance: 2.0
    profile: cpu
    resume: true
    run_name: ''
    save_interval: 100
    stop_rule: evaluation
    threshold_evaluations: null
  seed: 5
  symmetry:
    mirror_loss_coeff: 0.0
    use_data_augmentation: true
    use_mirror_loss: false
ended:
  how: interrupted
  at: '2026-12-25T00:29:50'
  env_steps: 100232448
