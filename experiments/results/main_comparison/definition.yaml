name: main_comparison
description: GenVid2Robot vs ReKep-, RIGVid- and NovaFlow-style execution, 20 trials per task (simulation).
paper: Fig. fig:success_rate (real-world success rates over 20 trials per task)
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: [fixed]
config:
  {}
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
    caption: Success rates over 20 trials per task (simulation)
    rows: variant
    columns: task
    metric: success
    total_row: false
    total_column: true
    bold_best: true
    labels:
      {}
    paper_values:
      genvid2robot: {all: 86% (69/80), delivery: 85%, lifting: 90%, pouring: 90%, sweeping: 80%}
  - name: failures
    caption: Outcome of every trial per method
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
