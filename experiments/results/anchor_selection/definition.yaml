name: anchor_selection
description: Anchor survival, valid-PnP rate and reprojection error per point-selection strategy, pooled over the four tasks.
paper: Table tab:keypoint_pnp (Anchor selection and PnP diagnostic)
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 10
base_seed: 2000
perturb: [fixed]
config:
  {}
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
    caption: Anchor selection and PnP diagnostic (simulation)
    rows: variant
    columns: metric
    metrics: [anchor_survival, valid_pnp_rate, reprojection_error_px]
    total_row: false
    total_column: false
    bold_best: true
    labels:
      reprojection_error_px: Reproj. err.
    paper_values:
      random_points: {anchor_survival: 72.4%, reprojection_error_px: 6.7 px, valid_pnp_rate: 68.1%}
      semantic_anchors: {anchor_survival: 91.8%, reprojection_error_px: 3.6 px, valid_pnp_rate: 90.5%}
      uniform_mask_points: {anchor_survival: 81.6%, reprojection_error_px: 5.1 px, valid_pnp_rate: 78.9%}
  - name: anchor_selection_success
    caption: Success per point-selection strategy (simulation)
    rows: variant
    columns: task
    metric: success
    total_row: false
    total_column: true
    bold_best: false
    labels:
      {}
    paper_values:
      {}
chart: false
