#!/usr/bin/env bash
# Runs an experiment as a Slurm job array, for users who outgrow one machine.
#
# Usage:
#   scripts/slurm-array.sh DEFINITION.yaml OUT_DIR SHARDS [EXTRA_EXPERIMENT_OPTIONS...]
# e.g.
#   SBATCH_OPTIONS="--partition=cpu --time=04:00:00 --cpus-per-task=4" \
#     scripts/slurm-array.sh experiments/main_comparison.yaml /scratch/main 16 --set verify.eps_mean_px=4
#
# What it does:
#   1. writes two job scripts into OUT_DIR/slurm/ (kept, so a failed part can be resubmitted
#      by hand with sbatch);
#   2. submits shard.sbatch as an array of SHARDS tasks: task i runs
#        genvid2robot experiment DEFINITION --out OUT_DIR/shard-i --shard i/SHARDS --resume
#                     -j $SLURM_CPUS_PER_TASK --progress lines EXTRA...
#      (--resume: a requeued or resubmitted task continues where it stopped; all variants of
#      a trial are in the same shard, so its generated videos are made once; the worker count
#      comes from --cpus-per-task, so do not pass -j in EXTRA);
#   3. submits merge.sbatch depending on the whole array (afterok): it runs
#        genvid2robot merge OUT_DIR/shard-0 ... OUT_DIR/shard-(SHARDS-1) --out OUT_DIR/merged
#      which writes the combined trials.csv and the tables into OUT_DIR/merged.
# If an array task fails (exit != 0), the merge job never starts: look at
# OUT_DIR/slurm/shard-<i>.log, fix the cause, then rerun this script with the same arguments
# (finished trials are kept) or run the merge command above by hand.
#
# Environment:
#   GV2R_BIN        the genvid2robot binary (default: build/bin/genvid2robot of this checkout);
#                   it must be reachable from the compute nodes (shared file system)
#   SBATCH_OPTIONS  extra options for both sbatch calls (partition, time, account, cpus...)
#   SBATCH          the sbatch command (default: sbatch)
# Every path is made absolute, because jobs start in another directory.
set -euo pipefail

usage() {
  sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//' >&2
  exit 2
}
[ $# -ge 3 ] || usage
definition="$1"
out_dir="$2"
shards="$3"
shift 3
extra=("$@")

root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${GV2R_BIN:-$root/build/bin/genvid2robot}"
sbatch="${SBATCH:-sbatch}"
read -r -a sbatch_options <<<"${SBATCH_OPTIONS:-}"

case "$shards" in
  '' | *[!0-9]* | 0) echo "slurm-array.sh: SHARDS must be a positive whole number, got '$shards'" >&2; exit 2 ;;
esac
[ -f "$definition" ] || { echo "slurm-array.sh: $definition: no such definition file" >&2; exit 2; }
[ -x "$bin" ] || { echo "slurm-array.sh: $bin: not an executable (build first, or set GV2R_BIN)" >&2; exit 2; }
command -v "$sbatch" >/dev/null 2>&1 || { echo "slurm-array.sh: $sbatch not found (is Slurm installed?)" >&2; exit 2; }

definition="$(cd "$(dirname "$definition")" && pwd)/$(basename "$definition")"
bin="$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")"
mkdir -p "$out_dir/slurm"
out_dir="$(cd "$out_dir" && pwd)"
name="$(basename "$definition" .yaml)"

# The array task: one shard per task.
{
  echo '#!/usr/bin/env bash'
  echo "#SBATCH --job-name=gv2r-$name"
  echo "#SBATCH --output=$out_dir/slurm/shard-%a.log"
  echo 'set -euo pipefail'
  echo 'i="${SLURM_ARRAY_TASK_ID:?this script runs as a Slurm array task}"'
  printf 'exec %q experiment %q --out %q"/shard-$i" --shard "$i/%s" --resume -j "${SLURM_CPUS_PER_TASK:-1}" --progress lines' \
    "$bin" "$definition" "$out_dir" "$shards"
  for option in "${extra[@]+"${extra[@]}"}"; do printf ' %q' "$option"; done
  echo
} >"$out_dir/slurm/shard.sbatch"

# The merge, after every shard.
{
  echo '#!/usr/bin/env bash'
  echo "#SBATCH --job-name=gv2r-$name-merge"
  echo "#SBATCH --output=$out_dir/slurm/merge.log"
  echo 'set -euo pipefail'
  printf 'exec %q merge' "$bin"
  for ((i = 0; i < shards; i++)); do printf ' %q' "$out_dir/shard-$i"; done
  printf ' --out %q\n' "$out_dir/merged"
} >"$out_dir/slurm/merge.sbatch"
chmod +x "$out_dir/slurm/shard.sbatch" "$out_dir/slurm/merge.sbatch"

array_job="$("$sbatch" --parsable --array="0-$((shards - 1))" "${sbatch_options[@]+"${sbatch_options[@]}"}" \
  "$out_dir/slurm/shard.sbatch")"
array_job="${array_job%%;*}"  # --parsable prints "id" or "id;cluster"
merge_job="$("$sbatch" --parsable --dependency="afterok:$array_job" \
  "${sbatch_options[@]+"${sbatch_options[@]}"}" "$out_dir/slurm/merge.sbatch")"
merge_job="${merge_job%%;*}"
echo "submitted array job $array_job ($shards shards of $name -> $out_dir/shard-*)"
echo "submitted merge job $merge_job (after the array succeeds -> $out_dir/merged)"
echo "watch: squeue -j $array_job,$merge_job   logs: $out_dir/slurm/"
