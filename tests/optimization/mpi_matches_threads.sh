#!/usr/bin/env bash
# The same scenario optimized by one process (2 threads) and by 2 MPI ranks gives identical results:
# the same CMA-ES state (checkpoint), the same generation history and the same best controller.
# Usage: mpi_matches_threads.sh BIOLOCO_EXE MPIEXEC WORK_DIR
set -euo pipefail
exe=$1; mpiexec=$2; work=$3
scenario="$(cd "$(dirname "$0")" && pwd)/data/tiny_walk.yaml"
rm -rf "$work"; mkdir -p "$work"
"$exe" optimize "$scenario" --out "$work/threads" --threads 2 2> "$work/threads.log"
root=(); [ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
OMPI_MCA_rmaps_base_oversubscribe=1 "$mpiexec" "${root[@]}" --oversubscribe -np 2 \
  "$exe" optimize "$scenario" --out "$work/mpi" --threads 1 2> "$work/mpi.log"
grep -q "2 MPI ranks" "$work/mpi.log" || { echo "FAIL: the MPI run did not use 2 ranks"; cat "$work/mpi.log"; exit 1; }
# Wall times differ (a 'wall_time_s' line or key, and the last column of each history row), and with them the
# checkpoint's checksum line; all else must match.
strip() { grep -v -i -e "wall" -e "^checksum-" "$1" | sed -E 's/^(([0-9]+ ){2}([^ ]+ ){5})[^ ]+$/\1/; s/^(([^,]+,){7})[^,]+$/\1/'; }
for f in checkpoint.txt generations.csv best_controller.yaml; do
  if ! diff <(strip "$work/threads/$f") <(strip "$work/mpi/$f") > "$work/$f.diff"; then
    echo "FAIL: $f differs between the threaded and the MPI run"; cat "$work/$f.diff"; exit 1
  fi
done
echo "mpi_matches_threads: identical checkpoint, history and best controller (2 threads vs 2 ranks)"
