name: depth_compensation
description: Depth-axis execution error and success with and without bounded depth compensation.
paper: Fig. fig:ablation_diagnostics (d) (bounded depth compensation)
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 10
base_seed: 3000
perturb: [fixed]
config:
  sensor.calibration_residual: true
variants:
  - name: with_compensation
    label: With compensation
    method: genvid2robot
    overrides:
      {}
  - name: without_compensation
    label: Without compensation
    method: genvid2robot
    overrides:
      depth_compensation.enabled: false
tables:
  - name: depth_compensation
    caption: Execution error along the camera axis with and without depth compensation (simulation)
    rows: variant
    columns: metric
    metrics: [depth_error_compensated_mm, depth_error_uncompensated_mm, success]
    total_row: false
    total_column: false
    bold_best: true
    labels:
      {}
    paper_values:
      {}
  - name: depth_compensation_success
    caption: Success with and without depth compensation (simulation)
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
chart: true
