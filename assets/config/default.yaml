# genvid2robot default configuration: every parameter of the method, the robot, the twin and
# the experiments. Override with `--config FILE` (a YAML file with any subset of these keys)
# and `--set section.key=value`. Unknown keys are an error. Units: metres, radians, seconds,
# pixels where the key says _px.
#
# Where each value comes from is written here and nowhere else: a key's comment ends with
# [paper: <equation or section>] when the value is stated in the paper "GenVid2Robot: From
# Video Generation to Robot Manipulation via Rigid-Geometric Consistency" (equations by their
# LaTeX labels), or [ours: <reason or measurement>] when it is this project's choice; a key
# without a tag takes its section's. Only a few values are the paper's: most parameters the
# paper names without a value, or does not have. `genvid2robot config --doc KEY` prints it.

anchors:
  strategy: semantic          # semantic | random | uniform_mask (the paper's anchor ablation)
                              # [paper: Sec. Phase 1 (semantic anchors); random and uniform_mask are
                              # the anchor ablation of Table tab:keypoint_pnp]
  clusters_per_part: 20       # K_m, KMeans centres per part mask
                              # [ours: the paper's K_m = 5 (Sec. Phase 1) leaves 5-10 anchors on a
                              # one- or two-part object, too few to determine its pose within
                              # verify's motion tolerance: the twin's pouring seed 1 then accepts a
                              # motion 12.6 deg off; with 20, verify.pose_gate passes the twin's
                              # lifting, delivery and sweeping seed 1 at 640x480]
  boundary_margin_px: 4.0     # eps_b, distance from the mask edge a sample must keep
                              # [ours: the paper names eps_b (Eq. method_kmeans_anchor_sampling)
                              # without a value; a few pixels off the mask edge, where mask and
                              # depth edges need not agree]
  depth_norm_m: 1.0           # d_s, depth normalisation in the feature [u/W, v/H, D/d_s]
                              # [ours: the paper names d_s without a value; 1 m keeps depth in
                              # metres]
  max_samples_per_part: 4000  # thinning: at most this many pixels per part enter KMeans
                              # [ours: bounds the KMeans cost on large masks]
  min_separation_px: 8.0      # near-duplicate suppression radius
                              # [ours: the paper suppresses nearby duplicates (Sec. Phase 1) without
                              # a radius; 8 px is under half the 21 px tracking window]
  trackable_radius_px: 0.0    # >0 moves each anchor to its cluster's most trackable pixel
                              # (largest min-eigenvalue of the structure tensor) within this radius
                              # (px at 640 width); 0 = the pixel nearest the centre (the paper)
                              # [ours: not in the paper (0 keeps its rule)]
  depth_window_px: 7          # side (odd px) of the window around an anchor whose valid depths, on
                              # its part mask eroded like the tracker's template support, give
                              # its depth: a robust plane fit (holes and outliers left out); an
                              # anchor with under a quarter of the window valid moves to the
                              # nearest pixel of its cluster that has one, or is dropped; 1 = the
                              # pixel's own depth (the paper's back-projection)
                              # [ours: the paper back-projects one depth pixel; the twin's D435-like
                              # depth (about 2.5 mm at 0.77 m) then tilts the pouring seed 1 pose
                              # 1.2 deg while the object is only lifted, 0.3 deg with a 7x7 mean]
  kmeans_iterations: 50       # [ours: iteration cap of OpenCV's kmeans]
  kmeans_attempts: 3          # [ours: restarts of OpenCV's kmeans; the most compact clustering is
                              # kept]
  seed: 0                     # [ours: determinism: every random choice takes a seed]

tracking:                     # [ours: the paper tracks with CoTracker (Eq. cotracker_tracking); the
                              # built-in trackers and every setting below are the project's]
  tracker: lk                 # lk (drift-free template LK) | dis (chained DIS flow) | external (npy)
  window_px: 21               # LK window side, also the side of each anchor's template (odd)
  pyramid_levels: 3           # coarse pyramid levels above full resolution (OpenCV maxLevel)
  max_iterations: 30          # LK iterations per pyramid level
  epsilon_px: 0.03            # LK stops when an update moves the point less than this
  fb_max_error_px: 2.0        # forward-backward error at which confidence reaches 0
  min_template_ncc: 0.5       # lk: correlation with the O0 template at which confidence reaches 0
  full_template_ncc: 0.8      # lk: correlation at or above which the appearance term is 1
  min_texture: 0.1           # lk: least structure-tensor eigenvalue (gray^2/px^2, window mean) to track
  reacquire_neighbours: 6     # lk: tracked anchors nearest in O0 that predict where a lost one is
  min_confidence: 0.5         # below this an anchor is invisible in that frame (alpha set to 0)
  predict_turn: false         # lk: start each alignment with the anchor's affine part extrapolated at
                              # its last rate of change (a patch turning fast in the image, e.g. a pour)
  template_update: false      # lk: when the I0 template fails, match the anchor's look in the last frame
                              # it was tracked into (follows appearance change; may drift)
  mask_templates: true        # lk: each anchor's template keeps only the object's pixels (the part
                              # masks' union, eroded 2 px), so a window across the outline ignores
                              # the background [ours: on the re-rendered real frame, 11 of 45 rigid
                              # cases accepted with it, 5 without; no non-rigid one either way]
  dis_preset: fast            # dis: ultrafast | fast | medium (cv::DISOpticalFlow presets)
  fit_mode: none              # none | resize | crop: what to do when the video aspect differs
  aspect_tolerance: 0.005     # relative aspect difference up to which a video is simply resized

