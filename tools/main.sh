#!/usr/bin/env bash
# README command (1): install dependencies, build (Release), run the main job on the shipped default model.
# Until the walker exists, the main job is the muscle experiment on the shipped GH2010 muscle set.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
out=${1:-results/mtu-experiment}
./build/tools/bioloco mtu-experiment models/muscles/gh2010.yaml --out "$out"
echo "[main] results in $out (summary: $out/summary.yaml)"
