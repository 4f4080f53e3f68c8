#!/usr/bin/env bash
# Reproduces every table of the paper in simulation: runs each definition
# of experiments/*.yaml except ci_smoke into experiments/results/<name>/ and prints the wall
# time of each and of the whole reproduction. Long (see experiments/README.md, "Reproducing
# the paper"); NOT run by scripts/test.sh. Build first (scripts/build.sh).
#
#   scripts/reproduce.sh            the reduced trial-video setting (below), -j 2
#   scripts/reproduce.sh --full     the paper's setting for every definition (640x480 twin,
#                                   videogen.frames as in assets/config/default.yaml)
#
# Environment: GV2R_BUILD_DIR (build/), GV2R_RESULTS_DIR (experiments/results), GV2R_JOBS (2),
# GV2R_EXPERIMENT_ARGS (extra arguments of every `experiment`, e.g. "--trials-per-task 1" for a
# quick check of the whole script; not for results).
# A killed reproduction continues where it stopped when started again (each definition whose
# folder has a trials.csv is resumed; a finished one costs only its tables).
# It writes <results>/manifest.json after every definition: the commit and date of the run, the
# setting, the machine (CPU model, core count) and, per definition, its wall time, exit status
# and the trials in its trials.csv.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${GV2R_BUILD_DIR:-$root/build}/bin/genvid2robot"
results="${GV2R_RESULTS_DIR:-$root/experiments/results}"
jobs="${GV2R_JOBS:-2}"
read -r -a extra <<<"${GV2R_EXPERIMENT_ARGS:-}"
defs="$root/experiments"

# The reduced setting of the trial videos: the twin's camera at 480x360 (same field of view)
# and 60-frame candidates. (At the CI tests' 320x240 with 40 frames the built-in tracker loses
# most anchors of a turning object between frames: e.g. delivery seed 21000 accepts none of
# 15 candidates there, and succeeds at 480x360 / 60 frames, 1.0 deg / 5.5 mm motion error.)
# runtime_profile pins the paper's 153-frame 640x480 setting in its own `config`, which
# overrides these.
setting=(--set sim.image_width=480 --set sim.image_height=360 --set videogen.frames=60)
if [[ "${1:-}" == "--full" ]]; then
  setting=()
  shift
fi
[[ $# -eq 0 ]] || { echo "usage: scripts/reproduce.sh [--full]" >&2; exit 2; }
[[ -x "$bin" ]] || { echo "$bin: not built (run scripts/build.sh)" >&2; exit 2; }
unset DISPLAY  # the twin renders headless through OSMesa

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { s = b - a; printf "%dh %02dm %02ds", s / 3600, (s % 3600) / 60, s % 60 }'; }

commit="$(git -C "$root" describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)"
started="$(date -u +%Y-%m-%dT%H:%M:%SZ)"
cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)"
entries=()

trials_in() {  # trials.csv -> its number of trial rows
  [[ -f "$1" ]] && echo $(($(wc -l <"$1") - 1)) || echo 0
}

json_text() {  # a string as a JSON string literal (backslashes and quotes escaped)
  local text="${1//\\/\\\\}"
  printf '"%s"' "${text//\"/\\\"}"
}

write_manifest() {  # total wall seconds so far
  local body="" entry
  for entry in "${entries[@]}"; do body+="${body:+,}"$'\n'"    $entry"; done
  {
    printf '{\n  "commit": %s,\n  "started_utc": %s,\n' "$(json_text "$commit")" "$(json_text "$started")"
    printf '  "setting": %s,\n  "cpu": %s,\n  "cores": %s,\n' "$(json_text "${setting[*]:-paper}")" \
      "$(json_text "$cpu")" "$(nproc)"
    printf '  "wall_s": %s,\n  "definitions": [%s\n  ]\n}\n' "$1" "$body"
  } >"$results/manifest.json"
}

record() {  # name source wall_s exit
  entries+=("{\"name\": $(json_text "$1"), \"source\": $(json_text "$2"), \"wall_s\": $3, \"exit\": $4, \"trials\": $(trials_in "$results/$1/trials.csv")}")
  write_manifest "$(awk -v a="$start" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')"
}

run_definition() {  # name jobs [--reuse DIR ...]
  local name="$1" j="$2" out="$results/$1" resume=()
  shift 2
  [[ -f "$out/trials.csv" ]] && resume=(--resume)
  local t0
  t0="$(now)"
  echo "== $name (-j $j) -> $out"
  local status=0
  "$bin" experiment "$defs/$name.yaml" --out "$out" -j "$j" --progress lines \
    "${resume[@]}" "$@" "${setting[@]}" "${extra[@]}" || status=$?
  echo "== $name: $(elapsed "$t0" "$(now)") (exit $status)"
  record "$name" run "$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')" "$status"
  # Exit 1 = some trials raised an internal error (recorded; --resume --retry-errors reruns
  # them): the other tables are still made. Anything else stops the reproduction.
  if [[ $status -eq 1 ]]; then failed+=("$name"); elif [[ $status -ne 0 ]]; then exit "$status"; fi
}

# A definition whose trials are a subset of another's (same seeds and variant name): its
# tables are made from that run's trials.csv, nothing is run again.
tabulate_from() {  # name source
  local name="$1" source="$results/$2" out="$results/$1"
  echo "== $name: tables from $source/trials.csv (same seeds and variant)"
  mkdir -p "$out"
  cp "$source/trials.csv" "$out/trials.csv"
  cp "$defs/$name.yaml" "$out/definition.yaml"
  mkdir -p "$out/config"
  cp "$source/config/genvid2robot.yaml" "$out/config/genvid2robot.yaml"
  "$bin" tables "$out"
  record "$name" "tables from $2" 0 0
}

failed=()
start="$(now)"
mkdir -p "$results"
run_definition main_comparison "$jobs"
tabulate_from candidate_filtering main_comparison
tabulate_from failure_analysis main_comparison
# Trials shared with main_comparison (variant genvid2robot on its seeds, same configuration:
# the "with filter" row, the fixed layout level) are taken from it, not run again.
run_definition filter_ablation "$jobs" --reuse "$results/main_comparison"
run_definition anchor_selection "$jobs"
run_definition layout_perturbation "$jobs" --reuse "$results/main_comparison"
run_definition depth_compensation "$jobs"
# Alone (-j 1): module times are not inflated by a concurrent trial.
run_definition runtime_profile 1
echo "== reproduction: $(elapsed "$start" "$(now)") wall on $(nproc) cores" \
  "(setting: ${setting[*]:-paper})"
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "trials with internal errors in: ${failed[*]} (see their trials.csv error column)" >&2
  exit 1
fi
