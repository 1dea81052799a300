#!/usr/bin/env bash
# Times two builds of bioloco on the same job, interleaved (A B A B ...), so that both see the same machine load:
# the 2D main job (20 s of the default walker with the shipped controller, summary only, one core).
# Usage: tools/bench/compare_binaries.sh OLD_BUILD_DIR NEW_BUILD_DIR [REPEATS=7]
# Prints each run's real-time factor and the median per build.
set -euo pipefail
old=$1 new=$2 n=${3:-7}
cd "$(dirname "$0")/../.."
out=$(mktemp -d)
run() {  # build-dir tag k (its own library first: binaries carry the RUNPATH of the folder they were built in)
  LD_LIBRARY_PATH="$1/plugin" "$1/tools/bioloco" simulate models/gh2010_walker.yaml --controller models/controllers/walk_1.25_default.yaml \
    --duration 20 --record-interval 0 --out "$out/$2_$3" > /dev/null 2>&1
  awk '/^real_time_factor:/ {print $2}' "$out/$2_$3/summary.yaml"
}
declare -a A B
for k in $(seq 1 "$n"); do
  A+=("$(run "$old" old "$k")")
  B+=("$(run "$new" new "$k")")
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
echo "old ($old): ${A[*]}  median $(median "${A[@]}")x real time"
echo "new ($new): ${B[*]}  median $(median "${B[@]}")x real time"
for t in old new; do grep -E "^(distance_m|steps|realizations):" "$out/${t}_1/summary.yaml" | tr '\n' ' '; echo "($t)"; done
rm -rf "$out"