verify:
  filter: true                # false: the "w/o filter" ablation (accept every candidate)
                              # [paper: true is the method (Sec. Phase 3); false is the w/o-filter
                              # ablation of Table tab:filter_ablation]
  ransac_threshold_px: 8.0    # [paper: Sec. Phase 3, RANSAC inlier threshold of approximately 8
                              # pixels]
  ransac_iterations: 100      # at most per frame; OpenCV's default (the paper does not state it)
                              # [ours: OpenCV solvePnPRansac's default]
  ransac_confidence: 0.99     # p3p stops once an all-inlier set was drawn with this probability
                              # [ours: OpenCV solvePnPRansac's default]
  ransac_solver: p3p          # p3p (own seeded P3P RANSAC) | opencv_epnp (cv::solvePnPRansac)
                              # [ours: the paper uses OpenCV solvePnPRansac (opencv_epnp); p3p is
                              # the default because it is seeded, so a run repeats exactly]
  ransac_seed: 0              # seed of the p3p sampling (the same per frame: deterministic)
                              # [ours: determinism]
  ransac_early_exit: true     # p3p: stop once a consensus passing the frame rules is ruled out
                              # [ours: speed only: it stops frames whose result is already decided]
  warm_start: true            # first hypothesis = previous frame's pose (RANSAC only if it fails)
                              # [ours: not in the paper; the previous frame's pose is tried first
                              # (fewer RANSAC runs, continuity)]
  warm_start_min_inlier_ratio: 0.9  # consensus the warm start must reach to skip full RANSAC
                                    # [ours: the warm start must explain almost every anchor to
                                    # replace RANSAC]
  min_anchors: 4              # [paper: Sec. Phase 3, PnP only with at least four valid anchors]
  min_confidence: 0.5         # anchors below this alpha are dropped before PnP
                              # [ours: the paper drops anchors of low tracking confidence (Sec.
                              # Phase 3) without a threshold; 0.5 is the middle of alpha's [0, 1]]
  degeneracy_min_sigma_m: 0.005  # 2nd principal std-dev of valid 3D anchors below -> degenerate
                                 # [ours: the paper's nearly collinear rule (Sec. Phase 3) made
                                 # concrete: 5 mm of spread across the main axis]
  min_inlier_ratio: 0.5       # a frame whose RANSAC keeps fewer of its visible anchors is invalid
                              # [ours: the paper's RANSAC inlier set (Eq. method_pnp_ransac) has no
                              # minimum size; half the visible anchors]
  min_anchor_survival: 0.5    # ... or fewer than this fraction of ALL anchors, so that a consensus
                              # on a remnant of the anchor set cannot verify the object's motion
                              # [ours: the paper's "poorly distributed" rule (Sec. Phase 3) made
                              # concrete]
  eps_mean_px: 5.0            # epsilon_mean [paper: Eq. candidate_acceptance_set, eps_mean = 5 px]
  eps_max_px: 12.0            # epsilon_max [paper: Eq. candidate_acceptance_set, eps_max = 12 px]
  eta_valid: 0.8              # eta_v, minimum fraction of valid frames
                              # [ours: the paper names eta_v (Eq. candidate_acceptance_set) without
                              # a value; 0.8 lets at most one frame in five be invalid]
  max_invalid_run: 10         # L_max, invalid runs must be shorter than this many frames
                              # [ours: the paper names L_max (Eq. candidate_acceptance_set) without
                              # a value; 10 frames is 1 s at the twin's 10 fps candidates]
  reference_width_px: 640.0   # the pixel thresholds above and below hold at this image width and
                              # scale with the width of the tracks' image
                              # [ours: the paper's pixel thresholds hold for an image size it does
                              # not state; 640 px wide as the 640x480 video it profiles (Sec.
                              # Runtime Profiling)]
  pose_noise_floor_px: 0.1    # lower bound of the reprojection noise sigma of the pose covariance
                              # (sigma is the 95 % upper bound from the frame's residuals)
                              # [ours: not in the paper; keeps the covariance finite for noise-free
                              # tracks]
  pose_gate: true             # the conditioning rule below invalidates frames (false: the pose
                              # spread is measured and written only) [ours: a small reprojection
                              # error does not prove a determined pose; without the rule the
                              # re-rendered real frame had 11 accepted motions beyond 2 deg / 10 mm]
  max_rotation_std_deg: 1.0   # a frame whose pose is determined worse than this (1 sigma along
                              # its least determined axis) is invalid: ill-conditioned
                              # [ours: not in the paper; half of motion_tolerance_deg, see below]
  max_translation_std_mm: 5.0 # ... or worse than this at the anchors' centroid
                              # [ours: not in the paper. Half the motion tolerance below: an
                              # accepted frame is within it at 2 sigma. Measured on 84 box-top
                              # cases (10 nearly coplanar anchors, 0.6 px noise): at 1.5 deg /
                              # 7.5 mm 1 of 20 accepted was >2 deg off]
  split_check: true           # with pose_gate: a frame whose two halves of inliers (split along their
                              # longest axis) move apart by more than the motion tolerance and by
                              # more than split_sigma of their combined 1-sigma is non-rigid
                              # [ours: not in the paper; a smooth wobble biases one pose with small
                              # residuals and a small spread]
  split_sigma: 3.0            # [ours: 3 sigma]
  ambiguity_chi2: 9.0         # a second pose fitting within this chi^2 gap (3 sigma) is ambiguous
                              # [ours: not in the paper; a 3-sigma gap (9 = 3^2)]
  motion_tolerance_deg: 2.0   # two poses closer than this and motion_tolerance_mm are the same
                              # motion; also the accuracy the gate promises an accepted candidate
                              # [ours: not in the paper]
  motion_tolerance_mm: 10.0   # ... and this (see motion_tolerance_deg) [ours: not in the paper]
  continuity_ratio: 0.5       # an ambiguous frame takes the pose at most this fraction as far from
                              # the last verified pose as the other one; else it is invalid
                              # [ours: not in the paper]
  lambda_max: 0.2             # C_n weights
                              # [ours: the paper names lambda_max (Eq. candidate_score_selection)
                              # without a value; e_max counts a fifth of e_mean]
  lambda_valid: 1.0           # [ours: the paper names lambda_v (Eq. candidate_score_selection)
                              # without a value; unit weight]
  lambda_smooth: 1.0          # [ours: the paper names lambda_s (Eq. candidate_score_selection)
                              # without a value; unit weight]
  smooth_window: 9            # Savitzky-Golay window (odd, frames) for the selected motion
                              # [ours: the paper smooths with a moving-window or Savitzky-Golay
                              # filter (Sec. Phase 3) without its size; 9 frames is 0.9 s at 10 fps]
  smooth_order: 2             # [ours: quadratic, so a steady turn is not flattened]
  early_reject: false         # true: stop a candidate once it cannot enter A (statistics then
                              # cover the frames seen; reject_reason says so)
                              # [ours: speed only, off so that every statistic covers every frame]
  support_check: true         # reject a candidate whose motion sinks the object's O0 points into
                              # the support plane fitted to O0's depth (the table it stands on)
                              # [ours: a physical-plausibility check, not in the paper; a shrinking
                              # object reads as moving away from the camera, i.e. into the table]
  max_support_penetration_mm: 20.0  # ... by more than this (the lowest tenth of the object's
                              # points; an object standing on the table may not move down at all)
                              # [ours: twice motion_tolerance_mm, so that an accepted motion within
                              # tolerance never trips it]
  jump_check: true            # reject a candidate whose recovered motion jumps between two valid frames:
                              # a step of the anchors' centroid (mm per frame) or rotation (deg per
                              # frame) above max_jump_ratio x the median step of its neighbours
                              # [ours: not in the paper; a teleport is rigid on both sides of it]
  max_jump_ratio: 8.0         # [ours: the twin's clean candidates at 640x480 reach 4.8 (40 of them, pose
                              # gate off), teleports of 6-9 cm 119 and 501]
  jump_window: 4              # steps on either side whose median is the usual step [ours: 0.4 s at 10 fps]
  jump_floor_mm: 5.0          # the usual step is at least this, mm per frame [ours: a still object]
  jump_floor_deg: 1.0         # ... and this, deg per frame [ours: a still object]
  overlay_scale: 0.5          # overlay videos (verify's overlays/<name>.mp4) at this fraction of the
                              # candidate's size, in (0, 1] [ours: output only; at 0.5 drawing and
                              # encoding cost about a third of full size (bench/verify_bench)]

