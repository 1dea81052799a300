#!/usr/bin/env bash
# Times two builds of bioloco on the same job, interleaved (A B A B ...), so that both see the same machine load:
# the 2D main job (20 s of the default walker with the shipped controller, summary only, one core).
# Usage: tools/bench/compare_binaries.sh OLD_BUILD_DIR NEW_BUILD_DIR [REPEATS=7] [OLD_REV]
# OLD_REV (a git revision): the old build reads models/ as of that revision (model files gained keys since).
# Prints each run's real-time factor, the median per build, and the runs' distance/steps/realizations.
set -euo pipefail
old=$1 new=$2 n=${3:-7} rev=${4:-}
cd "$(dirname "$0")/../.."
out=$(mktemp -d)
oldModels=models
if [ -n "$rev" ]; then
  mkdir -p "$out/old_tree" && git archive "$rev" models | tar -x -C "$out/old_tree"
  oldModels=$out/old_tree/models
fi
run() {  # build-dir models-dir tag k (the build's own library first: binaries carry their build folder's RUNPATH)
  LD_LIBRARY_PATH="$1/plugin" "$1/tools/bioloco" simulate "$2/gh2010_walker.yaml" \
    --controller "$2/controllers/walk_1.25_default.yaml" --duration 20 --record-interval 0 --out "$out/$3_$4" \
    > "$out/$3_$4.log" 2>&1 || { cat "$out/$3_$4.log" >&2; exit 1; }
  awk '/^real_time_factor:/ {print $2}' "$out/$3_$4/summary.yaml"
}
declare -a A B
for k in $(seq 1 "$n"); do
  A+=("$(run "$old" "$oldModels" old "$k")")
  B+=("$(run "$new" models new "$k")")
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
echo "old ($old): ${A[*]}  median $(median "${A[@]}")x real time"
echo "new ($new): ${B[*]}  median $(median "${B[@]}")x real time"
for t in old new; do grep -E "^(distance_m|steps|realizations):" "$out/${t}_1/summary.yaml" | tr '\n' ' '; echo "($t)"; done
rm -rf "$out"
