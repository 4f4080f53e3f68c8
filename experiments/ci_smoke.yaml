# A small regression experiment for CI: 2 tasks x 2 trials x 2 variants (GenVid2Robot with and
# without the rigid-geometric filter). Quick enough to run on every change:
#   genvid2robot experiment experiments/ci_smoke.yaml --out build/ci_smoke -j 2
name: ci_smoke
description: "CI regression: GenVid2Robot with and without the filter on two tasks, two trials each."
tasks: [pouring, lifting]
trials_per_task: 2
base_seed: 1000
perturb: fixed
variants:
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
  - name: without_filter
    label: "w/o filter"
    method: genvid2robot
    overrides:
      verify.filter: false
tables:
  - name: success
    caption: "CI regression: success per task"
    rows: variant
    columns: task
    total_column: true
  - name: diagnostics
    caption: "CI regression: verification statistics"
    rows: variant
    columns: metric
    metrics: [candidates_drawn, pass_rate, reprojection_error_px, rotation_error_deg, translation_error_mm]