robot:                        # the arm model read from the URDF (core/kinematics): the TCP is this
                              # fixed offset from a flange link, so a URDF without a `tcp` link (the
                              # vendor's rm_75.urdf) serves too; a URDF `tcp` link must agree with it
                              # [ours: the RM75 model and its gripper, authored from the reference
                              # kinematics; the paper does not state them]
  flange_link: ""             # link the TCP is attached to; "" = the child link of the chain's last
                              # revolute joint (link_7 in assets/rm75/rm75.urdf, Link7 in rm_75.urdf)
  tcp_offset_m: [0.0, 0.0, 0.13]  # TCP origin in the flange frame: the centre between the finger pads
  tcp_rpy_rad: [0.0, 0.0, 0.0]    # TCP orientation in the flange frame (URDF roll, pitch, yaw)
  gripper_urdf: ""            # URDF holding the gripper (fingers, stroke) for plan and run; "" = the
                              # arm's --urdf. With an arm-only URDF (rm_75.urdf), assets/rm75/rm75.urdf

ik:                           # damped least-squares IK on the RM75 URDF (core/kinematics)
                              # [ours: the paper checks with PyBullet IK (Sec. Phase 4); the damped
                              # least-squares solver and its settings below are the project's]
  backcheck_position_m: 0.01  # FK back-check: a frame is feasible within this position error
                              # [paper: Sec. Phase 4, FK back-check threshold 0.01 m]
  backcheck_rotation_rad: 0.40  # ... and this orientation error, radians
                                # [paper: Sec. Phase 4, FK back-check threshold 0.40 rad]
  max_iterations: 100         # DLS iterations per solve
  damping: 0.02               # lambda, in metres of weighted task error
  convergence_position_m: 1.0e-6  # a solve stops once both errors are below these
  convergence_rotation_rad: 1.0e-5
  max_step_rad: 0.3           # largest joint change per iteration, radians
  nullspace_gain: 0.05        # pull of the redundant DoF towards mid-range, fraction per iteration
  rotation_weight_m: 0.3      # metres of position error that weigh as much as one radian
  restarts: 8                 # random restarts of a cold solve (grasp pose, `robot ik` without seed)
  seed: 0                     # seed of those restarts
  home_joints_rad: [0.0, 0.6, 0.0, 1.4, 0.0, 1.1, 0.0]  # first seed of a cold solve, radians

