# The paper's main comparison (Fig. "success rates"): GenVid2Robot against the reproduced
# ReKep-, RIGVid- and NovaFlow-style baselines on the four tasks, 20 trials each. All methods
# share the grasp source, the IK checker and the execution interface, and every variant of a
# trial judges the same generated candidates (same seed).
#   genvid2robot experiment experiments/main_comparison.yaml --out results/main_comparison -j 2
name: main_comparison
description: "GenVid2Robot vs ReKep-, RIGVid- and NovaFlow-style execution, 20 trials per task (simulation)."
paper: "Fig. fig:success_rate (real-world success rates over 20 trials per task)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: fixed
variants:
  - name: rekep_style
    label: ReKep-style
    method: rekep_style
  - name: rigvid_style
    label: RIGVid-style
    method: rigvid_style
  - name: novaflow_style
    label: NovaFlow-style
    method: novaflow_style
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
tables:
  - name: success
    caption: "Success rates over 20 trials per task (simulation)"
    rows: variant
    columns: task
    total_column: true
    bold_best: true
    # The figure gives no numbers; GenVid2Robot's are those of Table tab:filter_ablation and
    # of the failure analysis (69 of 80).
    paper_values:
      genvid2robot: {pouring: "90%", lifting: "90%", delivery: "85%", sweeping: "80%", all: "86% (69/80)"}
  - name: failures
    caption: "Outcome of every trial per method"
    rows: failure
    columns: variant
    total_row: true
  # The semantic screen (the twin's ORACLE at videogen.oracle.false_accept_rate and
  # false_reject_rate) against the stand-in's ground truth, and how often a semantically wrong
  # candidate was selected. Every variant judges the same candidates, so the screen's rates
  # differ between variants only in how many candidates each drew.
  - name: screening
    caption: "Semantic screen against the ground truth (simulation, evaluation only)"
    rows: variant
    columns: metric
    metrics: [screen_false_accept_rate, screen_false_reject_rate, wrong_semantics_selected]
