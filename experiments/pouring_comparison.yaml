# The main comparison's pouring column with the pouring tracker overlay of
# assets/config/pouring.yaml applied to every variant (main_comparison.yaml runs the defaults,
# with which the built-in tracker loses the cup). Same seeds as the main comparison's pouring
# trials (base_seed 1000).
#   genvid2robot experiment experiments/pouring_comparison.yaml --out results/pouring_comparison -j 2
name: pouring_comparison
description: "Pouring: GenVid2Robot vs ReKep-, RIGVid- and NovaFlow-style execution, 20 trials, with the pouring tracker overlay (simulation)."
paper: "Fig. fig:success_rate, pouring column (real-world success rates over 20 trials)"
tasks: [pouring]
trials_per_task: 20
base_seed: 1000
perturb: fixed
config:
  tracking.predict_turn: true
  tracking.template_update: true
  tracking.trust_full_matches: true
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
    caption: "Pouring success rates over 20 trials (simulation, tracker overlay)"
    rows: variant
    columns: task
    bold_best: true
    paper_values:
      genvid2robot: {pouring: "90%"}
  - name: failures
    caption: "Outcome of every pouring trial per method"
    rows: failure
    columns: variant
    total_row: true
