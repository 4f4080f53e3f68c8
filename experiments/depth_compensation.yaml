# The paper's Fig. "ablation_diagnostics"(d): execution error along the camera depth axis and
# success with and without the bounded depth compensation (Phase 5), under a calibration
# residual and a contact disturbance. The paper does not state a trial count; 10 per task here.
#   genvid2robot experiment experiments/depth_compensation.yaml --out results/depth_compensation -j 2
#
# TODO(lead): the keys below belong to sections that are not in assets/config/default.yaml on
# this branch yet (Stage 3 planning and the twin); definitions are validated against the
# config, so they are commented out until those sections are merged. Until then the two
# variants run the same configuration and this experiment must not be reported.
#   config:   sensor.calibration_residual: true      (twin: injected T_base_camera error)
#             <contact disturbance key of the twin>  (not yet defined anywhere)
#   without_compensation: depth_compensation.max_correction_m: 0.0   (d_max = 0 disables it)
name: depth_compensation
description: "Depth-axis execution error and success with and without bounded depth compensation."
paper: "Fig. fig:ablation_diagnostics (d) (bounded depth compensation)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 10
base_seed: 3000
perturb: fixed
variants:
  - name: with_compensation
    label: With compensation
    method: genvid2robot
  - name: without_compensation
    label: Without compensation
    method: genvid2robot
    # overrides:
    #   depth_compensation.max_correction_m: 0.0
tables:
  - name: depth_compensation
    caption: "Execution error along the camera axis with and without depth compensation (simulation)"
    rows: variant
    columns: metric
    metrics: [depth_error_compensated_mm, depth_error_uncompensated_mm, success]
    bold_best: true
  - name: depth_compensation_success
    caption: "Success with and without depth compensation (simulation)"
    rows: variant
    columns: task
    total_column: true
