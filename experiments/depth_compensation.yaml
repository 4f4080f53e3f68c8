# The paper's Fig. "ablation_diagnostics"(d): execution error along the camera depth axis and
# success with and without the bounded depth compensation (Phase 5), under a calibration
# residual and a contact disturbance. The paper does not state a trial count; 10 per task here.
#   genvid2robot experiment experiments/depth_compensation.yaml --out results/depth_compensation -j 2
# The calibration residual is the twin's (sensor.calibration_residual, on by default and set
# here explicitly); "without" turns the correction off (depth_compensation.enabled: false: the
# error is still measured, so trials.csv gets depth_error_uncompensated_mm for that variant and
# depth_error_compensated_mm for the other).
# TODO: the paper's contact disturbance has no key in the twin yet (no config key defines one);
# until it does, only the calibration residual disturbs the execution.
name: depth_compensation
description: "Depth-axis execution error and success with and without bounded depth compensation."
paper: "Fig. fig:ablation_diagnostics (d) (bounded depth compensation)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 10
base_seed: 3000
perturb: fixed
config:
  sensor.calibration_residual: true
variants:
  - name: with_compensation
    label: With compensation
    method: genvid2robot
  - name: without_compensation
    label: Without compensation
    method: genvid2robot
    overrides:
      depth_compensation.enabled: false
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
