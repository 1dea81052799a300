#!/usr/bin/env bash
# How the cost of a simulation step grows with DOFs and MTUs (docs/benchmarks.md, "How cost grows"): the 2D walker
# (9 DOF, 16 MTUs), the 3D humanoid walking and standing (30 joint DOFs + a free pelvis, 16 MTUs) and the same
# humanoid standing with 80 MTUs (tools/bench/scaling_models.py). Fixed semi-explicit Euler at 1/1200 s, one core,
# summary only (--record-interval 0); each row is the median of REPEATS runs of µs per integrator step
# (summary.yaml: wall_time_s / integrator_steps).
# Usage: tools/bench/cost_scaling.sh [BUILD_DIR=build] [REPEATS=3]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}; n=${2:-3}
exe=(env LD_LIBRARY_PATH="$build/plugin" "$build/tools/bioloco")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 tools/bench/scaling_models.py --copies 5 --out "$out/models" > /dev/null
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
row() {  # label dofs mtus model controller duration
  local us=() rt=()
  for k in $(seq 1 "$n"); do
    "${exe[@]}" simulate "$4" --controller "$5" --duration "$6" --record-interval 0 --out "$out/run" > /dev/null 2>&1 ||
      { echo "failed: $4 $5" >&2; exit 1; }
    us+=("$(awk '/^wall_time_s:/ {w=$2} /^integrator_steps:/ {s=$2} END {printf "%.2f", 1e6 * w / s}' "$out/run/summary.yaml")")
    rt+=("$(awk '/^real_time_factor:/ {printf "%.1f", $2}' "$out/run/summary.yaml")")
  done
  printf '| %s | %s | %s | %s | %s× |\n' "$1" "$2" "$3" "$(median "${us[@]}")" "$(median "${rt[@]}")"
}
echo "| run | DOFs | MTUs | µs per step | real-time factor |"
echo "|---|---|---|---|---|"
row "2D walker, walking (walk_1.25_default, 10 s)" 9 16 models/gh2010_walker.yaml models/controllers/walk_1.25_default.yaml 10
row "3D humanoid, walking (stage 4, 10 s)" "30 + 6" 16 models/humanoid3d.yaml models/controllers/humanoid3d_walk_1.25_stage4.yaml 10
row "3D humanoid, standing (PD servos, 5 s)" "30 + 6" 16 models/humanoid3d.yaml models/controllers/humanoid3d_stand_pd.yaml 5
row "3D humanoid, standing, every MTU split in 5 (5 s)" "30 + 6" 80 "$out/models/humanoid3d_80mtu.yaml" models/controllers/humanoid3d_stand_pd.yaml 5
