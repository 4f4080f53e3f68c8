# The paper's Fig. "perturb_traj"(a): success under fixed, mild and moderate initial layouts
# (the twin's perturbation ranges are in its config section). The fixed level repeats
# main_comparison's GenVid2Robot trials (same seeds).
#   genvid2robot experiment experiments/layout_perturbation.yaml --out results/layout_perturbation -j 2
name: layout_perturbation
description: "GenVid2Robot success under fixed, mild and moderate initial layout perturbation."
paper: "Fig. fig:perturb_traj (a) (initial layout perturbation robustness)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: [fixed, mild, moderate]
variants:
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
tables:
  - name: layout_perturbation
    caption: "Success under initial layout perturbation (simulation)"
    rows: perturb
    columns: task
    total_column: true
chart: false
