name: pilot_comparison
description: "Pilot (not the paper's counts): the four methods on delivery and sweeping, 4 trials each, 320x240, 40-frame candidates."
tasks: [delivery, sweeping]
trials_per_task: 4
base_seed: 1000
perturb: fixed
config:
  sim.image_width: 320
  sim.image_height: 240
  videogen.frames: 40
variants:
  - {name: rekep_style, label: ReKep-style, method: rekep_style}
  - {name: rigvid_style, label: RIGVid-style, method: rigvid_style}
  - {name: novaflow_style, label: NovaFlow-style, method: novaflow_style}
  - {name: genvid2robot, label: GenVid2Robot, method: genvid2robot}
  - name: without_filter
    label: "w/o filter"
    method: genvid2robot
    overrides:
      verify.filter: false
tables:
  - name: success
    caption: "Pilot success (4 trials per task, simulation, 320x240)"
    rows: variant
    columns: task
    total_column: true
  - name: failures
    caption: "Outcome of every trial per method"
    rows: failure
    columns: variant