trajectory:                   # joint trajectory of the induced TCP motion (core/trajectory)
                              # [ours: the paper smooths the joints with CubicSpline and Savitzky-
                              # Golay (Sec. Phase 4) without parameters; every setting here is the
                              # project's]
  frame_period_s: 0.1         # nominal time between motion frames before velocity limiting, s
  max_duration_s: 60.0        # a trajectory timed longer under the velocity limits is infeasible
                              # (its joints jump between motion frames: IK branch changes, jitter)
  velocity_scale: 0.5         # safety scale on the URDF joint velocity limits, (0, 1]
  output_period_s: 0.02       # sample period of the smoothed joint trajectory, s
  smooth_window: 15           # Savitzky-Golay window over those samples (odd)
  smooth_order: 3             # Savitzky-Golay polynomial order
  max_retime_iterations: 5    # timing stretches when smoothing overshoots the velocity limit

depth_compensation:           # Phase 5 bounded depth correction along the camera depth axis
                              # [ours: how d_rs is measured on the held object, which the paper
                              # does not detail (hardware/execution/held_object_depth.hpp)]
  enabled: true               # apply the correction (the error is measured and logged either way)
                              # [paper: Sec. Phase 5, bounded depth compensation]
  measure_period_s: 0.1       # camera reads during execution (also the execution video's frame period), s
  window_radius_px: 2         # held-object depth: (2r+1)^2 pixels around each projected anchor
  gate_m: 0.02                # anchors whose measured depth differs more see another surface: skipped, m
  min_anchors: 3              # fewer usable anchors: no measurement, no correction
  relocalize: true            # find each anchor in the live image by its O0 appearance (the tracker's
                              # affine template) and read depth there; false: at its projection,
                              # which a sideways offset of the held object biases
  relocalize_min_ncc: 0.8     # template correlation an anchor must reach to be used
  relocalize_max_offset_px: 40.0  # ... within this distance of its projection, px
  gain: 0.4                   # lambda_d
                              # [paper: Sec. Phase 5, lambda_d in [0.3, 0.5] (Eq.
                              # method_depth_correction); 0.4 the middle]
  max_correction_m: 0.008     # d_max, metres
                              # [paper: Sec. Phase 5, d_max in [0.005, 0.01] m (Eq.
                              # method_depth_correction)]
  oppose_measured_error: true # d_rs is read on the HELD object (moves with the TCP): the step opposes
                              # e_d; false = the paper's literal "+" (d_rs on a region that stays put)
                              # [ours: the sign for a measurement on the held object
                              # (core/trajectory/depth_compensation.hpp)]

run:                          # one trial of the whole pipeline (`genvid2robot run`, hardware/execution)
                              # [ours: the trial loop of this project]
  candidates_per_batch: 1     # candidates generated, screened and verified at a time; 1 = one at a
                              # time until the first is accepted, so candidates_drawn counts the
                              # draws up to the first acceptance
                              # [paper: Table tab:trajectory_filter, "Avg. samples" 1.6-2.4 per
                              # task, below the five candidates of Sec. Phase 2: candidates are
                              # drawn and verified until one is accepted]
  candidate_budget: 15        # at most this many drawn until one is accepted; then the trial fails
                              # [ours: the paper regenerates rejected candidates without a stated
                              # limit; three times the paper's five]
  write_overlays: false       # verification overlay videos of every candidate (slow; for inspection)
  semantic_screen: oracle     # sim: oracle (over the stand-in's ground truth, erring at
                              # videogen.oracle.false_accept_rate / false_reject_rate) | none
                              # [ours: the paper screens with a VLM (Sec. Phase 2); the twin has
                              # only its ORACLE or none]

