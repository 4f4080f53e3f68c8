# The paper's Table "Anchor selection and PnP diagnostic": random points over the valid-depth
# image, uniform points inside the object mask, and part-wise semantic anchors, with the same
# tracker, intrinsics, PnP/RANSAC solver and validity rules (only anchors.strategy changes; the
# count is the semantic strategy's). The paper does not state its trial count; 10 per task here.
#   genvid2robot experiment experiments/anchor_selection.yaml --out results/anchor_selection -j 2
name: anchor_selection
description: "Anchor survival, valid-PnP rate and reprojection error per point-selection strategy, pooled over the four tasks."
paper: "Table tab:keypoint_pnp (Anchor selection and PnP diagnostic)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 10
base_seed: 2000
perturb: fixed
variants:
  - name: random_points
    label: Random points
    method: genvid2robot
    overrides:
      anchors.strategy: random
  - name: uniform_mask_points
    label: Uniform mask points
    method: genvid2robot
    overrides:
      anchors.strategy: uniform_mask
  - name: semantic_anchors
    label: Semantic anchors
    method: genvid2robot
    overrides:
      anchors.strategy: semantic
tables:
  - name: anchor_selection
    caption: "Anchor selection and PnP diagnostic (simulation)"
    rows: variant
    columns: metric
    metrics: [anchor_survival, valid_pnp_rate, reprojection_error_px]
    bold_best: true
    labels: {reprojection_error_px: "Reproj. err."}
    paper_values:
      random_points: {anchor_survival: "72.4%", valid_pnp_rate: "68.1%", reprojection_error_px: "6.7 px"}
      uniform_mask_points: {anchor_survival: "81.6%", valid_pnp_rate: "78.9%", reprojection_error_px: "5.1 px"}
      semantic_anchors: {anchor_survival: "91.8%", valid_pnp_rate: "90.5%", reprojection_error_px: "3.6 px"}
  - name: anchor_selection_success
    caption: "Success per point-selection strategy (simulation)"
    rows: variant
    columns: task
    total_column: true
chart: false
