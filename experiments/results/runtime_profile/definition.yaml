name: runtime_profile
description: Time per pre-execution module on a 153-frame 640x480 video with 18 semantic anchors. The paper's video generation and anchor grounding run in the cloud; here they are the twin's stand-ins, so only the local modules are comparable.
paper: Table tab:runtime_profile_measured (Runtime profiling of major pre-execution modules)
tasks: [pouring, delivery]
trials_per_task: 3
base_seed: 4000
perturb: [fixed]
config:
  sim.image_width: 640
  sim.image_height: 480
  videogen.frames: 153
  anchors.strategy: semantic
  anchors.clusters_per_part: 6
variants:
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
    overrides:
      {}
tables:
  - name: runtime_profile
    caption: Runtime profiling of major pre-execution modules (simulation, this machine's CPU)
    rows: metric
    columns: task
    metrics: [time_video_s, time_anchors_s, time_tracking_s, time_pnp_s, time_grasp_s, time_ik_s, time_pre_execution_s]
    total_row: false
    total_column: false
    bold_best: false
    labels:
      delivery: Tool Delivery
      pouring: Pouring
      time_grasp_s: Grasp (AnyGrasp in the paper)
      time_tracking_s: Tracking (CoTracker in the paper)
    paper_values:
      time_anchors_s: {pouring: 224.8 s (Cloud/API+GPU)}
      time_grasp_s: {pouring: 2.1 s (GPU)}
      time_ik_s: {pouring: 0.5 s (CPU)}
      time_pnp_s: {pouring: 0.204 s (CPU)}
      time_pre_execution_s: {pouring: 420.5 s (Mixed)}
      time_tracking_s: {pouring: 7.41 s (GPU)}
      time_video_s: {pouring: 185.5 s (Cloud/GPU)}
chart: false