execution:                    # approach, grasp and follow over the hardware interface (hardware/execution)
                              # [ours: the paper does not describe approach, grasp and release;
                              # these are the project's]
  approach_speed_fraction: 0.3  # blocking joint move to the pre-grasp, fraction of the joint speed limits
  descent_duration_s: 1.5     # pre-grasp -> grasp
  grip_force_n: 15.0          # per finger
  settle_s: 1.0               # hold after the last trajectory sample, s
  release_tasks: [delivery]   # tasks that end by placing: open and retreat after the hold
  retreat_duration_s: 1.0     # retreat back along the approach axis after a release, s

grasp:                        # Phase 4a grasp candidates and selection (core/grasp)
                              # [ours: the paper takes AnyGrasp candidates (Sec. Phase 4); the
                              # built-in antipodal sampler and every setting below without a tag of
                              # its own are the project's]
  samples: 120                # surface points drawn from the object mask by the antipodal sampler
  seed: 0                     # seed of every random choice in grasping
  closing_angles: 8           # closing-axis directions tried per approach, over 180 degrees
  insertion_depths_m: [0.015, 0.03]  # how far the fingertips pass the sampled surface point, m
  finger_clearance_m: 0.01    # free space each side of the object when the fingers open, m
  min_width_m: 0.005          # thinner object slices are not grasped, m
  contact_band_m: 0.004       # points this close to an extreme of the closing region are contacts, m
  min_contact_points: 3       # per side
  min_region_points: 10       # object points between the fingers
  friction_coefficient: 0.5   # mu: the antipodal test uses friction cones of half-angle atan(mu)
  silhouette_normal_slack_deg: 30.0  # a silhouette contact bounds a hidden face whose normal may
                              # turn this far away from the camera, degrees (single-view uncertainty)
  max_approach_elevation_deg: 10.0  # approach may point at most this far above horizontal, degrees
  table_clearance_m: 0.005    # every gripper shape stays this far above the table plane, m
  arm_table_clearance_m: 0.07 # beyond the paper: grasp and pre-grasp arm poses keep joint frames 2..7
                              # this far above the table plane (forearm, wrist), m; 0 = off
  probe_spacing_m: 0.008      # spacing of the collision probes on the gripper shapes, m
  max_candidates: 40          # candidates kept after non-maximum suppression
  nms_distance_m: 0.01        # non-maximum suppression radius, m
  nms_angle_deg: 15.0         # ... and angle, degrees
  normal_radius_m: 0.005      # radius of the local plane fit giving depth normals, m
  max_depth_jump_m: 0.01      # neighbours farther apart in depth lie across an edge, m
  silhouette_band_px: 3       # mask pixels this close to the mask edge, or to a pixel farther by
                              # max_depth_jump_m (an occluding contour inside the mask), take the
                              # silhouette normal
  surface_tolerance_m: 0.004  # occupancy: a point this close to the measured depth is on the surface, m
  obstacle_thickness_m: 0.03  # occluded space behind non-object surfaces still counted solid, m
  object_max_depth_m: 0.3     # occluded space behind the object counted solid (single-view hull), m
  max_object_points: 3000     # the object surface is subsampled to at most this many points
  table_inlier_m: 0.006       # RANSAC inlier distance of the table plane, m
  table_max_tilt_deg: 25.0    # the table normal is within this angle of base +z, degrees
  lambda_mask: 1.0            # lambda_m, weight of the mask inconsistency E_m
                              # [ours: the paper names lambda_m (Eq. grasp_selection) without a
                              # value]
  lambda_reach: 0.5           # lambda_r, weight of the reachability / singularity penalty E_r
                              # [ours: the paper names lambda_r (Eq. grasp_selection) without a
                              # value]
  lambda_collision: 2.0       # lambda_c, weight of the collision penalty E_c
                              # [ours: the paper names lambda_c (Eq. grasp_selection) without a
                              # value; a collision weighs most]
  mask_min_fraction: 0.8      # a grasp is kept when this fraction of its contact region is in the mask
                              # [ours: the paper removes grasps whose contact region leaves the mask
                              # (Sec. Phase 4) without a threshold]
  mask_min_points: 10         # ... and that region holds at least this many scene points
  manipulability_ref: 0.02    # E_r = max(0, 1 - w / w_ref) for a reachable grasp, 1 when unreachable
  pregrasp_distance_m: 0.08   # pre-grasp pose: this far back along the approach, m
  ik_restarts: 4              # random restarts of the grasp-pose IK (after ik.home_joints_rad)
  trajectory_aware: true      # beyond the paper: prefer grasps whose whole induced trajectory is
                              # IK-feasible; false = the paper's argmax of S_j
  trajectory_aware_top_k: 25  # candidates (best S_j first) whose trajectories are checked (pouring's
                              # side grasp from the robot's side ranks ~15th by S_j)

