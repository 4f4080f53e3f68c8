# The paper's failure analysis (Sec. "Failure Analysis"): outcome counts per failure class over
# all GenVid2Robot trials (paper: 80 trials, 69 successes, 8 workspace-limit, 2 keypoint-loss,
# 1 grasp-execution failures). Same seeds and variant name as main_comparison, so
#   genvid2robot tables results/main_comparison --definition experiments/failure_analysis.yaml
# tabulates it from that run without running anything; or run it alone:
#   genvid2robot experiment experiments/failure_analysis.yaml --out results/failure_analysis -j 2
name: failure_analysis
description: "Outcome counts per failure class over all GenVid2Robot trials."
paper: "Sec. sec:failure_analysis (failure analysis)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: fixed
variants:
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
tables:
  - name: failure_analysis
    caption: "Failure analysis of GenVid2Robot (simulation)"
    rows: failure
    columns: task
    total_row: true
    total_column: true
    paper_values:
      success: {all: "69"}
      no_accepted_candidate: {all: "0"}
      keypoint_loss: {all: "2"}
      workspace_limit: {all: "8"}
      grasp_failure: {all: "1"}
      task_not_achieved: {all: "0"}
      all: {all: "80"}
