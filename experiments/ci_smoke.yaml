# The regression gate of CI: GenVid2Robot with and without the rigid-geometric filter, three
# tasks, two trials each, at the CI's size (320x240, 40-frame candidates, budget 6) with the
# paper's rules (verify.pose_gate off: at 320x240 the twin's small objects leave most poses
# beyond the conditioning rule). `tests/apps/genvid2robot/regression_gate_test.cc` runs it and
# compares every trial's outcome and each variant's statistics with the committed reference
# (experiments/reference/ci_smoke.json); after a deliberate change, rewrite it with
#   genvid2robot experiment experiments/ci_smoke.yaml --out build/ci_smoke -j 2 \
#       --reference experiments/reference/ci_smoke.json --update-reference
name: ci_smoke
description: "CI regression: GenVid2Robot with and without the filter on three tasks, two trials each."
tasks: [lifting, delivery, sweeping]
trials_per_task: 2
base_seed: 1000
perturb: fixed
config:
  sim.image_width: 320
  sim.image_height: 240
  videogen.frames: 40
  run.candidates_per_batch: 3
  run.candidate_budget: 6
  verify.pose_gate: false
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
