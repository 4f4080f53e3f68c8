# The paper's Table "Runtime profiling of major pre-execution modules", measured on its setting:
# one pouring trial with a 153-frame 640x480 generated video and 18 semantic anchors from three
# object parts (6 KMeans centres per part). Here three trials per task, averaged per task; run
# it alone (-j 1) so that module times are not inflated by concurrent trials. Delivery is
# profiled beside pouring because the twin's pouring trials end before grasp selection (no
# candidate survives the tilt with the built-in tracker: keypoint_loss), so only delivery
# measures the grasp and IK modules.
#   genvid2robot experiment experiments/runtime_profile.yaml --out results/runtime_profile -j 1
# The setting is pinned in `config` below (the definition's config overrides --config/--set),
# so a reproduction at a reduced resolution (scripts/reproduce.sh) still profiles this one.
name: runtime_profile
description: "Time per pre-execution module on a 153-frame 640x480 video with 18 semantic anchors. The paper's video generation and anchor grounding run in the cloud; here they are the twin's stand-ins, so only the local modules are comparable."
paper: "Table tab:runtime_profile_measured (Runtime profiling of major pre-execution modules)"
tasks: [pouring, delivery]
trials_per_task: 3
base_seed: 4000
perturb: fixed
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
tables:
  - name: runtime_profile
    caption: "Runtime profiling of major pre-execution modules (simulation, this machine's CPU)"
    rows: metric
    columns: task
    metrics: [time_video_s, time_anchors_s, time_tracking_s, time_pnp_s, time_grasp_s, time_ik_s, time_pre_execution_s]
    labels: {time_tracking_s: "Tracking (CoTracker in the paper)", time_grasp_s: "Grasp (AnyGrasp in the paper)", pouring: Pouring, delivery: "Tool Delivery"}
    paper_values:
      time_video_s: {pouring: "185.5 s (Cloud/GPU)"}
      time_anchors_s: {pouring: "224.8 s (Cloud/API+GPU)"}
      time_tracking_s: {pouring: "7.41 s (GPU)"}
      time_pnp_s: {pouring: "0.204 s (CPU)"}
      time_grasp_s: {pouring: "2.1 s (GPU)"}
      time_ik_s: {pouring: "0.5 s (CPU)"}
      time_pre_execution_s: {pouring: "420.5 s (Mixed)"}
chart: false
