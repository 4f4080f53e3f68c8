name: pouring_comparison
description: "Pouring: GenVid2Robot vs ReKep-, RIGVid- and NovaFlow-style execution, 20 trials, with the pouring tracker overlay (simulation)."
paper: Fig. fig:success_rate, pouring column (real-world success rates over 20 trials)
tasks: [pouring]
trials_per_task: 20
base_seed: 1000
perturb: [fixed]
config:
  tracking.predict_turn: true
  tracking.template_update: true
  tracking.trust_full_matches: true
variants:
  - name: rekep_style
    label: ReKep-style
    method: rekep_style
    overrides:
      {}
  - name: rigvid_style
    label: RIGVid-style
    method: rigvid_style
    overrides:
      {}
  - name: novaflow_style
    label: NovaFlow-style
    method: novaflow_style
    overrides:
      {}
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
    overrides:
      {}
tables:
  - name: success
    caption: Pouring success rates over 20 trials (simulation, tracker overlay)
    rows: variant
    columns: task
    metric: success
    total_row: false
    total_column: false
    bold_best: true
    labels:
      {}
    paper_values:
      genvid2robot: {pouring: 90%}
  - name: failures
    caption: Outcome of every pouring trial per method
    rows: failure
    columns: variant
    total_row: true
    total_column: false
    bold_best: false
    labels:
      {}
    paper_values:
      {}
chart: true
