anchors:
  strategy: semantic
  clusters_per_part: 5
  boundary_margin_px: 4.0
  depth_norm_m: 1.0
  max_samples_per_part: 4000
  min_separation_px: 8.0
  kmeans_iterations: 50
  kmeans_attempts: 3
  seed: 0
tracking:
  tracker: lk
  window_px: 21
  pyramid_levels: 3
  max_iterations: 30
  epsilon_px: 0.03
  fb_max_error_px: 2.0
  min_template_ncc: 0.5
  full_template_ncc: 0.8
  min_texture: 0.1
  reacquire_neighbours: 6
  min_confidence: 0.5
  predict_turn: true
  template_update: true
  trust_full_matches: true
  dis_preset: fast
  fit_mode: none
  aspect_tolerance: 0.005
verify:
  filter: true
  ransac_threshold_px: 8.0
  ransac_iterations: 100
  ransac_confidence: 0.99
  ransac_solver: p3p
  ransac_seed: 0
  ransac_early_exit: true
  warm_start: true
  warm_start_min_inlier_ratio: 0.9
  min_anchors: 4
  min_confidence: 0.5
  degeneracy_min_sigma_m: 0.005
  min_inlier_ratio: 0.5
  min_anchor_survival: 0.5
  eps_mean_px: 5.0
  eps_max_px: 12.0
  eta_valid: 0.8
  max_invalid_run: 10
  lambda_max: 0.2
  lambda_valid: 1.0
  lambda_smooth: 1.0
  smooth_window: 9
  smooth_order: 2
  early_reject: false
ik:
  backcheck_position_m: 0.01
  backcheck_rotation_rad: 0.40
  max_iterations: 100
  damping: 0.02
  convergence_position_m: 1.0e-6
  convergence_rotation_rad: 1.0e-5
  max_step_rad: 0.3
  nullspace_gain: 0.05
  rotation_weight_m: 0.3
  restarts: 8
  seed: 0
  home_joints_rad: [0.0, 0.6, 0.0, 1.4, 0.0, 1.1, 0.0]
trajectory:
  frame_period_s: 0.1
  max_duration_s: 60.0
  velocity_scale: 0.5
  output_period_s: 0.02
  smooth_window: 15
  smooth_order: 3
  max_retime_iterations: 5
depth_compensation:
  enabled: true
  measure_period_s: 0.1
  window_radius_px: 2
  gate_m: 0.02
  min_anchors: 3
  relocalize: true
  relocalize_min_ncc: 0.8
  relocalize_max_offset_px: 40.0
  gain: 0.4
  max_correction_m: 0.008
  oppose_measured_error: true
run:
  candidates_per_batch: 5
  candidate_budget: 15
  write_overlays: false
  semantic_screen: oracle
execution:
  approach_speed_fraction: 0.3
  descent_duration_s: 1.5
  grip_force_n: 15.0
  settle_s: 1.0
  release_tasks: [delivery]
  retreat_duration_s: 1.0
grasp:
  samples: 120
  seed: 0
  closing_angles: 8
  insertion_depths_m: [0.015, 0.03]
  finger_clearance_m: 0.01
  min_width_m: 0.005
  contact_band_m: 0.004
  min_contact_points: 3
  min_region_points: 10
  friction_coefficient: 0.5
  silhouette_normal_slack_deg: 30.0
  max_approach_elevation_deg: 10.0
  table_clearance_m: 0.005
  arm_table_clearance_m: 0.07
  probe_spacing_m: 0.008
  max_candidates: 40
  nms_distance_m: 0.01
  nms_angle_deg: 15.0
  normal_radius_m: 0.005
  max_depth_jump_m: 0.01
  silhouette_band_px: 3
  surface_tolerance_m: 0.004
  obstacle_thickness_m: 0.03
  object_max_depth_m: 0.3
  max_object_points: 3000
  table_inlier_m: 0.006
  table_max_tilt_deg: 25.0
  lambda_mask: 1.0
  lambda_reach: 0.5
  lambda_collision: 2.0
  mask_min_fraction: 0.8
  mask_min_points: 10
  manipulability_ref: 0.02
  pregrasp_distance_m: 0.08
  ik_restarts: 4
  trajectory_aware: true
  trajectory_aware_top_k: 25