realman:                      # [ours: the RealMan controller's interface and this cell's safety
                              # limits; not in the paper]
  # The real RM75 backend (hardware/realman/, docs/real-robot.md). Units: metres, radians,
  # seconds; the client converts to the wire's 0.001 deg / 0.001 mm / 0.001 rad integers.
  host: 192.168.1.18          # controller address (the RealMan factory default)
  port: 8080                  # controller JSON/TCP port
  connect_timeout_s: 3.0      # time to connect to the controller
  reply_timeout_s: 1.0        # a reply later than this is a fault: set_arm_stop, the run fails
  stop_timeout_s: 1.0         # after a fault: time to (re)connect for set_arm_stop and for its reply
  motion_timeout_s: 30.0      # longest blocking movej, until its trajectory-state message
  stream_period_s: 0.02       # movej_canfd period; 0.02 s is the fastest on Gen 2 Ethernet/WiFi
  stream_replies: true        # Gen 2 answers each movej_canfd with joint_state; false on Gen 3
  stream_follow: false        # movej_canfd "follow" field
  blend_radius_percent: 0     # movej "r" (blend radius percentage, 0..100)
  max_joint_speed_rad_s: 0.5  # joint-speed cap of every joint (URDF limit 3.14 rad/s)
  max_step_rad: 0.1745        # per-period step cap of streamed targets, at most 10 deg = 0.1745 rad
  joint_limit_margin_rad: 0.02  # usable joint range = URDF limits shrunk by this on both sides
  urdf: ""                    # arm model giving the joint limits and the gripper stroke; empty = assets/rm75/rm75.urdf
  workspace_min_m: [-0.75, -0.75, 0.02]  # TCP box in the base frame, lower corner (x, y, z)
  workspace_max_m: [0.75, 0.75, 0.95]    # upper corner; measure your cell before a first run
  log_sent_commands: false    # also log every command sent in execute mode
  gripper:
    force_full_scale_n: 19.6  # newtons at force 1000 (about 2 kg); wire force = 1000 F / this, clamped to 50..1000
    speed: 500                # gripper speed, 1..1000
    continuous_pick: true     # close with set_gripper_pick_on (keeps the force) rather than set_gripper_pick
    motion_timeout_s: 5.0     # longest blocking gripper move

netcam:                       # camera=sim of the real backend: RGB-D frames over TCP (hardware/netcam/)
                              # [ours: a transport of this project; not in the paper]
  port_offset: 1              # default camera port = robot port + this (serve-rm serves frames there)
  connect_timeout_s: 3.0      # time to connect to the frame server
  reply_timeout_s: 10.0       # longest wait for one reply (a frame; the twin's first render sets up GL)

experiments:                  # the experiment runner and its tables (experiments/, `genvid2robot experiment`)
                              # [ours: the experiment runner of this project; not in the paper]
  gnuplot: gnuplot            # program that draws the charts, success_rates.png and failure_classes.png (gnuplot-nox); "" = no chart
  chart_width_px: 960         # size of the charts
  chart_height_px: 540
  keep_shared_dirs: false     # keep each trial's shared folder (e.g. its generated candidates) after its last variant ran
  share_candidates: true      # variants of a trial reuse its generated candidates (rendered once into the shared folder); false = each renders its own

sim:                          # the MuJoCo twin (sim/); base frame = table frame, z up, table top z = 0
                              # [ours: the twin is this project's; the paper runs only on the real
                              # robot]
  image_width: 640            # px, rendered RGB-D size (the field of view stays the D435's)
  image_height: 480           # px
  camera_fy_px: 610.65        # D435 colour focal length at 480 rows; fovy = 2 atan(240 / fy)
  camera_position_m: [0.78, -0.34, 0.48]  # camera centre in the base frame (lifting, delivery, sweeping)
  camera_target_m: [0.38, 0.0, 0.07]      # point on the optical axis (fixed mount looks at it)
  camera_mounts:              # a task's own fixed mount, replacing the two keys above for that task
    pouring:                  # low on the robot's right, looking along the pour's tilt axis: the grasps
                              # a single view verifies come from the robot's side, and the pour turns
                              # the cup in the image (an in-plane turn a template tracker follows)
      position_m: [-0.004, -0.568, 0.34]
      target_m: [0.51, -0.01, 0.10]
  witness_position_m: [0.40, 1.10, 0.70]  # third-person camera of the execution videos
                              # (execution_witness.mp4; evaluation only, the pipeline never sees it):
                              # on the robot's left, seeing arm, object and table from the side
  witness_target_m: [0.35, 0.0, 0.12]     # point on its optical axis
  witness_fovy_deg: 50.0      # its vertical field of view, degrees
  timestep_s: 0.002           # physics step
  noslip_iterations: 0        # MuJoCo noslip solver passes (friction grasps slip less; 0.3 kg hold
                              # drift 0.2 mm vs 0.7 mm at 0); costs ~40% of the pouring physics
  impratio: 10.0              # friction-to-normal impedance ratio (elliptic cones)
  initial_settle_s: 0.5       # physics run before time 0 so that objects come to rest
  texture_size_px: 128        # side of each face of the seeded procedural textures
  arm:
    kp_nm_per_rad: [3000, 3000, 1500, 1500, 600, 600, 300]    # joint position gains
    damping_nm_s_per_rad: [60, 60, 30, 30, 10, 10, 6]         # joint damping (velocity loop)
    armature_kg_m2: [0.15, 0.15, 0.08, 0.08, 0.03, 0.03, 0.02] # reflected rotor inertia
    gravity_compensation: true  # feed-forward of gravity + Coriolis torques of arm and gripper
    home_rad: [0.0, 0.05, 0.0, 1.4, 0.0, 1.7, 0.0]  # start: tcp 0.25 m above the table at x = 0.22, pointing down
    stream_period_s: 0.01     # period of streamed joint targets
    max_stream_step_rad: 0.1745  # largest change of a streamed target per period (10 deg)
    move_tolerance_rad: 0.02  # blocking moves fail when they end farther than this
    move_settle_s: 1.0        # time allowed after a blocking move's profile to reach it
  gripper:
    kp_n_per_m: 3000.0        # finger position gain; the force is clamped to the command
    damping_n_s_per_m: 20.0   # finger joint damping
    armature_kg: 0.05         # finger drive inertia
    default_force_n: 20.0     # grip force per finger when none is given
    closed_width_m: 0.003     # narrower than this = closed on nothing (not holding)
    timeout_s: 2.0            # blocking open/close give up after this
  layout:                     # perturbation: uniform offsets in +-position (x and y) and +-yaw
    mild_position_m: 0.02
    mild_yaw_rad: 0.1745      # 10 deg
    moderate_position_m: 0.05
    moderate_yaw_rad: 0.4363  # 25 deg
  success:
    pouring_spheres: 12       # spheres in the cup (10..24)
    pouring_min_fraction: 0.5 # fraction that must end inside the bowl
    lifting_height_m: 0.08    # lid underside above the pot rim
    lifting_hold_s: 1.0       # ... held continuously this long
    delivery_distance_m: 0.04 # tool head centre to tray centre, horizontal
    delivery_angle_rad: 0.349 # tool axis to tray axis (20 deg)
    delivery_height_m: 0.02   # head underside above the tray surface, at most
    rest_speed_m_s: 0.05      # objects slower than this are at rest
  replay:
    start_speed_fraction: 0.3 # blocking move from home to the first trajectory point
    settle_s: 1.0             # physics run after the last point before the success check
    video_fps: 20.0           # frames per second of simulated time in replay.mp4

