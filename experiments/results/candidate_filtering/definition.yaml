# The paper's Table "Generated-trajectory filtering": candidates drawn until one passes (or the
# budget is spent), pass rate (accepted / drawn) and mean reprojection error, per task. Same
# seeds and variant name as main_comparison, so
#   genvid2robot tables results/main_comparison --definition experiments/candidate_filtering.yaml
# tabulates it from that run without running anything; or run it alone:
#   genvid2robot experiment experiments/candidate_filtering.yaml --out results/candidate_filtering -j 2
name: candidate_filtering
description: "Generated-candidate filtering statistics of GenVid2Robot per task."
paper: "Table tab:trajectory_filter (Generated-trajectory filtering)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: fixed
variants:
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
tables:
  - name: candidate_filtering
    caption: "Generated-trajectory filtering (simulation)"
    rows: task
    columns: metric
    metrics: [candidates_drawn, pass_rate, reprojection_error_px]
    paper_values:
      pouring: {candidates_drawn: "2.1", pass_rate: "61%", reprojection_error_px: "3.4 px"}
      lifting: {candidates_drawn: "1.6", pass_rate: "74%", reprojection_error_px: "2.8 px"}
      delivery: {candidates_drawn: "1.9", pass_rate: "68%", reprojection_error_px: "3.1 px"}
      sweeping: {candidates_drawn: "2.4", pass_rate: "55%", reprojection_error_px: "4.0 px"}
chart: false
