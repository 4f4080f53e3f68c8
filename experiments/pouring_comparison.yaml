# The main comparison's pouring column alone (the same 20 trials per method, base_seed 1000),
# on the default configuration: pouring's success without the other tasks' trials.
#   genvid2robot experiment experiments/pouring_comparison.yaml --out results/pouring_comparison -j 2
name: pouring_comparison
description: "Pouring: GenVid2Robot vs ReKep-, RIGVid- and NovaFlow-style execution, 20 trials, on the defaults (simulation)."
paper: "Fig. fig:success_rate, pouring column (real-world success rates over 20 trials)"
tasks: [pouring]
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
    caption: "Pouring success rates over 20 trials (simulation, default configuration)"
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