sensor:                       # RealSense D435-like degradation of the twin's camera
                              # [ours: the twin's D435-like depth degradation after Intel's
                              # published depth-noise model; not in the paper]
  depth_noise: true           # Gaussian depth noise, RMS = Z^2 * subpixel / (focal * baseline)
  depth_subpixel_px: 0.08     # disparity RMS
  depth_baseline_m: 0.05      # stereo baseline
  depth_focal_px: 383.0       # depth imager focal length at 640x480
  depth_quantisation_m: 0.001 # rounding step (0 = off)
  depth_holes: true           # invalid pixels along depth silhouettes
  hole_jump_m: 0.01           # a 3x3 depth step above this is a silhouette
  hole_probability: 0.6       # chance that a silhouette pixel is invalid
  depth_min_m: 0.11           # nearer = invalid
  depth_max_m: 6.0            # farther = invalid
  calibration_residual: true  # the reported T_base_camera differs from the truth
  calibration_translation_m: 0.003  # size of the translation error
  calibration_rotation_rad: 0.005   # size of the rotation error (0.29 deg)
  seed: 0                     # mixed with the scene seed for noise and residual directions

baselines:                    # reproduced-style baselines (experiments/baselines/): Phases 1-3 only (the motion estimate), they share grasp, IK and execution
                              # [ours: the paper reproduces the baselines without giving their
                              # parameters; these are the project's]
  mono_depth_png_scale: 0.0002  # estimated-depth units per value of a candidate's mono_depth PNG (as the twin's videogen.mono_depth.png_scale); the per-video affine map stays unknown
  rigvid:                     # RIGVid-style: one affine depth alignment, per-frame rigid fit of lifted tracked anchors
    align_window_px: 21       # side (odd, pixels) of the window at the mask median for the ONE fit alpha d + beta; 0 = whole mask (a more robust variant, not RIGVid's)
    min_align_pixels: 20      # pixels with valid real and estimated depth the alignment needs
    min_points: 4             # lifted anchors a frame needs for its least-squares pose (FoundationPose stand-in)
    min_valid_fraction: 0.5   # a candidate is selected when at least this fraction of its frames got a pose (no reprojection gate)
    smooth_window: 9          # Savitzky-Golay window (odd, frames) of the object trajectory ("smoothing is crucial")
    smooth_order: 2
  novaflow:                   # NovaFlow-style: dense DIS object flow, median-scale depth, frame-to-first Kabsch
    grid_stride_px: 4         # object-mask pixels tracked: every this many pixels in u and v
    boundary_margin_px: 4.0   # mask pixels closer than this to the mask edge are not tracked (as anchors.boundary_margin_px; chained flow drifts off edges)
    dis_preset: medium        # DIS preset of the dense flow (ultrafast | fast | medium); medium drifts ~4x less than fast on the 320x240 box test
    min_points: 20            # lifted flow points a frame needs for its Kabsch pose
    min_valid_fraction: 0.5   # a candidate is selected when at least this fraction of its frames got a pose (no reprojection gate)
    smooth_window: 1          # Savitzky-Golay window (odd, frames); 1 = none (NovaFlow optimises the trajectory later)
    smooth_order: 0
  rekep:                      # ReKep-style: keypoints, subgoal poses solved by least squares over all visible keypoints (no consensus gate), interpolated
    intermediate_subgoals: 1  # subgoal frames between the start and the final frame, evenly spaced in time (0..2)
    min_keypoints: 4          # visible keypoints a subgoal frame needs
