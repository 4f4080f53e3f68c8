#!/usr/bin/env bash
# The main job (README "Demo"): installs, builds, generates a synthetic scene with one rigid
# and two corrupted candidate videos, and runs `verify` on it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
bin="${GV2R_BUILD_DIR:-$root/build}/bin/genvid2robot"
out="${GV2R_DEMO_OUT:-$root/demo-out}"
rm -rf "$out"
echo "== 1. synthetic observation + candidate videos (textured box, 60 frames, 640x480)"
"$bin" synth --out "$out/case"
echo
echo "== 2. verify: anchors -> tracking -> per-frame PnP/RANSAC -> acceptance -> selection"
set +e
"$bin" verify --scene "$out/case/scene" --candidates "$out/case/candidates" --out "$out/verify"
code=$?
set -e
echo
echo "exit code $code (0 = a candidate was accepted, 3 = none was)"
echo "outputs: $out/verify/result.json, anchors_overlay.png, overlays/<candidate>.mp4, config.yaml"
echo "truth (for comparison only, never read by verify): $out/case/gt.json"
exit $code
