#!/usr/bin/env bash
# Sets up, builds and runs the main job: a simulated person walks through a rendered building while
# the unit's cameras record what they see, then the unit guides them home by the belt alone.
# Output folder: $1 (default: out/demo).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/demo}"
./scripts/setup.sh
cmake --preset host >/dev/null
cmake --build --preset host --target bodynav
./build/host/src/app/bodynav sim walk --world office-loop --seed 1 --max-seconds 60 --out "$out"
./build/host/src/app/bodynav sim render --world office-loop --at 3,1.5,0 --out "$out/view" >/dev/null
echo "frames: $out/<camera>/*.png   plan with the walked path: $out/plan.png   one view: $out/view/mosaic.png"
# The closed loop: train the rig, record a walk that goes round the loop and back along part of it
# (the map closes the loop), then guide a simulated person home by the belt — the short way round.
./build/host/src/app/bodynav sim run --world office-loop --route revisit --scenario homing --seed 1 \
  --out "$out/homing"
echo "guided homing: $out/homing/run.png (blue: taught route, red: guided walk, green: cues), report: $out/homing/report.json"