videogen:                     # the generated-video stand-in in the twin (sim/videogen); ground truth only for evaluation
                              # [ours: the generated-video stand-in is this project's; the paper
                              # uses Kling 1.6]
  frames: 60                  # frames per candidate video (T)
  fps: 10.0                   # frame rate written into the mp4 (frames per second)
  seed: 0                     # mixed with the scene seed; candidate i uses its own derived stream
  clean_fraction: 0.3         # fraction of candidates drawn without any artifact
  max_artifacts: 2            # a corrupted candidate gets 1..max_artifacts artifacts
  severity_min: 0.2           # artifact severity drawn uniformly in [severity_min, severity_max], 0..1
  severity_max: 1.0
  artifact_weights:           # relative chance of each artifact kind in a corrupted candidate
    drift: 1.0                # parts slide against each other / texture swims
    nonrigid: 1.0             # elastic image-space warp of the object region, growing over time
    occlusion: 1.0            # a floating "hand" blob covers the object for a run of frames
    scale: 1.0                # object image grows / shrinks inconsistently with its motion
    shake: 1.0                # global image jitter
    wrong_semantics: 1.0      # the object moves the wrong way (reversed or mirrored)
    teleport: 0.0             # the object jumps up to 12 cm at once mid-video [ours: 0 until a rate is measured]
    through_table: 0.0        # the object sinks up to 10 cm into the table [ours: 0 until a rate is measured]
    vanish: 0.0               # the object is missing for a run of frames [ours: 0 until a rate is measured]
    duplicate: 0.0            # a second copy of the object appears [ours: 0 until a rate is measured]
    identity: 0.0             # the object changes colour mid-video, a semantic failure [ours: 0 until a rate is measured]
  imperfections:              # what a real image-to-video model's output carries even when it is right
                              # (sim/videogen/imperfections.hpp; px for a 640 px wide video, scaled with
                              # the width). Off by default: at the strengths of
                              # assets/config/imperfect_video.yaml the twin's pass rates fall to the
                              # conditioning gate (sim/README.md, "Imperfections of generated video")
    wobble_px: 0.0            # bound of the smooth non-rigid wobble of the object
    wobble_period_frames: 24.0  # the wobble's period, frames
    boil_px: 0.0              # bound of the per-frame texture boiling on the object
    flicker: 0.0              # RMS of the object's per-frame brightness change, fraction
    exposure_drift: 0.0       # a channel's gain change by the last frame, fraction
    blur_shutter: 0.0         # motion blur over this fraction of the frame interval
    native_fps: 30.0          # the model's own frame rate; below fps, frames are interpolated (ghosting)
                              # [ours: the paper profiles a 153-frame Kling video, about 30 fps for 5 s]
    jitter_px: 0.0            # RMS of the camera jitter per axis, px
    jpeg_quality: 0           # per-frame JPEG round trip at this quality, 0 = none
    quality_min: 0.5          # each candidate's strengths are scaled by a factor drawn in [min, max] [ours]
    quality_max: 1.5
  mono_depth:                 # simulated monocular depth: a d + b + noise with per-video unknown a, b
    scale_min: 0.5            # a (dimensionless)
    scale_max: 2.0
    offset_min_m: -0.2        # b, metres
    offset_max_m: 0.3
    noise_rel: 0.02           # Gaussian noise, fraction of the true depth (RMS)
    png_scale: 0.0002         # PNG value * png_scale = the (affine) depth; 16 bit (up to 13.1), 0 = no depth
  script:                     # the task motion scripts (sim/videogen/motion_script.hpp)
    timing_jitter: 0.25       # each phase's duration weight scaled by 1 +- this
    path_jitter_m: 0.01       # way points shifted by up to +- this, m
    pouring_lift_m: [0.10, 0.15]     # cup lifted this far before the carry, m
    pouring_tilt_deg: [100.0, 125.0] # cup tilt over the bowl, degrees
    lifting_margin_m: [0.03, 0.05]   # lid raised this far beyond sim.success.lifting_height_m, m
    delivery_lift_m: [0.08, 0.12]    # spatula carried this high, m
    sweeping_overshoot_m: [0.02, 0.04]  # brush swept this far past the zone centre, m
  oracle:                     # the semantic screen ORACLE over ground_truth/ (stands in for a VLM);
                              # it errs per candidate, seeded by the candidate's name; 0 and 0 =
                              # the exact oracle
                              # [ours: the paper and its peers (RIGVid's GPT-4o screen) publish no
                              # error rates of a VLM screen; 0.1 / 0.05 are a modelling choice, not
                              # a measurement]
    false_accept_rate: 0.1    # probability that a semantically wrong candidate passes, [0, 1]
    false_reject_rate: 0.05   # probability that a semantically right candidate fails, [0, 1]
    seed: 0
