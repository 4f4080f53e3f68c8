#!/usr/bin/env bash
# The main job (README "Demo"): installs, builds and runs one whole trial in the digital twin:
# `genvid2robot run --task lifting --backend sim --seed 1` with the default configuration
# (GV2R_DEMO_TASK=delivery|sweeping|pouring runs another task, on the same defaults).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
bin="${GV2R_BUILD_DIR:-$root/build}/bin/genvid2robot"
out="${GV2R_DEMO_OUT:-$root/demo-out}"
task="${GV2R_DEMO_TASK:-lifting}"
rm -rf "$out"
echo "== genvid2robot run --task $task --backend sim --seed 1 (640x480 twin, headless OSMesa)"
set +e
"$bin" run --task "$task" --backend sim --seed 1 --out "$out/run"
code=$?
set -e
echo
echo "exit code $code (0 = task achieved, 3 = no executable trajectory or task not achieved)"
echo "outputs: $out/run/trial.json, $out/run/execution.mp4, $out/run/plan.json,"
echo "         $out/run/videogen/candidates/ (what the pipeline read), $out/run/observation/"
echo "truth (evaluation only, never read by the pipeline): $out/run/videogen/ground_truth/"
if [ -f "$out/run/report.html" ]; then
  echo "trial report (open in a browser, works offline): $out/run/report.html"
else
  echo "trial report: not written (see the messages above)"
fi
exit $code