realman:
  host: 192.168.1.18
  port: 8080
  connect_timeout_s: 3.0
  reply_timeout_s: 1.0
  stop_timeout_s: 1.0
  motion_timeout_s: 30.0
  stream_period_s: 0.02
  stream_replies: true
  stream_follow: false
  blend_radius_percent: 0
  max_joint_speed_rad_s: 0.5
  max_step_rad: 0.1745
  joint_limit_margin_rad: 0.02
  urdf: ""
  workspace_min_m: [-0.75, -0.75, 0.02]
  workspace_max_m: [0.75, 0.75, 0.95]
  log_sent_commands: false
  gripper:
    force_full_scale_n: 19.6
    speed: 500
    continuous_pick: true
    motion_timeout_s: 5.0
netcam:
  port_offset: 1
  connect_timeout_s: 3.0
  reply_timeout_s: 10.0
experiments:
  gnuplot: gnuplot
  chart_width_px: 960
  chart_height_px: 540
  keep_shared_dirs: false
  share_candidates: true
sim:
  image_width: 480
  image_height: 360
  camera_fy_px: 610.65
  camera_position_m: [0.78, -0.34, 0.48]
  camera_target_m: [0.38, 0.0, 0.07]
  camera_mounts:
    pouring:
      position_m: [-0.004, -0.568, 0.34]
      target_m: [0.51, -0.01, 0.10]
  timestep_s: 0.002
  noslip_iterations: 0
  impratio: 10.0
  initial_settle_s: 0.5
  texture_size_px: 128
  arm:
    kp_nm_per_rad: [3000, 3000, 1500, 1500, 600, 600, 300]
    damping_nm_s_per_rad: [60, 60, 30, 30, 10, 10, 6]
    armature_kg_m2: [0.15, 0.15, 0.08, 0.08, 0.03, 0.03, 0.02]
    gravity_compensation: true
    home_rad: [0.0, 0.05, 0.0, 1.4, 0.0, 1.7, 0.0]
    stream_period_s: 0.01
    max_stream_step_rad: 0.1745
    move_tolerance_rad: 0.02
    move_settle_s: 1.0
  gripper:
    kp_n_per_m: 3000.0
    damping_n_s_per_m: 20.0
    armature_kg: 0.05
    default_force_n: 20.0
    closed_width_m: 0.003
    timeout_s: 2.0
  layout:
    mild_position_m: 0.02
    mild_yaw_rad: 0.1745
    moderate_position_m: 0.05
    moderate_yaw_rad: 0.4363
  success:
    pouring_spheres: 12
    pouring_min_fraction: 0.5
    lifting_height_m: 0.08
    lifting_hold_s: 1.0
    delivery_distance_m: 0.04
    delivery_angle_rad: 0.349
    delivery_height_m: 0.02
    rest_speed_m_s: 0.05
  replay:
    start_speed_fraction: 0.3
    settle_s: 1.0
    video_fps: 20.0
sensor:
  depth_noise: true
  depth_subpixel_px: 0.08
  depth_baseline_m: 0.05
  depth_focal_px: 383.0
  depth_quantisation_m: 0.001
  depth_holes: true
  hole_jump_m: 0.01
  hole_probability: 0.6
  depth_min_m: 0.11
  depth_max_m: 6.0
  calibration_residual: true
  calibration_translation_m: 0.003
  calibration_rotation_rad: 0.005
  seed: 0
baselines:
  mono_depth_png_scale: 0.0002
  rigvid:
    align_window_px: 21
    min_align_pixels: 20
    min_points: 4
    min_valid_fraction: 0.5
    smooth_window: 9
    smooth_order: 2
  novaflow:
    grid_stride_px: 4
    boundary_margin_px: 4.0
    dis_preset: medium
    min_points: 20
    min_valid_fraction: 0.5
    smooth_window: 1
    smooth_order: 0
  rekep:
    intermediate_subgoals: 1
    min_keypoints: 4
videogen:
  frames: 60
  fps: 10.0
  seed: 0
  clean_fraction: 0.3
  max_artifacts: 2
  severity_min: 0.2
  severity_max: 1.0
  artifact_weights:
    drift: 1.0
    nonrigid: 1.0
    occlusion: 1.0
    scale: 1.0
    shake: 1.0
    wrong_semantics: 1.0
  mono_depth:
    scale_min: 0.5
    scale_max: 2.0
    offset_min_m: -0.2
    offset_max_m: 0.3
    noise_rel: 0.02
    png_scale: 0.0002
  script:
    timing_jitter: 0.25
    path_jitter_m: 0.01
    pouring_lift_m: [0.10, 0.15]
    pouring_tilt_deg: [100.0, 125.0]
    lifting_margin_m: [0.03, 0.05]
    delivery_lift_m: [0.08, 0.12]
    sweeping_overshoot_m: [0.02, 0.04]
  oracle:
    error_rate: 0.0
    seed: 0
