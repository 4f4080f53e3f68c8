# The paper's Table "Ablation of rigid-geometric consistency filtering": GenVid2Robot with and
# without the filter (every candidate accepted). Same seeds as main_comparison.
#   genvid2robot experiment experiments/filter_ablation.yaml --out results/filter_ablation -j 2
name: filter_ablation
description: "GenVid2Robot with and without the rigid-geometric consistency filter."
paper: "Table tab:filter_ablation (Ablation of rigid-geometric consistency filtering)"
tasks: [pouring, lifting, delivery, sweeping]
trials_per_task: 20
base_seed: 1000
perturb: fixed
variants:
  - name: without_filter
    label: "w/o filter"
    method: genvid2robot
    overrides:
      verify.filter: false
  - name: genvid2robot
    label: GenVid2Robot
    method: genvid2robot
tables:
  - name: filter_ablation
    caption: "Ablation of rigid-geometric consistency filtering (simulation)"
    rows: variant
    columns: task
    bold_best: true
    labels: {delivery: Delivery}
    paper_values:
      without_filter: {pouring: "75%", lifting: "80%", delivery: "70%", sweeping: "60%"}
      genvid2robot: {pouring: "90%", lifting: "90%", delivery: "85%", sweeping: "80%"}
