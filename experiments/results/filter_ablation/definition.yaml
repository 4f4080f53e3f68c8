name: filter_ablation
description: GenVid2Robot with and without the rigid-geometric consistency filter.
paper: Table tab:filter_ablation (Ablation of rigid-geometric consistency filtering)
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: [fixed]
config:
  {}
variants:
  - name: without_filter
    label: w/o filter
    method: genvid2robot
    overrides:
      verify.filter: false
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
    overrides:
      {}
tables:
  - name: filter_ablation
    caption: Ablation of rigid-geometric consistency filtering (simulation)
    rows: variant
    columns: task
    metric: success
    total_row: false
    total_column: false
    bold_best: true
    labels:
      delivery: Delivery
    paper_values:
      genvid2robot: {delivery: 85%, lifting: 90%, pouring: 90%, sweeping: 80%}
      without_filter: {delivery: 70%, lifting: 80%, pouring: 75%, sweeping: 60%}
chart: true
