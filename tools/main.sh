#!/usr/bin/env bash
# README command (1): install dependencies, build (Release), run the main job on the shipped default model:
# 20 s of the GH2010 planar walker (the default, non-stiff model) with the shipped optimized reflex controller.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
out=${1:-results/walk}
./build/tools/bioloco simulate models/gh2010_walker.yaml --controller models/controllers/walk_1.25_default.yaml \
  --duration 20 --out "$out"
echo "[main] results in $out: summary.yaml, timeseries.csv"
