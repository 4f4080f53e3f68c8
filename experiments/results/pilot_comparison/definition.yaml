name: pilot_comparison
description: "Pilot (not the paper's counts): the four methods on delivery and sweeping, 4 trials each, 320x240, 40-frame candidates."
paper: ""
tasks: [delivery, sweeping]
trials_per_task: 4
base_seed: 1000
perturb: [fixed]
config:
  sim.image_width: 320
  sim.image_height: 240
  videogen.frames: 40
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
  - name: without_filter
    label: w/o filter
    method: genvid2robot
    overrides:
      verify.filter: false
tables:
  - name: success
    caption: Pilot success (4 trials per task, simulation, 320x240)
    rows: variant
    columns: task
    metric: success
    total_row: false
    total_column: true
    bold_best: false
    labels:
      {}
    paper_values:
      {}
  - name: failures
    caption: Outcome of every trial per method
    rows: failure
    columns: variant
    total_row: false
    total_column: false
    bold_best: false
    labels:
      {}
    paper_values:
      {}
chart: true
