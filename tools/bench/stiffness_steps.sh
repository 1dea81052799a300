#!/usr/bin/env bash
# docs/benchmarks.md "Stiffness": the fastest mode of the walker as the default model's four [numerics] constants
# are applied to the literal GH2010 model one after another (controller gh2010_walk_balance.yaml, see2 1e-3 walk,
# modes at 0.05-1.2 s). Usage: bash tools/bench/stiffness_steps.sh   (after bash tools/build.sh)
set -euo pipefail
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
lit=models/gh2010_walker_literal.yaml
base="s#set: muscles/#set: $PWD/models/muscles/#"
step1="$base; s/vertical_max_velocity_mps: 0.03 /vertical_max_velocity_mps: 3.0 /"
step2="$step1; s/max_velocity_deg_per_s: 1 /max_velocity_deg_per_s: 30 /"
step3="$step2; s#^  set: \(.*\)#  set: \1\n  options: {fiber_damping: 0.1}#"
step4="$step3; s/horizontal_max_velocity_mps: 0.03 /horizontal_max_velocity_mps: 0.3 /"
names=("literal" "+ v_gy,max 3 m/s" "+ omega_max 30 deg/s" "+ fiber damping 0.1" "+ v_gx,max 0.3 m/s (= default)")
scripts=("$base" "$step1" "$step2" "$step3" "$step4")
for i in 0 1 2 3 4; do
  sed "${scripts[$i]}" "$lit" > "$tmp/m$i.yaml"
  echo "== ${names[$i]}"
  ./build/tools/stiffness_modes "$tmp/m$i.yaml" models/controllers/gh2010_walk_balance.yaml \
      0.05 0.1 0.15 0.2 0.3 0.45 0.6 0.9 1.2 | grep -A1 "^t =" | grep "λ" | sort -t= -k3 -g -r | head -3
done
# The horizontal stick damping is stiff in push-off, which the shipped (optimized) controller's gait has:
for i in 3 4; do
  echo "== shipped controller, ${names[$i]}"
  ./build/tools/stiffness_modes "$tmp/m$i.yaml" models/controllers/walk_1.25_default.yaml \
      $(seq 0.90 0.02 1.10) | grep -A1 "^t =" | grep "λ" | sort -t= -k3 -g -r | head -2
done
rm -rf "$tmp"
