name: layout_perturbation
description: GenVid2Robot success under fixed, mild and moderate initial layout perturbation.
paper: Fig. fig:perturb_traj (a) (initial layout perturbation robustness)
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: [fixed, mild, moderate]
config:
  {}
variants:
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
    overrides:
      {}
tables:
  - name: layout_perturbation
    caption: Success under initial layout perturbation (simulation)
    rows: perturb
    columns: task
    metric: success
    total_row: false
    total_column: true
    bold_best: false
    labels:
      {}
    paper_values:
      {}
chart: false
